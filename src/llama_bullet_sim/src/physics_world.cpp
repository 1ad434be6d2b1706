#include "llama_bullet_sim/physics_world.h"

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Dynamics/btRigidBody.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace llama_bullet_sim {
namespace {

// Collision filter groups: robot links meet obstacles only (never each other,
// never the ground, which is the penalty model).
constexpr int kRobotGroup = 1 << 8;
constexpr int kObstacleGroup = 1 << 9;
// btCollisionObject::m_userIndex2 tag of obstacles (m_userIndex holds their index).
constexpr int kObstacleTag = 7001;

btVector3 toBt(const Eigen::Vector3d& v) { return btVector3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const btVector3& v) { return {v.x(), v.y(), v.z()}; }
btQuaternion toBt(const Eigen::Quaterniond& q) { return btQuaternion(q.x(), q.y(), q.z(), q.w()); }
Eigen::Quaterniond toEigen(const btQuaternion& q) { return Eigen::Quaterniond(q.w(), q.x(), q.y(), q.z()); }
btTransform toBt(const Eigen::Isometry3d& t) {
  return btTransform(toBt(Eigen::Quaterniond(t.rotation())), toBt(Eigen::Vector3d(t.translation())));
}
Eigen::Isometry3d toEigen(const btTransform& t) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = toEigen(t.getRotation()).toRotationMatrix();
  out.translation() = toEigen(t.getOrigin());
  return out;
}
Eigen::Isometry3d toEigen(const urdf::Pose& p) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  out.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return out;
}

/// Bullet's multibody world without the motion prediction for continuous
/// collision detection, which this simulator does not use (every body but the
/// robot is static and the step is fixed): the predicted link transforms would
/// be computed and never read.
class MultiBodyWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

 protected:
  void predictUnconstraintMotion(btScalar time_step) override {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(time_step);
  }
};

/// One link of the tree in Bullet order (index 0 = root/base).
struct LinkModel {
  std::string name;
  int parent = -1;                  //!< index into the LinkModel array of the parent (-1 for the root)
  urdf::JointConstSharedPtr joint;  //!< null for the root
  Eigen::Isometry3d link_T_com = Eigen::Isometry3d::Identity();  //!< principal COM frame in the link frame
  double mass = 0.0;
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();  //!< principal moments [kg m^2]
  std::vector<urdf::CollisionSharedPtr> collisions;
};

/// Mass, COM frame aligned with the principal axes, and principal moments of a URDF link.
Status readInertia(const urdf::Link& link, LinkModel* m) {
  if (!link.inertial) return Status::success();
  const urdf::Inertial& in = *link.inertial;
  m->mass = in.mass;
  if (!std::isfinite(in.mass) || in.mass < 0.0) {
    return Status::failure("link '" + link.name + "': mass must be a non-negative number");
  }
  Eigen::Matrix3d i_in;
  i_in << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  if (!i_in.allFinite()) return Status::failure("link '" + link.name + "': inertia is not finite");
  const Eigen::Isometry3d origin = toEigen(in.origin);
  const Eigen::Matrix3d i_link = origin.linear() * i_in * origin.linear().transpose();
  Eigen::Matrix3d rot = Eigen::Matrix3d::Identity();
  Eigen::Vector3d moments = i_link.diagonal();
  const double off = std::max({std::abs(i_link(0, 1)), std::abs(i_link(0, 2)), std::abs(i_link(1, 2))});
  if (off > 1e-12 * i_link.trace()) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(i_link);
    rot = eig.eigenvectors();
    if (rot.determinant() < 0) rot.col(2) = -rot.col(2);
    moments = eig.eigenvalues();
  }
  if ((moments.array() < 0.0).any()) {
    return Status::failure("link '" + link.name + "': inertia is not positive semi-definite");
  }
  m->inertia = moments;
  m->link_T_com = Eigen::Isometry3d::Identity();
  m->link_T_com.translation() = origin.translation();
  m->link_T_com.linear() = rot;
  return Status::success();
}

}  // namespace

Status PhysicsParams::validate() const {
  if (!(std::isfinite(time_step) && time_step > 0.0 && time_step <= 0.01)) {
    return Status::failure("physics: time_step must be in (0, 0.01] s");
  }
  if (!gravity.allFinite()) return Status::failure("physics: gravity must be finite");
  if (solver_iterations < 1) return Status::failure("physics: solver_iterations must be >= 1");
  if (mobility_refresh_steps < 1) return Status::failure("physics: mobility_refresh_steps must be >= 1");
  if (!(std::isfinite(obstacle_friction) && obstacle_friction >= 0.0)) {
    return Status::failure("physics: obstacle_friction must be a non-negative number");
  }
  if (!std::isfinite(obstacle_contact_distance)) {
    return Status::failure("physics: obstacle_contact_distance must be finite");
  }
  return contact.validate();
}

struct PhysicsWorld::Impl {
  explicit Impl(const PhysicsParams& p) : params(p), law(p.contact) {}

  PhysicsParams params;
  GroundContactLaw law;

  // Declared in construction order; the world goes first on destruction.
  std::unique_ptr<btDefaultCollisionConfiguration> config;
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btDbvtBroadphase> broadphase;
  std::unique_ptr<btMultiBodyConstraintSolver> solver;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits;
  std::vector<std::unique_ptr<btRigidBody>> obstacles;
  std::unique_ptr<btMultiBodyDynamicsWorld> world;

  std::vector<LinkModel> links;           //!< index = Bullet link index + 1
  std::map<std::string, int> link_index;  //!< URDF link name -> Bullet link index (-1 root)
  std::vector<std::string> joint_names;
  std::vector<int> joint_link;  //!< movable joint -> Bullet link index
  std::map<std::string, int> joint_index;
  std::vector<GroundContactPoint> contact_points;
  std::vector<int> contact_link;               //!< Bullet link index of each point
  std::vector<Eigen::Vector3d> contact_local;  //!< sphere centre / corner in the COM frame
  std::vector<ContactPointState> contact_state;
  std::vector<GroundContactReport> contact_reports;
  std::vector<Eigen::Matrix3d> contact_mobility;  //!< cached W of each point
  std::vector<long> mobility_step;                //!< step W was computed at, -1 = stale
  std::vector<Eigen::Vector3d> prev_velocity;     //!< contact point velocity one step ago
  std::vector<Eigen::Vector3d> prev_force;        //!< its ground force one step ago
  std::vector<char> has_prev;                     //!< the two above are valid
  double min_effective_mass = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector3d> link_v, link_w;  //!< COM velocity, angular velocity (world), index = link + 1
  std::vector<ObstacleContact> obstacle_contacts;
  Eigen::VectorXd q, qd, effort;
  double total_mass = 0.0;
  double time = 0.0;
  long steps = 0;

  btAlignedObjectArray<btScalar> scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  btAlignedObjectArray<btMatrix3x3> scratch_m;
  btAlignedObjectArray<btQuaternion> fk_rot;
  btAlignedObjectArray<btVector3> fk_pos;
  std::vector<btScalar> jac[3], delta[3];

  Status build(const urdf::ModelInterface& model);
  Status addShapes(int bullet_link, const LinkModel& m);
  btTransform comTransform(int bullet_link) const {
    return bullet_link < 0 ? body->getBaseWorldTransform() : body->getLink(bullet_link).m_cachedWorldTransform;
  }
  void refresh(bool teleported);
  void computeLinkVelocities();
  Eigen::Matrix3d mobilityAt(int link, const btVector3& p);
  void resetContacts() {
    contact_state.assign(contact_points.size(), ContactPointState());
    mobility_step.assign(contact_points.size(), -1);
    prev_velocity.assign(contact_points.size(), Eigen::Vector3d::Zero());
    prev_force.assign(contact_points.size(), Eigen::Vector3d::Zero());
    has_prev.assign(contact_points.size(), 0);
  }
  void applyGroundForces();
  void collectObstacleContacts();
};

Status PhysicsWorld::Impl::build(const urdf::ModelInterface& model) {
  urdf::LinkConstSharedPtr root = model.getRoot();
  if (!root) return Status::failure("URDF has no root link");
  // Depth-first order, children by name, so that every parent precedes its children.
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack = {{root, -1}};
  while (!stack.empty()) {
    auto [link, parent] = stack.back();
    stack.pop_back();
    LinkModel m;
    m.name = link->name;
    m.parent = parent;
    m.joint = parent < 0 ? nullptr : link->parent_joint;
    Status s = readInertia(*link, &m);
    if (!s.ok()) return s;
    m.collisions = link->collision_array;
    if (m.collisions.empty() && link->collision) m.collisions.push_back(link->collision);
    const int index = static_cast<int>(links.size());
    links.push_back(m);
    std::vector<urdf::LinkSharedPtr> children = link->child_links;
    std::sort(children.begin(), children.end(),
              [](const urdf::LinkSharedPtr& a, const urdf::LinkSharedPtr& b) { return a->name > b->name; });
    for (const auto& c : children) stack.push_back({c, index});
  }

  const LinkModel& base = links[0];
  if (!(base.mass > 0.0) || !(base.inertia.array() > 0.0).all()) {
    return Status::failure("root link '" + base.name + "' needs a positive mass and inertia");
  }
  const int n_links = static_cast<int>(links.size()) - 1;
  body = std::make_unique<btMultiBody>(n_links, base.mass, toBt(base.inertia), false, false);
  for (int i = 1; i <= n_links; ++i) {
    const LinkModel& m = links[i];
    const LinkModel& p = links[m.parent];
    const urdf::Joint& j = *m.joint;
    const Eigen::Isometry3d parent_T_joint = toEigen(j.parent_to_joint_origin_transform);
    const Eigen::Matrix3d r_c = m.link_T_com.linear(), r_p = p.link_T_com.linear();
    // Bullet works in COM frames: rotation parent COM -> this COM at q = 0, pivot offsets.
    const Eigen::Quaterniond rot_parent_to_this(r_c.transpose() * parent_T_joint.linear().transpose() * r_p);
    const Eigen::Vector3d parent_com_to_pivot =
        r_p.transpose() * (parent_T_joint.translation() - p.link_T_com.translation());
    const Eigen::Vector3d pivot_to_com = r_c.transpose() * m.link_T_com.translation();
    const Eigen::Vector3d axis = r_c.transpose() * Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z).normalized();
    const int bl = i - 1, bp = m.parent - 1;
    switch (j.type) {
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
      case urdf::Joint::PRISMATIC:
        if (!(m.mass > 0.0)) return Status::failure("link '" + m.name + "' has a movable joint but no mass");
        if (j.type == urdf::Joint::PRISMATIC) {
          body->setupPrismatic(bl, m.mass, toBt(m.inertia), bp, toBt(rot_parent_to_this), toBt(axis),
                               toBt(parent_com_to_pivot), toBt(pivot_to_com), true);
        } else {
          body->setupRevolute(bl, m.mass, toBt(m.inertia), bp, toBt(rot_parent_to_this), toBt(axis),
                              toBt(parent_com_to_pivot), toBt(pivot_to_com), true);
        }
        joint_index[j.name] = static_cast<int>(joint_names.size());
        joint_names.push_back(j.name);
        joint_link.push_back(bl);
        break;
      case urdf::Joint::FIXED:
        body->setupFixed(bl, m.mass, toBt(m.inertia), bp, toBt(rot_parent_to_this), toBt(parent_com_to_pivot),
                         toBt(pivot_to_com), true);
        break;
      default:
        return Status::failure("joint '" + j.name + "': only revolute, continuous, prismatic and fixed joints");
    }
  }
  body->finalizeMultiDof();
  body->setLinearDamping(0.0);
  body->setAngularDamping(0.0);
  body->setUseGyroTerm(true);
  body->setCanSleep(false);
  body->setHasSelfCollision(false);
  // Bullet clamps every generalised speed to this; no physical clamp is wanted.
  body->setMaxCoordinateVelocity(1.0e6);
  world->addMultiBody(body.get());

  for (int i = 0; i <= n_links; ++i) {
    link_index[links[i].name] = i - 1;
    total_mass += links[i].mass;
    Status s = addShapes(i - 1, links[i]);
    if (!s.ok()) return s;
    const urdf::JointConstSharedPtr& j = links[i].joint;
    if (j && (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::PRISMATIC) && j->limits &&
        j->limits->lower < j->limits->upper) {
      limits.push_back(
          std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), i - 1, j->limits->lower, j->limits->upper));
      world->addMultiBodyConstraint(limits.back().get());
    }
  }
  const int n = static_cast<int>(joint_names.size());
  q = Eigen::VectorXd::Zero(n);
  qd = Eigen::VectorXd::Zero(n);
  effort = Eigen::VectorXd::Zero(n);
  resetContacts();
  contact_reports.assign(contact_points.size(), GroundContactReport());
  contact_mobility.assign(contact_points.size(), Eigen::Matrix3d::Zero());
  link_v.assign(links.size(), Eigen::Vector3d::Zero());
  link_w.assign(links.size(), Eigen::Vector3d::Zero());
  const int dofs = 6 + body->getNumDofs();
  for (int k = 0; k < 3; ++k) {
    jac[k].assign(dofs, 0.0);
    delta[k].assign(dofs, 0.0);
  }
  return Status::success();
}

Status PhysicsWorld::Impl::addShapes(int bullet_link, const LinkModel& m) {
  if (m.collisions.empty()) return Status::success();
  const Eigen::Isometry3d com_T_link = m.link_T_com.inverse();
  std::vector<std::pair<btCollisionShape*, Eigen::Isometry3d>> parts;
  for (const auto& c : m.collisions) {
    if (!c || !c->geometry) continue;
    const Eigen::Isometry3d com_T_shape = com_T_link * toEigen(c->origin);
    std::unique_ptr<btCollisionShape> shape;
    switch (c->geometry->type) {
      case urdf::Geometry::SPHERE: {
        const double r = std::static_pointer_cast<urdf::Sphere>(c->geometry)->radius;
        shape = std::make_unique<btSphereShape>(r);
        contact_points.push_back({m.name, r, true});
        contact_link.push_back(bullet_link);
        contact_local.push_back(com_T_shape.translation());
        break;
      }
      case urdf::Geometry::BOX: {
        const auto& d = std::static_pointer_cast<urdf::Box>(c->geometry)->dim;
        const Eigen::Vector3d half(d.x / 2, d.y / 2, d.z / 2);
        shape = std::make_unique<btBoxShape>(toBt(half));
        for (int corner = 0; corner < 8; ++corner) {
          const Eigen::Vector3d sign((corner & 1) ? 1 : -1, (corner & 2) ? 1 : -1, (corner & 4) ? 1 : -1);
          contact_points.push_back({m.name, 0.0, false});
          contact_link.push_back(bullet_link);
          contact_local.push_back(com_T_shape * sign.cwiseProduct(half));
        }
        break;
      }
      case urdf::Geometry::CYLINDER: {
        const auto cyl = std::static_pointer_cast<urdf::Cylinder>(c->geometry);
        shape = std::make_unique<btCylinderShapeZ>(btVector3(cyl->radius, cyl->radius, cyl->length / 2));
        break;
      }
      default:
        return Status::failure("link '" + m.name + "': only box, cylinder and sphere collisions are supported");
    }
    parts.push_back({shape.get(), com_T_shape});
    shapes.push_back(std::move(shape));
  }
  if (parts.empty()) return Status::success();
  btCollisionShape* shape = parts[0].first;
  if (parts.size() > 1 || !parts[0].second.isApprox(Eigen::Isometry3d::Identity(), 1e-12)) {
    auto compound = std::make_unique<btCompoundShape>(false);
    for (const auto& [child, pose] : parts) compound->addChildShape(toBt(pose), child);
    shape = compound.get();
    shapes.push_back(std::move(compound));
  }
  auto col = std::make_unique<btMultiBodyLinkCollider>(body.get(), bullet_link);
  col->setCollisionShape(shape);
  col->setFriction(params.obstacle_friction);
  col->setRestitution(0.0);
  col->setActivationState(DISABLE_DEACTIVATION);
  world->addCollisionObject(col.get(), kRobotGroup, kObstacleGroup);
  if (bullet_link < 0) {
    body->setBaseCollider(col.get());
  } else {
    body->getLink(bullet_link).m_collider = col.get();
  }
  colliders.push_back(std::move(col));
  return Status::success();
}

void PhysicsWorld::Impl::refresh(bool teleported) {
  // After a step Bullet has placed the colliders already; link frames are refreshed here.
  body->forwardKinematics(fk_rot, fk_pos);
  if (teleported) {
    body->updateCollisionObjectWorldTransforms(fk_rot, fk_pos);
    // The contact mobilities use the articulated inertias of the last forward-dynamics
    // pass; redo it for the new configuration (dt = 0 leaves the velocities alone, and
    // no forces are pending between steps).
    body->computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, scratch_r, scratch_v, scratch_m, false, false,
                                                               false);
    // A set velocity is no acceleration to extrapolate.
    has_prev.assign(contact_points.size(), 0);
    mobility_step.assign(contact_points.size(), -1);
  }
  for (size_t i = 0; i < joint_link.size(); ++i) {
    q[i] = body->getJointPos(joint_link[i]);
    qd[i] = body->getJointVel(joint_link[i]);
  }
  computeLinkVelocities();
}

void PhysicsWorld::Impl::computeLinkVelocities() {
  link_v[0] = toEigen(body->getBaseVel());
  link_w[0] = toEigen(body->getBaseOmega());
  for (int i = 0; i < body->getNumLinks(); ++i) {
    const btMultibodyLink& l = body->getLink(i);
    const int parent = l.m_parent + 1;
    const btTransform& tr = l.m_cachedWorldTransform;
    const Eigen::Vector3d r = toEigen(tr.getOrigin());
    const Eigen::Vector3d r_parent = toEigen(comTransform(l.m_parent).getOrigin());
    const Eigen::Vector3d pivot = r - toEigen(tr.getBasis() * l.m_dVector);
    Eigen::Vector3d w = link_w[parent];
    Eigen::Vector3d v = link_v[parent] + w.cross(pivot - r_parent);
    if (l.m_jointType == btMultibodyLink::eRevolute) {
      w += toEigen(tr.getBasis() * l.getAxisTop(0)) * body->getJointVel(i);
    } else if (l.m_jointType == btMultibodyLink::ePrismatic) {
      v += toEigen(tr.getBasis() * l.getAxisBottom(0)) * body->getJointVel(i);
    }
    link_v[i + 1] = v + w.cross(r - pivot);
    link_w[i + 1] = w;
  }
}

Eigen::Matrix3d PhysicsWorld::Impl::mobilityAt(int link, const btVector3& p) {
  static const btVector3 kAxes[3] = {btVector3(1, 0, 0), btVector3(0, 1, 0), btVector3(0, 0, 1)};
  const int dofs = 6 + body->getNumDofs();
  for (int a = 0; a < 3; ++a) {
    body->fillContactJacobianMultiDof(link, p, kAxes[a], jac[a].data(), scratch_r, scratch_v, scratch_m);
    body->calcAccelerationDeltasMultiDof(jac[a].data(), delta[a].data(), scratch_r, scratch_v);
  }
  Eigen::Matrix3d w;
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) {
      double sum = 0.0;
      for (int d = 0; d < dofs; ++d) sum += jac[a][d] * delta[b][d];
      w(a, b) = sum;
    }
  }
  return 0.5 * (w + w.transpose());
}

void PhysicsWorld::Impl::applyGroundForces() {
  const double dt = params.time_step;
  for (size_t k = 0; k < contact_points.size(); ++k) {
    const int link = contact_link[k];
    const btTransform tr = comTransform(link);
    btVector3 p = tr * toBt(contact_local[k]);
    p.setZ(p.z() - contact_points[k].radius);
    const Eigen::Vector3d u = link_v[link + 1] + link_w[link + 1].cross(toEigen(p - tr.getOrigin()));
    GroundContactReport& report = contact_reports[k];
    if (p.z() >= 0.0) {
      contact_state[k].mode = ContactMode::kSeparated;
      mobility_step[k] = -1;
      report = GroundContactReport();
      report.point = toEigen(p);
      prev_velocity[k] = u;
      prev_force[k].setZero();
      has_prev[k] = 1;
      continue;
    }
    // The mobility depends on the configuration only and changes slowly; it is
    // recomputed at touch-down and every mobility_refresh_steps steps.
    if (mobility_step[k] < 0 || steps - mobility_step[k] >= params.mobility_refresh_steps) {
      contact_mobility[k] = mobilityAt(link, p);
      mobility_step[k] = steps;
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
      eig.computeDirect(contact_mobility[k], Eigen::EigenvaluesOnly);
      if (eig.eigenvalues()[2] > 0.0) min_effective_mass = std::min(min_effective_mass, 1.0 / eig.eigenvalues()[2]);
    }
    ContactKinematics kin;
    kin.point = toEigen(p);
    kin.velocity = u;
    kin.mobility = contact_mobility[k];
    // Free velocity: the last step's velocity change without this contact's own
    // push, extrapolated one step (gravity, joint torques, other contacts).
    kin.free_velocity = u;
    if (has_prev[k]) kin.free_velocity += (u - prev_velocity[k]) - dt * (kin.mobility * prev_force[k]);
    const Eigen::Vector3d f = law.force(kin, dt, &contact_state[k]);
    prev_velocity[k] = u;
    prev_force[k] = f;
    has_prev[k] = 1;
    report.touching = true;
    report.mode = contact_state[k].mode;
    report.depth = -kin.point.z();
    report.point = kin.point;
    report.force = f;
    const btVector3 force = toBt(f);
    const btVector3 torque = (p - tr.getOrigin()).cross(force);
    if (link < 0) {
      body->addBaseForce(force);
      body->addBaseTorque(torque);
    } else {
      body->addLinkForce(link, force);
      body->addLinkTorque(link, torque);
    }
  }
}

void PhysicsWorld::Impl::collectObstacleContacts() {
  obstacle_contacts.clear();
  const int n = dispatcher->getNumManifolds();
  for (int i = 0; i < n; ++i) {
    const btPersistentManifold* m = dispatcher->getManifoldByIndexInternal(i);
    const btCollisionObject* a = m->getBody0();
    const btCollisionObject* b = m->getBody1();
    bool robot_is_a = true;
    const btMultiBodyLinkCollider* robot = btMultiBodyLinkCollider::upcast(a);
    const btCollisionObject* other = b;
    if (!robot) {
      robot = btMultiBodyLinkCollider::upcast(b);
      other = a;
      robot_is_a = false;
    }
    if (!robot || other->getUserIndex2() != kObstacleTag) continue;
    int best = -1;
    for (int c = 0; c < m->getNumContacts(); ++c) {
      if (best < 0 || m->getContactPoint(c).getDistance() < m->getContactPoint(best).getDistance()) best = c;
    }
    if (best < 0 || m->getContactPoint(best).getDistance() > params.obstacle_contact_distance) continue;
    const btManifoldPoint& pt = m->getContactPoint(best);
    ObstacleContact contact;
    contact.obstacle = other->getUserIndex();
    contact.link = links[robot->m_link + 1].name;
    contact.point = toEigen(robot_is_a ? pt.getPositionWorldOnA() : pt.getPositionWorldOnB());
    contact.depth = -pt.getDistance();
    obstacle_contacts.push_back(contact);
  }
}

PhysicsWorld::PhysicsWorld(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
PhysicsWorld::~PhysicsWorld() = default;

Status PhysicsWorld::create(const std::string& urdf_file, const PhysicsParams& params,
                            std::unique_ptr<PhysicsWorld>* world) {
  Status s = params.validate();
  if (!s.ok()) return s;
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_file);
  if (!model) return Status::failure(urdf_file + ": cannot read or parse URDF");
  auto impl = std::make_unique<Impl>(params);
  impl->config = std::make_unique<btDefaultCollisionConfiguration>();
  impl->dispatcher = std::make_unique<btCollisionDispatcher>(impl->config.get());
  impl->broadphase = std::make_unique<btDbvtBroadphase>();
  impl->solver = std::make_unique<btMultiBodyConstraintSolver>();
  impl->world = std::make_unique<MultiBodyWorld>(impl->dispatcher.get(), impl->broadphase.get(), impl->solver.get(),
                                                 impl->config.get());
  impl->world->setGravity(toBt(params.gravity));
  impl->world->getSolverInfo().m_numIterations = params.solver_iterations;
  s = impl->build(*model);
  if (!s.ok()) return Status::failure(urdf_file + ": " + s.error);
  std::unique_ptr<PhysicsWorld> out(new PhysicsWorld(std::move(impl)));
  out->setBasePose(Eigen::Isometry3d::Identity());
  *world = std::move(out);
  return Status::success();
}

const PhysicsParams& PhysicsWorld::params() const { return impl_->params; }
const std::vector<std::string>& PhysicsWorld::jointNames() const { return impl_->joint_names; }
int PhysicsWorld::findJoint(const std::string& name) const {
  auto it = impl_->joint_index.find(name);
  return it == impl_->joint_index.end() ? -1 : it->second;
}
double PhysicsWorld::totalMass() const { return impl_->total_mass; }
const std::vector<GroundContactPoint>& PhysicsWorld::groundContactPoints() const { return impl_->contact_points; }
Eigen::Vector3d PhysicsWorld::groundContactPosition(int k) const {
  const Impl& m = *impl_;
  btVector3 p = m.comTransform(m.contact_link[k]) * toBt(m.contact_local[k]);
  return toEigen(p) - Eigen::Vector3d(0, 0, m.contact_points[k].radius);
}

std::vector<int> PhysicsWorld::groundContactsOf(const std::string& link) const {
  std::vector<int> out;
  for (size_t k = 0; k < impl_->contact_points.size(); ++k) {
    if (impl_->contact_points[k].link == link) out.push_back(static_cast<int>(k));
  }
  return out;
}

int PhysicsWorld::addObstacle(const Obstacle& o) {
  Impl& m = *impl_;
  std::unique_ptr<btCollisionShape> shape;
  if (o.type == ObstacleType::kBox) {
    shape = std::make_unique<btBoxShape>(btVector3(o.size_x / 2, o.size_y / 2, o.height / 2));
  } else {
    shape = std::make_unique<btCylinderShapeZ>(btVector3(o.radius, o.radius, o.height / 2));
  }
  btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
  info.m_startWorldTransform = btTransform(btQuaternion(btVector3(0, 0, 1), o.yaw), btVector3(o.x, o.y, o.height / 2));
  info.m_friction = 1.0;  // Bullet multiplies the two coefficients: robot side carries the value
  info.m_restitution = 0.0;
  auto rb = std::make_unique<btRigidBody>(info);
  const int index = static_cast<int>(m.obstacles.size());
  rb->setUserIndex(index);
  rb->setUserIndex2(kObstacleTag);
  m.world->addRigidBody(rb.get(), kObstacleGroup, kRobotGroup);
  m.shapes.push_back(std::move(shape));
  m.obstacles.push_back(std::move(rb));
  return index;
}

int PhysicsWorld::numObstacles() const { return static_cast<int>(impl_->obstacles.size()); }

void PhysicsWorld::setBasePose(const Eigen::Isometry3d& world_T_base) {
  Impl& m = *impl_;
  const Eigen::Isometry3d world_T_com = world_T_base * m.links[0].link_T_com;
  m.body->setBasePos(toBt(Eigen::Vector3d(world_T_com.translation())));
  m.body->setWorldToBaseRot(toBt(Eigen::Quaterniond(world_T_com.linear()).conjugate()));
  m.resetContacts();
  m.refresh(true);
}

void PhysicsWorld::setBaseVelocity(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular) {
  Impl& m = *impl_;
  const Eigen::Vector3d r = toEigen(m.body->getBasePos()) - basePose().translation();
  m.body->setBaseVel(toBt(Eigen::Vector3d(linear + angular.cross(r))));
  m.body->setBaseOmega(toBt(angular));
  m.refresh(true);
}

void PhysicsWorld::setJointPositions(const Eigen::VectorXd& q) {
  Impl& m = *impl_;
  for (size_t i = 0; i < m.joint_link.size() && i < static_cast<size_t>(q.size()); ++i) {
    m.body->setJointPos(m.joint_link[i], q[i]);
  }
  m.resetContacts();
  m.refresh(true);
}

void PhysicsWorld::setJointVelocities(const Eigen::VectorXd& qd) {
  Impl& m = *impl_;
  for (size_t i = 0; i < m.joint_link.size() && i < static_cast<size_t>(qd.size()); ++i) {
    m.body->setJointVel(m.joint_link[i], qd[i]);
  }
  m.refresh(true);
}

void PhysicsWorld::setGravity(const Eigen::Vector3d& gravity) {
  impl_->params.gravity = gravity;
  impl_->world->setGravity(toBt(gravity));
}

void PhysicsWorld::setJointEfforts(const Eigen::VectorXd& effort) {
  Impl& m = *impl_;
  for (int i = 0; i < m.effort.size() && i < effort.size(); ++i) m.effort[i] = effort[i];
}

void PhysicsWorld::step() {
  Impl& m = *impl_;
  m.applyGroundForces();
  for (size_t i = 0; i < m.joint_link.size(); ++i) m.body->addJointTorque(m.joint_link[i], m.effort[i]);
  m.world->stepSimulation(m.params.time_step, 0, m.params.time_step);
  ++m.steps;
  m.time = m.steps * m.params.time_step;
  m.refresh(false);
  m.collectObstacleContacts();
}

double PhysicsWorld::time() const { return impl_->time; }
long PhysicsWorld::stepCount() const { return impl_->steps; }

Eigen::Isometry3d PhysicsWorld::basePose() const {
  return toEigen(impl_->body->getBaseWorldTransform()) * impl_->links[0].link_T_com.inverse();
}

Eigen::Vector3d PhysicsWorld::baseLinearVelocity() const {
  const btMultiBody& b = *impl_->body;
  const Eigen::Vector3d r = basePose().translation() - toEigen(b.getBasePos());
  return toEigen(b.getBaseVel()) + toEigen(b.getBaseOmega()).cross(r);
}

Eigen::Vector3d PhysicsWorld::baseAngularVelocity() const { return toEigen(impl_->body->getBaseOmega()); }
const Eigen::VectorXd& PhysicsWorld::jointPositions() const { return impl_->q; }
const Eigen::VectorXd& PhysicsWorld::jointVelocities() const { return impl_->qd; }

bool PhysicsWorld::hasLink(const std::string& link) const { return impl_->link_index.count(link) > 0; }

Eigen::Isometry3d PhysicsWorld::linkPose(const std::string& link) const {
  auto it = impl_->link_index.find(link);
  if (it == impl_->link_index.end()) return Eigen::Isometry3d::Identity();
  return toEigen(impl_->comTransform(it->second)) * impl_->links[it->second + 1].link_T_com.inverse();
}

double PhysicsWorld::minContactEffectiveMass() const { return impl_->min_effective_mass; }

const std::vector<GroundContactReport>& PhysicsWorld::groundContacts() const { return impl_->contact_reports; }
const std::vector<ObstacleContact>& PhysicsWorld::obstacleContacts() const { return impl_->obstacle_contacts; }

double PhysicsWorld::kineticEnergy() const {
  const Impl& m = *impl_;
  double energy = 0.0;
  for (size_t i = 0; i < m.links.size(); ++i) {
    const btTransform tr = m.comTransform(static_cast<int>(i) - 1);
    const Eigen::Vector3d w_local = toEigen(tr.getRotation()).conjugate() * m.link_w[i];
    energy +=
        0.5 * m.links[i].mass * m.link_v[i].squaredNorm() + 0.5 * w_local.dot(m.links[i].inertia.cwiseProduct(w_local));
  }
  return energy;
}

}  // namespace llama_bullet_sim
