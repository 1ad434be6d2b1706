#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <mutex>
#include <set>

#include "stride_model/collector.h"
#include "stride_model/run_plan.h"
#include "stride_model/stride_model.h"
#include "stride_model/synthetic_source.h"

namespace stride_model {
namespace {

TEST(RunPlan, DefaultPlanIsThePaperSweepPlusRandomRuns) {
  const CollectParams params;
  ASSERT_TRUE(params.validate().ok());
  const std::vector<RunSpec> plan = makeRunPlan(params);
  ASSERT_EQ(plan.size(), 6u * 13u + 22u);
  std::set<std::pair<double, double>> sweep;
  int training_strides = 0;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const RunSpec& r = plan[i];
    EXPECT_EQ(r.id, static_cast<int>(i));
    training_strides += r.totalStrides() - r.startup_strides;
    if (r.kind == "sweep") {
      ASSERT_EQ(r.segments.size(), 1u);
      sweep.insert({r.segments[0].command.f, r.segments[0].command.dy});
    } else {
      EXPECT_EQ(r.kind, "random");
      EXPECT_GT(r.segments.size(), 10u);
      for (std::size_t s = 0; s < r.segments.size(); ++s) {
        EXPECT_TRUE(params.domains.of(Gait::kTrot).contains(r.segments[s].command.f, r.segments[s].command.dy));
        EXPECT_LE(r.segments[s].strides, params.segment_max_strides + (s == 0 ? params.startup_strides : 0));
        if (s + 1 < r.segments.size()) {
          EXPECT_GE(r.segments[s].strides, params.segment_min_strides);
        }
      }
    }
  }
  EXPECT_EQ(sweep.size(), 78u);
  // The sweep values are exactly the decimal literals (no accumulated step error).
  const double dys[] = {-0.12, -0.10, -0.08, -0.06, -0.04, -0.02, 0.0, 0.02, 0.04, 0.06, 0.08, 0.10, 0.12};
  for (double f : {2.5, 3.0, 3.5, 4.0, 4.5, 4.74})
    for (double dy : dys) EXPECT_EQ(sweep.count({f, dy}), 1u) << f << " " << dy;
  EXPECT_GE(training_strides, 7900);  // the paper had 7931
  // Deterministic.
  const std::vector<RunSpec> again = makeRunPlan(params);
  EXPECT_EQ(again.back().segments.size(), plan.back().segments.size());
  EXPECT_EQ(again.back().segments[3].command, plan.back().segments[3].command);
}

TEST(RunPlan, AGaitsPlanSweepsEachGaitAndItsRandomRunsSwitchBetweenAllThree) {
  CollectParams params;
  params.gaits = {Gait::kTurn, Gait::kSidestep};
  params.random_gaits = {Gait::kTrot, Gait::kTurn, Gait::kSidestep};
  ASSERT_TRUE(params.validate().ok());
  const std::vector<RunSpec> plan = makeRunPlan(params);
  ASSERT_EQ(plan.size(), 2u * 6u * 13u + 22u);
  std::map<Gait, std::set<std::pair<double, double>>> sweeps;
  std::set<std::pair<Gait, Gait>> switches;
  for (const RunSpec& r : plan) {
    for (std::size_t s = 0; s < r.segments.size(); ++s) {
      const llama_world::GaitCommand& c = r.segments[s].command;
      EXPECT_TRUE(params.domains.of(c.gait).contains(c.f, c.parameter())) << r.describe();
      if (r.kind == "sweep") sweeps[c.gait].insert({c.f, c.parameter()});
      if (s > 0) switches.insert({r.segments[s - 1].command.gait, c.gait});
    }
  }
  EXPECT_EQ(sweeps.count(Gait::kTrot), 0u);
  EXPECT_EQ(sweeps[Gait::kTurn].size(), 78u);
  EXPECT_EQ(sweeps[Gait::kTurn].count({2.5, -0.30}), 1u);
  EXPECT_EQ(sweeps[Gait::kTurn].count({4.74, 0.30}), 1u);
  EXPECT_EQ(sweeps[Gait::kSidestep].size(), 78u);
  EXPECT_EQ(switches.size(), 9u);  // every ordered pair of gaits, staying in one included
  EXPECT_EQ(plan[78].describe(), "run 78 sweep sidestep f=2.5 lateral=-0.08");
}

TEST(RunPlan, ATrotOnlyPlanIsThePlanOfBeforeTheGaits) {
  // Its random commands draw no gait: the committed default model's data set is still this plan's.
  const std::vector<RunSpec> plan = makeRunPlan(CollectParams());
  for (const RunSpec& r : plan)
    for (const Segment& s : r.segments) ASSERT_EQ(s.command.gait, Gait::kTrot);
  // The first random run's first command, as the plan drew it before the gaits (seed 7: Random's first draws).
  const Segment& first = plan[78].segments[0];
  EXPECT_EQ(first.command, llama_world::GaitCommand::trot(4.1898230813024018, 0.10783228869423461));
  EXPECT_EQ(first.strides, 4 + CollectParams().startup_strides);
}

TEST(RunPlan, InvalidParamsAreNamed) {
  CollectParams p;
  p.sweep_f = {2.0};
  EXPECT_NE(p.validate().error.find("sweep_f"), std::string::npos);
  p = CollectParams();
  p.segment_max_strides = 1;
  EXPECT_NE(p.validate().error.find("segment_min_strides"), std::string::npos);
}

TEST(SyntheticSource, FollowsItsRelationAndFlagsStartup) {
  const SyntheticRelation rel;
  const Eigen::Vector4d straight = rel.steady(4.74, 0.0);
  EXPECT_NEAR(straight(1), 1.55, 1e-12);   // Section II-B: 1.55 m/s at 4.74 Hz
  EXPECT_NEAR(straight(3), 1140.0, 1e-9);  // ... at 1140 W
  EXPECT_EQ(straight(0), 0.0);
  EXPECT_GT(rel.steady(4.74, 0.12)(0), 1.0);           // fast left turn
  EXPECT_LT(rel.steady(4.74, 0.12)(1), straight(1));   // slower when turning (Fig. 5b)
  EXPECT_GT(rel.steady(4.74, -0.12)(3), straight(3));  // turning costs power (Fig. 5a)

  RunSpec spec;
  spec.startup_strides = 2;
  spec.segments = {{llama_world::GaitCommand::trot(3.0, 0.05), 6}, {llama_world::GaitCommand::trot(4.0, -0.05), 4}};
  spec.seed = 9;
  std::vector<StrideRecord> strides;
  SyntheticStrideSource source;
  ASSERT_TRUE(source
                  .run(spec,
                       [&](const StrideRecord& s) {
                         strides.push_back(s);
                         return Status::success();
                       })
                  .ok());
  ASSERT_EQ(strides.size(), 10u);
  for (std::size_t i = 0; i < strides.size(); ++i) {
    EXPECT_EQ(strides[i].index, i);
    EXPECT_EQ(strides[i].startup, i < 2);
    EXPECT_EQ(strides[i].f, i < 6 ? 3.0 : 4.0);
    if (i > 0) {
      EXPECT_GT(strides[i].start_time, strides[i - 1].start_time);
      EXPECT_EQ(strides[i].start_pose, strides[i - 1].end_pose);
    }
  }
  // A sink failure stops the run with that error.
  int calls = 0;
  const Status s = source.run(
      spec, [&](const StrideRecord&) { return ++calls == 3 ? Status::failure("disk full") : Status::success(); });
  EXPECT_EQ(s.error, "disk full");
  EXPECT_EQ(calls, 3);
}

/// Keeps runs in memory; the ones in `done` count as recorded before.
class MemoryStore : public RunStore {
 public:
  std::set<int> done;
  std::map<int, std::vector<StrideRecord>> runs;
  std::mutex mutex;
  bool hasRun(const RunSpec& run) const override { return done.count(run.id) > 0; }
  Status openRun(const RunSpec& run, const std::string&, std::unique_ptr<RunWriter>* writer) override;
};

class MemoryWriter : public RunWriter {
 public:
  MemoryWriter(MemoryStore* store, int id) : store_(store), id_(id) {}
  Status write(const StrideRecord& s) override {
    pending_.push_back(s);
    return Status::success();
  }
  Status commit() override {
    std::lock_guard<std::mutex> lock(store_->mutex);
    store_->runs[id_] = pending_;
    return Status::success();
  }

 private:
  MemoryStore* store_;
  int id_;
  std::vector<StrideRecord> pending_;
};

Status MemoryStore::openRun(const RunSpec& run, const std::string&, std::unique_ptr<RunWriter>* writer) {
  *writer = std::make_unique<MemoryWriter>(this, run.id);
  return Status::success();
}

std::vector<RunSpec> smallPlan() {
  CollectParams p;
  p.sweep_f = {3.0, 4.0};
  p.sweep_dy_min = -0.04;
  p.sweep_dy_max = 0.04;
  p.sweep_strides = 5;
  p.random_runs = 3;
  p.random_strides = 7;
  return makeRunPlan(p);
}

StrideSourceFactory syntheticFactory() {
  return [](std::unique_ptr<StrideSource>* out) {
    *out = std::make_unique<SyntheticStrideSource>();
    return Status::success();
  };
}

TEST(Collector, RunsThePlanInParallelAndResumes) {
  const std::vector<RunSpec> plan = smallPlan();
  ASSERT_EQ(plan.size(), 2u * 5u + 3u);
  MemoryStore store;
  store.done = {1, 4};
  std::vector<int> progress_done;
  CollectResult result;
  const Status s = collectRuns(
      plan, syntheticFactory(), &store, 2, false,
      [&](const CollectProgress& p) { progress_done.push_back(p.runs_done); }, &result);
  ASSERT_TRUE(s.ok()) << s.error;
  EXPECT_EQ(result.runs_recorded, 11);
  EXPECT_EQ(result.runs_skipped, 2);
  EXPECT_EQ(result.source, "synthetic-provisional");
  EXPECT_EQ(store.runs.size(), 11u);
  EXPECT_EQ(store.runs.count(1), 0u);
  std::size_t strides = 0;
  for (const auto& [id, samples] : store.runs) {
    EXPECT_EQ(static_cast<int>(samples.size()), plan[static_cast<std::size_t>(id)].totalStrides());
    strides += samples.size();
  }
  EXPECT_EQ(result.strides, strides);
  ASSERT_EQ(progress_done.size(), plan.size());
  for (std::size_t i = 0; i < progress_done.size(); ++i) EXPECT_EQ(progress_done[i], static_cast<int>(i + 1));
  // The same plan twice gives the same strides (per-run seeds, whatever the thread schedule).
  MemoryStore again;
  ASSERT_TRUE(collectRuns(plan, syntheticFactory(), &again, 1, false, {}, nullptr).ok());
  EXPECT_EQ(again.runs[7].back().mean_power, store.runs[7].back().mean_power);
}

class FailingSource : public StrideSource {
 public:
  Status run(const RunSpec& spec, const StrideSink& sink) override {
    if (spec.id == 2) return Status::failure("robot fell");
    return sink(StrideRecord());
  }
  std::string source() const override { return "failing"; }
};

TEST(Collector, StopsAtTheFirstFailureNamingTheRun) {
  MemoryStore store;
  const Status s = collectRuns(
      smallPlan(),
      [](std::unique_ptr<StrideSource>* out) {
        *out = std::make_unique<FailingSource>();
        return Status::success();
      },
      &store, 1, false, {}, nullptr);
  EXPECT_NE(s.error.find("run 2 sweep"), std::string::npos) << s.error;
  EXPECT_NE(s.error.find("robot fell"), std::string::npos);
  EXPECT_EQ(store.runs.size(), 2u);  // runs 0 and 1, nothing after the failure
  // keep_going tries every run, records all but the failed one and lists it.
  MemoryStore all;
  CollectResult r;
  const Status kept = collectRuns(
      smallPlan(),
      [](std::unique_ptr<StrideSource>* out) {
        *out = std::make_unique<FailingSource>();
        return Status::success();
      },
      &all, 2, true, {}, &r);
  EXPECT_NE(kept.error.find("robot fell"), std::string::npos);
  EXPECT_EQ(all.runs.size(), smallPlan().size() - 1);
  EXPECT_EQ(all.runs.count(2), 0u);
  ASSERT_EQ(r.failures.size(), 1u);
  EXPECT_NE(r.failures[0].find("run 2 sweep"), std::string::npos);
  EXPECT_EQ(r.runs_recorded, static_cast<int>(smallPlan().size()) - 1);
  EXPECT_FALSE(collectRuns(
                   smallPlan(), [](std::unique_ptr<StrideSource>*) { return Status::failure("no source"); }, &store, 1,
                   false, {}, nullptr)
                   .ok());
  EXPECT_FALSE(collectRuns(smallPlan(), syntheticFactory(), &store, 0, false, {}, nullptr).ok());
}

}  // namespace
}  // namespace stride_model
