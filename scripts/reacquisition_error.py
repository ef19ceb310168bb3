#!/usr/bin/env python3
"""The navigator's pose error at each re-acquisition of the target, from `vsnav run`'s trajectory.csv files.

Usage: scripts/reacquisition_error.py OUT/trajectory.csv...

For every loss of the target (a tracked tick followed by one that is not) and the re-acquisition that ends it
(tracked again), prints the error of the estimated motion since the loss, which is what moves the virtual target
(TargetMemory's H_lost), and the absolute error of the estimated pose (started at the true start), in the robot's
floor plane. docs/navigation.md compares stereo visual odometry and wheel odometry with it.
"""
import csv, math, sys
def pose(r, p=''):
    return float(r[p+'x_m']), float(r[p+'y_m']), float(r[p+'theta_rad'])
def between(a, b):
    dx, dy = b[0]-a[0], b[1]-a[1]; c, s = math.cos(a[2]), math.sin(a[2])
    return (c*dx+s*dy, -s*dx+c*dy, math.atan2(math.sin(b[2]-a[2]), math.cos(b[2]-a[2])))
for path in sys.argv[1:]:
    rows = list(csv.DictReader(open(path)))
    loss = None
    for prev, r in zip(rows, rows[1:]):
        if prev['target'] == 'tracked' and r['target'] != 'tracked':
            loss = prev
        if r['target'] == 'tracked' and prev['target'] != 'tracked' and loss is not None:
            t, e = pose(r), pose(r, 'est_')
            mt, me = between(pose(loss), t), between(pose(loss, 'est_'), e)
            dist = math.hypot(mt[0], mt[1])
            print(f"{path}: loss {float(loss['t_s']):.2f} s -> reacq {float(r['t_s']):.2f} s, moved {dist:.2f} m, turned {math.degrees(mt[2]):.1f} deg: "
                  f"motion-since-loss error {math.hypot(mt[0]-me[0], mt[1]-me[1])*100:.2f} cm, {abs(math.degrees(math.atan2(math.sin(mt[2]-me[2]), math.cos(mt[2]-me[2])))):.2f} deg; "
                  f"absolute {math.hypot(t[0]-e[0], t[1]-e[1])*100:.2f} cm, {abs(math.degrees(math.atan2(math.sin(t[2]-e[2]), math.cos(t[2]-e[2])))):.2f} deg")
            loss = None
