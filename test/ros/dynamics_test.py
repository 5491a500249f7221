#!/usr/bin/python3
"""rostest for seadyn_node's inputs in the time domain, dynamics.test: the hanging
cable with a winch at its top (test/ros/decks/hanging_payout.sdn), stepped unthrottled.

Checks: a payout rate on ~payout_rate grows the paid-out length by rate x simulation time
within 1 % (and the element list grows live past the 10 m mitosis length); a current on
~current_vector trails the free end in its own direction (+X, then -Y), the trail angle
growing with the current's speed.
"""
import math
import sys
import unittest

import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped
from seadyn.msg import CableState
from std_msgs.msg import Float64
from std_srvs.srv import SetBool, Trigger

NODE = '/seadyn_node'


class DynamicsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('seadyn_dynamics_test')
        cls.payout = rospy.Publisher(NODE + '/payout_rate', Float64, queue_size=1, latch=True)
        cls.current = rospy.Publisher(NODE + '/current_vector', Vector3Stamped, queue_size=1, latch=True)
        rospy.wait_for_service(NODE + '/pause', 30.0)
        cls.pause = rospy.ServiceProxy(NODE + '/pause', SetBool)
        cls.reset = rospy.ServiceProxy(NODE + '/reset', Trigger)
        cls.latest = None
        cls.sub = rospy.Subscriber(NODE + '/state', CableState, cls.on_state, queue_size=1)

    @classmethod
    def on_state(cls, m):
        cls.latest = m

    def wait_sim(self, t, timeout=60.0):
        """Waits until the published sim_time reaches t; returns that state."""
        end = rospy.get_time() + timeout
        while rospy.get_time() < end and not rospy.is_shutdown():
            s = self.latest
            if s is not None and s.sim_time >= t:
                return s
            rospy.sleep(0.01)
        self.fail('sim_time %g not reached' % t)

    def start_from_rest(self):
        self.assertTrue(self.pause(True).success)
        self.assertTrue(self.reset().success)
        rospy.sleep(0.3)
        s = rospy.wait_for_message(NODE + '/state', CableState, timeout=10.0)
        self.assertLess(s.sim_time, 1e-9)
        return s

    def set_current(self, x, y):
        m = Vector3Stamped()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = 'world'
        m.vector.x, m.vector.y = x, y
        self.current.publish(m)

    def test_1_payout_rate_times_time(self):
        s0 = self.start_from_rest()
        self.assertEqual(len(s0.paid_out_lengths), 1)
        elements0 = len(s0.tensions)
        rate = 0.5
        self.payout.publish(Float64(rate))
        rospy.sleep(0.5)  # the rate is in before stepping starts
        self.assertTrue(self.pause(False).success)
        a = self.wait_sim(2.0)
        b = self.wait_sim(a.sim_time + 30.0)
        self.assertTrue(self.pause(True).success)
        self.assertAlmostEqual(a.payout_rates[0], rate, delta=1e-12)
        grown = b.paid_out_lengths[0] - a.paid_out_lengths[0]
        expected = rate * (b.sim_time - a.sim_time)
        rospy.loginfo('payout: %.6f m in %.4f s at %.3f m/s: %.6f m expected (%.3g %%)', grown,
                      b.sim_time - a.sim_time, rate, expected, 100 * (grown / expected - 1))
        self.assertLess(abs(grown / expected - 1.0), 0.01)
        # From start-up: the whole paid-out length.
        self.assertLess(abs(b.paid_out_lengths[0] / (rate * b.sim_time) - 1.0), 0.01)
        # Past the mitosis length (10 m + 10 m) the element list grew live.
        self.assertGreater(len(b.tensions), elements0)
        self.assertEqual(b.status, CableState.STATUS_OK, b.message)
        self.payout.publish(Float64(0.0))
        rospy.sleep(0.3)

    def trail(self, s):
        """Horizontal offset (x, y) of the free end (the last node) from the top (node 1)."""
        top, end = s.positions[0], s.positions[-1]
        return end.x - top.x, end.y - top.y, top.z - end.z

    def test_2_current_trails_the_cable_its_way(self):
        self.start_from_rest()
        self.set_current(0.5, 0.0)
        rospy.sleep(0.3)
        self.assertTrue(self.pause(False).success)
        s = self.wait_sim(60.0)
        x, y, h = self.trail(s)
        angle_x = math.degrees(math.atan2(x, h))
        rospy.loginfo('current +X 0.5 m/s: free end at x %.3f y %.3f m, trail angle %.2f deg', x, y, angle_x)
        self.assertGreater(angle_x, 1.0)
        self.assertLess(abs(y), 0.01 * abs(x))
        # Faster current: larger angle.
        self.set_current(1.0, 0.0)
        s = self.wait_sim(s.sim_time + 60.0)
        x2, y2, h2 = self.trail(s)
        angle_x2 = math.degrees(math.atan2(x2, h2))
        rospy.loginfo('current +X 1.0 m/s: trail angle %.2f deg', angle_x2)
        self.assertGreater(angle_x2, angle_x + 1.0)
        # Current towards -Y: the free end goes to -Y.
        self.set_current(0.0, -1.0)
        s = self.wait_sim(s.sim_time + 90.0)
        x3, y3, h3 = self.trail(s)
        rospy.loginfo('current -Y 1.0 m/s: free end at x %.3f y %.3f m', x3, y3)
        self.assertLess(y3, -0.5 * abs(x2))
        self.assertLess(abs(x3), 0.2 * abs(y3))
        self.assertEqual(s.status, CableState.STATUS_OK, s.message)
        self.assertTrue(self.pause(True).success)
        self.set_current(0.0, 0.0)


if __name__ == '__main__':
    rostest.rosrun('seadyn', 'dynamics_test', DynamicsTest, sys.argv)
