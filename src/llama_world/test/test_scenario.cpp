// Scenario files: parsing, validation naming the bad entry, rasterisation, map_server maps.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "llama_world/scenario.h"

namespace llama_world {
namespace {

const std::string kData = LLAMA_WORLD_TEST_DATA;

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

const char* const kGood =
    "name: t\nframe_id: map\nbounds: {x_min: -2.0, x_max: 20.0, y_min: -8.0, y_max: 8.0}\n"
    "resolution: 0.05\nstart: {x: 0.0, y: 0.0, yaw: 0.0}\ngoal: {x: 16.0, y: 2.0, tolerance: 0.5}\n"
    "obstacles:\n"
    "  - {type: box, x: 8.0, y: 4.5, yaw: 0.0, size_x: 0.4, size_y: 7.0, height: 1.0}\n"
    "  - {type: cylinder, x: 5.0, y: -1.0, radius: 0.4, height: 1.0}\n";

TEST(Scenario, LoadsTheDesignExample) {
  Scenario s;
  Status st = loadScenario(writeTemp("good.yaml", kGood), &s);
  ASSERT_TRUE(st.ok()) << st.error;
  EXPECT_EQ(s.name, "t");
  EXPECT_DOUBLE_EQ(s.goal.x, 16.0);
  ASSERT_EQ(s.obstacles.size(), 2u);
  EXPECT_EQ(s.obstacles[1].type, ObstacleType::kCylinder);
  EXPECT_DOUBLE_EQ(s.obstacles[0].size_y, 7.0);
}

TEST(Scenario, RasterisesObstaclesIntoTheGrid) {
  Scenario s;
  ASSERT_TRUE(loadScenario(writeTemp("good.yaml", kGood), &s).ok());
  const OccupancyGrid g = rasterize(s);
  EXPECT_EQ(g.width, 440);
  EXPECT_EQ(g.height, 320);
  EXPECT_TRUE(g.blocked(8.0, 4.5));    // inside the wall
  EXPECT_TRUE(g.blocked(8.19, 1.1));   // wall edge
  EXPECT_FALSE(g.blocked(8.0, 0.5));   // below the wall
  EXPECT_TRUE(g.blocked(5.0, -1.0));   // cylinder centre
  EXPECT_TRUE(g.blocked(5.38, -1.0));  // cylinder rim
  EXPECT_FALSE(g.blocked(5.5, -1.0));
  EXPECT_FALSE(g.blocked(0.0, 0.0));
  EXPECT_TRUE(g.blocked(25.0, 0.0)) << "outside the map is not traversable";
}

TEST(Scenario, AnObstacleFarLargerThanTheMapBlocksAllOfIt) {
  // Their cell ranges used to overflow int, and the rasteriser dropped them while the simulator had them.
  for (const char* obstacle : {"{type: cylinder, x: 0, y: 0, radius: 1.0e9, height: 1.0}",
                               "{type: box, x: 0, y: 0, yaw: 0, size_x: 3.0e8, size_y: 3.0e8, height: 1.0}"}) {
    Scenario s;
    const std::string text =
        "name: huge\nframe_id: map\nresolution: 0.5\nbounds: {x_min: -5, x_max: 5, y_min: -5, "
        "y_max: 5}\nstart: {x: -4, y: 0, yaw: 0}\ngoal: {x: 4, y: 0, tolerance: 0.5}\n"
        "obstacles:\n  - " +
        std::string(obstacle) + "\n";
    const Status st = loadScenario(writeTemp("huge.yaml", text), &s);
    ASSERT_TRUE(st.ok()) << st.error;
    const OccupancyGrid g = rasterize(s);
    for (int8_t cell : g.data) ASSERT_EQ(cell, 100) << obstacle;
  }
  OccupancyGrid g;
  g.resolution = 1.0;
  g.width = g.height = 4;
  g.data.assign(16, 0);
  int ix, iy;
  g.worldToCell(1e300, -1e300, &ix, &iy);
  EXPECT_EQ(ix, 4);
  EXPECT_EQ(iy, -1);
  g.worldToCell(std::nan(""), 2.5, &ix, &iy);
  EXPECT_EQ(ix, -1);
  EXPECT_EQ(iy, 2);
  EXPECT_TRUE(g.blocked(std::nan(""), 1.0));
}

TEST(Scenario, BadObstacleIsRejectedNamingTheEntry) {
  Scenario s;
  Status st = loadScenario(kData + "/bad_obstacle.yaml", &s);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error.find("obstacles[1]: 'size_x' must be positive"), std::string::npos) << st.error;
}

TEST(Scenario, UnknownTypeNaNAndUnknownKeysAreRejected) {
  Scenario s;
  std::string text = kGood;
  text.replace(text.find("cylinder"), 8, "pyramid");
  Status st = loadScenario(writeTemp("t1.yaml", text), &s);
  EXPECT_NE(st.error.find("obstacles[1]: unknown obstacle type 'pyramid'"), std::string::npos) << st.error;
  text = kGood;
  text.replace(text.find("radius: 0.4"), 11, "radius: .nan");
  st = loadScenario(writeTemp("t2.yaml", text), &s);
  EXPECT_NE(st.error.find("obstacles[1]: 'radius' is not a finite number"), std::string::npos) << st.error;
  st = loadScenario(writeTemp("t3.yaml", std::string(kGood) + "wind: 3\n"), &s);
  EXPECT_NE(st.error.find("unknown key 'wind'"), std::string::npos) << st.error;
  text = kGood;
  text.replace(text.find("goal: {x: 16.0"), 14, "goal: {x: 26.0");
  st = loadScenario(writeTemp("t4.yaml", text), &s);
  EXPECT_NE(st.error.find("goal lies outside the bounds"), std::string::npos) << st.error;
  st = loadScenario("/nonexistent/scenario.yaml", &s);
  EXPECT_FALSE(st.ok());
  EXPECT_TRUE(s.name.empty()) << "unchanged on failure";
}

// Sizes are checked before anything is allocated (these aborted with std::bad_alloc or ran for minutes).
TEST(Scenario, GridsLargerThanTheLimitAreRefusedNamingTheSize) {
  Scenario s;
  std::string text = kGood;
  text.replace(text.find("resolution: 0.05"), 16, "resolution: 1e-9");
  Status st = loadScenario(writeTemp("fine.yaml", text), &s);
  EXPECT_NE(st.error.find("bounds and resolution make a grid of 3.52e+20 cells, more than the limit of 1e+08"),
            std::string::npos)
      << st.error;
  text = kGood;
  text.replace(text.find("x_min: -2.0"), 11, "x_min: -1e308");
  st = loadScenario(writeTemp("wide.yaml", text), &s);
  EXPECT_NE(st.error.find("more than the limit of 1e+08"), std::string::npos) << st.error;
  const std::string dir = testing::TempDir();
  writeTemp("huge.pgm", "P5\n100000 100000\n255\n" + std::string(1000, '\0'));
  writeTemp("huge.yaml", "image: huge.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n");
  OccupancyGrid g;
  st = loadMap(dir + "/huge.yaml", &g);
  EXPECT_NE(st.error.find("huge.pgm: map image of 100000 x 100000 pixels, more than the limit of 1e+08 cells"),
            std::string::npos)
      << st.error;
}

// P2 pixels outside [0, maxval] were read as they were.
TEST(Scenario, PgmPixelsOutsideTheRangeAreRefused) {
  const std::string dir = testing::TempDir();
  writeTemp("bad_pixels.yaml", "image: bad_pixels.pgm\nresolution: 0.5\norigin: [0, 0, 0]\n");
  OccupancyGrid g;
  for (const std::string value : {"-5", "99999"}) {
    writeTemp("bad_pixels.pgm", "P2\n2 1\n255\n0 " + value + "\n");
    const Status st = loadMap(dir + "/bad_pixels.yaml", &g);
    EXPECT_NE(st.error.find("bad_pixels.pgm: pixel value " + value + " outside [0, 255]"), std::string::npos)
        << st.error;
  }
}

TEST(Scenario, ADirectoryIsRefusedByName) {
  Scenario s;
  const std::string dir = testing::TempDir();
  EXPECT_EQ(loadScenario(dir, &s).error, dir + ": not a regular file");
  OccupancyGrid g;
  EXPECT_EQ(loadMap(dir, &g).error, dir + ": not a regular file");
}

TEST(Scenario, LoadsMapServerMaps) {
  Scenario s;
  Status st = loadScenario(kData + "/map_scenario.yaml", &s);
  ASSERT_TRUE(st.ok()) << st.error;
  ASSERT_TRUE(s.map.has_value());
  const OccupancyGrid g = rasterize(s);
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_DOUBLE_EQ(s.bounds.x_max, 1.0);
  // The image's top-left pixel is the cell at the largest y, smallest x.
  EXPECT_EQ(g.at(0, 2), 100);
  EXPECT_EQ(g.at(1, 2), 0);
  EXPECT_EQ(g.at(2, 0), -1) << "mid-grey is unknown";
  EXPECT_TRUE(g.blocked(-0.8, 0.3));
  EXPECT_FALSE(g.blocked(0.7, -0.7));
  EXPECT_TRUE(g.blocked(0.2, -0.7)) << "unknown is not traversable";
}

}  // namespace
}  // namespace llama_world
