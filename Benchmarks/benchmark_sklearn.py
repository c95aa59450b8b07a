#!/usr/bin/env python3
"""Compare the greedy-EM mixtures of BenchmarkFoundation with scikit-learn.

Usage: benchmark_sklearn.py <output dir of BenchmarkFoundation> [subsample] [kmin] [kmax]

Reads engine_features.npy (value, gradient magnitude per voxel, all voxels),
engine_histogram.csv (range and bin widths h0, h1) and engine_mixtures.csv.
Both models are scored by their mean log-likelihood per voxel in feature
units, on all voxels and on the voxels off the (0, 0) air point mass.

scikit-learn's GaussianMixture (full covariance) is fitted on a random
subsample of voxels (default 500,000) in BIN units (features / h), with
reg_covar = 1/12: the same covariance floor diag(h^2/12) as our EM on the
histogram. Log-likelihoods in bin units are converted back to feature units
by subtracting log(h0 h1). Writes sklearn_comparison.csv next to the inputs.
"""
import csv
import os
import sys
import time

import numpy as np
from sklearn.mixture import GaussianMixture


def log_density(x, weights, means, covariances):
    """log sum_j w_j N(x | mu_j, Sigma_j) for rows of x (feature units)."""
    logs = []
    for w, mu, cov in zip(weights, means, covariances):
        inv = np.linalg.inv(cov)
        d = x - mu
        maha = np.einsum("ni,ij,nj->n", d, inv, d)
        logs.append(np.log(w) - 0.5 * maha - np.log(2 * np.pi) - 0.5 * np.log(np.linalg.det(cov)))
    return np.logaddexp.reduce(np.stack(logs), axis=0)


def read_mixtures(path):
    mixtures = {}
    with open(path) as f:
        for row in csv.DictReader(f):
            key = (row["mode"], int(row["k"]))
            m = mixtures.setdefault(key, {"w": [], "mu": [], "cov": [], "ms": float(row["time_ms"])})
            m["w"].append(float(row["weight"]))
            m["mu"].append([float(row["mean0"]), float(row["mean1"])])
            c01 = float(row["cov01"])
            m["cov"].append([[float(row["cov00"]), c01], [c01, float(row["cov11"])]])
    return mixtures


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "."
    subsample = int(sys.argv[2]) if len(sys.argv) > 2 else 500_000
    kmin = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    kmax = int(sys.argv[4]) if len(sys.argv) > 4 else 6
    x = np.load(os.path.join(out, "engine_features.npy")).astype(np.float64)
    with open(os.path.join(out, "engine_histogram.csv")) as f:
        hist = next(csv.DictReader(f))
    h = np.array([float(hist["h0"]), float(hist["h1"])])
    log_bin_area = np.log(h[0] * h[1])
    off_air = ~((x[:, 0] == 0) & (x[:, 1] == 0))
    print(f"{len(x)} voxels, {100 * (1 - off_air.mean()):.1f}% at (0, 0); bin widths {h[0]:.6g} x {h[1]:.6g}")

    mixtures = read_mixtures(os.path.join(out, "engine_mixtures.csv"))
    rng = np.random.default_rng(0)
    sample = x[rng.choice(len(x), size=min(subsample, len(x)), replace=False)] / h

    rows = []
    header = f"{'model':<28}{'k':>3}{'time ms':>12}{'LL/voxel':>12}{'LL off air':>12}"
    print(header)
    for k in range(kmin, kmax + 1):
        for mode in ("one-round", "multi-round"):
            m = mixtures.get((mode, k))
            if not m:
                continue
            ll = log_density(x, np.array(m["w"]), np.array(m["mu"]), np.array(m["cov"]))
            rows.append((f"greedy EM {mode}", k, m["ms"], ll.mean(), ll[off_air].mean()))
            print(f"{rows[-1][0]:<28}{k:>3}{m['ms']:>12.1f}{rows[-1][3]:>12.4f}{rows[-1][4]:>12.4f}")
        gmm = GaussianMixture(n_components=k, covariance_type="full", reg_covar=1.0 / 12, random_state=0)
        start = time.perf_counter()
        gmm.fit(sample)
        ms = 1000 * (time.perf_counter() - start)
        ll = gmm.score_samples(x / h) - log_bin_area
        rows.append((f"sklearn {len(sample)} voxels", k, ms, ll.mean(), ll[off_air].mean()))
        print(f"{rows[-1][0]:<28}{k:>3}{ms:>12.1f}{rows[-1][3]:>12.4f}{rows[-1][4]:>12.4f}")
    with open(os.path.join(out, "sklearn_comparison.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["model", "k", "time_ms", "mean_loglik_per_voxel", "mean_loglik_off_air"])
        w.writerows(rows)


if __name__ == "__main__":
    main()
