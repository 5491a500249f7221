#!/usr/bin/python3
"""rostest for seadyn_node's run_mode and run_check on test/ros/decks/hanging_services.sdn,
started paused (services.test), so that the live state is the start-up DEAD state.

Checks: run_mode's frequencies, periods and shapes equal `seadyn run`'s MODE after the same DEAD
to 1e-9 relative, each mode in both horizontal planes, the latched ~mode_shapes markers (one
namespace per mode); a fresh equilibrium gives the same modes; bad requests come back as
messages. run_check with the deck's requests: capacities from the appendix D inventory by hand
(stockless 3000 lb anchor 21000 lb, 3/4 in chain 48550 lb, x 4.448222 N/lb), demands equal to the
DEAD tensions, verdicts capacity >= SAFAC x demand; the latched ~check_report; explicit requests;
errors in requests returned with the record and word, the node still running.
"""
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
from seadyn.msg import CableState
from seadyn.srv import RunCheck, RunMode
from std_msgs.msg import String
from visualization_msgs.msg import Marker, MarkerArray

NODE = '/seadyn_node'
LB = 4.448222  # N per lb (the deck's INVE FRCVY)


def cli_path():
    """The seadyn CLI of the workspace under test (lib/seadyn/seadyn of a CMAKE_PREFIX_PATH entry)."""
    for d in os.environ.get('CMAKE_PREFIX_PATH', '').split(':'):
        p = os.path.join(d, 'lib', 'seadyn', 'seadyn')
        if d and os.path.isfile(p) and os.access(p, os.X_OK):
            return p
    raise RuntimeError('the seadyn CLI was not found under CMAKE_PREFIX_PATH')


def seadyn_run_statics(deck):
    """`seadyn run` of the deck up to its DYN (DEAD, MODE, CHEK): the DYN is not needed here."""
    d = tempfile.mkdtemp(prefix='seadyn_services_test_')
    with open(deck) as f:
        text = f.read()
    path = os.path.join(d, 'statics.sdn')
    with open(path, 'w') as f:
        f.write(text[:text.index('\nDYN\n')] + '\nEND\n')
    subprocess.run([cli_path(), 'run', path, '--out', d], check=True, capture_output=True)
    with open(os.path.join(d, 'results.json')) as f:
        return json.load(f)


def rel(a, b):
    return abs(a - b) / max(abs(b), 1e-300)


class ServicesTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node('seadyn_services_test')
        cls.deck = rospy.get_param('~deck')
        analyses = seadyn_run_statics(cls.deck)['problems'][0]['analyses']
        assert [a['type'] for a in analyses] == ['DEAD', 'MODE', 'CHEK'], analyses
        cls.dead, cls.mode, cls.chek = analyses
        rospy.wait_for_service(NODE + '/run_mode', 30.0)
        rospy.wait_for_service(NODE + '/run_check', 30.0)
        cls.run_mode = rospy.ServiceProxy(NODE + '/run_mode', RunMode)
        cls.run_check = rospy.ServiceProxy(NODE + '/run_check', RunCheck)

    def test_1_modes_equal_the_core(self):
        r = self.run_mode(modes=6, fresh_equilibrium=False, amplitude=5.0)
        self.assertTrue(r.success, r.message)
        self.assertEqual(len(r.omega), 6)
        self.assertEqual(r.node_count, 11)
        self.assertEqual(r.free_components, 30)  # node 1 fixed, 10 free nodes
        self.assertTrue(r.dense)
        self.assertEqual(len(r.shapes), 6 * 11)
        self.assertIn('MODE', r.report)
        core = self.mode['modes']
        for k in range(6):
            self.assertLess(rel(r.omega[k], core[k]['omega']), 1e-9, 'mode %d' % (k + 1))
            self.assertLess(rel(r.frequencies[k], core[k]['frequency']), 1e-9)
            self.assertLess(rel(r.periods[k], core[k]['period']), 1e-9)
            self.assertAlmostEqual(r.frequencies[k], r.omega[k] / (2 * math.pi), delta=1e-12)
            self.assertGreater(r.modal_masses[k], 0.0)
        # The lowest pendulum modes come in pairs (X and Y planes) for a vertical cable.
        for k in (0, 2, 4):
            self.assertLess(rel(r.omega[k + 1], r.omega[k]), 1e-9)
        # Shapes: largest component 1, node 1 held, and the core's shape up to the sign and
        # the choice of basis within a pair: compare the horizontal magnitudes.
        for k in range(6):
            s = r.shapes[k * 11:(k + 1) * 11]
            self.assertEqual((s[0].x, s[0].y, s[0].z), (0.0, 0.0, 0.0))
            big = max(max(abs(v.x), abs(v.y), abs(v.z)) for v in s)
            self.assertAlmostEqual(big, 1.0, delta=1e-12)
        for k in range(0, 6, 2):
            # The pair spans the same plane pair: horizontal amplitude profile of both modes.
            ours = [math.hypot(r.shapes[k * 11 + i].x, r.shapes[k * 11 + i].y) ** 2 +
                    math.hypot(r.shapes[(k + 1) * 11 + i].x, r.shapes[(k + 1) * 11 + i].y) ** 2
                    for i in range(11)]
            theirs = [math.hypot(*core[k]['shape'][i][:2]) ** 2 + math.hypot(*core[k + 1]['shape'][i][:2]) ** 2
                      for i in range(11)]
            for a, b in zip(ours, theirs):
                self.assertAlmostEqual(a, b, delta=1e-7)
        # Positions: the DEAD state (m, world = deck here).
        final = self.dead['frames'][-1]['nodes']
        for i in range(11):
            self.assertAlmostEqual(r.positions[i].z, final[i]['x'][2], delta=1e-9)

    def test_2_mode_shapes_markers_latched(self):
        r = self.run_mode(modes=4, fresh_equilibrium=False, amplitude=5.0)
        self.assertTrue(r.success, r.message)
        m = rospy.wait_for_message(NODE + '/mode_shapes', MarkerArray, timeout=10.0)
        self.assertEqual(m.markers[0].action, Marker.DELETEALL)
        namespaces = sorted(set(mk.ns for mk in m.markers[1:]))
        self.assertEqual(namespaces, ['equilibrium', 'mode_1', 'mode_2', 'mode_3', 'mode_4'])
        texts = [mk for mk in m.markers if mk.type == Marker.TEXT_VIEW_FACING]
        self.assertEqual(len(texts), 4)
        self.assertEqual(texts[0].text, 'mode 1: %.4g Hz' % r.frequencies[0])
        # Mode 1's strip: the equilibrium displaced by 5 m x the shape.
        strip = [mk for mk in m.markers if mk.ns == 'mode_1' and mk.type == Marker.LINE_STRIP][0]
        self.assertEqual(len(strip.points), 11)
        for i in range(11):
            self.assertAlmostEqual(strip.points[i].x, r.positions[i].x + 5.0 * r.shapes[i].x, delta=1e-9)
            self.assertAlmostEqual(strip.points[i].z, r.positions[i].z + 5.0 * r.shapes[i].z, delta=1e-9)

    def test_3_fresh_equilibrium(self):
        r = self.run_mode(modes=3, fresh_equilibrium=True, amplitude=0.0)
        self.assertTrue(r.success, r.message)
        self.assertIn('fresh LIVE equilibrium', r.message)
        core = self.mode['modes']
        for k in range(3):
            self.assertLess(rel(r.omega[k], core[k]['omega']), 1e-6, 'mode %d' % (k + 1))

    def test_4_bad_mode_requests(self):
        r = self.run_mode(modes=-1, fresh_equilibrium=False, amplitude=0.0)
        self.assertFalse(r.success)
        self.assertEqual(r.message, 'modes must be >= 0 (0 = 10), got -1')
        r = self.run_mode(modes=2, fresh_equilibrium=False, amplitude=float('nan'))
        self.assertFalse(r.success)
        self.assertEqual(r.message, "amplitude must be a finite number >= 0 (m; 0 = 10 % of the cable's extent)")
        r = self.run_mode(modes=0, fresh_equilibrium=False, amplitude=0.0)
        self.assertTrue(r.success, r.message)
        self.assertEqual(len(r.omega), 10)  # 0 = 10

    def test_5_check_the_deck_requests_by_hand(self):
        r = self.run_check(requests=[])
        self.assertTrue(r.success, r.message)
        self.assertEqual(list(r.kinds), ['ANCH', 'LINE', 'LINE'])
        self.assertEqual(list(r.ids), [1, 1, 10])
        self.assertEqual(list(r.components), ['NAVY STD STOCKLESS', 'CHAIN', 'OTHER LINE'])
        t = [e['tension'] for e in self.dead['frames'][-1]['elements']]
        # Anchor at node 1 with the whole resultant: the top element's tension (vertical line).
        self.assertLess(rel(r.demands[0], t[0]), 1e-9)
        self.assertLess(rel(r.capacities[0], 21000.0 * LB * 1.0), 1e-12)  # x bottom factor 1
        self.assertLess(rel(r.demands[1], t[0]), 1e-9)
        self.assertLess(rel(r.capacities[1], 48550.0 * LB), 1e-12)
        self.assertLess(rel(r.demands[2], t[9]), 1e-9)
        self.assertEqual(r.capacities[2], 600.0)
        self.assertEqual(list(r.safety_factors), [1.5, 1.5, 2.0])
        for k in range(3):
            self.assertEqual(r.adequate[k], r.capacities[k] >= r.safety_factors[k] * r.demands[k])
            self.assertLess(rel(r.achieved[k], r.capacities[k] / r.demands[k]), 1e-12)
        self.assertEqual(list(r.adequate), [True, True, False])
        self.assertEqual(list(r.skipped), [False, False, False])
        # The same as `seadyn run`'s CHEK.
        for k, c in enumerate(self.chek['checks']):
            self.assertLess(rel(r.demands[k], c['demand']), 1e-9)
            self.assertEqual(r.capacities[k], c['capacity'])
            self.assertEqual(r.adequate[k], c['adequate'])
        self.assertIn('COMPONENT ADEQUACY CHECK', r.report)
        self.assertIn('INADEQUATE', r.report)
        report = rospy.wait_for_message(NODE + '/check_report', String, timeout=10.0)
        self.assertEqual(report.data, r.report)

    def test_6_check_explicit_requests(self):
        r = self.run_check(requests=['ANCH,1,1,1,,3000,1.5', 'LINE,5,0,,,1.0', 'DONE'])
        self.assertTrue(r.success, r.message)
        self.assertEqual(list(r.kinds), ['ANCH', 'LINE'])
        # Horizontal demand of a vertical line: zero (no achieved factor), adequate.
        self.assertLess(abs(r.demands[0]), 1e-6 * r.capacities[0])
        self.assertTrue(r.adequate[0])
        t = [e['tension'] for e in self.dead['frames'][-1]['elements']]
        self.assertLess(rel(r.demands[1], t[4]), 1e-9)
        self.assertLess(rel(r.capacities[1], 84500.0 * LB), 1e-12)  # 1 in chain
        # A request the CHEK skips comes back skipped with its message.
        r = self.run_check(requests=['ANCH,5,1,1,,3000'])
        self.assertTrue(r.success, r.message)
        self.assertEqual(list(r.skipped), [True])
        self.assertIn('ANCHOR NOT ON BOTTOM AT NODE 5', r.notes[0])
        self.assertIn('ANCHOR NOT ON BOTTOM AT NODE 5', r.message)

    def test_7_check_errors_are_messages(self):
        r = self.run_check(requests=['ANCH,X,1,1'])
        self.assertFalse(r.success)
        self.assertTrue(r.message.startswith('requests[0]: '), r.message)
        self.assertIn('word 2', r.message)
        r = self.run_check(requests=['LINE,1,0,,,0.75', 'WHAT,1'])
        self.assertFalse(r.success)
        self.assertTrue(r.message.startswith('requests[1]: '), r.message)
        r = self.run_check(requests=['DEAD'])
        self.assertFalse(r.success)
        self.assertEqual(r.message, "requests[0]: 'DEAD' is an SAO flag, not a CHEK request "
                                    "(ANCH, BUOY, LINE, CONF, DONE)")
        r = self.run_check(requests=['LINE,1,0\nLINE,2,0'])
        self.assertFalse(r.success)
        self.assertEqual(r.message, 'requests[0]: one record per request (no line breaks)')
        r = self.run_check(requests=['LINE,99,0,,,0.75'])
        self.assertTrue(r.success, r.message)
        self.assertEqual(list(r.skipped), [True])
        # Still publishing.
        s = rospy.wait_for_message(NODE + '/state', CableState, timeout=10.0)
        self.assertEqual(len(s.positions), 11)


if __name__ == '__main__':
    rostest.rosrun('seadyn', 'services_test', ServicesTest, sys.argv)
