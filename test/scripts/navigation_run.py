#!/usr/bin/env python3
"""Run one navigation through the launched stack and keep its result.

    navigation_run.py --scenario gap --cost energy --out-dir results/runs [--timeout 150]
                      [--record | --no-record] [ARG:=VALUE ...]

Starts `roslaunch llama_experiments navigate.launch scenario:=S cost:=C rviz:=false auto_goal:=true
record:=true bag:=OUT/S_C.bag result_file:=OUT/S_C.json` on a private ROS master (a free port),
prints a progress line every few seconds, and waits until the tracker ends the goal (the launch
then ends) or the timeout. Extra ARG:=VALUE pairs go to the launch (e.g. real_time_factor:=0).
The launch output goes to OUT/S_C.log. On success the result JSON is OUT/S_C.json; otherwise
OUT/S_C.failed holds one line naming the run and why, which is also printed, and the exit code
is 1. Outputs of an earlier run of the same name are removed first.
"""
import argparse
import os
import re
import signal
import subprocess
import sys
import time

from llama_description.ros_ports import free_port
from llama_system_tests import nav_results as nr

# ROS log lines of the launch output worth showing as progress: "[ INFO] [wall, sim]: node: text".
PROGRESS_LINE = re.compile(r"\]: ((?:sbmpc_tracker|sbmpo_planner|llama_sim)\w*: .*)$")
ANSI = re.compile(r"\x1b\[[0-9;]*[A-Za-z]|\x1b\][^\x07]*\x07")


def last_progress_line(log_file):
    """The last line of the launch log that the tracker, the planner or the sim logged, or ''."""
    try:
        with open(log_file, "rb") as fh:
            fh.seek(0, os.SEEK_END)
            fh.seek(max(0, fh.tell() - 16384))
            lines = fh.read().decode("utf-8", "replace").splitlines()
    except OSError:
        return ""
    for line in reversed(lines):
        m = PROGRESS_LINE.search(ANSI.sub("", line))
        if m:
            return m.group(1).strip()[:120]
    return ""


def tail(log_file, n=6):
    try:
        with open(log_file, "rb") as fh:
            lines = ANSI.sub("", fh.read().decode("utf-8", "replace")).splitlines()
    except OSError:
        return ""
    return " | ".join(l.strip() for l in lines[-n:] if l.strip())


def stop(process, grace=15.0):
    """SIGINT the launch's process group (roslaunch stops its nodes), then SIGKILL if needed."""
    if process.poll() is not None:
        return
    for sig, wait in ((signal.SIGINT, grace), (signal.SIGTERM, 5.0), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(timeout=wait)
            return
        except subprocess.TimeoutExpired:
            continue


def summary(result, wall):
    p = result["predicted"]
    return ("%s, %s, %.2f m (plan %.2f m), %.2f kJ (plan %.2f kJ), %d collision(s), %s, %d strides, "
            "planning %.1f ms, %.0f s wall"
            % (result["outcome"], "reached goal" if result["reached_goal"] else "goal NOT reached",
               result["distance_m"], p["distance_m"], result["energy_J"] / 1000.0, p["energy_J"] / 1000.0,
               int(result["collisions"]), "fell" if result["fell"] else "no fall", int(result["strides"]),
               result["planning_time_ms"], wall))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--scenario", required=True, help="scenario name (gap, scattered) or file")
    ap.add_argument("--cost", required=True, choices=nr.COSTS)
    ap.add_argument("--out-dir", required=True, help="directory for the result, bag and log")
    ap.add_argument("--name", help="run name in file names (default: <scenario>_<cost>)")
    ap.add_argument("--timeout", type=float, default=150.0, help="wall-clock limit [s]")
    ap.add_argument("--progress", type=float, default=5.0, help="seconds between progress lines")
    ap.add_argument("--no-record", dest="record", action="store_false", help="do not record a bag")
    ap.add_argument("launch_args", nargs="*", metavar="ARG:=VALUE", help="more navigate.launch arguments")
    args = ap.parse_args()
    for a in args.launch_args:
        if ":=" not in a:
            ap.error("launch argument '%s' is not ARG:=VALUE" % a)
    try:
        scenario_file = nr.scenario_file(args.scenario)
    except nr.ResultError as e:
        sys.stderr.write("navigation_run: error: %s\n" % e)
        return 2
    scenario_name = nr.load_scenario(scenario_file)["name"] if os.path.isfile(args.scenario) else args.scenario
    name = args.name or nr.run_name(scenario_name, args.cost)
    label = "%s/%s" % (scenario_name, args.cost)
    out_dir = os.path.abspath(args.out_dir)
    os.makedirs(out_dir, exist_ok=True)
    files = {k: os.path.join(out_dir, name + ext) for k, ext in
             (("json", ".json"), ("bag", ".bag"), ("log", ".log"), ("failed", ".failed"))}
    for f in list(files.values()) + [files["bag"] + ".active"]:
        if os.path.exists(f):
            os.remove(f)

    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port, ROS_HOSTNAME="127.0.0.1")
    cmd = ["roslaunch", "-p", str(port), "llama_experiments", "navigate.launch", "scenario:=" + scenario_file,
           "cost:=" + args.cost, "rviz:=false", "auto_goal:=true", "result_file:=" + files["json"],
           "record:=" + ("true" if args.record else "false")]
    if args.record:
        cmd.append("bag:=" + files["bag"])
    cmd += args.launch_args
    print("navigation_run: %s: starting (%s)" % (label, " ".join(cmd[3:])), flush=True)

    def fail(why):
        line = "run %s: %s (log: %s)" % (label, why, files["log"])
        with open(files["failed"], "w") as fh:
            fh.write(line + "\n")
        print("navigation_run: FAILED: " + line, flush=True)
        return 1

    start = time.time()
    with open(files["log"], "w") as log:
        process = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                   start_new_session=True)
    timed_out = False
    try:
        next_progress = start + args.progress
        while process.poll() is None:
            now = time.time()
            if now - start > args.timeout:
                timed_out = True
                break
            if now >= next_progress:
                what = last_progress_line(files["log"]) or "running"
                print("navigation_run: %s: %3.0f s: %s" % (label, now - start, what), flush=True)
                next_progress = now + args.progress
            time.sleep(0.2)
    finally:
        # Also on Ctrl-C: stop roslaunch, which closes the bag.
        stop(process)
    wall = time.time() - start
    if timed_out:
        return fail("timed out after %.0f s (no result); last output: %s" % (args.timeout, tail(files["log"])))
    if not os.path.exists(files["json"]):
        return fail("the launch ended (exit code %s) after %.0f s without writing a result; last output: %s"
                    % (process.returncode, wall, tail(files["log"])))
    try:
        result = nr.load_result(files["json"])
    except nr.ResultError as e:
        return fail(str(e))
    if args.record and not os.path.exists(files["bag"]):
        return fail("no bag %s recorded" % files["bag"])
    if not nr.succeeded(result):
        return fail(nr.failure_text(result))
    print("navigation_run: %s: %s" % (label, summary(result, wall)), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
