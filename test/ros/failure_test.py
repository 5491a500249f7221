#!/usr/bin/python3
"""rostest (failure.test): a failed live solve. seadyn_node under use_sim_time, this test
publishing /clock one publish period at a time and the Odometry of the vehicle that holds node 1
of test/ros/decks/hanging_fail.sdn (a DYN allowed two Newton iterations per step, the step
forced).

Checks: at rest every step converges (status OK); a 3 m jump of the attachment (passed by the
input gate: max_jump is 5 m) makes the step fail, and then
 - every CableState is finite and shows the last good state: the same solver time, positions,
   velocities and tensions, bit for bit, as the last state that converged, status FAILED, with
   the manual's message (section 10.3) DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME t WITH A TIME
   INCREMENT OF dt LAST TWO NORMS n1 n2;
 - the stamps keep following the clock (one state per period, the held state re-stamped);
 - /diagnostics says ERROR "solver failed: <that message>; the last good state (t = ... s) is
   kept", with the failures counted;
and when the vehicle comes back the node steps again from the held state (status OK, the
solver time advancing).
"""
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from seadyn.msg import CableState

NODE = '/seadyn_node'
STEP = 0.02  # s of simulation time per /clock message (the node's publish period)
START = 10.0  # s: the first /clock
MESSAGE = 'DYNAMIC SOLUTION DOES NOT CONVERGE AT TIME '


def finite(s):
    return all(math.isfinite(v) for p in list(s.positions) + list(s.velocities)
               for v in (p.x, p.y, p.z)) and all(math.isfinite(t) for t in s.tensions)


class FailureTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('seadyn_failure_test')
        cls.lock = threading.Lock()
        cls.states = []
        cls.solver_diags = []
        cls.clock = rospy.Publisher('/clock', Clock, queue_size=10)
        cls.odom = rospy.Publisher('/test/odom', Odometry, queue_size=10)
        cls.sub = rospy.Subscriber(NODE + '/state', CableState, cls.on_state, queue_size=1000)
        cls.diag_sub = rospy.Subscriber('/diagnostics', DiagnosticArray, cls.on_diag, queue_size=100)
        cls.t = START

    @classmethod
    def on_state(cls, m):
        with cls.lock:
            cls.states.append(m)

    @classmethod
    def on_diag(cls, m):
        with cls.lock:
            for s in m.status:
                if s.name.endswith('solver'):
                    cls.solver_diags.append(s)

    def take(self):
        with self.lock:
            s = list(self.states)
            del self.states[:]
        return s

    def wait_connections(self):
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and (self.clock.get_num_connections() == 0 or
                                               self.odom.get_num_connections() == 0 or
                                               self.sub.get_num_connections() == 0):
            time.sleep(0.05)
        self.assertGreater(self.clock.get_num_connections(), 0)
        self.assertGreater(self.odom.get_num_connections(), 0)

    def send_odom(self, x):
        m = Odometry()
        m.header.stamp = rospy.Time.from_sec(self.t)
        m.header.frame_id = 'world'
        m.child_frame_id = 'vehicle'
        m.pose.pose.position.x = x
        m.pose.pose.orientation.w = 1.0
        self.odom.publish(m)

    def steps(self, n, x):
        """n publish periods: the vehicle at x (m), then the clock one period on; waits for the
        node to publish each period's state (it is fast on this 10-element cable)."""
        out = []
        for _ in range(n):
            self.send_odom(x)
            time.sleep(0.01)
            self.t = round(self.t + STEP, 9)
            self.clock.publish(Clock(clock=rospy.Time.from_sec(self.t)))
            deadline = time.monotonic() + 5.0
            while time.monotonic() < deadline:
                with self.lock:
                    if self.states and abs(self.states[-1].header.stamp.to_sec() - self.t) < 1e-6:
                        break
                time.sleep(0.002)
            out += self.take()
        return out

    def test_failed_solve_keeps_the_last_good_state(self):
        self.wait_connections()
        time.sleep(0.5)
        self.clock.publish(Clock(clock=rospy.Time.from_sec(self.t)))
        time.sleep(0.5)
        self.take()
        # At rest, the vehicle holding node 1 where it is: every step converges.
        good = self.steps(25, 0.0)
        self.assertEqual(len(good), 25)
        for s in good:
            self.assertEqual(s.status, CableState.STATUS_OK, s.message)
            self.assertTrue(finite(s))
        last_good = good[-1]
        # A 3 m jump within one period: the step fails; the last good state is kept.
        failed = self.steps(75, 3.0)
        self.assertEqual(len(failed), 75)
        previous = last_good.header.stamp.to_sec()
        for s in failed:
            self.assertEqual(s.status, CableState.STATUS_FAILED)
            self.assertTrue(s.message.startswith(MESSAGE), s.message)
            self.assertIn(' WITH A TIME INCREMENT OF ', s.message)
            self.assertIn(' LAST TWO NORMS ', s.message)
            self.assertTrue(finite(s))
            self.assertEqual(s.sim_time, last_good.sim_time)
            self.assertEqual(s.positions, last_good.positions)
            self.assertEqual(s.velocities, last_good.velocities)
            self.assertEqual(list(s.tensions), list(last_good.tensions))
            stamp = s.header.stamp.to_sec()
            self.assertAlmostEqual(stamp, previous + STEP, delta=1e-6)
            previous = stamp
        sys.__stderr__.write('failure: held at sim time %.3f s; message: %s\n' % (
            last_good.sim_time, failed[-1].message))
        # Diagnostics (published once per second of simulation time) say ERROR and why.
        deadline = time.monotonic() + 5.0
        errors = []
        while time.monotonic() < deadline and not errors:
            with self.lock:
                errors = [d for d in self.solver_diags if d.level == DiagnosticStatus.ERROR]
            time.sleep(0.05)
        self.assertTrue(errors, 'no ERROR on /diagnostics')
        d = errors[-1]
        self.assertTrue(d.message.startswith('solver failed: ' + MESSAGE), d.message)
        self.assertIn('; the last good state (t = %g s) is kept' % last_good.sim_time, d.message)
        values = {kv.key: kv.value for kv in d.values}
        self.assertGreater(int(values['failures']), 0)
        self.assertAlmostEqual(float(values['simulation time (s)']), last_good.sim_time, delta=1e-4)
        sys.__stderr__.write('failure: diagnostics: %s\n' % d.message)
        # The vehicle comes back: stepping resumes from the held state.
        back = self.steps(25, 0.0)
        self.assertEqual(len(back), 25)
        self.assertEqual(back[-1].status, CableState.STATUS_OK, back[-1].message)
        self.assertGreater(back[-1].sim_time, last_good.sim_time + 10 * STEP)
        for s in back:
            self.assertTrue(finite(s))


if __name__ == '__main__':
    rostest.rosrun('seadyn', 'failure_test', FailureTest, sys.argv)
