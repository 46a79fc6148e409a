#!/usr/bin/env python3
"""The speed check of the Python module: momav.efficiency on the paper's ten
configurations (2 degree grid), timed as `momav bench efficiency` times the
same sweep in C++, and the ratio of the two.

    PYTHONPATH=build/python /usr/bin/python3 python/bench_efficiency.py [--repeat 5] [--threads 0]

Both report the best wall time of --repeat runs of the whole sweep (airframes
loaded once, before timing; the Python run includes building the result
arrays), and the CPU time per sweep (all threads; for the CLI, its process
total / repeats, startup included), which a loaded machine disturbs less.
"""
import argparse
import json
import os
import pathlib
import resource
import subprocess
import time

import momav

PAPER = ["tet_rot", "oct_rot", "cub_rot", "hex_rot", "sqr_rot", "oct_fix", "cub_fix", "odar_fix", "o7p_fix", "hex_fix"]
REPO = pathlib.Path(__file__).resolve().parents[1]


def python_times(repeat, threads, grid):
    frames = [momav.load_airframe(n) for n in PAPER]
    times, cpu, checksum = [], [], 0.0
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        for af in frames:
            s = momav.efficiency(af, grid=grid, threads=threads).summary()
            checksum += s["X1"]["min"] + s["X2"]["min"]
        times.append(time.perf_counter() - t0)
        cpu.append(time.process_time() - c0)
    return min(times), min(cpu)


def cli_times(exe, repeat, threads, grid):
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    out = subprocess.run([exe, "bench", "efficiency", "--repeat", str(repeat), "--threads", str(threads), "--grid",
                          grid, "--json"], check=True, capture_output=True, text=True, cwd=REPO).stdout
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (r1.ru_utime - r0.ru_utime + r1.ru_stime - r0.ru_stime) / repeat
    return json.loads(out)["wall_time_s_best"], cpu


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=0)
    ap.add_argument("--grid", default="paper")
    ap.add_argument("--rounds", type=int, default=3, help="alternating rounds of the two (the best counts)")
    ap.add_argument("--momav", default=os.environ.get("MOMAV_EXE", str(REPO / "build" / "momav")),
                    help="the CLI, for `momav bench efficiency` (skipped if absent)")
    args = ap.parse_args()
    # Interleave the two so both see the same machine load.
    cli, py = [], []
    for _ in range(args.rounds):
        if os.path.exists(args.momav):
            cli.append(cli_times(args.momav, args.repeat, args.threads, args.grid))
        py.append(python_times(args.repeat, args.threads, args.grid))
    py_wall, py_cpu = min(t[0] for t in py), min(t[1] for t in py)
    print(f"python momav.efficiency, 10 configurations, grid {args.grid}: wall best {py_wall:.4f} s, "
          f"CPU {py_cpu:.4f} s per sweep")
    if cli:
        cli_wall, cli_cpu = min(t[0] for t in cli), min(t[1] for t in cli)
        print(f"momav bench efficiency:                            wall best {cli_wall:.4f} s, "
              f"CPU {cli_cpu:.4f} s per sweep")
        print(f"python / C++: wall {py_wall / cli_wall:.3f}, CPU {py_cpu / cli_cpu:.3f}")


if __name__ == "__main__":
    main()
