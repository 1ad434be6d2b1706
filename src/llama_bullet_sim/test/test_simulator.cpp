// The whole robot: drop and stand, determinism, obstacles, falls, strides.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "llama_bullet_sim/simulator.h"
#include "test_util.h"

namespace llama_bullet_sim {
namespace {

using llama_controller::StandController;

SimConfig tableOneConfig() {
  SimConfig c;
  const Status s = loadTableOneParams(&c);
  EXPECT_TRUE(s.ok()) << s.error;
  return c;
}

std::unique_ptr<Simulator> makeSim(const SimConfig& config) {
  std::unique_ptr<Simulator> sim;
  const Status s = Simulator::create(config, &sim);
  EXPECT_TRUE(s.ok()) << s.error;
  return sim;
}

std::unique_ptr<Controller> standController(const Simulator& sim) {
  return std::make_unique<StandController>(
      llama_description::standingPose(sim.description(), sim.config().stand_leg_length), StandController::Params());
}

/// Rocks the legs in a fixed diagonal rhythm that lifts feet off the ground and
/// puts them back (exercises touch-down, lift-off, stick and slip), and counts
/// a "stride" every 1 / f seconds.
class RockingController : public Controller {
 public:
  RockingController(JointVector pose, double f) : pose_(std::move(pose)), f_(f) {}
  void reset(const RobotState&) override {}
  JointVector update(const RobotState& s, double) override {
    JointVector target = pose_;
    const double phase = std::sin(2 * M_PI * f_ * s.time);
    for (int leg = 0; leg < 4; ++leg) {
      const double sign = (leg == 0 || leg == 3) ? 1.0 : -1.0;
      target[3 * leg + 2] += 0.25 * std::max(0.0, sign * phase);  // knee: lift
      target[3 * leg + 1] += 0.1 * sign * phase;                  // hip pitch: swing
    }
    stride_ = static_cast<int>(std::floor(s.time * f_ + 1e-9));
    return 600.0 * (target - s.q) - 12.0 * s.qd;
  }
  void setCommand(const GaitCommand& c) override { pending_ = c; }
  GaitCommand activeCommand() const override { return active_; }
  int strideIndex() const override { return stride_; }
  bool inStartup() const override { return stride_ < 2; }
  std::string name() const override { return "rocking"; }

 private:
  JointVector pose_;
  double f_;
  int stride_ = 0;
  GaitCommand pending_, active_{3.0, 0.05};
};

TEST(Simulator, DroppedRobotSettlesStandingAndCarriesItsWeight) {
  SimConfig c = tableOneConfig();
  c.initial_clearance = 0.1;
  auto sim = makeSim(c);
  sim->setController(standController(*sim));
  double max_speed = 0.0, max_joint_speed = 0.0;
  while (sim->time() < 2.0) {
    sim->step();
    max_speed = std::max(max_speed, sim->state().base_linear_velocity.norm());
    max_joint_speed = std::max(max_joint_speed, sim->state().qd.cwiseAbs().maxCoeff());
    ASSERT_TRUE(sim->state().q.allFinite());
  }
  // Free fall from 0.1 m reaches 1.4 m/s; nothing may explode beyond that.
  EXPECT_LT(max_speed, 1.6);
  EXPECT_LT(max_joint_speed, 20.0);  // the no-load joint speed is 19.9 rad/s
  EXPECT_FALSE(sim->fallen()) << sim->fall().reason;
  // Settled: slow, all four feet down, the trunk near its standing height.
  EXPECT_LT(sim->state().base_linear_velocity.norm(), 0.02);
  EXPECT_LT(sim->state().base_angular_velocity.norm(), 0.05);
  for (const FootState& f : sim->feet()) EXPECT_TRUE(f.contact);
  EXPECT_NEAR(sim->state().base_position.z(), 0.425, 0.015);
  // The feet carry the weight: mean over the next 0.2 s.
  double force = 0.0;
  int n = 0;
  while (sim->time() < 2.2) {
    sim->step();
    force += sim->verticalFootForce();
    ++n;
  }
  EXPECT_NEAR(force / n, 64.0 * 9.81, 0.005 * 64.0 * 9.81);
  // Each foot rests at the penetration its load predicts, K delta = F_z.
  for (int k = 0; k < 4; ++k) {
    const FootState& f = sim->feet()[k];
    EXPECT_NEAR(-f.position.z() * 1e6, f.force.z(), 0.02 * f.force.z()) << "foot " << k;
  }
  // Holding the pose costs copper loss only (Eq. 4 with w ~ 0), accumulated as energy.
  EXPECT_GT(sim->power().total, 0.0);
  EXPECT_GT(sim->energy(), 0.0);
}

TEST(Simulator, TwoRunsAreBitIdenticalAfterFiveSeconds) {
  auto run = [] {
    SimConfig c = tableOneConfig();
    c.initial_clearance = 0.05;
    auto sim = makeSim(c);
    sim->setController(std::make_unique<RockingController>(
        llama_description::standingPose(sim->description(), c.stand_leg_length), 2.0));
    sim->run(5.0);
    return sim;
  };
  auto a = run();
  auto b = run();
  EXPECT_EQ(a->stepCount(), 10000);
  const RobotState &sa = a->state(), &sb = b->state();
  EXPECT_EQ(std::memcmp(sa.q.data(), sb.q.data(), sizeof(double) * 12), 0);
  EXPECT_EQ(std::memcmp(sa.qd.data(), sb.qd.data(), sizeof(double) * 12), 0);
  EXPECT_EQ(std::memcmp(sa.base_position.data(), sb.base_position.data(), sizeof(double) * 3), 0);
  EXPECT_EQ(std::memcmp(sa.base_orientation.coeffs().data(), sb.base_orientation.coeffs().data(), sizeof(double) * 4),
            0);
  EXPECT_EQ(std::memcmp(sa.base_linear_velocity.data(), sb.base_linear_velocity.data(), sizeof(double) * 3), 0);
  const double ea = a->energy(), eb = b->energy();
  EXPECT_EQ(std::memcmp(&ea, &eb, sizeof(double)), 0);
  EXPECT_EQ(a->strides().size(), b->strides().size());
  // It did move: the rocking gait lifts feet and the strides were cut.
  EXPECT_GT((sa.base_position.head<2>() - Eigen::Vector2d::Zero()).norm(), 1e-3);
  EXPECT_EQ(a->strides().size(), 8u);  // boundaries at 0.5, 1.0, ..., 4.5 s
}

TEST(Simulator, StridesFollowTheControllersBoundaries) {
  SimConfig c = tableOneConfig();
  auto sim = makeSim(c);
  const double f = 2.0;
  sim->setController(
      std::make_unique<RockingController>(llama_description::standingPose(sim->description(), c.stand_leg_length), f));
  std::vector<StrideRecord> seen;
  sim->setStrideCallback([&](const StrideRecord& r) { seen.push_back(r); });
  double energy_at_first = 0.0, energy_at_last = 0.0;
  while (sim->time() < 3.0 - 1e-9) {
    if (std::abs(sim->time() - 0.5) < 1e-9) energy_at_first = sim->energy();
    if (std::abs(sim->time() - 2.5) < 1e-9) energy_at_last = sim->energy();
    sim->step();
  }
  ASSERT_EQ(seen.size(), 4u);  // boundaries at 0.5, 1.0, 1.5, 2.0, 2.5 s
  EXPECT_EQ(seen.size(), sim->strides().size());
  EXPECT_NEAR(sim->firstStrideStart(), 0.5, 1e-9);
  double energy = 0.0;
  for (size_t i = 0; i < seen.size(); ++i) {
    const StrideRecord& r = seen[i];
    EXPECT_EQ(r.index, static_cast<int>(i) + 1);
    EXPECT_NEAR(r.duration, 1.0 / f, 1e-9);
    EXPECT_NEAR(r.start_time, 0.5 * (i + 1), 1e-9);
    // inStartup() holds for strides 0 and 1: stride 1 begins inside it, stride 2 at its end.
    EXPECT_EQ(r.startup, i <= 1) << "stride " << r.index;
    EXPECT_DOUBLE_EQ(r.f, 3.0);
    EXPECT_DOUBLE_EQ(r.dy, 0.05);
    EXPECT_NEAR(r.mean_power * r.duration, r.energy, 1e-9);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(r.start_pose.x, seen[i - 1].end_pose.x);
      EXPECT_DOUBLE_EQ(r.start_pose.yaw, seen[i - 1].end_pose.yaw);
    }
    energy += r.energy;
  }
  // The strides partition the energy spent between the first and the last boundary.
  EXPECT_GT(energy, 0.0);
  EXPECT_NEAR(energy, energy_at_last - energy_at_first, 1e-9 * energy);
}

TEST(StrideTracker, CountsTheStridesSinceTheGaitLastChanged) {
  // (stride index, command f, start-up): a start-up stride, three at 3 Hz, two at 4 Hz, a stand,
  // a new start-up, one at 4 Hz.
  struct Step {
    int index;
    double f;
    bool startup;
  };
  const std::vector<Step> steps = {{0, 3, true},  {1, 3, true},  {2, 3, false}, {3, 3, false},
                                   {4, 3, false}, {5, 4, false}, {6, 4, false}, {0, 4, false},
                                   {1, 4, true},  {2, 4, false}, {3, 4, false}};
  StrideTracker tracker;
  std::vector<StrideRecord> done;
  double t = 0.0;
  for (const Step& s : steps) {
    const auto r = tracker.update(t, Pose2D{t, 0.0, 0.0}, s.index, {s.f, 0.0}, s.startup, 100.0, 0.1);
    if (r) done.push_back(*r);
    t += 0.1;
  }
  const std::vector<int> expected = {0, 0, 1, 2, 0, 1, 0, 0};  // strides 1-6, then 1-2 after the stand
  ASSERT_EQ(done.size(), expected.size());
  for (std::size_t i = 0; i < done.size(); ++i) EXPECT_EQ(done[i].strides_since_change, expected[i]) << "stride " << i;
  EXPECT_TRUE(done[0].startup);
  EXPECT_TRUE(done[6].startup);
}

TEST(Simulator, TrunkDrivenIntoABoxIsACollision) {
  SimConfig c = tableOneConfig();
  Scenario s;
  s.name = "wall";
  s.bounds = {-5, 5, -5, 5};
  s.goal = {4.0, 0.0, 0.5};
  s.obstacles.push_back({ObstacleType::kBox, 0.6, 0.0, 0.0, 0.2, 2.0, 0.0, 1.0});
  c.scenario = s;
  c.initial_clearance = 0.25;
  auto sim = makeSim(c);
  sim->setController(standController(*sim));
  // Thrown at the box at 2 m/s: the trunk's front face (x = 0.35) meets the box face (x = 0.5)
  // after 0.075 s, long before the feet land.
  sim->world().setBaseVelocity(Eigen::Vector3d(2.0, 0, 0), Eigen::Vector3d::Zero());
  ASSERT_TRUE(sim->collisions().empty());
  double max_front = -1.0;
  while (sim->time() < 0.4) {
    sim->step();
    max_front = std::max(max_front, sim->linkPose("base_link").translation().x() + 0.35);
  }
  ASSERT_FALSE(sim->collisions().empty());
  const CollisionEvent& e = sim->collisions().front();
  EXPECT_EQ(e.obstacle, 0);
  EXPECT_EQ(e.link, "base_link");
  EXPECT_NEAR(e.time, 0.075, 0.005);
  EXPECT_NEAR(e.point.x(), 0.5, 0.01);
  // The box resists: the trunk does not pass through its face.
  EXPECT_LT(max_front, 0.5 + 0.01);
  EXPECT_LT(sim->state().base_linear_velocity.x(), 0.5);
}

TEST(Simulator, LimpRobotFalls) {
  SimConfig c = tableOneConfig();
  auto sim = makeSim(c);  // no controller: limp joints
  while (sim->time() < 2.0 && !sim->fallen()) sim->step();
  ASSERT_TRUE(sim->fallen());
  EXPECT_LT(sim->fall().time, 2.0);
  EXPECT_FALSE(sim->fall().reason.empty());
}

TEST(Simulator, TiltedTrunkIsAFall) {
  SimConfig c = tableOneConfig();
  c.initial_clearance = 1.0;
  auto sim = makeSim(c);
  Eigen::Isometry3d pose = sim->world().basePose();
  pose.linear() = Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX()).toRotationMatrix();  // 57 deg
  sim->world().setBasePose(pose);
  sim->step();
  ASSERT_TRUE(sim->fallen());
  EXPECT_NE(sim->fall().reason.find("tilt"), std::string::npos) << sim->fall().reason;
}

TEST(Simulator, MobilityRefreshIntervalDoesNotChangeTheStance) {
  auto settle = [](int refresh) {
    SimConfig c = tableOneConfig();
    c.initial_clearance = 0.1;
    c.physics.mobility_refresh_steps = refresh;
    auto sim = makeSim(c);
    sim->setController(standController(*sim));
    sim->run(1.5);
    return sim;
  };
  auto every = settle(1);
  auto default_refresh = settle(SimConfig().physics.mobility_refresh_steps);
  EXPECT_NEAR(every->state().base_position.z(), default_refresh->state().base_position.z(), 1e-4);
  EXPECT_NEAR(every->energy(), default_refresh->energy(), 1e-3 * every->energy());
  // The explicit contact springs stay well inside their stability bound K dt^2 / m_eff < 4.
  const double m_eff = every->world().minContactEffectiveMass();
  EXPECT_LT(1e6 * 5e-4 * 5e-4 / m_eff, 2.0) << "m_eff " << m_eff;
}

TEST(Simulator, CommandsAreClampedIntoTheControlDomain) {
  SimConfig c = tableOneConfig();
  auto sim = makeSim(c);
  auto rocking =
      std::make_unique<RockingController>(llama_description::standingPose(sim->description(), c.stand_leg_length), 2.0);
  sim->setController(std::move(rocking));
  std::string warning;
  GaitCommand sent = sim->setCommand({6.0, -0.3}, &warning);
  EXPECT_FALSE(warning.empty());
  EXPECT_DOUBLE_EQ(sent.f, 4.74);
  EXPECT_DOUBLE_EQ(sent.dy, -0.12);
  sent = sim->setCommand({3.0, 0.05}, &warning);
  EXPECT_TRUE(warning.empty()) << warning;
  EXPECT_DOUBLE_EQ(sent.f, 3.0);
  sent = sim->setCommand({std::nan(""), std::nan("")}, &warning);
  EXPECT_FALSE(warning.empty());
  EXPECT_TRUE(std::isfinite(sent.f) && std::isfinite(sent.dy));
}

TEST(Simulator, BadConfigurationIsRejected) {
  SimConfig c = tableOneConfig();
  c.physics.contact.kinetic_friction = -1.0;
  std::unique_ptr<Simulator> sim;
  Status s = Simulator::create(c, &sim);
  EXPECT_NE(s.error.find("kinetic_friction"), std::string::npos) << s.error;
  c = tableOneConfig();
  c.urdf_file = "/nonexistent.urdf";
  EXPECT_FALSE(Simulator::create(c, &sim).ok());
  EXPECT_FALSE(loadTableOneParams(&c, "/nonexistent/motors.yaml").ok());
}

TEST(Simulator, MapScenariosGetTheirWallsAsBoxes) {
  OccupancyGrid g;
  g.resolution = 0.5;
  g.width = 4;
  g.height = 2;
  g.data = {100, 100, 0, 100,  // row y = 0: a run of two cells and a single one
            0,   -1,  0, 0};   // unknown cells are not walls
  const std::vector<Obstacle> boxes = mapObstacles(g, 1.0);
  ASSERT_EQ(boxes.size(), 2u);
  EXPECT_DOUBLE_EQ(boxes[0].x, 0.5);
  EXPECT_DOUBLE_EQ(boxes[0].size_x, 1.0);
  EXPECT_DOUBLE_EQ(boxes[0].y, 0.25);
  EXPECT_DOUBLE_EQ(boxes[1].x, 1.75);
  EXPECT_DOUBLE_EQ(boxes[1].size_y, 0.5);
}

}  // namespace
}  // namespace llama_bullet_sim
