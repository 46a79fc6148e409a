#!/usr/bin/env python3
"""The speed check of the Python module: momav.efficiency on the paper's ten
configurations (2 degree grid), timed as `momav bench efficiency` times the
same sweep in C++, and the ratio of the two.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_efficiency.py [--repeat 5] [--threads 0]

Both report the best of --repeat runs of the whole sweep (airframes loaded
once, before timing). The Python run includes building the result arrays.
"""
import argparse
import json
import os
import pathlib
import subprocess
import time

import momav

PAPER = ["tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot", "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"]
REPO = pathlib.Path(__file__).resolve().parents[1]


def python_times(repeat, threads, grid):
    frames = [momav.load_airframe(n) for n in PAPER]
    times, checksum = [], 0.0
    for _ in range(repeat):
        t0 = time.perf_counter()
        for af in frames:
            s = momav.efficiency(af, grid=grid, threads=threads).summary()
            checksum += s["X1"]["min"] + s["X2"]["min"]
        times.append(time.perf_counter() - t0)
    return sorted(times)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--grid", default="paper")
    ap.add_argument("--momav", default=os.environ.get("MOMAV_EXE", str(REPO / "build" / "momav")),
                    help="the CLI, for `momav bench efficiency` (skipped if absent)")
    args = ap.parse_args()
    # Interleave the two so both see the same machine load.
    cli_best, py_best = [], []
    for _ in range(2):
        if os.path.exists(args.momav):
            out = subprocess.run([args.momav, "bench", "efficiency", "--repeat", str(args.repeat), "--threads",
                                  str(args.threads), "--grid", args.grid, "--json"], check=True, capture_output=True,
                                 text=True, cwd=REPO).stdout
            cli_best.append(json.loads(out)["wall_time_s_best"])
        py_best.append(python_times(args.repeat, args.threads, args.grid)[0])
    py = min(py_best)
    print(f"python momav.efficiency, 10 configurations, grid {args.grid}: best {py:.3f} s")
    if cli_best:
        cli = min(cli_best)
        print(f"momav bench efficiency:                            best {cli:.3f} s")
        print(f"python / C++: {py / cli:.3f}")


if __name__ == "__main__":
    main()
