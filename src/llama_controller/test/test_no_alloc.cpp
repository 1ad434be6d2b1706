// TrotController::update() runs every 0.5 ms physics step: it must not allocate.
// This binary replaces the global operator new to count allocations.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <vector>

#include "llama_controller/trot_controller.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace llama_controller {
namespace {

TEST(NoAllocationTest, UpdateAllocatesNothingOverStartupStridesAndCommandChanges) {
  llama_description::RobotDescription d;
  ASSERT_TRUE(llama_description::loadRobotDescription(llama_description::defaultUrdfFile(), &d).ok());
  TrotController c(d, GaitParams());
  RobotState s;
  s.q = c.standingJointAngles();
  c.setCommand({3.0, 0.1});  // setCommand may allocate (warning text); update may not
  c.update(s, 0.0005);
  const long before = g_allocations.load();
  double checksum = 0.0;
  for (int k = 1; k <= 6000; ++k) {  // 3 s: start-up, first stride, ramped and steady strides
    s.time = k * 0.0005;
    s.q(0) = 0.01 * std::sin(s.time);
    checksum += c.update(s, 0.0005).sum();
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_GT(c.strideIndex(), 5);
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(NoAllocationTest, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* v = new std::vector<double>(100);
  EXPECT_GE(g_allocations.load() - before, 2);
  delete v;
}

}  // namespace
}  // namespace llama_controller
