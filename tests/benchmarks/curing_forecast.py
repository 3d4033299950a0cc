#!/usr/bin/python3
"""The readiness forecast against the simulator's truth (curing_forecast.sh).

The truth: each measurement point of the site takes the nearest point of
sim_24/wall_truth.ply (temperature T24, age of its concrete a24). Only the
hydration term of the simulator's model changes with time (proto/
simulation_options.proto, SimTemperatureOptions):
    T(a) = T24 - h(a24) + h(a),  h(a) = R (a / P) exp(1 - a / P),
so the true Nurse-Saul maturity from the point's own pour (age 0) is
    M(a) = (T24 - h(a24) - T0) a + R e P (1 - (1 + a / P) exp(-a / P))
(while T > T0, true on this site), and the true time to a strength S is where
    log_a + log_b ln M(a) = S,
in hours since the site's pour: a - a24 + 24. A wall's truth is the 95 %
quantile of its points' times (the same rule as the forecast's "slowest 5 %
decide"), over the points the forecast measured.

Usage: curing_forecast.py pours WORK_DIR  (Lua lines: the per-wall pour
           times of the truth where they differ from the site's by > 1 h)
       curing_forecast.py table WORK_DIR T0 LOG_A LOG_B
"""
import calendar
import csv
import math
import os
import re
import sqlite3
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import curing_three_sessions as c3  # noqa: E402

HOURS = [24, 48, 72]
FRACTION = 0.95


def hydration_parameters(path):
    text = open(path).read()
    rise = float(re.search(r'hydration_peak_rise: ([-0-9.e+]+)', text).group(1))
    peak = float(re.search(r'hydration_peak_hours: ([-0-9.e+]+)',
                           text).group(1))
    return rise, peak


def true_hours_to(strength, t24, a24, t0, log_a, log_b, rise, peak):
    """Hours since the site pour at which each point reaches 'strength'."""
    need = math.exp((strength - log_a) / log_b)
    h24 = rise * (a24 / peak) * np.exp(1. - a24 / peak)
    slope = t24 - h24 - t0
    lo, hi = np.zeros_like(t24), np.full_like(t24, 5000.)

    def maturity(a):
        return slope * a + rise * math.e * peak * (
            1. - (1. + a / peak) * np.exp(-a / peak))

    for _ in range(60):  # bisection: M is increasing in the age
        mid = 0.5 * (lo + hi)
        low = maturity(mid) < need
        lo = np.where(low, mid, lo)
        hi = np.where(low, hi, mid)
    return 0.5 * (lo + hi) - a24 + 24.


def quantile(values, fraction):
    values = sorted(values)
    rank = max(1, math.ceil(fraction * len(values) - 1e-9))
    return values[rank - 1]


def iso_hours(text, pour_s):
    if not text:
        return None
    seconds = calendar.timegm(time.strptime(text, '%Y-%m-%dT%H:%M:%SZ'))
    return (seconds - pour_s) / 3600.


def measured_points(db_path):
    db = sqlite3.connect(db_path)
    rows = db.execute(
        'SELECT p.id, w.name, p.x, p.y, p.z FROM measurement_points p '
        'JOIN walls w ON w.id = p.wall_id WHERE p.id IN '
        '(SELECT DISTINCT point_id FROM samples) ORDER BY p.id').fetchall()
    time_ns, hours = db.execute(
        'SELECT time_ns, hours_since_pour FROM sessions ORDER BY time_ns '
        'LIMIT 1').fetchone()
    return rows, time_ns / 1e9 - 3600. * hours


def read_forecast(path, pour_s):
    walls = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            if row['status'] == 'no data':
                continue
            walls[row['wall']] = {
                'status': row['status'],
                'expected': iso_hours(row['expected'], pour_s),
                'earliest': iso_hours(row['earliest'], pour_s),
                'latest': iso_hours(row['latest'], pour_s),
            }
    return walls


def cell(forecast):
    if forecast is None:
        return '-'
    e, lo, hi = forecast['expected'], forecast['earliest'], forecast['latest']
    if e is None:
        return 'beyond horizon'
    if forecast['status'] == 'ready':
        return '%.1f (reached)' % e
    return '%.1f [%s, %s]' % (e, '%.1f' % lo if lo is not None else '-',
                              '%.1f' % hi if hi is not None else 'beyond')


def truth_at_points(work, db_path, truth, frame):
    """The db's measured points, the site pour (s), T24 and age at 24 h."""
    r1, t1 = frame
    points, pour_s = measured_points(db_path)
    xyz = np.array([p[2:5] for p in points])
    world = np.column_stack([xyz[:, :2] @ r1.T + t1, xyz[:, 2]])
    ages = {'x': truth['x'], 'y': truth['y'], 'z': truth['z'],
            'temperature': truth['age_hours']}
    return (points, pour_s, c3.nearest_truth(truth, world, 0.1),
            c3.nearest_truth(ages, world, 0.1))


def load_truth(work):
    truth = c3.read_ply(work + '/sim_24/wall_truth.ply')
    if 'age_hours' not in truth:
        sys.exit('wall_truth.ply has no age_hours: re-simulate with this build')
    r1, t1, _ = c3.world_from_map(work + '/sim_24', work + '/out_24')
    return truth, (r1, t1)


def pours(work):
    truth, frame = load_truth(work)
    points, pour_s, _, age = truth_at_points(
        work, work + '/forecast_1.db', truth, frame)
    by_wall = {}
    for p, a in zip(points, age):
        if not math.isnan(a):
            by_wall.setdefault(p[1], []).append(24. - a)
    for wall, hours in sorted(by_wall.items()):
        pour_h = float(np.median(hours))
        if abs(pour_h) > 1.:
            print('MONITOR.curing.pour.pour_time_by_wall["%s"] = "%s"' %
                  (wall, time.strftime('%Y-%m-%dT%H:%M:%SZ',
                                       time.gmtime(pour_s + 3600. * pour_h))))


def table(work, t0, log_a, log_b):
    rise, peak = hydration_parameters(work + '/sim_24/scenario.pbtxt')
    truth, frame = load_truth(work)
    # Per k: the measured points with their truth (T24, age at 24 h).
    sites = [truth_at_points(work, '%s/forecast_%d.db' % (work, k), truth,
                             frame) for k in (1, 2, 3)]
    for variant, title in (('sessions', 'pour times from the sessions'),
                           ('pour_log', 'per-wall pour times set from the '
                            'pour log')):
        for strength, tag in ((5., '5mpa'), (21., '21mpa')):
            print_table(sites, work, variant, title, strength, tag, t0, log_a,
                        log_b, rise, peak)


def print_table(sites, work, variant, title, strength, tag, t0, log_a, log_b,
                rise, peak):
    truth_by_k, forecast_by_k, count_by_k = [], [], []
    for k in (1, 2, 3):
        points, pour_s, t24, age = sites[k - 1]
        ok = ~np.isnan(t24)
        hours = np.full(len(points), np.nan)
        hours[ok] = true_hours_to(strength, t24[ok], age[ok], t0, log_a, log_b,
                                  rise, peak)
        per_wall = {}
        for p, h in zip(points, hours):
            if not math.isnan(h):
                per_wall.setdefault(p[1], []).append(h)
        truth_by_k.append({w: quantile(v, FRACTION)
                           for w, v in per_wall.items()})
        count_by_k.append({w: len(v) for w, v in per_wall.items()})
        forecast_by_k.append(read_forecast(
            '%s/report_%d_%s_%s/forecast.csv' % (work, k, variant, tag),
            pour_s))
    walls = sorted(truth_by_k[2], key=lambda w: int(re.sub(r'\D', '', w) or 0))
    print('\n### %g MPa, %s: hours since the site\'s pour (forecast '
          '[band]; truth = the 95 %% quantile of the points\' true times)\n' %
          (strength, title))
    print('| wall | points | truth | after 24 h | error | after 48 h | error | '
          'after 72 h | error |')
    print('|---|---|---|---|---|---|---|---|---|')
    errors = {k: [] for k in range(3)}
    inside = {k: 0 for k in range(3)}
    for wall in walls:
        row = [wall, '%d' % count_by_k[2][wall], '%.1f' % truth_by_k[2][wall]]
        for k in range(3):
            f = forecast_by_k[k].get(wall)
            t = truth_by_k[k].get(wall)
            row.append(cell(f))
            if f is None or t is None or f['expected'] is None:
                row.append('-')
                continue
            error = f['expected'] - t
            errors[k].append(error)
            lo = f['earliest'] if f['earliest'] is not None else -1e9
            hi = f['latest'] if f['latest'] is not None else 1e9
            inside[k] += lo - 0.05 <= t <= hi + 0.05
            row.append('%+.1f' % error)
        print('| ' + ' | '.join(row) + ' |')
    print()
    for k in range(3):
        e = np.array(errors[k])
        if len(e):
            print('after %d h: %d walls, error mean %+.1f h, mean |error| '
                  '%.1f h, max |error| %.1f h, truth inside the band for %d' %
                  (HOURS[k], len(e), e.mean(), np.abs(e).mean(),
                   np.abs(e).max(), inside[k]))


def main():
    if sys.argv[1] == 'pours':
        pours(sys.argv[2])
    else:
        table(sys.argv[2], *map(float, sys.argv[3:6]))


if __name__ == '__main__':
    main()
