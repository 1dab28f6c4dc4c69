"""Reproduce the golden flutter table ``golden/flutter_derivatives_theta_0.snap`` from Python.

The table is ``skewwind flutter --coefficients example --theta 0``: the 18 k-free flutter
derivatives of costa3d (from the AD Jacobians, eqs 104-108) and their difference to the
closed forms (eqs 109-117), beta = 0 ... 180 deg every 5 deg, U = 30 m/s. One vectorised
``skewwind.matrices`` call gives every row; the script prints the table's CSV rows in the
golden file's number format, compares them with the file, and, when matplotlib is installed
and ``--plot FILE`` is given, plots the derivatives against beta.

    python examples/flutter_table.py [--golden PATH] [--plot flutter.svg]

Exit status 0 when every row equals the golden file's.
"""

from __future__ import annotations

import argparse
import pathlib
import sys

import numpy as np

import skewwind

HERE = pathlib.Path(__file__).resolve().parent
GOLDEN = HERE.parent.parent / "golden" / "flutter_derivatives_theta_0.snap"

#: The derivatives in the table's column order (eqs 107-108), with their k-scaling.
NAMES = [f"{g}{i}" for g in "PHA" for i in range(1, 7)]
K_SQUARED = {3, 4, 6}


def sig10(x: float) -> str:
    """10 significant digits, ``0`` for an exact zero (the golden tables' format)."""
    if x == 0.0:
        return "0"
    mantissa, exponent = f"{x:.9e}".split("e")
    return f"{mantissa}e{int(exponent)}"


def table_rows(theta_deg: float = 0.0, step: float = 5.0):
    """The table's CSV rows (beta_deg first) and the derivatives by name, from one call."""
    beta = np.arange(0.0, 180.0 + step / 2, step)
    r = skewwind.matrices(beta, theta_deg, 30.0, "example")
    fd = r["flutter_derivatives"]
    jac = np.array([fd[n]["jacobian"] for n in NAMES]).T  # (n_beta, 18)
    cf = np.array([fd[n]["closed_form"] for n in NAMES]).T
    scale = np.abs(jac).max()

    def clean(x):
        return 0.0 if abs(x) < 1e-12 * scale else x

    rows = []
    for i, b in enumerate(beta):
        cells = [f"{b:g}"]
        for j in range(18):
            cells.append(sig10(clean(jac[i, j])))
            cells.append("" if np.isnan(cf[i, j]) else sig10(clean(jac[i, j] - cf[i, j])))
        rows.append(",".join(cells))
    return beta, rows, {n: jac[:, j] for j, n in enumerate(NAMES)}


def golden_rows(path: pathlib.Path):
    lines = path.read_text(encoding="utf-8").splitlines()
    start = next(i for i, line in enumerate(lines) if line.startswith("beta_deg,"))
    return [line for line in lines[start + 1 :] if line.strip()]


def plot(beta, derivs, out):
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no plot", file=sys.stderr)
        return False
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharex=True)
    for ax, g in zip(axes, "PHA"):
        for i in range(1, 7):
            n = f"{g}{i}"
            k = "k^2" if i in K_SQUARED else "k"
            ax.plot(beta, derivs[n], label=f"${k}{g}_{i}^*$")
        ax.set_xlabel("beta (deg)")
        ax.set_title(f"{g}* (costa3d, example model, theta = 0)")
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out)
    return True


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--golden", type=pathlib.Path, default=GOLDEN)
    ap.add_argument("--plot", metavar="FILE", help="plot the derivatives against beta")
    args = ap.parse_args(argv)
    beta, rows, derivs = table_rows()
    want = golden_rows(args.golden)
    bad = [(a, b) for a, b in zip(rows, want) if a != b]
    for a, b in bad[:3]:
        print(f"differs:\n  python: {a}\n  golden: {b}", file=sys.stderr)
    if len(rows) != len(want) or bad:
        print(f"{len(bad)} of {len(want)} rows differ ({len(rows)} computed)", file=sys.stderr)
        return 1
    print(f"all {len(rows)} rows equal {args.golden.name}")
    if args.plot:
        plot(beta, derivs, args.plot)
    return 0


if __name__ == "__main__":
    sys.exit(main())
