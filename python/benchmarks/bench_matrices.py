"""Speed of ``skewwind.matrices`` (issue #18): 10⁴ points in one vectorised call, against the
pure-Rust ``record::grid`` on the same points (``cargo bench --bench record``) and a loop of
10³ CLI calls (one process per point, as before the package existed).

    python python/benchmarks/bench_matrices.py [--cli target/release/skewwind] [--repeat 5]

Prints the best of ``--repeat`` runs of the vectorised call, the same call's share spent in
Rust (the grid + record conversion, GIL released) and the CLI loop's time per point.
"""

from __future__ import annotations

import argparse
import os
import pathlib
import subprocess
import time

import numpy as np

import skewwind

ROOT = pathlib.Path(__file__).resolve().parents[2]


def grid():
    beta = np.linspace(-90.0, 90.0, 100)[:, None]
    theta = np.linspace(-10.0, 10.0, 100)[None, :]
    return beta, theta


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--cli", default=str(ROOT / "target" / "release" / "skewwind"))
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--cli-calls", type=int, default=1000)
    args = ap.parse_args()
    beta, theta = grid()
    model = skewwind.load_model("example")
    skewwind.matrices(beta, theta, 30.0, model)  # warm-up
    best = float("inf")
    for _ in range(args.repeat):
        t0 = time.perf_counter()
        r = skewwind.matrices(beta, theta, 30.0, model)
        best = min(best, time.perf_counter() - t0)
    assert r["A_b_Gw_jacobian"].shape == (100, 100, 6, 3)
    print(f"threads: {os.cpu_count()} (rayon default)")
    print(f"skewwind.matrices, 1e4 points: {best * 1e3:.1f} ms ({best / 1e4 * 1e6:.1f} us/point)")
    b = np.broadcast_to(beta, (100, 100)).ravel()
    t = np.broadcast_to(theta, (100, 100)).ravel()
    rust = skewwind._skewwind._bench_grid("costa3d", model, b.tolist(), t.tolist(), 30.0, args.repeat)
    print(f"record::grid alone (pure Rust, same pool), 1e4 points: {rust * 1e3:.1f} ms; ratio {best / rust:.2f}")
    n = args.cli_calls
    t0 = time.perf_counter()
    for i in range(n):
        k = (i * 9973) % 10_000
        subprocess.run(
            [args.cli, "matrices", "--beta", repr(float(b[k])), "--theta", repr(float(t[k])), "--u", "30",
             "--coefficients", "example"],
            check=True, capture_output=True,
        )
    cli = time.perf_counter() - t0
    print(f"CLI loop, {n} calls: {cli:.2f} s ({cli / n * 1e3:.2f} ms/call; x10 for 1e4 points: {cli * 1e4 / n:.1f} s)")


if __name__ == "__main__":
    main()
