#!/usr/bin/env python3
"""Prints what is up in a running LLAMA ROS graph: nodes, topics, foot frames in tf."""
import sys

import rospy
import rosnode
import tf2_ros

FEET = ["fl_foot", "fr_foot", "rl_foot", "rr_foot"]


def main():
    rospy.init_node("llama_status", anonymous=True)
    buf = tf2_ros.Buffer()
    tf2_ros.TransformListener(buf)
    deadline = rospy.Time.now().to_sec() + 10.0
    found = {}
    while not rospy.is_shutdown() and len(found) < len(FEET) and rospy.Time.now().to_sec() < deadline:
        for foot in FEET:
            if foot not in found and buf.can_transform("base_link", foot, rospy.Time(0)):
                found[foot] = buf.lookup_transform("base_link", foot, rospy.Time(0)).transform.translation
        rospy.sleep(0.1)
    print("nodes:  " + " ".join(sorted(rosnode.get_node_names())))
    topics = sorted(t for t, _ in rospy.get_published_topics())
    print("topics: " + " ".join(topics))
    for foot in FEET:
        if foot in found:
            t = found[foot]
            print("tf base_link -> %-8s x=%+.3f y=%+.3f z=%+.3f m" % (foot, t.x, t.y, t.z))
        else:
            print("tf base_link -> %-8s MISSING" % foot)
    return 0 if len(found) == len(FEET) else 1


if __name__ == "__main__":
    sys.exit(main())
