#!/usr/bin/env python3
"""Error-vs-time curves from BenchmarkRendering's rendering_error_time.csv.

One panel per dataset, one curve per method (Analytic, Numerical,
PointSampled, TF_2D); each point is one sample distance (labelled in voxels).
x: median frame time (s), y: RMSE against the CPU reference (log-log).

    /usr/bin/python3 Benchmarks/plot_rendering.py rendering_error_time.csv [out.png]
"""
import csv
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
    markers = {"Analytic": "o", "Numerical": "s", "PointSampled": "^", "TF_2D": "D"}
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


def main():
    if len(sys.argv) < 2:
        print(__doc__)
        return 1
    out = sys.argv[2] if len(sys.argv) > 2 else "rendering_error_time.png"
    plot(read_rows(sys.argv[1]), out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
