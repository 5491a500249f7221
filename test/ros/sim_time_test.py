#!/usr/bin/python3
"""rostest (sim_time.test): seadyn_node with use_sim_time, this test publishing /clock.

Checks: nothing is stepped before the first /clock; the published stamps follow the clock and
the simulation time advances by the clock's advance; a current (held after its timeout) trails
the cable; the clock going backwards resets the model to its start-up state (the first state
after it is at rest at its start); every publish period the clock passes gives one state, on the
grid k x period; replaying the same clock sequence with the same inputs gives the same states
bit for bit (positions, velocities, tensions and unstretched lengths compared with ==: the
message carries the doubles themselves, no formatting stands in the way).
"""
import sys
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Vector3Stamped
from rosgraph_msgs.msg import Clock
from seadyn.msg import CableState

NODE = '/seadyn_node'
STEP = 0.02  # s of simulation time per /clock message (the node's publish period)


class SimTimeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('seadyn_sim_time_test')
        cls.lock = threading.Lock()
        cls.states = []
        cls.clock = rospy.Publisher('/clock', Clock, queue_size=10)
        cls.current = rospy.Publisher(NODE + '/current_vector', Vector3Stamped, queue_size=1, latch=True)
        cls.sub = rospy.Subscriber(NODE + '/state', CableState, cls.on_state, queue_size=100)

    @classmethod
    def on_state(cls, m):
        with cls.lock:
            cls.states.append(m)

    def take(self):
        with self.lock:
            s = list(self.states)
            del self.states[:]
        return s

    def wait_connections(self):
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline and (self.clock.get_num_connections() == 0 or
                                               self.sub.get_num_connections() == 0):
            time.sleep(0.05)
        self.assertGreater(self.clock.get_num_connections(), 0)

    def drive(self, start, seconds):
        """Publishes /clock from `start` every STEP for `seconds` of simulation time, at about
        half real time, then waits for the node to catch up."""
        n = int(round(seconds / STEP))
        for k in range(n + 1):
            self.clock.publish(Clock(clock=rospy.Time.from_sec(start + k * STEP)))
            time.sleep(0.5 * STEP)
        time.sleep(0.5)
        return start + n * STEP

    def test_clock(self):
        self.wait_connections()
        time.sleep(1.0)
        self.assertEqual(self.take(), [], 'states published before the first /clock')
        m = Vector3Stamped()
        m.header.stamp = rospy.Time.from_sec(100.0)
        m.header.frame_id = 'world'
        m.vector.x = 1.0
        self.current.publish(m)
        time.sleep(0.5)
        # Run 1 from t = 100 s.
        end = self.drive(100.0, 10.0)
        run1 = self.take()
        last = run1[-1]
        stamp = last.header.stamp.to_sec()
        self.assertLessEqual(stamp, end + 1e-6)
        self.assertGreater(stamp, end - 3 * STEP)
        # The simulation time advanced by the clock's advance (from the first message).
        self.assertAlmostEqual(last.sim_time - run1[0].sim_time,
                               stamp - run1[0].header.stamp.to_sec(), delta=1e-6)
        self.assertGreater(last.sim_time, 10.0 - 3 * STEP)
        for a, b in zip(run1, run1[1:]):
            self.assertGreater(b.header.stamp.to_sec(), a.header.stamp.to_sec())
        x_end = last.positions[-1].x - last.positions[0].x
        self.assertGreater(x_end, 0.5, 'the current did not trail the cable')
        # Time goes backwards: the model resets to its start-up state.
        end2 = self.drive(50.0, 10.0)
        run2 = self.take()
        first = run2[0]
        self.assertLess(first.sim_time, 2 * STEP + 1e-9)
        self.assertLess(abs(first.positions[-1].x - first.positions[0].x), 0.05 * x_end)
        self.assertAlmostEqual(first.header.stamp.to_sec(), 50.0 + first.sim_time, delta=2 * STEP)
        self.assertLessEqual(run2[-1].header.stamp.to_sec(), end2 + 1e-6)
        # One state per publish period the clock passed, on the grid (and the start state).
        n = int(round(10.0 / STEP))
        for run, start in ((run1, 100.0), (run2, 50.0)):
            self.assertEqual(len(run), n + 1)
            for k, st in enumerate(run):
                self.assertAlmostEqual(st.sim_time, k * STEP, delta=1e-9)
                self.assertAlmostEqual(st.header.stamp.to_sec(), start + k * STEP, delta=2e-9)
        # Deterministic: the same clock sequence and inputs gave the same states, bit for bit.
        differences = 0
        first_bad = None
        worst = 0.0
        for a, b in zip(run1, run2):
            same = (a.sim_time == b.sim_time and a.status == b.status and
                    a.positions == b.positions and a.velocities == b.velocities and
                    list(a.tensions) == list(b.tensions) and
                    list(a.unstretched_lengths) == list(b.unstretched_lengths))
            if not same:
                differences += 1
                if first_bad is None:
                    first_bad = a.sim_time
                for p, q in zip(a.positions, b.positions):
                    worst = max(worst, abs(p.x - q.x), abs(p.y - q.y), abs(p.z - q.z))
        sys.__stderr__.write('sim time: %d states per run, %d differ (first at %s), largest position '
                             'difference %.3g m\n' % (len(run1), differences, first_bad, worst))
        self.assertEqual(differences, 0)


if __name__ == '__main__':
    rostest.rosrun('seadyn', 'sim_time_test', SimTimeTest, sys.argv)
