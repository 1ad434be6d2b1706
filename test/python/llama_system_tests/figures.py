"""The "figure bag" of a scenario for llama_description/rviz/figure_topdown.rviz, built from the
scenario's runs: one latched message per topic
  /figure/map                  nav_msgs/OccupancyGrid   the recorded /map
  /figure/obstacles            MarkerArray              the recorded /llama/obstacles, else the scenario's,
                                                        and the start and the goal region
  /figure/planned              MarkerArray              planned strides as spheres, one colour per cost
  /figure/energy/executed      nav_msgs/Path            executed path of the energy plan
  /figure/distance/executed    nav_msgs/Path            executed path of the distance plan
"""
import math
import sys

from llama_system_tests import nav_results as nr

FIGURE_STAMP_S = 1.0  # bag time of the figure messages (rosbag refuses 0)
PLANNED_Z = 1.15      # [m] planned strides: above the 1 m obstacles and the paths (offset 1.1 m)


def latched_header(topic, msg):
    """A connection header that makes `rosbag play` publish the topic latched."""
    return {"topic": topic, "type": msg._type, "md5sum": msg._md5sum, "message_definition": msg._full_text,
            "latching": "1"}


def read_first(bag_file, topic):
    """The first message on topic in bag_file, or None."""
    import rosbag
    with rosbag.Bag(bag_file) as bag:
        for _, msg, _ in bag.read_messages(topics=[topic]):
            return msg
    return None


def obstacle_markers(scenario, frame_id="map"):
    """The scenario's obstacles as a MarkerArray (boxes and cylinders, grey)."""
    from visualization_msgs.msg import Marker, MarkerArray
    out = MarkerArray()
    for i, o in enumerate(scenario["obstacles"]):
        m = Marker()
        m.header.frame_id = frame_id
        m.ns = "obstacles"
        m.id = i
        m.action = Marker.ADD
        height = float(o.get("height", 1.0))
        m.pose.position.x, m.pose.position.y, m.pose.position.z = o["x"], o["y"], 0.5 * height
        yaw = float(o.get("yaw", 0.0))
        m.pose.orientation.z, m.pose.orientation.w = math.sin(0.5 * yaw), math.cos(0.5 * yaw)
        if o["type"] == "cylinder":
            m.type = Marker.CYLINDER
            m.scale.x = m.scale.y = 2.0 * o["radius"]
        else:
            m.type = Marker.CUBE
            m.scale.x, m.scale.y = o["size_x"], o["size_y"]
        m.scale.z = height
        m.color.r = m.color.g = m.color.b = 0.35
        m.color.a = 1.0
        out.markers.append(m)
    return out


def start_goal_markers(scenario, frame_id="map"):
    """The start (a black sphere) and the goal region (a black circle of the goal tolerance)."""
    from geometry_msgs.msg import Point
    from visualization_msgs.msg import Marker
    start, goal = scenario["start"], scenario["goal"]
    s = Marker(ns="start", id=0, type=Marker.SPHERE, action=Marker.ADD)
    s.pose.position = Point(x=start["x"], y=start["y"], z=PLANNED_Z + 0.05)
    s.scale.x = s.scale.y = s.scale.z = 0.35
    g = Marker(ns="goal", id=0, type=Marker.LINE_STRIP, action=Marker.ADD)
    g.pose.position.z = PLANNED_Z
    g.scale.x = 0.05
    r = float(goal.get("tolerance", 0.5))
    g.points = [Point(x=goal["x"] + r * math.cos(2 * math.pi * i / 48), y=goal["y"] + r * math.sin(2 * math.pi * i / 48))
                for i in range(49)]
    for m in (s, g):
        m.header.frame_id = frame_id
        m.pose.orientation.w = 1.0
        m.color.a = 1.0  # black
    return [s, g]


def planned_markers(planned_by_cost, frame_id="map", diameter=0.16):
    """Planned strides as one SPHERE_LIST per cost, in the cost's colour."""
    from geometry_msgs.msg import Point
    from visualization_msgs.msg import Marker, MarkerArray
    out = MarkerArray()
    for i, cost in enumerate(nr.COSTS):
        points = planned_by_cost.get(cost)
        if not points:
            continue
        m = Marker()
        m.header.frame_id = frame_id
        m.ns = "planned/" + cost
        m.id = i
        m.type = Marker.SPHERE_LIST
        m.action = Marker.ADD
        m.pose.orientation.w = 1.0
        m.scale.x = m.scale.y = m.scale.z = diameter
        m.color.r, m.color.g, m.color.b = nr.COLOURS[cost]
        m.color.a = 1.0
        m.points = [Point(x=p[0], y=p[1], z=PLANNED_Z) for p in points]
        out.markers.append(m)
    return out


def path_msg(points, frame_id="map"):
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Path
    path = Path()
    path.header.frame_id = frame_id
    for p in points:
        pose = PoseStamped()
        pose.header.frame_id = frame_id
        pose.pose.position.x, pose.pose.position.y = p[0], p[1]
        pose.pose.orientation.w = 1.0
        path.poses.append(pose)
    return path


def top_down_view(extent, size):
    """'X,Y,SCALE' for rviz_export.py --top-down: the centre of extent and the largest scale
    [px/m] at which it fits the render area of a window of size (W, H) (rviz_export.py crops
    32 x 92 px of rviz's frame off)."""
    x0, x1, y0, y1 = extent
    width, height = size[0] - 32, size[1] - 92
    scale = min(width / (x1 - x0), height / (y1 - y0))
    return "%.3f,%.3f,%.2f" % (0.5 * (x0 + x1), 0.5 * (y0 + y1), scale)


def build(scenario, runs, run_bags, out):
    """Writes the figure bag; returns the list of topics written.

    runs: {(scenario name, cost): {"result": dict or None, ...}} (nav_results.load_runs);
    run_bags: recorded bags of the scenario's runs (the first one that has /map and
    /llama/obstacles is used).
    """
    import genpy
    import rosbag
    name = scenario["name"]
    grid, obstacles = None, None
    for bag_file in run_bags:
        if grid is None:
            grid = read_first(bag_file, "/map")
        if obstacles is None:
            obstacles = read_first(bag_file, "/llama/obstacles")
    if obstacles is None or not obstacles.markers:
        obstacles = obstacle_markers(scenario)
    obstacles.markers += start_goal_markers(scenario)
    stamp = genpy.Time.from_sec(FIGURE_STAMP_S)
    written = []
    with rosbag.Bag(out, "w") as bag:
        def write(topic, msg):
            bag.write(topic, msg, stamp, connection_header=latched_header(topic, msg))
            written.append(topic)
        if grid is not None:
            write("/figure/map", grid)
        else:
            sys.stderr.write("figure_bag: warning: no recorded /map in %s; the figure has no map layer\n"
                             % (", ".join(run_bags) or "the runs (no bags)"))
        write("/figure/obstacles", obstacles)
        planned = {}
        for cost in nr.COSTS:
            r = runs.get((name, cost), {}).get("result")
            if r is None:
                continue
            planned[cost] = r["planned"]
            write("/figure/%s/executed" % cost, path_msg(r["executed"]))
        write("/figure/planned", planned_markers(planned))
    return written
