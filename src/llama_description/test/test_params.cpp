// Loading config/motors.yaml and config/contact.yaml, and rejecting bad files.
#include <gtest/gtest.h>

#include <fstream>

#include "llama_description/params.h"
#include "llama_description/robot_description.h"

namespace llama_description {
namespace {

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* const kMotors =
    "stall_torque: 26.667\nno_load_speed_rpm: 997.5\ngear_ratio: 5.25\n"
    "torque_constant: 1.95\nwinding_resistance: 10.8\nregeneration: false\n";
const char* const kContact =
    "stiffness: 1.0e6\ndamping: 1.0e3\nstatic_friction: 1.0\nkinetic_friction: 0.7\n"
    "stick_velocity: 0.01\n";

TEST(MotorParams, LoadsTableOne) {
  MotorParams p;
  p.stall_torque = -1;
  Status s = loadMotorParams(defaultMotorsFile(), &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_DOUBLE_EQ(p.stall_torque, 26.667);
  EXPECT_DOUBLE_EQ(p.no_load_speed_rpm, 997.5);
  EXPECT_DOUBLE_EQ(p.gear_ratio, 5.25);
  EXPECT_DOUBLE_EQ(p.torque_constant, 1.95);
  EXPECT_DOUBLE_EQ(p.winding_resistance, 10.8);
  EXPECT_FALSE(p.regeneration);
  EXPECT_NEAR(p.noLoadSpeed(), 104.458, 1e-3);
  EXPECT_NEAR(p.jointEffortLimit(), 140.0, 0.01);
}

TEST(ContactParams, LoadsTableOne) {
  ContactParams p;
  Status s = loadContactParams(defaultContactFile(), &p);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_DOUBLE_EQ(p.stiffness, 1e6);
  EXPECT_DOUBLE_EQ(p.damping, 1e3);
  EXPECT_DOUBLE_EQ(p.static_friction, 1.0);
  EXPECT_DOUBLE_EQ(p.kinetic_friction, 0.7);
}

TEST(MotorParams, RejectsMissingKey) {
  std::string text = kMotors;
  text.erase(text.find("torque_constant"), std::string("torque_constant: 1.95\n").size());
  MotorParams p;
  Status s = loadMotorParams(writeTemp("m1.yaml", text), &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("missing key 'torque_constant'"), std::string::npos) << s.error;
  EXPECT_DOUBLE_EQ(p.torque_constant, 1.95) << "unchanged on failure";
}

TEST(MotorParams, RejectsNegativeResistance) {
  std::string text = kMotors;
  text.replace(text.find("10.8"), 4, "-10.8");
  MotorParams p;
  Status s = loadMotorParams(writeTemp("m2.yaml", text), &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("winding_resistance must not be negative"), std::string::npos) << s.error;
}

TEST(MotorParams, RejectsNaN) {
  std::string text = kMotors;
  text.replace(text.find("5.25"), 4, ".nan");
  MotorParams p;
  Status s = loadMotorParams(writeTemp("m3.yaml", text), &p);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error.find("'gear_ratio' is not a finite number"), std::string::npos) << s.error;
}

TEST(MotorParams, RejectsUnknownKeyAndWrongType) {
  MotorParams p;
  Status s = loadMotorParams(writeTemp("m4.yaml", std::string(kMotors) + "voltage: 48\n"), &p);
  EXPECT_NE(s.error.find("unknown key 'voltage'"), std::string::npos) << s.error;
  std::string text = kMotors;
  text.replace(text.find("1.95"), 4, "abc");
  s = loadMotorParams(writeTemp("m5.yaml", text), &p);
  EXPECT_NE(s.error.find("'torque_constant' must be a number, got 'abc'"), std::string::npos) << s.error;
  s = loadMotorParams("/nonexistent.yaml", &p);
  EXPECT_FALSE(s.ok());
}

TEST(ContactParams, RejectsMissingKeyNegativeAndNaN) {
  ContactParams p;
  std::string text = kContact;
  text.erase(text.find("damping"), std::string("damping: 1.0e3\n").size());
  Status s = loadContactParams(writeTemp("c1.yaml", text), &p);
  EXPECT_NE(s.error.find("missing key 'damping'"), std::string::npos) << s.error;
  text = kContact;
  text.replace(text.find("1.0e3"), 5, "-1.0e3");
  s = loadContactParams(writeTemp("c2.yaml", text), &p);
  EXPECT_NE(s.error.find("damping must not be negative"), std::string::npos) << s.error;
  text = kContact;
  text.replace(text.find("1.0e6"), 5, ".nan");
  s = loadContactParams(writeTemp("c3.yaml", text), &p);
  EXPECT_NE(s.error.find("'stiffness' is not a finite number"), std::string::npos) << s.error;
}

TEST(ContactParams, KineticAboveStaticIsRejected) {
  ContactParams p;
  p.kinetic_friction = 1.2;
  EXPECT_FALSE(p.validate().ok());
}

}  // namespace
}  // namespace llama_description
