#!/usr/bin/env python3
"""Markdown tables for docs/performance.md from impnav_bench's JSON output.

    build/release/bench/impnav_bench --benchmark_repetitions=5 --benchmark_min_time=0.1 \
        --benchmark_enable_random_interleaving=true \
        --benchmark_out=bench.json --benchmark_out_format=json
    python3 bench/perf_table.py bench.json

Prints, per benchmark, the median over the repetitions of the wall-clock and the CPU time per
iteration [ns], the spread (min-max of the CPU time over the repetitions), and the ratio of
MuJoCo's mj_step on the same arm to it (mj_step / benchmark, from the medians of the CPU times:
how many times faster than mj_step).
"""
import json
import statistics
import sys
from collections import OrderedDict


def main(path):
    with open(path) as f:
        data = json.load(f)
    runs = OrderedDict()
    for b in data["benchmarks"]:
        if b.get("run_type") != "iteration" or b.get("error_occurred"):
            continue
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        r = runs.setdefault(b["run_name"], {"real": [], "cpu": []})
        r["real"].append(b["real_time"] * scale)
        r["cpu"].append(b["cpu_time"] * scale)
    med = {k: (statistics.median(v["real"]), statistics.median(v["cpu"]), min(v["cpu"]),
               max(v["cpu"]), len(v["cpu"])) for k, v in runs.items()}

    def mj_for(name):
        arm = "elbow3" if "elbow3" in name else ("planar2" if "planar2" in name else None)
        if arm is None:
            return None
        key = f"BM_MjStep_{arm}" + ("_rk4" if name.endswith("_rk4") or "_rk4_" in name else "")
        return med.get(key)

    # the order of docs/performance.md: by group, then as registered
    groups = ["BM_ClosedLoopStep", "BM_ControlStep_elbow3_10", "BM_ControlStep_planar2",
              "BM_PlantStep_elbow3", "BM_PlantStep_planar2", "BM_MjStep", "BM_ArmTerms",
              "BM_ForwardDynamics", "BM_MassMatrix", "BM_KDL_elbow3", "BM_KDL_planar2",
              "BM_ControlStep_elbow3_0", "BM_ControlStep_elbow3_obstacles", "BM_Simulate"]

    def order(name):
        for i, g in enumerate(groups):
            if name.startswith(g):
                n = name.split("/")[-1]
                return (i, int(n) if n.isdigit() else -1, name)
        return (len(groups), 0, name)

    med = OrderedDict(sorted(med.items(), key=lambda kv: order(kv[0])))
    ctx = data.get("context", {})
    print(f"<!-- {ctx.get('date', '')} host={ctx.get('host_name', '')} "
          f"cpus={ctx.get('num_cpus', '')} mhz={ctx.get('mhz_per_cpu', '')} "
          f"load={ctx.get('load_avg', '')} -->")
    print("| benchmark | CPU time [ns] (median) | min–max [ns] | wall time [ns] (median) "
          "| mj_step / this |")
    print("|---|---:|---:|---:|---:|")
    for name, (real, cpu, lo, hi, n) in med.items():
        mj = mj_for(name)
        per_step = not name.startswith(("BM_MjStep", "BM_Simulate"))
        ratio = f"{mj[1] / cpu:.1f}×" if mj and per_step else ""
        print(f"| `{name}` | {cpu:.1f} | {lo:.1f}–{hi:.1f} | {real:.1f} | {ratio} |")
    print(f"\n{n} repetitions each.")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "bench.json")
