#!/usr/bin/env python3
"""How far a `thermal_slam run` of a Radish log is from the log's corrected path.

The FLASER lines of the Radish "corrected" logs carry the pose a SLAM system
found for each scan (the three fields after the ranges). trajectory.tum holds a
pose for every scan, in the log's order, so the two are paired by index (the
stamps of five logs were written at low precision and are not unique).

Prints one line: scan-to-scan steps whose motion differs from the corrected
path's by more than 0.2 m or 3 degrees, and the ATE RMSE / max after the best
rigid 2D alignment (Umeyama 1991 without scale).

Usage: radish_path_errors.py LOG.gz TRAJECTORY.tum
"""
import gzip
import math
import sys

WRONG_STEP_M = 0.2
WRONG_STEP_DEG = 3.


def flaser_poses(path):
    poses = []
    with gzip.open(path, 'rt', errors='replace') as log:
        for line in log:
            fields = line.split()
            if len(fields) < 2 or fields[0] != 'FLASER':
                continue
            n = int(fields[1])
            poses.append(tuple(float(v) for v in fields[2 + n:5 + n]))
    return poses


def tum_poses(path):
    poses = []
    with open(path) as tum:
        for line in tum:
            if not line.strip() or line.startswith('#'):
                continue
            f = [float(v) for v in line.split()]
            poses.append((f[1], f[2], 2. * math.atan2(f[6], f[7])))
    return poses


def wrap(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def step(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return (c * dx + s * dy, -s * dx + c * dy, wrap(b[2] - a[2]))


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    truth, estimate = flaser_poses(sys.argv[1]), tum_poses(sys.argv[2])
    if len(truth) != len(estimate) or len(truth) < 2:
        sys.exit(f'{sys.argv[2]}: {len(estimate)} poses, but {sys.argv[1]} '
                 f'has {len(truth)} FLASER lines (expected equal, >= 2)')
    n = len(truth)
    wrong = 0
    for k in range(1, n):
        e, t = step(estimate[k - 1], estimate[k]), step(truth[k - 1], truth[k])
        if (math.hypot(e[0] - t[0], e[1] - t[1]) > WRONG_STEP_M or
                abs(wrap(e[2] - t[2])) > math.radians(WRONG_STEP_DEG)):
            wrong += 1
    mean_t = [sum(p[i] for p in truth) / n for i in (0, 1)]
    mean_e = [sum(p[i] for p in estimate) / n for i in (0, 1)]
    dot = cross = 0.
    for e, t in zip(estimate, truth):
        ex, ey = e[0] - mean_e[0], e[1] - mean_e[1]
        tx, ty = t[0] - mean_t[0], t[1] - mean_t[1]
        dot += ex * tx + ey * ty
        cross += ex * ty - ey * tx
    c, s = math.cos(math.atan2(cross, dot)), math.sin(math.atan2(cross, dot))
    errors = []
    for e, t in zip(estimate, truth):
        ex, ey = e[0] - mean_e[0], e[1] - mean_e[1]
        errors.append(math.hypot(c * ex - s * ey - (t[0] - mean_t[0]),
                                 s * ex + c * ey - (t[1] - mean_t[1])))
    rmse = math.sqrt(sum(v * v for v in errors) / n)
    print(f'wrong steps {wrong} of {n - 1}; ATE RMSE {rmse:.2f} m '
          f'(max {max(errors):.2f} m)')


if __name__ == '__main__':
    main()
