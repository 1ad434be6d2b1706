#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "llama_bullet_sim/motor_model.h"
#include "llama_bullet_sim/physics_world.h"
#include "llama_bullet_sim/stride_tracker.h"
#include "llama_bullet_sim/world.h"
#include "llama_controller/controller.h"
#include "llama_description/robot_description.h"

namespace llama_bullet_sim {

using llama_controller::Controller;
using llama_controller::GaitCommand;
using llama_controller::RobotState;
using llama_description::JointVector;
using llama_description::kNumJoints;
using llama_description::kNumLegs;

/// When the robot counts as fallen (checked after every step; latched).
struct FallParams {
  double min_trunk_height = 0.20;        //!< base_link origin below this height [m]
  double max_tilt = 0.7853981633974483;  //!< trunk z axis further than this from vertical [rad] (45 deg)
  // A trunk box corner touching the ground is a fall as well.
  Status validate() const;
};

/// Everything a simulation run is made of.
struct SimConfig {
  std::string urdf_file = llama_description::defaultUrdfFile();
  llama_description::MotorParams motors;  //!< Table I motor (see loadTableOneParams())
  PhysicsParams physics;                  //!< step, gravity, ground contact (Table I), solver
  std::optional<Scenario> scenario;       //!< obstacles, map and start; none = open ground
  Pose2D start;                           //!< start pose on open ground (a scenario brings its own)
  double stand_leg_length = 0.40;         //!< hip-pitch-to-foot-centre distance of the initial pose [m] (L_nom)
  /// Initial joint angles; unset: standingPose(stand_leg_length).
  std::optional<JointVector> initial_joint_positions;
  double initial_clearance = 0.005;  //!< height of the lowest foot above the ground at t = 0 [m]
  double map_obstacle_height = 1.0;  //!< height of the boxes spawned for occupied map cells [m]
  double collision_debounce = 0.05;  //!< a link-obstacle pair must be apart this long for a new event [s]
  FallParams fall;

  Status validate() const;
};

/// Reads Table I from motors.yaml and contact.yaml into @p config (motors and
/// physics.contact); the other fields are left alone.
Status loadTableOneParams(SimConfig* config, const std::string& motors_file = llama_description::defaultMotorsFile(),
                          const std::string& contact_file = llama_description::defaultContactFile());

/// Electrical state of the 12 motors during one step, joint order of llama_description.
struct PowerSample {
  std::array<MotorSample, kNumJoints> motors{};
  double total = 0.0;  //!< sum of the per-motor power, regeneration rule applied [W]
};

/// Ground contact of one foot after the last step.
struct FootState {
  bool contact = false;
  ContactMode mode = ContactMode::kSeparated;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  //!< contact point, world [m]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();     //!< ground force on the foot, world [N]
};

/// Start of a robot-obstacle contact.
struct CollisionEvent {
  double time = 0.0;                                //!< [s]
  int obstacle = -1;                                //!< index into Simulator::obstacles()
  std::string link;                                 //!< robot link that touched it
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  //!< world [m]
};

struct FallState {
  bool fallen = false;
  double time = 0.0;   //!< when it was first detected [s]
  std::string reason;  //!< e.g. "trunk height 0.12 m below 0.20 m"
};

/// Headless LLAMA simulation: Bullet multibody from the URDF, the 12 DC motors
/// (Eq. 3, 4), Hunt-Crossley ground with Coulomb friction, static obstacles,
/// and an in-process Controller called once per fixed physics step.
///
/// One step: the controller sees the state at time t and returns joint
/// torques; each motor saturates its torque on the Eq. 3 line at its current
/// speed and draws Eq. 4 power; the torques act for one step; energy grows by
/// total power * dt. Identical inputs give bit-identical trajectories.
class Simulator {
 public:
  /// @return failure naming the bad input (config, URDF, Table I, scenario).
  static Status create(const SimConfig& config, std::unique_ptr<Simulator>* sim);
  ~Simulator();
  Simulator(const Simulator&) = delete;
  Simulator& operator=(const Simulator&) = delete;

  /// Hosts @p controller (reset with the current state). Without one the joints are limp.
  void setController(std::unique_ptr<Controller> controller);
  Controller* controller() const;
  /// Clamps @p command into the control domain (llama_controller::clampToDomain())
  /// and hands it to the controller, which applies it at its next stride
  /// boundary. Returns what was sent; @p warning (optional) says what was clamped.
  GaitCommand setCommand(const GaitCommand& command, std::string* warning = nullptr);

  void step();             //!< one physics step
  void run(double until);  //!< steps while time() < until [s]

  double time() const;  //!< [s]
  long stepCount() const;
  double timeStep() const;                    //!< [s]
  const RobotState& state() const;            //!< what the controller sees next
  Pose2D pose() const;                        //!< base_link (x, y, yaw)
  const JointVector& appliedTorques() const;  //!< joint torques of the last step after Eq. 3 [N m]
  const PowerSample& power() const;           //!< motors during the last step
  double energy() const;                      //!< electrical energy since t = 0 [J]
  const std::array<FootState, kNumLegs>& feet() const;
  double verticalFootForce() const;  //!< sum of the feet's ground force z [N]

  /// Called at the end of every stride (from inside step()).
  void setStrideCallback(std::function<void(const StrideRecord&)> callback);
  const std::vector<StrideRecord>& strides() const;  //!< all finished strides
  double firstStrideStart() const;                   //!< [s], -1 before any stride

  const std::vector<CollisionEvent>& collisions() const;         //!< every contact start
  const std::vector<ObstacleContact>& obstacleContacts() const;  //!< touching now
  bool fallen() const;
  const FallState& fall() const;

  const llama_description::RobotDescription& description() const;
  const SimConfig& config() const;
  const std::vector<Obstacle>& obstacles() const;  //!< spawned: scenario obstacles, then map boxes
  Eigen::Isometry3d linkPose(const std::string& link) const;
  PhysicsWorld& world();
  const PhysicsWorld& world() const;

 private:
  struct Impl;
  explicit Simulator(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace llama_bullet_sim
