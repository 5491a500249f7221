#!/usr/bin/python3
"""rostest for a bare `rosrun seadyn seadyn_node` (see bare_rosrun.test).

Starts the node with rosrun and no parameters on the built-in default deck and checks: stderr
holds nothing at start-up but the node's own lines (no rosrun, find or rospack messages);
`rospack find seadyn` writes nothing on stderr; ~tow_wrench arrives within one second of the
first ~state, before any input is sent; the node's log says where to drive the tow point.
"""
import os
import signal
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import WrenchStamped
from seadyn.msg import CableState

STARTUP_S = 60.0  # the start-up statics of the default deck, generously (a loaded machine)
WRENCH_AFTER_STATE_S = 1.0


class BareRosrunTest(unittest.TestCase):
    def test_rospack_find_is_quiet(self):
        r = subprocess.run(['rospack', 'find', 'seadyn'], capture_output=True, text=True)
        self.assertEqual(r.returncode, 0)
        self.assertEqual(r.stderr, '')
        self.assertTrue(os.path.isfile(os.path.join(r.stdout.strip(), 'package.xml')))

    def test_bare_rosrun(self):
        first = {}

        def note(key):
            def cb(_):
                first.setdefault(key, time.monotonic())
            return cb

        rospy.Subscriber('/seadyn_node/state', CableState, note('state'))
        rospy.Subscriber('/seadyn_node/tow_wrench', WrenchStamped, note('wrench'))
        out = tempfile.TemporaryFile(mode='w+')
        err = tempfile.TemporaryFile(mode='w+')
        env = dict(os.environ, ROSCONSOLE_FORMAT='[${severity}] ${message}')
        started = time.monotonic()
        node = subprocess.Popen(['rosrun', 'seadyn', 'seadyn_node'], stdout=out, stderr=err,
                                env=env)
        try:
            deadline = time.monotonic() + STARTUP_S
            while 'state' not in first and time.monotonic() < deadline and node.poll() is None:
                time.sleep(0.01)
            self.assertIn('state', first, 'no ~state within %g s' % STARTUP_S)
            while ('wrench' not in first and
                   time.monotonic() < first['state'] + WRENCH_AFTER_STATE_S + 0.5):
                time.sleep(0.01)
            self.assertIn('wrench', first, 'no ~tow_wrench before any input')
            self.assertLessEqual(first['wrench'] - first['state'], WRENCH_AFTER_STATE_S)
            print('rosrun -> first ~state %.3f s, first ~tow_wrench %.3f s'
                  % (first['state'] - started, first['wrench'] - started))
            time.sleep(1.0)
        finally:
            node.send_signal(signal.SIGINT)
            node.wait(timeout=20)
        err.seek(0)
        out.seek(0)
        stderr, stdout = err.read(), out.read()
        foreign = [l for l in stderr.splitlines() if l.strip() and 'seadyn_node:' not in l]
        self.assertEqual(foreign, [], 'stderr:\n' + stderr)
        self.assertIn('/seadyn_node/tow_point/odom', stdout)


if __name__ == '__main__':
    rospy.init_node('bare_rosrun_test')
    rostest.rosrun('seadyn', 'bare_rosrun_test', BareRosrunTest)
