#!/usr/bin/python3
"""ATE of a second trajectory in the frame of a first map.

Usage: state_ate_in_first_frame.py FIRST.tum FIRST_GT.tum SECOND.tum SECOND_GT.tum

The first trajectory is rigidly aligned to its ground truth (2D least squares,
Umeyama 1991); that alignment is applied unchanged to the second trajectory,
whose RMSE against its own ground truth is then "the ATE in the first map's
frame". Also prints each trajectory's ATE after its own alignment. Each line
gives the RMSE and the largest position error.
"""
import sys

import numpy as np


def read_tum(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith('#')]
    data = np.array([[float(v) for v in r[:3]] for r in rows])
    return data[:, 0], data[:, 1:3]


def interpolate(t, truth_t, truth_xy):
    keep = (t >= truth_t[0]) & (t <= truth_t[-1])
    x = np.interp(t[keep], truth_t, truth_xy[:, 0])
    y = np.interp(t[keep], truth_t, truth_xy[:, 1])
    return keep, np.stack([x, y], axis=1)


def align(estimate, truth):
    mean_e, mean_t = estimate.mean(0), truth.mean(0)
    p, q = estimate - mean_e, truth - mean_t
    angle = np.arctan2((p[:, 0] * q[:, 1] - p[:, 1] * q[:, 0]).sum(),
                       (p * q).sum())
    r = np.array([[np.cos(angle), -np.sin(angle)], [np.sin(angle), np.cos(angle)]])
    return r, mean_t - r @ mean_e


def errors(estimate, truth, r, t):
    """RMSE and maximum of the position errors after the alignment (r, t)."""
    squared = (((estimate @ r.T + t) - truth) ** 2).sum(1)
    return float(np.sqrt(squared.mean())), float(np.sqrt(squared.max()))


def main():
    t1, e1 = read_tum(sys.argv[1])
    g1t, g1 = read_tum(sys.argv[2])
    t2, e2 = read_tum(sys.argv[3])
    g2t, g2 = read_tum(sys.argv[4])
    keep1, truth1 = interpolate(t1, g1t, g1)
    keep2, truth2 = interpolate(t2, g2t, g2)
    r1, o1 = align(e1[keep1], truth1)
    r2, o2 = align(e2[keep2], truth2)
    for name, e, g, r, o in (
            ('first ATE (own alignment)', e1[keep1], truth1, r1, o1),
            ('second ATE (own alignment)', e2[keep2], truth2, r2, o2),
            ('second ATE in the first map frame', e2[keep2], truth2, r1, o1)):
        print('%s %.4f m (max %.4f m, %d poses)' % ((name,) + errors(e, g, r, o)
                                                   + (len(e),)))


if __name__ == '__main__':
    main()
