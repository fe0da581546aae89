#!/usr/bin/env python3
"""The cost of one impnav.Controller.step call from Python (docs/performance.md, "From Python").

    PYTHONPATH=build/release/python python3 bench/python_step.py

For each scenario: the best of 5 timeit repeats of 100000 calls, per call, for step(q, qd, t, dt,
tau) (written into tau: no array made), the same with out=tau as a keyword, step(q, qd, t, dt) (a
new tau array each call), step with lists (converted each call), Plant.step(tau), reading Plant.q,
and for reference a property, numpy.zeros(n) and an empty Python call.
"""
import sys
import timeit

import numpy as np

import impnav

SCENARIOS = sys.argv[1:] or ["scenarios/thesis/fig4_3_4.yaml", "scenarios/thesis/fig4_5_2.yaml"]
N = 100000


def best(stmt):
    return min(timeit.repeat(stmt, number=N, repeat=5)) / N * 1e6


def noop():
    return None


for path in SCENARIOS:
    ctl, plant = impnav.Controller(path), impnav.Plant(path)
    q, qd, tau, dt = ctl.start_q, np.zeros(ctl.dof), np.zeros(ctl.dof), ctl.dt
    ql, qdl = list(q), [0.0] * ctl.dof
    rows = [
        ("Controller.step(q, qd, t, dt, tau)", lambda: ctl.step(q, qd, 0.0, dt, tau)),
        ("Controller.step(q, qd, t, dt, out=tau)", lambda: ctl.step(q, qd, 0.0, dt, out=tau)),
        ("Controller.step(q, qd, t, dt)", lambda: ctl.step(q, qd, 0.0, dt)),
        ("Controller.step(lists)", lambda: ctl.step(ql, qdl, 0.0, dt)),
        ("Plant.step(tau)", lambda: plant.step(tau)),
        ("Plant.q", lambda: plant.q),
        ("Controller.dof (a property)", lambda: ctl.dof),
        ("numpy.zeros(n)", lambda: np.zeros(ctl.dof)),
        ("an empty Python call", noop),
    ]
    print(f"{path} ({ctl.dof} joints)")
    for name, stmt in rows:
        print(f"  {name:<42} {best(stmt):7.3f} us")
