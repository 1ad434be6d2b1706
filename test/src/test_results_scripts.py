#!/usr/bin/env python3
"""The main job's result tools on hand-made inputs (installed scripts, run as commands):
results_report.py tables and figures, figure_bag.py, and the rviz export of a figure bag.

The inputs are result files of the tracker's format and a run bag with /map and
/llama/obstacles, written here; numbers are chosen so that every derived value is checkable by hand.
"""
import csv
import json
import os
import random
import shutil
import socket
import subprocess
import sys
import tempfile
import unittest

import genpy
import matplotlib
matplotlib.use("Agg")
import matplotlib.image as mpimg
import numpy as np
import rosbag
import rospkg
import rostest
from llama_description.ros_ports import free_port
from nav_msgs.msg import OccupancyGrid
from visualization_msgs.msg import Marker, MarkerArray

PKG = "llama_system_tests"
CYAN = (0, 200, 220)   # energy (Figs. 8/9 and figure_topdown.rviz)
RED = (230, 40, 40)    # distance


def result(cost, predicted_energy, simulated_energy, planned, executed):
    return {"scenario": "gap", "cost": cost, "outcome": "succeeded", "reason": "", "reached_goal": True,
            "collisions": 0, "fell": False, "strides": 70, "distance_m": 17.6, "energy_J": simulated_energy,
            "duration_s": 14.0, "planning_time_ms": 12.5,
            "predicted": {"distance_m": 16.0, "energy_J": predicted_energy, "duration_s": 13.0},
            "replans": 0, "corrections": 4, "planned": planned, "executed": executed}


def detour(y_peak, n=33, dx=0.5, offset=0.0):
    """A path from (0, 0) over the gap near (8, y_peak) to (16, 0)."""
    return [[dx * i, y_peak * np.sin(np.pi * i / (n - 1)) + offset] for i in range(n)]


def write_json(path, obj):
    with open(path, "w") as fh:
        json.dump(obj, fh)


def colour_pixels(png, rgb, tol=40):
    """Number of pixels within tol (per channel, 0-255) of rgb."""
    img = mpimg.imread(png)[:, :, :3] * 255.0
    return int((np.abs(img - np.array(rgb, dtype=float)).max(axis=2) < tol).sum())


def run(tool, *args):
    p = subprocess.run(["rosrun", PKG, tool] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True, timeout=120)
    return p.returncode, p.stdout, p.stderr


def read_bag(path):
    msgs = {}
    with rosbag.Bag(path) as bag:
        conns = {c.topic: c for c in bag._get_connections()}
        for topic, msg, _ in bag.read_messages():
            msgs[topic] = msg
    return msgs, conns


class ResultsScripts(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(prefix="llama_results_test_")
        cls.scenario = os.path.join(rospkg.RosPack().get_path("sbmpo_planner"), "scenarios", "gap.yaml")
        cls.runs = os.path.join(cls.tmp, "runs")
        os.makedirs(cls.runs)
        # The energy plan: 19 kJ predicted, 20 kJ simulated; the distance plan 21 / 22.5 kJ.
        write_json(os.path.join(cls.runs, "gap_energy.json"),
                   result("energy", 19000.0, 20000.0, detour(3.0), detour(3.0, offset=0.05)))
        write_json(os.path.join(cls.runs, "gap_distance.json"),
                   result("distance", 21000.0, 22500.0, detour(2.6), detour(2.6, offset=-0.05)))

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def report(self, out, *scenarios):
        args = ["--runs", self.runs, "--out", out]
        for s in scenarios:
            args += ["--scenario", s]
        return run("results_report.py", *args)

    def test_tables_have_the_measured_numbers_and_the_saving(self):
        out = os.path.join(self.tmp, "report_gap")
        rc, _, err = self.report(out, self.scenario)
        self.assertEqual(rc, 0, err)
        with open(os.path.join(out, "results.csv")) as fh:
            rows = {r["cost"]: r for r in csv.DictReader(fh)}
        e, d = rows["energy"], rows["distance"]
        self.assertEqual(e["status"], "ok")
        self.assertAlmostEqual(float(e["simulated_energy_kJ"]), 20.0)
        self.assertAlmostEqual(float(e["predicted_energy_kJ"]), 19.0)
        self.assertAlmostEqual(float(e["energy_error_pct"]), 100.0 / 19.0, places=4)
        self.assertAlmostEqual(float(e["distance_error_pct"]), 10.0, places=4)  # 17.6 vs 16.0 m
        self.assertAlmostEqual(float(e["energy_saving_kJ"]), 2.5)
        self.assertAlmostEqual(float(e["energy_saving_pct"]), 100.0 * 2.5 / 22.5, places=4)
        self.assertEqual(d["energy_saving_kJ"], "")
        self.assertAlmostEqual(float(d["planning_time_ms"]), 12.5)
        with open(os.path.join(out, "results.md")) as fh:
            md = fh.read()
        self.assertIn("| Energy [kJ] | 19.00 | 20.00 | 21.00 | 22.50 |", md)
        self.assertIn("2.50 kJ (11.1 %)", md)
        # Tracking: the energy run is 5 cm above its plan (the most where the detour is flat); the
        # trunk clears the gap's upper wall (y >= 3.6) by 3.6 - (3.05 + 0.2) m at the top of the
        # detour; the distance run's trunk overlaps the lower wall (y <= 2.4): no room.
        self.assertAlmostEqual(float(e["cross_track_max_m"]), 0.05, places=3)
        self.assertLessEqual(float(e["cross_track_p95_m"]), float(e["cross_track_max_m"]))
        self.assertAlmostEqual(float(e["least_room_m"]), 0.35, delta=0.01)
        self.assertEqual(float(d["least_room_m"]), 0.0)
        self.assertIn("| Least room to obstacles [m] |  | 0.3", md)
        self.assertNotIn("FAILED", md)
        self.assertNotIn("Note:", md)  # 10 % beyond the plan is not yet a detour

    def test_a_run_far_beyond_its_plan_is_noted(self):
        runs = os.path.join(self.tmp, "runs_detour")
        os.makedirs(runs)
        write_json(os.path.join(runs, "gap_energy.json"), result("energy", 19000.0, 20000.0, detour(3.0), detour(3.0)))
        looped = result("distance", 21000.0, 50000.0, detour(2.6), detour(2.6))
        looped.update(distance_m=40.0, replans=1)  # 40 m for a 16 m plan: it looped back to the goal
        write_json(os.path.join(runs, "gap_distance.json"), looped)
        out = os.path.join(self.tmp, "report_detour")
        rc, _, err = run("results_report.py", "--runs", runs, "--out", out, "--scenario", self.scenario)
        self.assertEqual(rc, 0, err)  # the run succeeded
        line = "gap/distance travelled 40.00 m for a plan of 16.00 m (+150.0 %, 1 re-plan(s))"
        self.assertIn("results_report: note: " + line, err)
        with open(os.path.join(out, "results.md")) as fh:
            md = fh.read()
        self.assertIn("Note: " + line, md)
        self.assertNotIn("gap/energy travelled", md)

    def test_matplotlib_figure_draws_both_costs(self):
        out = os.path.join(self.tmp, "report_fig")
        rc, _, err = self.report(out, self.scenario)
        self.assertEqual(rc, 0, err)
        png = os.path.join(out, "fig_gap.png")
        self.assertGreater(colour_pixels(png, CYAN, 25), 200)
        self.assertGreater(colour_pixels(png, RED, 25), 200)

    def test_a_missing_run_is_named_and_the_others_still_reported(self):
        out = os.path.join(self.tmp, "report_missing")
        with open(os.path.join(self.runs, "scattered_distance.failed"), "w") as fh:
            fh.write("run scattered/distance: timed out after 120 s (no result)\n")
        try:
            scattered = os.path.join(os.path.dirname(self.scenario), "scattered.yaml")
            rc, _, err = self.report(out, self.scenario, scattered)
        finally:
            os.remove(os.path.join(self.runs, "scattered_distance.failed"))
        self.assertEqual(rc, 1)
        self.assertIn("FAILED: scattered/energy: no result file", err)
        self.assertIn("FAILED: scattered/distance: run scattered/distance: timed out after 120 s", err)
        with open(os.path.join(out, "results.md")) as fh:
            md = fh.read()
        self.assertIn("| Energy [kJ] | 19.00 | 20.00 | 21.00 | 22.50 |", md)
        self.assertIn("**FAILED: scattered/distance**: run scattered/distance: timed out", md)
        self.assertTrue(os.path.isfile(os.path.join(out, "fig_gap.png")))
        self.assertFalse(os.path.exists(os.path.join(out, "fig_scattered.png")))

    def test_no_saving_from_a_failed_run_and_a_negative_one_is_said(self):
        runs = os.path.join(self.tmp, "runs_fell")
        os.makedirs(runs)
        fell = result("distance", 21000.0, 30000.0, detour(2.6), detour(2.6))
        fell.update(outcome="aborted", reason="robot fell: trunk tilt", reached_goal=False, fell=True)
        write_json(os.path.join(runs, "gap_distance.json"), fell)
        write_json(os.path.join(runs, "gap_energy.json"), result("energy", 19000.0, 20000.0, detour(3.0), detour(3.0)))
        out = os.path.join(self.tmp, "report_fell")
        rc, _, err = run("results_report.py", "--runs", runs, "--out", out, "--scenario", self.scenario)
        self.assertEqual(rc, 1)
        self.assertIn("FAILED: gap/distance: aborted: robot fell: trunk tilt; goal not reached; fell", err)
        with open(os.path.join(out, "results.csv")) as fh:
            rows = {r["cost"]: r for r in csv.DictReader(fh)}
        self.assertEqual(rows["energy"]["energy_saving_kJ"], "")  # not against a run that fell
        self.assertEqual(rows["distance"]["status"], "failed")
        # Both succeeded, the energy plan spent more: said so, not as a saving.
        write_json(os.path.join(runs, "gap_distance.json"), result("distance", 21000.0, 18000.0, detour(2.6), detour(2.6)))
        rc, _, err = run("results_report.py", "--runs", runs, "--out", out, "--scenario", self.scenario)
        self.assertEqual(rc, 0, err)
        with open(os.path.join(out, "results.md")) as fh:
            self.assertIn("spent **2.00 kJ (11.1 %) more** simulated energy than the distance plan", fh.read())

    def test_a_broken_result_file_is_reported_with_its_problem(self):
        runs = os.path.join(self.tmp, "runs_broken")
        os.makedirs(runs)
        r = result("energy", 1.0, 1.0, [], [])
        del r["energy_J"]
        write_json(os.path.join(runs, "gap_energy.json"), r)
        rc, _, err = run("results_report.py", "--runs", runs, "--out", os.path.join(self.tmp, "o"),
                         "--scenario", self.scenario)
        self.assertEqual(rc, 1)
        self.assertIn("FAILED: gap/energy: result %s/gap_energy.json: missing key 'energy_J'" % runs, err)

    def test_an_unknown_scenario_is_one_line_and_exit_2(self):
        rc, _, err = run("results_report.py", "--runs", self.runs, "--out", self.tmp, "--scenario", "nowhere")
        self.assertEqual(rc, 2)
        self.assertEqual(len(err.strip().splitlines()), 1, err)
        self.assertIn("scenario 'nowhere'", err)

    def write_run_bag(self, path):
        """A run bag as the launch records it: the latched /map and /llama/obstacles."""
        grid = OccupancyGrid()
        grid.header.frame_id = "map"
        grid.info.resolution = 0.5
        grid.info.width, grid.info.height = 4, 3
        grid.info.origin.position.x, grid.info.origin.position.y = -1.0, -2.0
        grid.info.origin.orientation.w = 1.0
        grid.data = [0, 0, 100, 0, 0, 100, 0, 0, 0, 0, 0, 100]
        obstacles = MarkerArray(markers=[Marker(ns="obstacles", id=7, type=Marker.CUBE)])
        with rosbag.Bag(path, "w") as bag:
            bag.write("/map", grid, genpy.Time(5))
            bag.write("/llama/obstacles", obstacles, genpy.Time(5))
        return grid

    def test_figure_bag_has_every_layer_latched(self):
        runs = os.path.join(self.tmp, "runs_bag")
        shutil.copytree(self.runs, runs)
        grid = self.write_run_bag(os.path.join(runs, "gap_energy.bag"))
        out = os.path.join(self.tmp, "figure.bag")
        rc, stdout, err = run("figure_bag.py", "--scenario", self.scenario, "--runs", runs, "--out", out)
        self.assertEqual(rc, 0, err)
        self.assertEqual(stdout.strip(), out)
        msgs, conns = read_bag(out)
        self.assertEqual(sorted(msgs), ["/figure/distance/executed", "/figure/energy/executed", "/figure/map",
                                        "/figure/obstacles", "/figure/planned"])
        for topic, conn in conns.items():
            self.assertEqual(conn.header.get("latching"), b"1", topic)  # what rosbag play latches on
        self.assertEqual(list(msgs["/figure/map"].data), list(grid.data))  # the recorded map
        self.assertEqual([(m.ns, m.id) for m in msgs["/figure/obstacles"].markers],
                         [("obstacles", 7), ("start", 0), ("goal", 0)])  # the recorded markers, start, goal
        planned = {m.ns: m for m in msgs["/figure/planned"].markers}
        self.assertEqual(sorted(planned), ["planned/distance", "planned/energy"])
        self.assertEqual(len(planned["planned/energy"].points), 33)
        e = planned["planned/energy"].color
        self.assertEqual((round(e.r * 255), round(e.g * 255), round(e.b * 255)), CYAN)
        self.assertEqual(len(msgs["/figure/energy/executed"].poses), 33)
        self.assertAlmostEqual(msgs["/figure/energy/executed"].poses[16].pose.position.y, 3.05, places=6)

    def test_figure_bag_without_run_bags_draws_the_scenario_obstacles(self):
        out = os.path.join(self.tmp, "figure_nobag.bag")
        rc, _, err = run("figure_bag.py", "--scenario", self.scenario, "--runs", self.runs, "--out", out)
        self.assertEqual(rc, 0, err)
        self.assertIn("no recorded /map", err)
        msgs, _ = read_bag(out)
        self.assertNotIn("/figure/map", msgs)
        self.assertEqual([m.type for m in msgs["/figure/obstacles"].markers],
                         [Marker.CUBE, Marker.CUBE, Marker.SPHERE, Marker.LINE_STRIP])

    def test_rviz_export_shows_the_planned_strides_in_the_energy_colour(self):
        # Only planned strides (no executed paths): any cyan in the picture comes from them.
        runs = os.path.join(self.tmp, "runs_planned_only")
        os.makedirs(runs)
        write_json(os.path.join(runs, "gap_energy.json"), result("energy", 1.0, 1.0, detour(3.0), []))
        bag = os.path.join(self.tmp, "planned_only.bag")
        rc, view, err = run("figure_bag.py", "--scenario", self.scenario, "--runs", runs, "--out", bag,
                            "--top-down-for", "800x600")
        self.assertEqual(rc, 0, err)
        png = os.path.join(self.tmp, "planned_only.png")
        config = os.path.join(rospkg.RosPack().get_path("llama_description"), "rviz", "figure_topdown.rviz")
        p = subprocess.run(["rosrun", "llama_description", "rviz_export.py", "--config", config, "--bag", bag,
                            "--top-down", view.strip(), "--size", "800x600", "--out", png],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True, timeout=90)
        self.assertEqual(p.returncode, 0, p.stdout)
        img = mpimg.imread(png)[:, :, :3]
        self.assertEqual(img.shape[:2], (600 - 92, 800 - 32))
        self.assertGreater(float(img.std()), 0.01)  # not blank
        self.assertGreater(colour_pixels(png, CYAN), 100)  # 33 spheres of ~8 px
        self.assertEqual(colour_pixels(png, RED), 0)
        self.assertGreater(colour_pixels(png, (89, 89, 89), 12), 1000)  # the wall

    def test_free_port_lies_below_the_ephemeral_range_and_is_free(self):
        # (navigation_run.py and rviz_export.py start their masters on it: a port of the
        # ephemeral range can be handed to another socket bound to port 0 before the master binds it.)
        with open("/proc/sys/net/ipv4/ip_local_port_range") as fh:
            low = int(fh.read().split()[0])
        rng = random.Random(7)
        ports = {free_port(rng) for _ in range(20)}
        self.assertGreater(len(ports), 1)  # drawn at random, not the same one every time
        for port in ports:
            self.assertGreaterEqual(port, 1024)
            self.assertLess(port, low)
            with socket.socket() as s:
                s.bind(("127.0.0.1", port))


if __name__ == "__main__":
    rostest.rosrun(PKG, "results_scripts", ResultsScripts, sys.argv)
