#!/usr/bin/env python3
"""Run a scenario with impnav from Python and plot it (docs/python.md).

    PYTHONPATH=build/release/python python3 examples/python/run_and_plot.py \
        scenarios/thesis/fig4_3_4.yaml --png fig4_3_4.png

Runs the scenario (as `impnav run` does), prints its summary, then runs the same scenario again
as a closed loop written in Python (impnav.Controller + impnav.Plant) and checks that both agree.
With matplotlib (Debian: apt install python3-matplotlib) it draws the tool's path and the
clearance to the nearest obstacle against time into the --png file; without it, it says so and
draws nothing.
"""

import argparse
import sys

import numpy as np

import impnav


def python_loop(path):
    """The same run, one Controller.step and one Plant.step per dt; returns q per step."""
    ctl, plant = impnav.Controller(path), impnav.Plant(path)
    tau = np.zeros(ctl.dof)
    qs = []
    dt = ctl.dt  # a local: every attribute read is a call into the module
    steps = round(ctl.duration / dt)
    for k in range(steps + 1):
        q = plant.q
        qs.append(q)
        ctl.step(q, plant.qd, k * dt, dt, tau)  # tau written in place
        if k < steps:
            plant.step(tau)
    return np.array(qs)


def plot(result, png):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (apt install python3-matplotlib): no picture")
        return False
    tr = result.trajectory
    fig, (path_ax, clear_ax) = plt.subplots(1, 2, figsize=(10, 4))
    path_ax.plot(tr["x"], tr["y"], label="tool")
    path_ax.plot(tr["target_x"], tr["target_y"], "--", label="target")
    for ob in result.summary.get("obstacles", []):
        if "center" in ob and "radius" in ob:
            path_ax.add_patch(plt.Circle(ob["center"][:2], ob["radius"], color="grey", alpha=0.5))
    path_ax.set_xlabel("x [m]")
    path_ax.set_ylabel("y [m]")
    path_ax.set_aspect("equal")
    path_ax.legend()
    if np.isfinite(tr["clearance"]).any():
        clear_ax.plot(tr["t"], tr["clearance"])
    clear_ax.set_xlabel("t [s]")
    clear_ax.set_ylabel("clearance [m]")
    fig.suptitle(result.name)
    fig.tight_layout()
    fig.savefig(png)
    print(f"wrote {png}")
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("scenario", help="scenario YAML file")
    ap.add_argument("--out", help="also keep the run folder under this folder")
    ap.add_argument("--png", default="run.png", help="picture to write (needs matplotlib)")
    args = ap.parse_args()
    try:
        result = impnav.run(args.scenario, args.out)
    except ValueError as e:  # bad input: the CLI's message
        print(f"error: {e}", file=sys.stderr)
        return 2
    s = result.summary
    print(f"{result.name}: status {result.status}, reached {s['reached']}, "
          f"final error {s['final_error']:.3g} m, min clearance {s.get('min_clearance')}")
    if result.status == 0 and result.trajectory["q1"].size:
        qs = python_loop(args.scenario)
        ref = np.column_stack([result.trajectory[f"q{i + 1}"] for i in range(qs.shape[1])])
        if ref.shape == qs.shape:  # every step recorded (simulation.record_every 1)
            print(f"Python loop vs impnav.run: max |dq| = {np.abs(qs - ref).max():.3g} rad")
    plot(result, args.png)
    return 0 if result.status == 0 else 3


if __name__ == "__main__":
    sys.exit(main())
