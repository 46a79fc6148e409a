#!/usr/bin/env bash
# The main job: the efficiency analysis of the paper's ten configurations on
# the paper's grid, written to results/ (CSV maps, summary JSON), the paper's
# two composite figures regenerated, and one render per airframe.
set -euo pipefail
cd "$(dirname "$0")/.."
PAPER="tet_rot oct_rot cub_rot hex_rot sqr_rot oct_fix cub_fix odar_fix o7p_fix hex_fix"
mkdir -p results
build/momav efficiency $PAPER --grid paper --out results
build/momav -q efficiency $PAPER --grid paper --out results --no-csv --json > results/efficiency_summary.json.tmp
mv results/efficiency_summary.json.tmp results/efficiency_summary.json
build/momav plot results/efficiency_{tet_rot,oct_rot,cub_rot,hex_rot,sqr_rot}.csv --composite fig2_rotating_arms \
  --title "Flight efficiency X1, X2 over orientation: drones with rotating arms (paper Fig. 2)" --out results
build/momav plot results/efficiency_{oct_fix,cub_fix,odar_fix,o7p_fix,hex_fix}.csv --composite fig3_fixed_tilt_arms \
  --title "Flight efficiency X1, X2 over orientation: drones with fixed-tilt arms (paper Fig. 3)" --out results
build/momav render $PAPER momav --out results
# Beyond the paper: MOMAV (13 N motors, 2.5 kg) with any one motor out, maps side by side
# (exit 3 would mean some single failure cannot hover somewhere: a valid answer, not an error).
build/momav faults momav --out results || [ $? -eq 3 ]
