#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "llama_bullet_sim/ground_contact.h"
#include "llama_bullet_sim/world.h"

namespace llama_bullet_sim {

/// Settings of the rigid-body world.
struct PhysicsParams {
  double time_step = 5.0e-4;                               //!< fixed step [s]
  Eigen::Vector3d gravity = Eigen::Vector3d(0, 0, -9.81);  //!< [m/s^2]
  GroundContactParams contact;                             //!< penalty ground contact
  int solver_iterations = 10;                 //!< Bullet constraint solver (joint limits, obstacle contacts)
  double obstacle_friction = 0.7;             //!< Coulomb coefficient robot-obstacle (Bullet's rigid contact)
  double obstacle_contact_distance = 1.0e-3;  //!< a robot-obstacle gap below this counts as touching [m]
  /// The mobility W of a ground contact point (for its implicit damper) is
  /// recomputed at touch-down and then every this many steps.
  int mobility_refresh_steps = 8;

  Status validate() const;
};

/// A point of the body that is pushed out of the ground plane z = 0: the
/// lowest point of every collision sphere, every corner of every collision box.
struct GroundContactPoint {
  std::string link;   //!< URDF link it belongs to
  double radius = 0;  //!< sphere radius [m]; 0 for a box corner
  bool sphere = false;
};

/// The state of one ground contact point after the last step.
struct GroundContactReport {
  bool touching = false;
  ContactMode mode = ContactMode::kSeparated;
  double depth = 0.0;                               //!< penetration [m]
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  //!< contact point, world [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  //!< ground force on the robot, world [N]
};

/// A robot link touching a static obstacle after the last step.
struct ObstacleContact {
  int obstacle = -1;                                //!< index returned by addObstacle()
  std::string link;                                 //!< robot link
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  //!< on the robot, world [m]
  double depth = 0.0;                               //!< penetration [m] (negative: gap)
};

/// One articulated body (floating base) built from a URDF by urdfdom, standing
/// on the ground plane z = 0 among static obstacles, stepped by Bullet's
/// Featherstone btMultiBody at a fixed step. Bullet types stay inside.
///
/// The URDF gives masses, inertias, joint frames, axes and limits (revolute,
/// continuous, prismatic and fixed joints) and the collision boxes, cylinders
/// and spheres. Joint limits are Bullet multibody limit constraints; obstacle
/// contacts are Bullet rigid contacts; the ground is the GroundContactLaw on
/// every GroundContactPoint (leg cylinders do not touch the ground).
class PhysicsWorld {
 public:
  static Status create(const std::string& urdf_file, const PhysicsParams& params, std::unique_ptr<PhysicsWorld>* world);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  const PhysicsParams& params() const;
  /// Movable joints in the order of every joint vector of this class.
  const std::vector<std::string>& jointNames() const;
  int findJoint(const std::string& name) const;  //!< -1 when there is none
  double totalMass() const;                      //!< [kg]
  const std::vector<GroundContactPoint>& groundContactPoints() const;
  /// Current world position of ground contact point @p k (lowest point of its sphere) [m].
  Eigen::Vector3d groundContactPosition(int k) const;
  /// Indices into groundContactPoints() of the points on @p link.
  std::vector<int> groundContactsOf(const std::string& link) const;

  /// Adds a static obstacle standing on the ground; returns its index.
  int addObstacle(const Obstacle& obstacle);
  int numObstacles() const;

  // State setters (between steps). Each resets contact memory of the changed body.
  void setBasePose(const Eigen::Isometry3d& world_T_base);  //!< URDF root link frame
  void setBaseVelocity(const Eigen::Vector3d& linear, const Eigen::Vector3d& angular);
  void setJointPositions(const Eigen::VectorXd& q);  //!< [rad] or [m]
  void setJointVelocities(const Eigen::VectorXd& qd);
  /// Gravity from the next step on [m/s^2] (tilting it stands in for an incline).
  void setGravity(const Eigen::Vector3d& gravity);
  /// Joint efforts [N m] or [N] applied from the next step on until changed.
  void setJointEfforts(const Eigen::VectorXd& effort);

  /// One fixed step.
  void step();

  double time() const;  //!< [s]
  long stepCount() const;
  Eigen::Isometry3d basePose() const;           //!< root link frame in the world
  Eigen::Vector3d baseLinearVelocity() const;   //!< of the root link origin, world [m/s]
  Eigen::Vector3d baseAngularVelocity() const;  //!< world [rad/s]
  const Eigen::VectorXd& jointPositions() const;
  const Eigen::VectorXd& jointVelocities() const;
  /// World pose of a URDF link frame. @pre the link exists (else identity).
  Eigen::Isometry3d linkPose(const std::string& link) const;
  bool hasLink(const std::string& link) const;
  /// Ground contacts as of the last step, index-aligned with groundContactPoints().
  const std::vector<GroundContactReport>& groundContacts() const;
  /// Robot-obstacle contacts after the last step.
  const std::vector<ObstacleContact>& obstacleContacts() const;
  /// Smallest effective mass 1 / lambda_max(W) seen at any touching ground
  /// contact point so far [kg] (infinity before the first contact). The explicit
  /// contact springs are stable while K dt^2 / m_eff < 4 (docs/simulator.md).
  double minContactEffectiveMass() const;
  /// Kinetic energy of the body [J].
  double kineticEnergy() const;

 private:
  struct Impl;
  explicit PhysicsWorld(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace llama_bullet_sim
