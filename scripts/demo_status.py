#!/usr/bin/python3
"""Prints one status line a second for scripts/demo: simulation time, real-time factor, tow
tension, paid-out length and the solver's message when it changes (from /seadyn_node/state,
/seadyn_node/tow_wrench, /diagnostics); '-' for a value not known yet."""
import math
import re
import sys

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import WrenchStamped
from seadyn.msg import CableState

last = {'state': None, 'wrench': None, 'rtf': float('nan')}


def on_diag(m):
    for s in m.status:
        if s.name.endswith('solver'):
            for kv in s.values:
                if kv.key == 'real-time factor':
                    last['rtf'] = float(kv.value)


def main():
    seconds = float(sys.argv[1]) if len(sys.argv) > 1 else 30.0
    rospy.init_node('seadyn_demo_status', anonymous=True)
    rospy.Subscriber('/seadyn_node/state', CableState, lambda m: last.__setitem__('state', m))
    rospy.Subscriber('/seadyn_node/tow_wrench', WrenchStamped, lambda m: last.__setitem__('wrench', m))
    rospy.Subscriber('/diagnostics', DiagnosticArray, on_diag)
    start = rospy.get_time()
    shown = ''
    while not rospy.is_shutdown() and rospy.get_time() - start < seconds:
        rospy.sleep(1.0)
        s, w = last['state'], last['wrench']
        if s is None:
            print('waiting for /seadyn_node/state ...', flush=True)
            continue
        rtf = '%6.2f' % last['rtf'] if math.isfinite(last['rtf']) else '     -'
        tension = '%9.1f' % math.sqrt(w.wrench.force.x ** 2 + w.wrench.force.y ** 2 +
                                      w.wrench.force.z ** 2) if w else '        -'
        paid = s.paid_out_lengths[0] if s.paid_out_lengths else 0.0
        # The solver's message once, when it changes (it repeats in every state; a new number in
        # the same message, such as the step size, is not a change).
        kind = re.sub(r'[-+]?[0-9][0-9.]*(e[-+]?[0-9]+)?', '#', s.message)
        message = s.message if kind != shown else ''
        shown = kind
        print(('t = %7.2f s  real-time factor %s  tow tension %s N  paid out %6.2f m  %s'
               % (s.sim_time, rtf, tension, paid, message)).rstrip(), flush=True)

if __name__ == '__main__':
    main()
