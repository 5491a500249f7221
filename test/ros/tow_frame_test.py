#!/usr/bin/python3
"""rostest for the default tow point driven by a tf frame (see tow_frame.test).

Starts `rosrun seadyn seadyn_node _tow_point/frame:=vehicle` on the built-in default deck,
broadcasts world -> vehicle at 50 Hz from the tow point's held position (its tf frame
seadyn/attachment_N), moving at 0.5 m/s along x for 4 s and then standing still for 1 s, and
checks: the tow point travels the frame's 2 m and ends within 1 cm of the frame's position (its
last sample, extrapolated to each step's time, has the frame's differenced velocity, 0 once it
stands); ~tow_wrench is stamped in `world` while the tow point is held and in `vehicle` from the
frame's first sample on; the node's log says the tow point is held until tf has the frame.
"""
import math
import os
import signal
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from geometry_msgs.msg import TransformStamped, WrenchStamped
from seadyn.msg import CableState

STARTUP_S = 60.0  # the start-up statics of the default deck, generously (a loaded machine)
DRIVE_S = 4.0     # the frame moves for this long
SPEED = 0.5       # m/s along world x
PERIOD = 0.02     # s between transforms
HOLD_S = 1.0      # then stands still for this long
TOLERANCE = 0.01  # m


class TowFrameTest(unittest.TestCase):
    def test_tow_point_follows_the_frame(self):
        states = []
        wrench_frames = []
        rospy.Subscriber('/seadyn_node/state', CableState, states.append)
        rospy.Subscriber('/seadyn_node/tow_wrench', WrenchStamped,
                         lambda m: wrench_frames.append(m.header.frame_id))
        out = tempfile.TemporaryFile(mode='w+')
        env = dict(os.environ, ROSCONSOLE_FORMAT='[${severity}] ${message}')
        node = subprocess.Popen(['rosrun', 'seadyn', 'seadyn_node', '_tow_point/frame:=vehicle'],
                                stdout=out, stderr=subprocess.STDOUT, env=env)
        broadcaster = tf2_ros.TransformBroadcaster()
        try:
            deadline = time.monotonic() + STARTUP_S
            while not states and time.monotonic() < deadline and node.poll() is None:
                time.sleep(0.01)
            self.assertTrue(states, 'no ~state within %g s' % STARTUP_S)
            # The tow point's own tf frame (seadyn/attachment_N, N its deck node) gives its held
            # position: the frame starts there.
            buffer = tf2_ros.Buffer()
            tf2_ros.TransformListener(buffer)
            attachment = None
            deadline = time.monotonic() + 5.0
            while attachment is None and time.monotonic() < deadline:
                frames = yaml.safe_load(buffer.all_frames_as_yaml()) or {}
                attachment = next((f for f in frames if f.startswith('seadyn/attachment_')), None)
                time.sleep(0.05)
            self.assertIsNotNone(attachment, 'no seadyn/attachment_N frame on tf')
            held = buffer.lookup_transform('world', attachment, rospy.Time(0),
                                           rospy.Duration(1.0)).transform.translation
            start = (held.x, held.y, held.z)
            def send(x):
                ts = TransformStamped()
                ts.header.stamp = rospy.Time.now()
                ts.header.frame_id = 'world'
                ts.child_frame_id = 'vehicle'
                ts.transform.translation.x = x
                ts.transform.translation.y = start[1]
                ts.transform.translation.z = start[2]
                ts.transform.rotation.w = 1.0
                broadcaster.sendTransform(ts)

            t0 = time.monotonic()
            while time.monotonic() - t0 < DRIVE_S:
                send(start[0] + SPEED * (time.monotonic() - t0))
                time.sleep(PERIOD)
            # Stopped: the frame stays where it is (broadcast on), and the node's differenced
            # velocity with it.
            frame_x = start[0] + SPEED * DRIVE_S
            t1 = time.monotonic()
            while time.monotonic() - t1 < HOLD_S:
                send(frame_x)
                time.sleep(PERIOD)
            q = buffer.lookup_transform('world', attachment, rospy.Time(0),
                                        rospy.Duration(1.0)).transform.translation
            print('tow point moved %.3f m (frame %.3f m); %.4f m from the frame'
                  % (q.x - start[0], frame_x - start[0],
                     math.dist((q.x, q.y, q.z), (frame_x, start[1], start[2]))))
            self.assertGreater(q.x - start[0], SPEED * DRIVE_S - TOLERANCE)
            self.assertLess(math.dist((q.x, q.y, q.z), (frame_x, start[1], start[2])), TOLERANCE)
            # In the world frame while the tow point is held (no sample of the frame yet), then
            # in the frame.
            self.assertIn('vehicle', wrench_frames)
            first = wrench_frames.index('vehicle')
            self.assertEqual(set(wrench_frames[:first]) | {'world'}, {'world'})
            self.assertEqual(set(wrench_frames[first:]), {'vehicle'})
        finally:
            node.send_signal(signal.SIGINT)
            node.wait(timeout=20)
        out.seek(0)
        log = out.read()
        self.assertIn('is held until tf has frame vehicle', log)


if __name__ == '__main__':
    rospy.init_node('tow_frame_test')
    rostest.rosrun('seadyn', 'tow_frame_test', TowFrameTest)
