#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <iterator>

#include "stride_model/ros/stride_bag.h"
#include "stride_model/synthetic_source.h"
#include "test_helpers.h"

namespace stride_model {
namespace {

bool exists(const std::string& f) {
  struct stat st;
  return ::stat(f.c_str(), &st) == 0;
}

std::vector<StrideRecord> someStrides(int n, std::uint64_t seed) {
  RunSpec spec;
  spec.id = 0;
  spec.startup_strides = 2;
  spec.segments = {{llama_world::GaitCommand::trot(3.5, 0.06), n / 2},
                   {llama_world::GaitCommand::trot(2.5, -0.1), n - n / 2}};
  spec.seed = seed;
  std::vector<StrideRecord> out;
  SyntheticStrideSource source;
  source.run(spec, [&](const StrideRecord& s) {
    out.push_back(s);
    return Status::success();
  });
  return out;
}

void writeBag(const std::string& file, const std::vector<StrideRecord>& strides) {
  std::unique_ptr<StrideBagWriter> w;
  ASSERT_TRUE(StrideBagWriter::open(file, "unit-test", &w).ok());
  for (const StrideRecord& s : strides) ASSERT_TRUE(w->write(s).ok());
  ASSERT_TRUE(w->close().ok());
}

void expectEqual(const StrideRecord& a, const StrideRecord& b) {
  EXPECT_NEAR(a.endTime(), b.endTime(), 1e-9);  // ros::Time keeps whole nanoseconds
  EXPECT_EQ(a.index, b.index);
  EXPECT_EQ(a.startup, b.startup);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.dy, b.dy);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.start_pose, b.start_pose);
  EXPECT_EQ(a.end_pose, b.end_pose);
  EXPECT_EQ(a.vx, b.vx);
  EXPECT_EQ(a.vy, b.vy);
  EXPECT_EQ(a.omega, b.omega);
  EXPECT_EQ(a.mean_power, b.mean_power);
  EXPECT_EQ(a.energy, b.energy);
}

TEST(StrideBag, WrittenStridesReadBackEqual) {
  const std::string file = test::tempPath("roundtrip.bag");
  const std::vector<StrideRecord> strides = someStrides(40, 1);
  std::unique_ptr<StrideBagWriter> w;
  ASSERT_TRUE(StrideBagWriter::open(file, "unit-test", &w).ok());
  for (const StrideRecord& s : strides) ASSERT_TRUE(w->write(s).ok());
  // Until close() only the .partial file exists: nothing looks complete.
  EXPECT_FALSE(exists(file));
  EXPECT_TRUE(exists(file + ".partial"));
  ASSERT_TRUE(w->close().ok());
  EXPECT_TRUE(exists(file));
  EXPECT_FALSE(exists(file + ".partial"));

  StrideBagContents c;
  const Status s = readStrideBag(file, &c);
  ASSERT_TRUE(s.ok()) << s.error;
  ASSERT_EQ(c.samples.size(), strides.size());
  for (std::size_t i = 0; i < strides.size(); ++i) expectEqual(c.samples[i], strides[i]);
  EXPECT_EQ(c.sources, std::vector<std::string>{"unit-test"});
  std::remove(file.c_str());
}

TEST(StrideBag, TruncatedOrCorruptBagsAreReportedNotCrashedOn) {
  const std::string file = test::tempPath("whole.bag");
  writeBag(file, someStrides(200, 2));
  std::ifstream is(file, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 4096u);
  const std::string cut = test::tempPath("cut.bag");
  for (std::size_t length : {std::size_t{0}, std::size_t{5}, std::size_t{13}, std::size_t{200}, std::size_t{4096},
                             bytes.size() / 2, bytes.size() - 100, bytes.size() - 1}) {
    {
      std::ofstream os(cut, std::ios::binary | std::ios::trunc);
      os.write(bytes.data(), static_cast<std::streamsize>(length));
    }
    StrideBagContents c;
    c.samples.resize(3);  // left unchanged on failure
    const Status s = readStrideBag(cut, &c);
    EXPECT_FALSE(s.ok()) << "truncated at " << length;
    EXPECT_NE(s.error.find(cut), std::string::npos) << s.error;
    EXPECT_EQ(c.samples.size(), 3u);
  }
  // Garbage in the middle of the data.
  std::string corrupt = bytes;
  for (std::size_t i = bytes.size() / 3; i < bytes.size() / 3 + 64; ++i) corrupt[i] = '\x5a';
  {
    std::ofstream os(cut, std::ios::binary | std::ios::trunc);
    os << corrupt;
  }
  StrideBagContents c;
  const Status s = readStrideBag(cut, &c);
  if (s.ok()) {
    // rosbag may skip over damage it cannot see; then the data is still well-formed strides.
    EXPECT_LE(c.samples.size(), 200u);
  }
  EXPECT_NE(readStrideBag("/nonexistent.bag", &c).error.find("no such file"), std::string::npos);
  std::remove(cut.c_str());
  std::remove(file.c_str());
}

TEST(StrideBag, WriterDestroyedWithoutCloseLeavesOnlyThePartialFile) {
  const std::string file = test::tempPath("interrupted.bag");
  {
    std::unique_ptr<StrideBagWriter> w;
    ASSERT_TRUE(StrideBagWriter::open(file, "unit-test", &w).ok());
    for (const StrideRecord& s : someStrides(10, 3)) ASSERT_TRUE(w->write(s).ok());
  }
  EXPECT_FALSE(exists(file));
  EXPECT_TRUE(exists(file + ".partial"));
  std::remove((file + ".partial").c_str());
}

TEST(StrideBag, AFullDiskIsAnErrorAndTheOldBagSurvives) {
  // FILE.partial is /dev/full: every write fails with ENOSPC, as on a full disk. rosbag's close and
  // destructor threw then (the tools aborted); now each step reports it and nothing terminates.
  const std::string file = test::tempPath("full.bag");
  {
    std::ofstream old(file);
    old << "old";
  }
  ASSERT_EQ(::symlink("/dev/full", (file + ".partial").c_str()), 0);
  std::unique_ptr<StrideBagWriter> w;
  Status s = StrideBagWriter::open(file, "unit-test", &w);
  if (s.ok()) {  // rosbag buffers: the failure may come with a later write or at close
    for (const StrideRecord& r : someStrides(400, 4)) {
      s = w->write(r);
      if (!s.ok()) break;
    }
    if (s.ok()) s = w->close();
    w.reset();
  }
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.error.find(file + ".partial"), std::string::npos) << s.error;
  std::ifstream in(file);
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "old");
  std::remove((file + ".partial").c_str());
  std::remove(file.c_str());
  // A target that is not a regular file is refused before anything is written.
  s = StrideBagWriter::open("/dev/full", "unit-test", &w);
  EXPECT_NE(s.error.find("/dev/full: it exists and is not a regular file"), std::string::npos) << s.error;
}

TEST(StrideBag, RunStoreCollectsResumesAndMergesInPlanOrder) {
  const std::string dir = test::tempPath("parts");
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  CollectParams params;
  params.sweep_f = {3.0};
  params.sweep_dy_min = 0.0;
  params.sweep_dy_max = 0.02;
  params.sweep_strides = 4;
  params.random_runs = 2;
  params.random_strides = 6;
  const std::vector<RunSpec> plan = makeRunPlan(params);
  ASSERT_EQ(plan.size(), 4u);
  auto factory = [](std::unique_ptr<StrideSource>* out) {
    *out = std::make_unique<SyntheticStrideSource>();
    return Status::success();
  };
  BagRunStore store(dir);
  CollectResult r;
  ASSERT_TRUE(collectRuns(plan, factory, &store, 2, false, {}, &r).ok());
  EXPECT_EQ(r.runs_recorded, 4);
  // An interrupted collection lost run 2: the next one records only that run.
  std::remove(store.runFile(plan[2]).c_str());
  ASSERT_TRUE(collectRuns(plan, factory, &store, 2, false, {}, &r).ok());
  EXPECT_EQ(r.runs_recorded, 1);
  EXPECT_EQ(r.runs_skipped, 3);

  std::vector<std::string> parts;
  std::vector<StrideRecord> expected;
  for (const RunSpec& run : plan) {
    parts.push_back(store.runFile(run));
    StrideBagContents c;
    ASSERT_TRUE(readStrideBag(parts.back(), &c).ok());
    EXPECT_EQ(c.sources, std::vector<std::string>{"synthetic-provisional"});
    EXPECT_EQ(static_cast<int>(c.samples.size()), run.totalStrides());
    expected.insert(expected.end(), c.samples.begin(), c.samples.end());
  }
  const std::string merged = dir + "/merged.bag";
  std::size_t count = 0;
  ASSERT_TRUE(mergeStrideBags(parts, merged, "synthetic-provisional", &count).ok());
  EXPECT_EQ(count, expected.size());
  StrideBagContents c;
  ASSERT_TRUE(readStrideBag(merged, &c).ok());
  ASSERT_EQ(c.samples.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) expectEqual(c.samples[i], expected[i]);  // runs not interleaved
  // Parts of another source are not merged silently.
  const Status s = mergeStrideBags(parts, merged, "simulation", &count);
  EXPECT_NE(s.error.find("not 'simulation'"), std::string::npos) << s.error;
  std::system(("rm -rf '" + dir + "'").c_str());
}

}  // namespace
}  // namespace stride_model
