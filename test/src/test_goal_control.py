#!/usr/bin/env python3
"""Goal control through the move_base action of the launched stack (navigate.launch under rostest):

- `test_goal_control.py cancel`: cancelling a goal stops the robot within two strides: at most two
  strides begin after the cancel, then the robot stands (no more strides, the trunk stays put);
- `test_goal_control.py kill_sim`: killing the simulator node makes the tracker abort the goal with
  a reason.
The goal is the scenario's (private parameter ~scenario, a name or file).
"""
import math
import subprocess
import sys
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from llama_msgs.msg import StrideReport
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry

from llama_system_tests import nav_results as nr

PKG = "llama_system_tests"


def wall_wait(predicate, timeout):
    """Waits up to timeout wall seconds (sim time may run at any rate or stop) for predicate()."""
    deadline = time.time() + timeout
    while time.time() < deadline and not rospy.is_shutdown():
        if predicate():
            return True
        time.sleep(0.01)
    return predicate()


class GoalControl(object):
    """Fixture: the move_base client, the strides and odometry seen, the scenario's goal."""
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_goal_control")
        cls.lock = threading.Lock()
        cls.strides = []   # (end stamp [s], end pose x, y)
        cls.odom = []      # (stamp [s], x, y)
        rospy.Subscriber("/llama/stride", StrideReport, cls.on_stride, queue_size=100)
        rospy.Subscriber("/odom", Odometry, cls.on_odom, queue_size=100)
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        # wait_for_server's timeout is in sim time, which may not run yet: wait in a thread instead.
        waiter = threading.Thread(target=cls.client.wait_for_server, daemon=True)
        waiter.start()
        waiter.join(60.0)
        if waiter.is_alive():
            raise RuntimeError("no move_base action server within 60 s")

    @classmethod
    def on_stride(cls, msg):
        if not msg.startup:
            with cls.lock:
                cls.strides.append((msg.header.stamp.to_sec(), msg.end_pose.x, msg.end_pose.y,
                                    msg.header.stamp.to_sec() - msg.duration))

    @classmethod
    def on_odom(cls, msg):
        with cls.lock:
            cls.odom.append((msg.header.stamp.to_sec(), msg.pose.pose.position.x, msg.pose.pose.position.y))

    def strides_after(self, t):
        with self.lock:
            return [s for s in self.strides if s[0] > t]

    def send_scenario_goal(self):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        target = nr.load_scenario(nr.scenario_file(rospy.get_param("~scenario", "gap")))["goal"]
        goal.target_pose.pose.position.x = target["x"]
        goal.target_pose.pose.position.y = target["y"]
        goal.target_pose.pose.orientation.w = 1.0
        t0 = rospy.Time.now().to_sec()
        self.client.send_goal(goal)
        # The robot trots: a few strides end after the goal.
        self.assertTrue(wall_wait(lambda: len(self.strides_after(t0)) >= 4, 60.0),
                        "fewer than 4 strides within 60 s of the goal")
        return t0


class CancelGoal(GoalControl, unittest.TestCase):
    def test_cancel_stops_the_robot_within_two_strides(self):
        self.send_scenario_goal()
        t_cancel = rospy.Time.now().to_sec()
        self.client.cancel_goal()
        self.assertTrue(wall_wait(lambda: self.client.get_state() == GoalStatus.PREEMPTED, 20.0),
                        "goal state %d, not PREEMPTED" % self.client.get_state())
        # Three seconds of sim time later (>= 7 strides of the slowest trot) the robot stands.
        self.assertTrue(wall_wait(lambda: rospy.Time.now().to_sec() > t_cancel + 3.0, 60.0))
        # Within two strides: at most two strides begin after the cancel (the stop's slow stride,
        # and one the tracker may have commanded at a stride boundary before the cancel reached
        # it); the stride running at the cancel finishes.
        after = self.strides_after(t_cancel)
        began = [s for s in after if s[3] > t_cancel]
        self.assertLessEqual(len(began), 2, "%d strides began after the cancel at %.3f s (ends: %s)"
                             % (len(began), t_cancel, ", ".join("%.3f" % s[0] for s in after)))
        with self.lock:
            last = [o for o in self.odom if o[0] > t_cancel + 2.0]
        self.assertGreater(len(last), 10)
        moved = max(math.hypot(o[1] - last[0][1], o[2] - last[0][2]) for o in last)
        self.assertLess(moved, 0.05, "the trunk moved %.3f m in the last second" % moved)


class KillSim(GoalControl, unittest.TestCase):
    def test_killing_the_sim_aborts_the_goal_with_a_reason(self):
        self.send_scenario_goal()
        subprocess.check_call(["rosnode", "kill", "/llama_sim"], stdout=subprocess.DEVNULL)
        self.assertTrue(wall_wait(lambda: self.client.get_state() == GoalStatus.ABORTED, 20.0),
                        "goal state %d, not ABORTED" % self.client.get_state())
        reason = self.client.get_goal_status_text()
        self.assertTrue(reason.strip(), "aborted without a reason")
        sys.stderr.write("aborted: %s\n" % reason)


CASES = {"cancel": CancelGoal, "kill_sim": KillSim}

if __name__ == "__main__":
    case = next((a for a in sys.argv[1:] if a in CASES), None)
    if case is None:
        sys.exit("usage: test_goal_control.py %s" % "|".join(CASES))
    rostest.rosrun(PKG, "goal_" + case, CASES[case], sys.argv)
