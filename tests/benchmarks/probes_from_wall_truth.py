#!/usr/bin/python3
"""Writes contact-probe readings for `run/export --reference_temperatures`
from a simulated run's truth: N wall points of wall_truth.ply with their true
temperature, placed in the SLAM map frame of OUT.

The map frame is tied to the world by a 2D least-squares fit (Umeyama 1991,
rotation and translation) of OUT/trajectory.tum to SIM/ground_truth.tum, as
`evaluate_thermal` aligns them; z is the same in both (the floor at z = 0).
The probes are truth samples 0.8-2.0 m above the floor with a thermal map
point within 5 cm (a wall the map has), at evenly spaced quantiles of their
temperature (two probes: the 10th and 90th percentiles), read at the middle
of the session. Pure Python (no numpy).

With FRAME_SIM FRAME_OUT the positions are written in FRAME_OUT's map frame
instead (tied to the world the same way): the site frame of a site database
whose first session is FRAME_OUT, for `monitor add --reference_temperatures`.

Usage: probes_from_wall_truth.py SIM OUT N PROBES.csv [FRAME_SIM FRAME_OUT]
"""
import bisect
import math
import sys

import binary_ply


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            rows.append([float(v) for v in line.split()[:4]])
    return rows


def read_ply(path):
    names, rows = binary_ply.read_vertices(path)
    return [dict(zip(names, row)) for row in rows]


def interpolate(t, times, values):
    i = min(max(bisect.bisect_left(times, t), 1), len(times) - 1)
    a = (t - times[i - 1]) / (times[i] - times[i - 1])
    return values[i - 1] + a * (values[i] - values[i - 1])


def world_from_map(sim, out):
    """(angle, tx, ty): world = R(angle) map + t."""
    truth = read_tum(sim + '/ground_truth.tum')
    times = [r[0] for r in truth]
    estimate = [r for r in read_tum(out + '/trajectory.tum')
                if times[0] <= r[0] <= times[-1]]
    p = [(r[1], r[2]) for r in estimate]
    q = [(interpolate(r[0], times, [g[1] for g in truth]),
          interpolate(r[0], times, [g[2] for g in truth])) for r in estimate]
    n = len(p)
    mp = (sum(v[0] for v in p) / n, sum(v[1] for v in p) / n)
    mq = (sum(v[0] for v in q) / n, sum(v[1] for v in q) / n)
    cross = dot = 0.
    for (px, py), (qx, qy) in zip(p, q):
        px, py, qx, qy = px - mp[0], py - mp[1], qx - mq[0], qy - mq[1]
        cross += px * qy - py * qx
        dot += px * qx + py * qy
    angle = math.atan2(cross, dot)
    c, s = math.cos(angle), math.sin(angle)
    return angle, mq[0] - (c * mp[0] - s * mp[1]), mq[1] - (s * mp[0] +
                                                            c * mp[1])


def main():
    sim, out, count, csv_path = sys.argv[1], sys.argv[2], int(
        sys.argv[3]), sys.argv[4]
    angle, tx, ty = world_from_map(sim, out)
    c, s = math.cos(angle), math.sin(angle)
    cell = 0.05
    grid = {}
    for p in read_ply(out + '/thermal_map.ply'):
        x = c * p['x'] - s * p['y'] + tx
        y = s * p['x'] + c * p['y'] + ty
        key = (math.floor(x / cell), math.floor(y / cell),
               math.floor(p['z'] / cell))
        grid.setdefault(key, []).append((x, y, p['z']))
    candidates = []
    for t in read_ply(sim + '/wall_truth.ply'):
        if not 0.8 <= t['z'] <= 2.0:
            continue
        k = (math.floor(t['x'] / cell), math.floor(t['y'] / cell),
             math.floor(t['z'] / cell))
        near = any(
            (x - t['x'])**2 + (y - t['y'])**2 + (z - t['z'])**2 <= cell**2
            for dx in (-1, 0, 1) for dy in (-1, 0, 1) for dz in (-1, 0, 1)
            for x, y, z in grid.get((k[0] + dx, k[1] + dy, k[2] + dz), ()))
        if near:
            candidates.append(t)
    candidates.sort(key=lambda t: (t['temperature'], t['x'], t['y'], t['z']))
    frame = out
    if len(sys.argv) > 6:
        frame = sys.argv[6]
        angle, tx, ty = world_from_map(sys.argv[5], frame)
        c, s = math.cos(angle), math.sin(angle)
    stamps = [r[0] for r in read_tum(out + '/trajectory.tum')]
    time = 0.5 * (stamps[0] + stamps[-1])
    quantiles = [0.5] if count == 1 else [
        0.1 + 0.8 * i / (count - 1) for i in range(count)]
    with open(csv_path, 'w') as f:
        f.write('# %d probes from %s/wall_truth.ply in the map frame of %s\n'
                % (count, sim, frame))
        f.write('time,x,y,z,temperature_c\n')
        for q in quantiles:
            t = candidates[int(q * (len(candidates) - 1))]
            # map = R(-angle) (world - t)
            wx, wy = t['x'] - tx, t['y'] - ty
            f.write('%.3f,%.4f,%.4f,%.4f,%.3f\n' %
                    (time, c * wx + s * wy, -s * wx + c * wy, t['z'],
                     t['temperature']))
    print('%s: %d probes from %d candidate truth samples' %
          (csv_path, count, len(candidates)))


if __name__ == '__main__':
    main()
