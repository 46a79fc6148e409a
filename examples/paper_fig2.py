#!/usr/bin/env python3
"""Redraw the MOMAV paper's Fig. 2 with matplotlib from the Python API: flight
efficiency X1 (top row) and X2 (bottom row) over roll and pitch for the five
drones with rotating arms (tetrahedron, octahedron, cube, hexagon, square).

    cmake --build build && PYTHONPATH=build/python /usr/bin/python3 examples/paper_fig2.py
    # -> results/fig2_python.png, and the table of minima and maxima on stdout

The colour scales are the paper's (X1 0.6..1.0, X2 0.3..1.0, viridis), as in
`momav plot --composite` (results/fig2_rotating_arms.png).
"""
import argparse
import os

import matplotlib

if not os.environ.get("DISPLAY") and not os.environ.get("MPLBACKEND"):
    matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import momav  # noqa: E402

CONFIGURATIONS = [("tet_rot", "A: tetrahedron"), ("oct_rot", "B: octahedron (MOMAV)"), ("cub_rot", "C: cube"),
                  ("hex_rot", "D: hexagon"), ("sqr_rot", "E: square")]
SCALES = {"X1": (0.6, 1.0), "X2": (0.3, 1.0)}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--grid", default="paper", help="roll-pitch grid: paper (2 degree steps) or paper:STEP_DEG")
    ap.add_argument("--out", default="results/fig2_python.png", help="output image (png, pdf, svg)")
    args = ap.parse_args()

    fig, axes = plt.subplots(2, len(CONFIGURATIONS), figsize=(3.2 * len(CONFIGURATIONS), 6.6), constrained_layout=True)
    print(f"{'geometry':<10} {'X1min':>6} {'X1max':>6} {'X2min':>6} {'X2max':>6}")
    images = {}
    for col, (name, label) in enumerate(CONFIGURATIONS):
        r = momav.efficiency(momav.load_airframe(name), grid=args.grid)
        if not r.rows:
            raise SystemExit("paper_fig2.py: --grid must be a roll-pitch grid (paper or paper:STEP)")
        s = r.summary()
        print(f"{name:<10} {s['X1']['min']:6.3f} {s['X1']['max']:6.3f} {s['X2']['min']:6.3f} {s['X2']['max']:6.3f}")
        # Rows of the map are roll values, columns pitch values (both -180..180 degrees).
        roll = r.roll_deg.reshape(r.rows, r.cols)[:, 0]
        pitch = r.pitch_deg.reshape(r.rows, r.cols)[0, :]
        for row, metric in enumerate(("X1", "X2")):
            ax = axes[row, col]
            values = getattr(r, metric).reshape(r.rows, r.cols)
            lo, hi = SCALES[metric]
            images[metric] = ax.pcolormesh(roll, pitch, values.T, cmap="viridis", vmin=lo, vmax=hi, shading="nearest")
            ax.set_aspect("equal")
            ax.set_xticks([-180, -90, 0, 90, 180])
            ax.set_yticks([-180, -90, 0, 90, 180])
            ax.set_xlabel("roll φ (deg)")
            if col == 0:
                ax.set_ylabel("pitch θ (deg)")
            ax.set_title(f"{label}\n{metric} ∈ [{np.nanmin(values):.2f}, {np.nanmax(values):.2f}]"
                         if row == 0 else f"{metric} ∈ [{np.nanmin(values):.2f}, {np.nanmax(values):.2f}]",
                         fontsize=10)
    for row, metric in enumerate(("X1", "X2")):
        fig.colorbar(images[metric], ax=axes[row, :], shrink=0.9, label=metric)
    fig.suptitle("Flight efficiency X1, X2 over orientation: drones with rotating arms (paper Fig. 2)")
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    tmp = args.out + ".tmp" + os.path.splitext(args.out)[1]
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, args.out)  # never a half-written figure
    print(f"written {args.out}")


if __name__ == "__main__":
    main()
