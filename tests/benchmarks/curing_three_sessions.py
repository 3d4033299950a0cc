#!/usr/bin/python3
"""Evaluates a site database built from simulated sessions against the truth.

For each session: the registration error (the database's site_from_session
against the simulator's ground truth, both map frames tied to the world by a
2D least-squares fit of trajectory.tum to ground_truth.tum), the mean absolute
error of the measurement points' temperatures against wall_truth.ply, and for
the points sampled in every session the Nurse-Saul maturity over the sessions
(trapezoid between sessions, datum T0) from the database and from the truth.

Usage: curing_three_sessions.py SITE_DB T0 SIM_1 OUT_1 SIM_2 OUT_2 ...
"""
import math
import sqlite3
import sys

import numpy as np

import binary_ply


def read_tum(path):
    rows = []
    with open(path) as f:
        for line in f:
            if line.startswith('#') or not line.strip():
                continue
            v = [float(x) for x in line.split()]
            rows.append(v[:3])
    return np.array(rows)


def read_ply(path):
    names, rows = binary_ply.read_vertices(path)
    values = np.array(rows)
    return {name: values[:, i] for i, name in enumerate(names)}


def fit_2d(source, target):
    """target ~ R source + t (Umeyama 1991 without scale)."""
    ms, mt = source.mean(0), target.mean(0)
    h = (source - ms).T @ (target - mt)
    u, _, vt = np.linalg.svd(h)
    r = vt.T @ u.T
    if np.linalg.det(r) < 0:
        vt[1] *= -1
        r = vt.T @ u.T
    return r, mt - r @ ms


def world_from_map(sim, out):
    gt = read_tum(sim + '/ground_truth.tum')
    est = read_tum(out + '/trajectory.tum')
    gx = np.interp(est[:, 0], gt[:, 0], gt[:, 1])
    gy = np.interp(est[:, 0], gt[:, 0], gt[:, 2])
    r, t = fit_2d(est[:, 1:3], np.stack([gx, gy], 1))
    residual = np.linalg.norm(
        (est[:, 1:3] @ r.T + t) - np.stack([gx, gy], 1), axis=1)
    return r, t, math.sqrt((residual**2).mean())


def nearest_truth(truth, points, max_distance):
    """Temperature of the nearest truth point within max_distance (or nan)."""
    cell = max_distance
    keys = np.floor(np.stack([truth['x'], truth['y'], truth['z']], 1) /
                    cell).astype(np.int64)
    table = {}
    for i, k in enumerate(map(tuple, keys)):
        table.setdefault(k, []).append(i)
    xyz = np.stack([truth['x'], truth['y'], truth['z']], 1)
    out = np.full(len(points), np.nan)
    for j, p in enumerate(points):
        k = np.floor(p / cell).astype(np.int64)
        best, best_d = -1, max_distance
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for i in table.get((k[0] + dx, k[1] + dy, k[2] + dz), ()):
                        d = np.linalg.norm(xyz[i] - p)
                        if d < best_d:
                            best, best_d = i, d
        if best >= 0:
            out[j] = truth['temperature'][best]
    return out


def main():
    db_path, datum = sys.argv[1], float(sys.argv[2])
    pairs = list(zip(sys.argv[3::2], sys.argv[4::2]))
    db = sqlite3.connect(db_path)
    sessions = db.execute(
        'SELECT id, time_ns, hours_since_pour, site_from_session_x, '
        'site_from_session_y, site_from_session_yaw, registration_fitness, '
        'registration_rms FROM sessions ORDER BY id').fetchall()
    points = np.array(db.execute(
        'SELECT id, x, y, z FROM measurement_points ORDER BY id').fetchall())
    index_of = {int(pid): i for i, pid in enumerate(points[:, 0])}
    frames = [world_from_map(sim, out) for sim, out in pairs]
    r1, t1, _ = frames[0]
    # Site frame = session 1's map frame; world position of every point.
    world_xy = points[:, 1:3] @ r1.T + t1
    # z: the map and the world share the floor height (wall extrusion).
    world = np.column_stack([world_xy, points[:, 3]])
    print('| session | h since pour | SLAM fit RMS (m) | fitness | ICP RMS (m) '
          '| registration error (m, mean / max over points) | yaw error (deg) '
          '| points sampled | MAE vs truth (degC) |')
    print('|---|---|---|---|---|---|---|---|---|')
    estimated = {}
    true_values = {}
    for k, (session, (sim, out), frame) in enumerate(
            zip(sessions, pairs, frames)):
        sid, _, hours, x, y, yaw, fitness, rms = session
        rk, tk, fit_rms = frame
        # True site_from_session = world_from_map1^-1 world_from_mapk.
        r_true = r1.T @ rk
        t_true = r1.T @ (tk - t1)
        c, s = math.cos(yaw), math.sin(yaw)
        r_est = np.array([[c, -s], [s, c]])
        # A site point q: session coordinates by the truth, back by the
        # estimate; the displacement is the registration error there.
        q = points[:, 1:3]
        session_xy = (q - t_true) @ r_true  # r_true^T (q - t_true)
        back = session_xy @ r_est.T + np.array([x, y])
        error = np.linalg.norm(back - q, axis=1)
        yaw_error = math.degrees(math.atan2(
            r_true[1, 0] * c - r_true[0, 0] * s,
            r_true[0, 0] * c + r_true[1, 0] * s))
        samples = np.array(db.execute(
            'SELECT point_id, temperature FROM samples WHERE session_id = ?',
            (sid,)).fetchall())
        truth = read_ply(sim + '/wall_truth.ply')
        rows = [index_of[int(p)] for p in samples[:, 0]]
        true_t = nearest_truth(truth, world[rows], 0.1)
        ok = ~np.isnan(true_t)
        mae = np.abs(samples[ok, 1] - true_t[ok]).mean() if ok.any() else \
            float('nan')
        for p, te, tt in zip(samples[:, 0], samples[:, 1], true_t):
            if not math.isnan(tt):
                estimated.setdefault(int(p), {})[k] = te
                true_values.setdefault(int(p), {})[k] = tt
        print('| %d | %s | %.3f | %.3f | %.4f | %.3f / %.3f | %.2f | %d (%d '
              'with truth) | %.2f |' %
              (sid, '%.0f' % hours if hours is not None else '?', fit_rms,
               fitness, rms, error.mean(), error.max(), yaw_error,
               len(samples), ok.sum(), mae))
    # Hours between sessions: hours_since_pour, else the session times.
    hours = [s[2] if s[2] is not None else s[1] / 3.6e12 for s in sessions]
    relative = []
    for p, series in estimated.items():
        if len(series) != len(sessions):
            continue
        truth = true_values[p]
        m_est = m_true = 0.
        for k in range(1, len(sessions)):
            dt = hours[k] - hours[k - 1]
            m_est += dt * 0.5 * (max(series[k - 1] - datum, 0.) +
                                 max(series[k] - datum, 0.))
            m_true += dt * 0.5 * (max(truth[k - 1] - datum, 0.) +
                                  max(truth[k] - datum, 0.))
        relative.append(abs(m_est - m_true) / m_true)
    relative = np.array(relative)
    if len(relative):
        print('\nNurse-Saul maturity over the sessions (T0 %g degC), %d points '
              'sampled in every session: relative error mean %.2f %%, median '
              '%.2f %%, 95th percentile %.2f %%, within 5 %%: %.1f %% of '
              'points' % (datum, len(relative), 100 * relative.mean(),
                          100 * np.median(relative),
                          100 * np.percentile(relative, 95),
                          100 * (relative <= 0.05).mean()))
    else:
        print('\nno point was sampled in every session')


if __name__ == '__main__':
    main()
