#include "llama_bullet_sim/simulator.h"

#include "llama_controller/gait_params.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

namespace llama_bullet_sim {
namespace {

using llama_description::footLinkName;
using llama_description::jointName;
using llama_description::kAllLegs;
using llama_description::Leg;

std::string formatNumber(double v, int precision = 2) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(precision);
  os << v;
  return os.str();
}

/// Counts the starts of robot-obstacle contacts, per (obstacle, link) pair.
class CollisionCounter {
 public:
  explicit CollisionCounter(double debounce) : debounce_(debounce) {}
  void update(double time, const std::vector<ObstacleContact>& contacts, std::vector<CollisionEvent>* events) {
    for (const ObstacleContact& c : contacts) {
      const auto key = std::make_pair(c.obstacle, c.link);
      auto it = last_touch_.find(key);
      if (it == last_touch_.end() || time - it->second > debounce_ + 1e-12) {
        events->push_back({time, c.obstacle, c.link, c.point});
      }
      last_touch_[key] = time;
    }
  }

 private:
  double debounce_;
  std::map<std::pair<int, std::string>, double> last_touch_;
};

}  // namespace

Status FallParams::validate() const {
  if (!std::isfinite(min_trunk_height)) return Status::failure("fall: min_trunk_height must be finite");
  if (!(max_tilt > 0.0 && max_tilt <= M_PI)) return Status::failure("fall: max_tilt must be in (0, pi] rad");
  return Status::success();
}

Status SimConfig::validate() const {
  Status s = motors.validate();
  if (!s.ok()) return s;
  s = physics.validate();
  if (!s.ok()) return s;
  s = fall.validate();
  if (!s.ok()) return s;
  if (!(stand_leg_length > 0.0)) return Status::failure("sim: stand_leg_length must be positive");
  if (!(std::isfinite(initial_clearance) && initial_clearance >= 0.0)) {
    return Status::failure("sim: initial_clearance must be a non-negative number");
  }
  if (!(map_obstacle_height > 0.0)) return Status::failure("sim: map_obstacle_height must be positive");
  if (!(collision_debounce >= 0.0)) return Status::failure("sim: collision_debounce must not be negative");
  if (initial_joint_positions && !initial_joint_positions->allFinite()) {
    return Status::failure("sim: initial_joint_positions must be finite");
  }
  if (!std::isfinite(start.x) || !std::isfinite(start.y) || !std::isfinite(start.yaw)) {
    return Status::failure("sim: start pose must be finite");
  }
  return Status::success();
}

Status loadTableOneParams(SimConfig* config, const std::string& motors_file, const std::string& contact_file) {
  llama_description::MotorParams motors;
  llama_description::ContactParams contact;
  Status s = llama_description::loadMotorParams(motors_file, &motors);
  if (!s.ok()) return s;
  s = llama_description::loadContactParams(contact_file, &contact);
  if (!s.ok()) return s;
  const double depth = config->physics.contact.damping_depth;
  config->motors = motors;
  config->physics.contact = GroundContactParams::fromTable(contact);
  config->physics.contact.damping_depth = depth;
  return Status::success();
}

struct Simulator::Impl {
  Impl(const SimConfig& c, const MotorModel& m) : config(c), motor(m), counter(c.collision_debounce) {}

  SimConfig config;
  MotorModel motor;
  llama_description::RobotDescription description;
  std::unique_ptr<PhysicsWorld> world;
  std::unique_ptr<Controller> controller;
  std::array<int, kNumJoints> world_joint{};           //!< llama joint index -> world joint index
  std::array<std::vector<int>, kNumLegs> foot_points;  //!< ground contact points of each foot
  std::vector<int> trunk_points;
  std::vector<Obstacle> obstacles;
  RobotState state;
  JointVector applied = JointVector::Zero();
  Eigen::VectorXd efforts;
  PowerSample power;
  double energy = 0.0;
  std::array<FootState, kNumLegs> feet{};
  StrideTracker tracker;
  std::vector<StrideRecord> strides;
  std::function<void(const StrideRecord&)> stride_callback;
  CollisionCounter counter;
  std::vector<CollisionEvent> collisions;
  FallState fall;

  void readState();
  void checkFall();
};

void Simulator::Impl::readState() {
  const Eigen::Isometry3d base = world->basePose();
  state.time = world->time();
  state.base_position = base.translation();
  state.base_orientation = Eigen::Quaterniond(base.linear()).normalized();
  state.base_linear_velocity = world->baseLinearVelocity();
  state.base_angular_velocity = world->baseAngularVelocity();
  const Eigen::VectorXd& q = world->jointPositions();
  const Eigen::VectorXd& qd = world->jointVelocities();
  for (int i = 0; i < kNumJoints; ++i) {
    state.q[i] = q[world_joint[i]];
    state.qd[i] = qd[world_joint[i]];
  }
  const auto& reports = world->groundContacts();
  for (Leg leg : kAllLegs) {
    FootState& f = feet[static_cast<int>(leg)];
    f = FootState();
    for (int k : foot_points[static_cast<int>(leg)]) {
      const GroundContactReport& r = reports[k];
      f.position = r.point;
      if (!r.touching) continue;
      f.contact = true;
      f.mode = r.mode;
      f.force += r.force;
    }
  }
}

void Simulator::Impl::checkFall() {
  if (fall.fallen) return;
  const double height = state.base_position.z();
  const double cos_tilt = (state.base_orientation * Eigen::Vector3d::UnitZ()).z();
  const double tilt = std::acos(std::clamp(cos_tilt, -1.0, 1.0));
  std::string reason;
  if (height < config.fall.min_trunk_height) {
    reason = "trunk height " + formatNumber(height) + " m below " + formatNumber(config.fall.min_trunk_height) + " m";
  } else if (tilt > config.fall.max_tilt) {
    reason = "trunk tilt " + formatNumber(tilt * 180.0 / M_PI, 1) + " deg beyond " +
             formatNumber(config.fall.max_tilt * 180.0 / M_PI, 1) + " deg";
  } else {
    for (int k : trunk_points) {
      if (world->groundContacts()[k].touching) {
        reason = "trunk touches the ground";
        break;
      }
    }
  }
  if (reason.empty()) return;
  fall.fallen = true;
  fall.time = state.time;
  fall.reason = reason;
}

Simulator::Simulator(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Simulator::~Simulator() = default;

Status Simulator::create(const SimConfig& config, std::unique_ptr<Simulator>* sim) {
  Status s = config.validate();
  if (!s.ok()) return s;
  auto impl = std::make_unique<Impl>(config, MotorModel(config.motors));
  s = llama_description::loadRobotDescription(config.urdf_file, &impl->description);
  if (!s.ok()) return s;
  s = PhysicsWorld::create(config.urdf_file, config.physics, &impl->world);
  if (!s.ok()) return s;
  PhysicsWorld& w = *impl->world;
  for (int i = 0; i < kNumJoints; ++i) {
    impl->world_joint[i] = w.findJoint(jointName(i));
    if (impl->world_joint[i] < 0) return Status::failure(config.urdf_file + ": no joint '" + jointName(i) + "'");
  }
  for (Leg leg : kAllLegs) {
    impl->foot_points[static_cast<int>(leg)] = w.groundContactsOf(footLinkName(leg));
    if (impl->foot_points[static_cast<int>(leg)].empty()) {
      return Status::failure(config.urdf_file + ": foot '" + footLinkName(leg) + "' has no collision sphere");
    }
  }
  const std::string root = "base_link";
  impl->trunk_points = w.groundContactsOf(root);
  impl->efforts = Eigen::VectorXd::Zero(static_cast<int>(w.jointNames().size()));

  Pose2D start = config.start;
  if (config.scenario) {
    start = config.scenario->start;
    impl->obstacles = config.scenario->obstacles;
    if (config.scenario->map) {
      const std::vector<Obstacle> walls = mapObstacles(*config.scenario->map, config.map_obstacle_height);
      impl->obstacles.insert(impl->obstacles.end(), walls.begin(), walls.end());
    }
  }
  for (const Obstacle& o : impl->obstacles) w.addObstacle(o);

  // Standing pose, then lift the body so that the lowest foot clears the ground.
  const JointVector q0 = config.initial_joint_positions
                             ? *config.initial_joint_positions
                             : llama_description::standingPose(impl->description, config.stand_leg_length);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(impl->efforts.size());
  for (int i = 0; i < kNumJoints; ++i) q[impl->world_joint[i]] = q0[i];
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.linear() = Eigen::AngleAxisd(start.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  base.translation() = Eigen::Vector3d(start.x, start.y, 0.0);
  w.setJointPositions(q);
  w.setBasePose(base);
  double lowest = std::numeric_limits<double>::infinity();
  for (Leg leg : kAllLegs) {
    for (int k : impl->foot_points[static_cast<int>(leg)]) {
      lowest = std::min(lowest, w.groundContactPosition(k).z());
    }
  }
  base.translation().z() = config.initial_clearance - lowest;
  w.setBasePose(base);
  impl->readState();
  *sim = std::unique_ptr<Simulator>(new Simulator(std::move(impl)));
  return Status::success();
}

void Simulator::setController(std::unique_ptr<Controller> controller) {
  impl_->controller = std::move(controller);
  if (impl_->controller) impl_->controller->reset(impl_->state);
}

Controller* Simulator::controller() const { return impl_->controller.get(); }

GaitCommand Simulator::setCommand(const GaitCommand& command, std::string* warning) {
  std::string text;
  const GaitCommand c = llama_controller::clampToDomain(command, &text);
  if (warning) *warning = text;
  if (impl_->controller) impl_->controller->setCommand(c);
  return c;
}

void Simulator::step() {
  Impl& m = *impl_;
  const double dt = m.world->params().time_step;
  // A stride that begins as the start-up ends (the trot's amplitude ramp) is a start-up stride.
  const bool was_startup = m.controller && m.controller->inStartup();
  JointVector command = m.controller ? m.controller->update(m.state, dt) : JointVector::Zero();
  m.power.total = 0.0;
  for (int i = 0; i < kNumJoints; ++i) {
    const double tau = std::isfinite(command[i]) ? command[i] : 0.0;
    MotorSample sample = m.motor.drive(tau, m.state.qd[i]);
    m.power.motors[i] = sample;
    m.power.total += sample.power;
    m.applied[i] = sample.joint_torque;
    m.efforts[m.world_joint[i]] = sample.joint_torque;
  }
  if (m.controller) {
    std::optional<StrideRecord> done =
        m.tracker.update(m.state.time, pose(), m.controller->strideIndex(), m.controller->activeCommand(),
                         was_startup || m.controller->inStartup(), m.power.total, dt);
    if (done) {
      m.strides.push_back(*done);
      if (m.stride_callback) m.stride_callback(*done);
    }
  }
  m.world->setJointEfforts(m.efforts);
  m.world->step();
  m.energy += m.power.total * dt;
  m.readState();
  m.checkFall();
  m.counter.update(m.state.time, m.world->obstacleContacts(), &m.collisions);
}

void Simulator::run(double until) {
  // Compare step counts, not accumulated times, so that run(t) always takes the same steps.
  const double dt = timeStep();
  const long target = static_cast<long>(std::ceil(until / dt - 1e-9));
  while (stepCount() < target) step();
}

double Simulator::time() const { return impl_->state.time; }
long Simulator::stepCount() const { return impl_->world->stepCount(); }
double Simulator::timeStep() const { return impl_->world->params().time_step; }
const RobotState& Simulator::state() const { return impl_->state; }

Pose2D Simulator::pose() const {
  const RobotState& s = impl_->state;
  const Eigen::Vector3d x_axis = s.base_orientation * Eigen::Vector3d::UnitX();
  return {s.base_position.x(), s.base_position.y(), std::atan2(x_axis.y(), x_axis.x())};
}

const JointVector& Simulator::appliedTorques() const { return impl_->applied; }
const PowerSample& Simulator::power() const { return impl_->power; }
double Simulator::energy() const { return impl_->energy; }
const std::array<FootState, kNumLegs>& Simulator::feet() const { return impl_->feet; }

double Simulator::verticalFootForce() const {
  double total = 0.0;
  for (const FootState& f : impl_->feet) total += f.force.z();
  return total;
}

void Simulator::setStrideCallback(std::function<void(const StrideRecord&)> callback) {
  impl_->stride_callback = std::move(callback);
}
const std::vector<StrideRecord>& Simulator::strides() const { return impl_->strides; }
double Simulator::firstStrideStart() const { return impl_->tracker.firstStrideStart(); }
const std::vector<CollisionEvent>& Simulator::collisions() const { return impl_->collisions; }
const std::vector<ObstacleContact>& Simulator::obstacleContacts() const { return impl_->world->obstacleContacts(); }
bool Simulator::fallen() const { return impl_->fall.fallen; }
const FallState& Simulator::fall() const { return impl_->fall; }
const llama_description::RobotDescription& Simulator::description() const { return impl_->description; }
const SimConfig& Simulator::config() const { return impl_->config; }
const std::vector<Obstacle>& Simulator::obstacles() const { return impl_->obstacles; }
Eigen::Isometry3d Simulator::linkPose(const std::string& link) const { return impl_->world->linkPose(link); }
PhysicsWorld& Simulator::world() { return *impl_->world; }
const PhysicsWorld& Simulator::world() const { return *impl_->world; }

}  // namespace llama_bullet_sim
