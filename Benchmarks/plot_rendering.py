#!/usr/bin/env python3
"""Error-vs-time curves from BenchmarkRendering's rendering_error_time*.csv.

One panel per dataset, one curve per method (Analytic, Numerical,
PointSampled, Adaptive, TF_2D); each point is one sample distance (labelled
in voxels). x: median frame time (s), y: RMSE against the CPU reference
(log-log). Also prints, for each sample distance of the --mode method
(default Adaptive), how much longer every other method needs to reach the
same RMSE ("equal-RMSE speed-up"; times interpolated log-log along each
curve, "-" where a curve never gets there).

    /usr/bin/python3 Benchmarks/plot_rendering.py rendering_error_time.csv [out.png] [--mode M]
"""
import csv
import math
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    data = defaultdict(lambda: defaultdict(list))
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            data[row["dataset"]][row["method"]].append(
                (float(row["median_frame_s"]), float(row["rmse"]),
                 float(row["max_error"]), float(row["sample_distance_voxels"])))
    return data


def plot(data, out_path):
    datasets = sorted(data)
    fig, axes = plt.subplots(1, len(datasets), figsize=(6 * len(datasets), 4.5), squeeze=False)
    markers = {"Analytic": "o", "Numerical": "s", "PointSampled": "^", "Adaptive": "*",
               "TF_2D": "D"}
    for ax, name in zip(axes[0], datasets):
        for method, points in sorted(data[name].items()):
            points.sort(key=lambda p: p[3])
            times = [p[0] for p in points]
            errors = [max(p[1], 1e-6) for p in points]
            ax.plot(times, errors, marker=markers.get(method, "x"), label=method)
            for t, e, p in zip(times, errors, points):
                ax.annotate(f"{p[3]:g}", (t, e), textcoords="offset points", xytext=(3, 3),
                            fontsize=7)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("median frame time (s)")
        ax.set_ylabel("RMSE vs reference (RGBA)")
        ax.set_title(f"{name} (labels: sample distance, voxels)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.tight_layout()
    fig.savefig(out_path, dpi=120)
    print(f"wrote {out_path}")


def time_to_reach(points, target):
    """Least frame time at which a curve (points: time, rmse, ...) has RMSE <= target."""
    best = None
    pts = sorted(points, key=lambda p: p[3], reverse=True)  # coarse to fine
    for p in pts:
        if p[1] <= target:
            best = p[0] if best is None else min(best, p[0])
    for a, b in zip(pts, pts[1:]):
        (ta, ea), (tb, eb) = a[:2], b[:2]
        if min(ea, eb) <= target <= max(ea, eb) and ea != eb and min(ta, tb, ea, eb) > 0:
            w = (math.log(target) - math.log(ea)) / (math.log(eb) - math.log(ea))
            t = math.exp(math.log(ta) + w * (math.log(tb) - math.log(ta)))
            best = t if best is None else min(best, t)
    return best


def equal_rmse(data, mode):
    for name in sorted(data):
        if mode not in data[name]:
            continue
        others = [m for m in sorted(data[name]) if m != mode]
        print(f"\n{name}: time other methods need for {mode}'s RMSE, as a multiple of {mode}'s")
        print(f"  {'dist':>5} {'RMSE':>9} {'time s':>8} " + " ".join(f"{m:>12}" for m in others))
        for t, e, _, d in sorted(data[name][mode], key=lambda p: p[3]):
            cells = []
            for m in others:
                tm = time_to_reach(data[name][m], e)
                cells.append(f"{tm / t:12.2f}" if tm is not None and t > 0 else f"{'-':>12}")
            print(f"  {d:5g} {e:9.5f} {t:8.4f} " + " ".join(cells))


def main():
    args = [a for a in sys.argv[1:]]
    mode = "Adaptive"
    if "--mode" in args:
        i = args.index("--mode")
        mode = args[i + 1]
        del args[i:i + 2]
    if not args:
        print(__doc__)
        return 1
    out = args[1] if len(args) > 1 else "rendering_error_time.png"
    data = read_rows(args[0])
    plot(data, out)
    equal_rmse(data, mode)
    return 0


if __name__ == "__main__":
    sys.exit(main())
