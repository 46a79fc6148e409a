#!/usr/bin/env bash
# The main job: the efficiency analysis of the paper's ten configurations on
# the paper's grid, written to results/ (CSV maps + summary JSON).
set -euo pipefail
cd "$(dirname "$0")/.."
PAPER="tet_rot oct_rot cub_rot hex_rot sqr_rot oct_fix cub_fix odar_fix o7p_fix hex_fix"
mkdir -p results
build/momav efficiency $PAPER --grid paper --out results
build/momav -q efficiency $PAPER --grid paper --out results --json > results/efficiency_summary.json.tmp
mv results/efficiency_summary.json.tmp results/efficiency_summary.json
