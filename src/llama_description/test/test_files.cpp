// Files the stack reads and writes: a directory or device is refused by name, an output is written
// complete or not at all, never over a non-file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "llama_description/files.h"
#include "llama_description/params.h"
#include "llama_description/robot_description.h"
#include "llama_description/yaml_reader.h"

namespace llama_description {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

class Files : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("files_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  /// Files in the directory besides @p keep: a failure must leave no temporary file.
  int strays(const std::string& keep) const {
    int n = 0;
    for (const auto& e : fs::directory_iterator(dir_)) n += e.path().filename() != keep;
    return n;
  }
  fs::path dir_;
};

TEST_F(Files, WritesANewFileAndReplacesAnOldOne) {
  const std::string file = (dir_ / "plan.json").string();
  ASSERT_TRUE(writeFileAtomically(file, "first\n").ok());
  EXPECT_EQ(slurp(file), "first\n");
  struct stat st;
  ASSERT_EQ(::stat(file.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0644u);
  ASSERT_TRUE(writeFileAtomically(file, "second\n").ok());
  EXPECT_EQ(slurp(file), "second\n");
  EXPECT_EQ(strays("plan.json"), 0);
}

TEST_F(Files, RefusesADirectoryAndAFifoAndLeavesThemAsTheyWere) {
  const fs::path sub = dir_ / "results";
  fs::create_directory(sub);
  Status s = writeFileAtomically(sub.string(), "x");
  EXPECT_EQ(s.error, sub.string() + ": not a regular file; refusing to replace it");
  EXPECT_TRUE(fs::is_directory(sub));
  const fs::path fifo = dir_ / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  s = writeFileAtomically(fifo.string(), "x");
  EXPECT_FALSE(s.ok());
  EXPECT_TRUE(fs::is_fifo(fifo));
}

// A directory named as an input threw from inside the readers (std::ios_base::failure).
TEST_F(Files, ReadersRefuseADirectoryByName) {
  EXPECT_EQ(refuseNonRegularFile(dir_.string()).error, dir_.string() + ": not a regular file");
  EXPECT_TRUE(refuseNonRegularFile((dir_ / "missing.yaml").string()).ok());  // the caller's own message
  YamlReader r;
  EXPECT_EQ(YamlReader::open(dir_.string(), &r).error, dir_.string() + ": not a regular file");
  RobotDescription d;
  EXPECT_EQ(loadRobotDescription(dir_.string(), &d).error, dir_.string() + ": not a regular file");
  MotorParams m;
  EXPECT_EQ(loadMotorParams(dir_.string(), &m).error, dir_.string() + ": not a regular file");
}

TEST_F(Files, AFailedWriteNamesThePathAndCreatesNothing) {
  const std::string file = (dir_ / "missing_dir" / "model.json").string();
  const Status s = writeFileAtomically(file, "x");
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error.rfind(file + ": cannot create a file beside it: ", 0), 0u) << s.error;
  EXPECT_EQ(s.error.find('\n'), std::string::npos);
  EXPECT_FALSE(fs::exists(dir_ / "missing_dir"));
}

}  // namespace
}  // namespace llama_description
