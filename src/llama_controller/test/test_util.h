// Fixtures shared by the core tests.
#pragma once

#include <gtest/gtest.h>

#include "llama_description/robot_description.h"

namespace llama_controller {

/// The installed LLAMA URDF, loaded once per test.
inline llama_description::RobotDescription loadDescription() {
  llama_description::RobotDescription d;
  const auto s = llama_description::loadRobotDescription(llama_description::defaultUrdfFile(), &d);
  EXPECT_TRUE(s.ok()) << s.error;
  return d;
}

}  // namespace llama_controller
