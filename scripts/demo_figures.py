#!/usr/bin/python3
"""Measures seadyn_node's figures for scripts/demo_figures: over `seconds` of wall time after a
warm-up, the real-time factor (simulation time / wall time from the published states), the
node process's CPU (utime + stime from /proc, as a fraction of one core), the solver's step
wall time and overruns (/diagnostics). Prints one line.
Usage: demo_figures.py PID SECONDS LABEL
"""
import os
import sys
import time

import rospy
from diagnostic_msgs.msg import DiagnosticArray
from seadyn.msg import CableState

last = {'state': None, 'diag': {}, 'reports': None}


def on_diag(m):
    for s in m.status:
        if s.name.endswith('solver'):
            last['diag'] = {kv.key: kv.value for kv in s.values}
            if last['reports'] is not None:
                last['reports'].append(last['diag'])


def median(values):
    v = sorted(values)
    if not v:
        return float('nan')
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def cpu_seconds(pid):
    with open('/proc/%d/stat' % pid) as f:
        fields = f.read().rsplit(')', 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')


def main():
    pid, seconds, label = int(sys.argv[1]), float(sys.argv[2]), sys.argv[3]
    rospy.init_node('seadyn_demo_figures', anonymous=True)
    rospy.Subscriber('/seadyn_node/state', CableState, lambda m: last.__setitem__('state', m),
                     queue_size=1)
    rospy.Subscriber('/diagnostics', DiagnosticArray, on_diag)
    deadline = time.monotonic() + 60.0
    while last['state'] is None and time.monotonic() < deadline:
        time.sleep(0.1)
    if last['state'] is None:
        print('%s: no state published' % label)
        return 1
    time.sleep(3.0)  # warm-up
    s0, w0, c0 = last['state'], time.monotonic(), cpu_seconds(pid)
    d0 = dict(last['diag'])
    last['reports'] = []
    time.sleep(seconds)
    s1, w1, c1 = last['state'], time.monotonic(), cpu_seconds(pid)
    d1 = dict(last['diag'])
    reports = list(last['reports'])
    means = [float(r['step wall time mean (s)']) for r in reports
             if 'step wall time mean (s)' in r and int(r.get('steps since last report', '0')) > 0]
    maxima = [float(r['step wall time max (s)']) for r in reports if 'step wall time max (s)' in r]
    rtf = (s1.sim_time - s0.sim_time) / (w1 - w0)
    cpu = (c1 - c0) / (w1 - w0)
    overruns = int(d1.get('overruns', '0')) - int(d0.get('overruns', '0'))
    skips = int(d1.get('skips', '0')) - int(d0.get('skips', '0'))
    skipped = float(d1.get('skipped time (s)', '0')) - float(d0.get('skipped time (s)', '0'))
    print('%s: %d nodes, %d elements; real-time factor %.2f; CPU %.1f %% of one core; step wall '
          'time median of 1-s means %.2f ms, largest %.2f ms (budget %.1f ms); overruns %d, '
          'skips %d (%.2f s of simulation time) in %.0f s; iterations %s; status %d %s'
          % (label, len(s1.positions), len(s1.tensions), rtf, 100 * cpu, 1e3 * median(means),
             1e3 * max(maxima) if maxima else float('nan'),
             1e3 * float(d1.get('step budget (s)', 'nan')), overruns, skips, skipped, w1 - w0,
             d1.get('iterations', '?'), s1.status, s1.message), flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
