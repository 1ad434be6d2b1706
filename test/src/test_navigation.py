#!/usr/bin/env python3
"""The whole stack on each bundled scenario, through navigate.launch (as the main job runs it):

- every run (gap and scattered, energy and distance cost) reaches the goal with no collision and
  no fall;
- in each scenario the energy plan's simulated energy is lower than the distance plan's;
- each plan ends goal_margin inside the goal region, and each run travels within 10 % of its plan;
- the bag a run records (record:=true) holds /llama/stride reports that `train` reads, together
  with a collected data set (the retraining loop of docs/navigation.md).

The four runs are made once (navigation_run.py, each on its own ROS master) and shared by the tests.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

import rosbag
import rospkg
import rostest
from llama_system_tests import nav_results as nr

PKG = "llama_system_tests"
SCENARIOS = ("gap", "scattered")
COSTS = ("energy", "distance")
# Arguments of every run: as fast as the CPU allows (see docs/navigation.md).
LAUNCH_ARGS = os.environ.get("LLAMA_TEST_NAV_ARGS", "real_time_factor:=0").split()
RUN_TIMEOUT_S = 120


class Navigation(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="llama_navigation_test_")
        cls.results, cls.errors = {}, {}
        for scenario in SCENARIOS:
            for cost in COSTS:
                p = subprocess.run(["rosrun", PKG, "navigation_run.py", "--scenario", scenario, "--cost", cost,
                                    "--out-dir", cls.tmp, "--timeout", str(RUN_TIMEOUT_S)] + LAUNCH_ARGS,
                                   stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True,
                                   timeout=RUN_TIMEOUT_S + 60)
                sys.stderr.write(p.stdout)
                path = os.path.join(cls.tmp, "%s_%s.json" % (scenario, cost))
                if os.path.exists(path):
                    with open(path) as fh:
                        cls.results[(scenario, cost)] = json.load(fh)
                else:
                    cls.errors[(scenario, cost)] = p.stdout.strip().splitlines()[-1:] or ["no output"]

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def result(self, scenario, cost):
        r = self.results.get((scenario, cost))
        self.assertIsNotNone(r, "run %s/%s wrote no result: %s" % (scenario, cost, self.errors.get((scenario, cost))))
        return r

    def problems(self, check):
        """check(scenario, cost, result) -> list of problems, over every run (one failure names all).
        A run without a result is a problem of its own."""
        found = []
        for scenario in SCENARIOS:
            for cost in COSTS:
                r = self.results.get((scenario, cost))
                if r is None:
                    found.append("%s/%s: no result: %s" % (scenario, cost, self.errors.get((scenario, cost))))
                else:
                    found += ["%s/%s: %s" % (scenario, cost, p) for p in check(scenario, cost, r)]
        return found

    def test_every_run_reaches_the_goal_without_collision_or_fall(self):
        def check(scenario, cost, r):
            p = []
            if r["outcome"] != "succeeded":
                p.append("%s: %s" % (r["outcome"], r.get("reason")))
            if not r["reached_goal"]:
                p.append("goal not reached")
            if r["collisions"] != 0:
                p.append("%d collisions" % r["collisions"])
            if r["fell"]:
                p.append("fell")
            if r["strides"] <= 10 or len(r["executed"]) <= 10:
                p.append("only %d strides, %d executed points" % (r["strides"], len(r["executed"])))
            return p
        self.assertEqual(self.problems(check), [])

    def test_energy_plan_spends_less_simulated_energy_than_distance_plan(self):
        def check(scenario, cost, r):
            d = self.results.get((scenario, "distance"))
            if cost != "energy" or d is None:
                return []
            p = []
            if not r["energy_J"] < d["energy_J"]:
                p.append("simulated %.0f J, not below the distance plan's %.0f J" % (r["energy_J"], d["energy_J"]))
            if not r["predicted"]["energy_J"] < d["predicted"]["energy_J"]:
                p.append("predicted %.0f J, not below the distance plan's %.0f J"
                         % (r["predicted"]["energy_J"], d["predicted"]["energy_J"]))
            return p
        self.assertEqual(self.problems(check), [])

    def test_plans_end_inside_the_goal_region_and_runs_follow_them(self):
        # The tracker asks for plans that end goal_margin inside the goal region (a plan grazing its
        # edge let a run pass beside the region and loop back, 58 m for a 25 m plan), and a run
        # then travels about as far as its plan (the paper: within 3 %).
        import yaml
        share = rospkg.RosPack().get_path("sbmpo_planner")
        with open(os.path.join(share, "config", "sbmpc_tracker.yaml")) as fh:
            margin = float(yaml.safe_load(fh)["goal_margin"])

        def check(scenario, cost, r):
            with open(os.path.join(share, "scenarios", scenario + ".yaml")) as fh:
                goal = yaml.safe_load(fh)["goal"]
            p = []
            end = r["planned"][-1]
            depth = max(goal["tolerance"] - margin, 0.5 * goal["tolerance"])
            off = ((end[0] - goal["x"]) ** 2 + (end[1] - goal["y"]) ** 2) ** 0.5
            if not off <= depth + 1e-6:
                p.append("the plan ends %.3f m from the goal, not within %.3f m" % (off, depth))
            planned = r["predicted"]["distance_m"]
            if not abs(r["distance_m"] - planned) <= nr.DETOUR_PCT / 100.0 * planned:  # as results_report
                p.append("ran %.2f m for a plan of %.2f m" % (r["distance_m"], planned))
            return p
        self.assertEqual(self.problems(check), [])

    def test_recorded_strides_feed_train_with_a_collected_set(self):
        self.result("gap", "energy")
        nav_bag = os.path.join(self.tmp, "gap_energy.bag")
        with rosbag.Bag(nav_bag) as bag:
            strides = [m for _, m, _ in bag.read_messages(topics=["/llama/stride"])]
        self.assertGreater(len(strides), 10)
        self.assertEqual(strides[0]._type, "llama_msgs/StrideReport")
        # A small collected set (6 simulated runs of 23 strides) and a short training: this checks
        # that the strides are read and used, not the model's quality.
        config = os.path.join(rospkg.RosPack().get_path(PKG), "config")
        collected = os.path.join(self.tmp, "collected.bag")
        p = subprocess.run(["rosrun", "llama_experiments", "collect", "--config", os.path.join(config, "collect_small.yaml"),
                            "--jobs", "1", "--out", collected, "--json"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=120)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        model = os.path.join(self.tmp, "retrained.json")
        p = subprocess.run(["rosrun", "stride_model", "train", "--bag", collected, "--bag", nav_bag, "--out", model,
                            "--config", os.path.join(config, "train_short.yaml"), "--json"],
                           stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True, timeout=180)
        self.assertEqual(p.returncode, 0, p.stderr[-2000:])
        m = re.search(r"train: %s: (\d+) strides" % re.escape(nav_bag), p.stderr)
        self.assertIsNotNone(m, p.stderr[-2000:])
        self.assertEqual(int(m.group(1)), len(strides))
        report = json.loads(p.stdout)
        self.assertIn("unlabelled-recording", report["source"])  # the navigation bag's strides were used
        self.assertTrue(os.path.isfile(model))


if __name__ == "__main__":
    rostest.rosrun(PKG, "navigation", Navigation, sys.argv)
