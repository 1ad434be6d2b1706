#include <gtest/gtest.h>

#include <random>

#include "sbmpo_planner/collision.h"
#include "test_helpers.h"

namespace sbmpo_planner {
namespace {

using test::box;
using test::cylinder;
using test::makeGrid;

OccupancyGrid clutteredGrid() {
  return makeGrid(
      0.0, 8.0, 0.0, 6.0, 0.05,
      {box(2.0, 2.0, 0.4, 2.0), box(5.0, 4.0, 1.5, 0.3, 0.6), cylinder(6.0, 1.5, 0.35), cylinder(3.5, 4.5, 0.2)});
}

TEST(CollisionChecker, FreePosesStayFreeWithinTheSamplingTolerance) {
  const OccupancyGrid grid = clutteredGrid();
  FootprintParams fp;
  CollisionChecker checker(fp);
  ASSERT_TRUE(checker.setMap(grid).ok());
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> ux(0.0, 8.0), uy(0.0, 6.0), uth(-M_PI, M_PI), unit(-1.0, 1.0);
  int free_poses = 0;
  for (int i = 0; i < 20000; ++i) {
    const Pose2D s{ux(rng), uy(rng), uth(rng)};
    if (checker.blocked(s.x, s.y, s.yaw)) continue;
    ++free_poses;
    // The guarantee covers every pose within positionStep()/2 and headingStep()/2.
    for (int k = 0; k < 4; ++k) {
      const double r = 0.5 * checker.positionStep() / std::sqrt(2.0);
      const Pose2D q{s.x + r * unit(rng), s.y + r * unit(rng), s.yaw + 0.5 * checker.headingStep() * unit(rng)};
      ASSERT_FALSE(footprintCollidesExact(grid, fp, q)) << "pose (" << q.x << ", " << q.y << ", " << q.yaw << ")";
    }
  }
  EXPECT_GT(free_poses, 5000);
}

TEST(CollisionChecker, BlocksCollidingPosesAndIsNotFarTooConservative) {
  const OccupancyGrid grid = clutteredGrid();
  FootprintParams fp;
  CollisionChecker checker(fp);
  ASSERT_TRUE(checker.setMap(grid).ok());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> ux(0.0, 8.0), uy(0.0, 6.0), uth(-M_PI, M_PI);
  FootprintParams grown = fp;
  grown.inflation += 0.15;  // beyond the checker's cell and heading margins
  for (int i = 0; i < 20000; ++i) {
    const Pose2D s{ux(rng), uy(rng), uth(rng)};
    if (footprintCollidesExact(grid, fp, s)) {
      EXPECT_TRUE(checker.blocked(s.x, s.y, s.yaw));
    }
    if (!footprintCollidesExact(grid, grown, s)) {
      EXPECT_FALSE(checker.blocked(s.x, s.y, s.yaw));
    }
  }
}

TEST(CollisionChecker, MapBorderAndOutsideAreBlocked) {
  CollisionChecker checker;
  ASSERT_TRUE(checker.setMap(makeGrid(0.0, 4.0, 0.0, 4.0, 0.05)).ok());
  EXPECT_FALSE(checker.blocked(2.0, 2.0, 0.3));
  EXPECT_TRUE(checker.blocked(-0.1, 2.0, 0.0));
  EXPECT_TRUE(checker.blocked(0.45, 2.0, 0.0));        // half length 0.45 m reaches the border
  EXPECT_FALSE(checker.blocked(0.45, 2.0, M_PI / 2));  // half width 0.3 m leaves 0.15 m
  EXPECT_TRUE(checker.blockedForAllHeadings(0.1, 2.0));
  EXPECT_FALSE(checker.blockedForAllHeadings(2.0, 2.0));
}

TEST(CollisionChecker, ClearanceDiscImpliesFreeCells) {
  const OccupancyGrid grid = clutteredGrid();
  CollisionChecker checker;
  ASSERT_TRUE(checker.setMap(grid).ok());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 8.0), uy(0.0, 6.0), ur(0.0, 1.0), ua(-M_PI, M_PI);
  int checked = 0;
  for (int i = 0; i < 5000; ++i) {
    const double x = ux(rng), y = uy(rng), r = ur(rng);
    if (!checker.discFree(x, y, r)) continue;
    ++checked;
    for (int k = 0; k < 20; ++k) {
      const double rr = r * std::sqrt(ur(rng)), a = ua(rng);
      const double px = x + rr * std::cos(a), py = y + rr * std::sin(a);
      int ix, iy;
      grid.worldToCell(px, py, &ix, &iy);
      ASSERT_EQ(checker.cellMask(ix, iy), 0u);
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_FALSE(checker.discFree(2.0, 2.0, 0.0));  // inside the wall
}

TEST(CollisionChecker, RejectsEmptyMapsAndBadFootprints) {
  CollisionChecker checker;
  EXPECT_FALSE(checker.setMap(OccupancyGrid()).ok());
  FootprintParams fp;
  fp.width = -1.0;
  EXPECT_FALSE(fp.validate().ok());
  CollisionChecker bad(fp);
  EXPECT_FALSE(bad.setMap(makeGrid(0.0, 2.0, 0.0, 2.0, 0.05)).ok());
}

TEST(CollisionChecker, AMapChangeBeyondTheMaskReachLeavesAPoseAlone) {
  // One obstacle cell appears; every pose whose test changes lies within maskReach() of it. A
  // repair (Planner::replan) re-checks the strides that come that close to a change. reach() alone
  // is not enough: poses between the two change too.
  const double res = 0.05;
  const OccupancyGrid before = makeGrid(0.0, 3.0, 0.0, 3.0, res);
  FootprintParams fp;
  CollisionChecker a(fp), b(fp);
  ASSERT_TRUE(a.setMap(before).ok());
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 3.0), uth(-M_PI, M_PI);
  int changed = 0, beyond_reach = 0;
  for (int trial = 0; trial < 8; ++trial) {
    OccupancyGrid after = before;
    const int ox = 25 + trial * 2, oy = 30 - trial;  // away from the border band
    after.data[static_cast<size_t>(oy) * after.width + ox] = 100;
    ASSERT_TRUE(b.setMap(after).ok());
    const double cx = (ox + 0.5) * res, cy = (oy + 0.5) * res;  // the cell's centre
    for (int i = 0; i < 20000; ++i) {
      const double x = u(rng), y = u(rng), th = uth(rng);
      if (a.blocked(x, y, th) == b.blocked(x, y, th)) continue;
      ++changed;
      const double d = std::hypot(x - cx, y - cy);
      ASSERT_LE(d, a.maskReach()) << "pose (" << x << ", " << y << ", " << th << ")";
      if (d > a.reach()) ++beyond_reach;
    }
  }
  EXPECT_GT(changed, 1000);
  EXPECT_GT(beyond_reach, 0);
}

TEST(ChangedRegion, BoundsTheCellsThatChanged) {
  const OccupancyGrid a = makeGrid(0.0, 4.0, 0.0, 4.0, 0.05);
  const OccupancyGrid b = makeGrid(0.0, 4.0, 0.0, 4.0, 0.05, {box(1.0, 3.0, 0.2, 0.2)});
  EXPECT_TRUE(sameGeometry(a, b));
  EXPECT_TRUE(changedRegion(a, a).empty());
  const Box2 r = changedRegion(a, b);
  ASSERT_FALSE(r.empty());
  EXPECT_NEAR(r.x_min, 0.85, 0.051);
  EXPECT_NEAR(r.x_max, 1.15, 0.051);
  EXPECT_NEAR(r.y_min, 2.85, 0.051);
  EXPECT_NEAR(r.y_max, 3.15, 0.051);
}

}  // namespace
}  // namespace sbmpo_planner
