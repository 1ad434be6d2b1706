#!/usr/bin/env python3
"""Render an rviz config headlessly to a PNG.

Starts a private Xvfb display (and a private ROS master unless --use-master),
optionally plays a bag into it, runs rviz with the given config, waits for the
scene to settle, grabs the rviz window and writes a PNG.

    rviz_export.py --config navigation.rviz --bag figure.bag --out fig.png

Needs xvfb, x11-apps (xwd) and imagemagick (convert) from Debian. Every child
process is stopped before the script returns, also on errors.
"""
import argparse
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

from llama_description.ros_ports import free_port


def fail(message):
    sys.stderr.write("rviz_export: error: %s\n" % message)
    sys.exit(2)


def free_display():
    for n in range(90, 190):
        if not os.path.exists("/tmp/.X%d-lock" % n) and not os.path.exists("/tmp/.X11-unix/X%d" % n):
            return n
    fail("no free X display number in :90-:189")


def wait_for(predicate, timeout, what):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.1)
    fail("timed out waiting for %s" % what)


def top_down_config(config, spec, width, height, tmp):
    """A copy of the config whose current view is a top-down ortho view."""
    import yaml
    try:
        x, y, scale = (float(v) for v in spec.split(","))
    except ValueError:
        fail("--top-down must be X,Y,SCALE, got '%s'" % spec)
    with open(config) as fh:
        doc = yaml.safe_load(fh)
    doc.setdefault("Visualization Manager", {})["Views"] = {
        "Current": {"Class": "rviz/TopDownOrtho", "Name": "Current View", "Near Clip Distance": 0.01,
                    "Scale": scale, "Target Frame": "<Fixed Frame>", "Value": "TopDownOrtho (rviz)",
                    "X": x, "Y": y, "Angle": 0, "Invert Z Axis": False},
        "Saved": None}
    doc["Window Geometry"] = {"Height": height, "Width": width, "Hide Left Dock": True,
                              "Hide Right Dock": True, "X": 0, "Y": 0,
                              "Displays": {"collapsed": True}}
    doc["Panels"] = []
    out = os.path.join(tmp, "view.rviz")
    with open(out, "w") as fh:
        yaml.safe_dump(doc, fh, default_flow_style=False)
    return out


def stop(p):
    """SIGINT to the child's process group, SIGKILL after 10 s."""
    if p.poll() is not None:
        return
    try:
        os.killpg(p.pid, signal.SIGINT)
        p.wait(timeout=10)
    except ProcessLookupError:
        pass
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, signal.SIGKILL)
        p.wait()


def capture(env, tmp, crop, timeout):
    """Screenshots (xwd -> RGB PNG) once a second until one is not blank (some contrast) and
    equals the one before, or until timeout; returns the PNG's path, or None when the render stays
    blank. One that keeps changing is taken as it is at the timeout."""
    xwd = os.path.join(tmp, "screen.xwd")
    deadline = time.time() + timeout
    previous = None
    n = 0
    while True:
        n += 1
        shot = os.path.join(tmp, "shot%d.png" % (n % 2))
        subprocess.check_call(["xwd", "-root", "-silent", "-out", xwd], env=env)
        subprocess.check_call(["convert", xwd] + crop + ["PNG24:" + shot])  # always RGB
        # Contrast and the pixel signature (a hash of the pixels, not of the file with its dates).
        contrast, data = subprocess.check_output(
            ["convert", shot, "-format", "%[fx:standard_deviation] %#", "info:"], universal_newlines=True).split()
        contrast = float(contrast)
        if contrast > 0.005 and data == previous:
            return shot
        if time.time() > deadline:
            if contrast <= 0.005:
                return None
            sys.stderr.write("rviz_export: the render still changed after %.0f s; writing the last one\n" % timeout)
            return shot
        previous = data
        time.sleep(1.0)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("--config", required=True, help="rviz config (.rviz)")
    ap.add_argument("--out", required=True, help="PNG to write")
    ap.add_argument("--bag", action="append", default=[], help="bag(s) to play (latched topics work best)")
    ap.add_argument("--size", default="1200x900", help="window size WxH [px]")
    ap.add_argument("--settle", type=float, default=6.0, help="seconds to wait after rviz starts")
    ap.add_argument("--timeout", type=float, default=60.0,
                    help="after --settle, seconds to wait for a render that is not blank and has "
                         "stopped changing (a loaded machine renders late)")
    ap.add_argument("--use-master", action="store_true", help="use the running ROS master (live topics)")
    ap.add_argument("--robot-description", help="URDF to load as robot_description")
    ap.add_argument("--top-down", metavar="X,Y,SCALE",
                    help="replace the config's view by a top-down orthographic view centred on "
                         "(X, Y) [m] at SCALE [px/m]")
    args = ap.parse_args()

    for tool in ("Xvfb", "xwd", "convert", "rviz"):
        if shutil.which(tool) is None:
            fail("'%s' not found on PATH (scripts/install_deps.sh installs it)" % tool)
    if not os.path.isfile(args.config):
        fail("rviz config '%s' does not exist" % args.config)
    for bag in args.bag:
        if not os.path.isfile(bag):
            fail("bag '%s' does not exist" % bag)
    try:
        width, height = (int(v) for v in args.size.lower().split("x"))
    except ValueError:
        fail("--size must be WxH, got '%s'" % args.size)

    env = dict(os.environ)
    display = free_display()
    env["DISPLAY"] = ":%d" % display
    env["LIBGL_ALWAYS_SOFTWARE"] = "1"
    children = []
    tmp = tempfile.mkdtemp(prefix="rviz_export_")

    def start(cmd, **kw):
        p = subprocess.Popen(cmd, env=env, stdout=kw.pop("stdout", subprocess.DEVNULL),
                             stderr=subprocess.STDOUT, start_new_session=True, **kw)
        children.append(p)
        return p

    try:
        start(["Xvfb", ":%d" % display, "-screen", "0", "%dx%dx24" % (width, height), "-nolisten", "tcp"])
        wait_for(lambda: os.path.exists("/tmp/.X11-unix/X%d" % display), 10, "Xvfb")
        if not args.use_master:
            port = free_port()
            env["ROS_MASTER_URI"] = "http://127.0.0.1:%d" % port
            env["ROS_HOSTNAME"] = "127.0.0.1"
            start(["roscore", "-p", str(port)])
            wait_for(lambda: subprocess.call(["rosparam", "list"], env=env, stdout=subprocess.DEVNULL,
                                             stderr=subprocess.DEVNULL) == 0, 20, "the ROS master")
        if args.robot_description:
            with open(args.robot_description) as fh:
                subprocess.check_call(["rosparam", "set", "robot_description", fh.read()], env=env)
        config = os.path.abspath(args.config)
        if args.top_down:
            config = top_down_config(config, args.top_down, width, height, tmp)
        crop = []
        if args.top_down:
            # Cut rviz's menu, tool bar, dock handles and status bar off the render view.
            crop = ["-crop", "%dx%d+16+62" % (width - 32, height - 92), "+repage"]
        # Under Xvfb rviz now and then starts without ever drawing: then it is started once more.
        attempts = 2
        for attempt in range(1, attempts + 1):
            rviz_log = os.path.join(tmp, "rviz%d.log" % attempt)
            with open(rviz_log, "w") as log:
                started = [start(["rviz", "-d", config], stdout=log)]
            time.sleep(3.0)  # rviz usually subscribes before the bag's latched messages arrive
            # --keep-alive: the player (and with it the latched topics) stays until the capture is
            # done, so an rviz that starts slowly (a loaded machine) still receives every message;
            # without it the player could exit before rviz subscribed and the render stayed blank.
            started += [start(["rosbag", "play", "-q", "--keep-alive", bag]) for bag in args.bag]
            time.sleep(args.settle)
            shot = capture(env, tmp, crop, args.timeout / attempts)
            if shot is not None:
                break
            for p in started:
                stop(p)
            if attempt < attempts:
                sys.stderr.write("rviz_export: rviz drew nothing in %.0f s; starting it again\n" % (args.timeout / attempts))
        else:
            with open(rviz_log) as fh:
                last = " | ".join(l.strip() for l in fh.read().splitlines()[-3:])
            fail("rviz rendered nothing (a uniform image) in %d attempts of %.0f s; rviz said: %s"
                 % (attempts, args.timeout / attempts, last or "nothing"))
        shutil.copyfile(shot, args.out)
    finally:
        for p in reversed(children):
            stop(p)
        shutil.rmtree(tmp, ignore_errors=True)
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
