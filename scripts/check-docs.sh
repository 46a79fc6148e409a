#!/bin/bash
# Re-runs the cheap measured numbers quoted in docs/ and checks that they still
# hold (counts and exact results; timings are not checked: the machine is shared).
# Usage: scripts/check-docs.sh [path/to/momav]   (ctest `docs_numbers` runs it).
# Each check prints the command, the number the doc quotes and the number now.
set -u
MOMAV=${1:-build/momav}
cd "$(dirname "$0")/.." || exit 1
fail=0
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

check() {  # check DOC DESCRIPTION EXPECTED ACTUAL
  if [ "$3" == "$4" ]; then
    echo "ok   $1: $2: $4"
  else
    echo "FAIL $1: $2: the doc says $3, the run gives $4"
    fail=1
  fi
}
jq_py() { /usr/bin/python3 -c "import json,sys; d=json.load(sys.stdin); print($1)"; }

# docs/figures.md: MOMAV with 5.5 N motors hovers at 2691 of 3721 orientations.
n=$("$MOMAV" -q feasibility momav --max-thrust 5.5 --grid paper:6 --no-margins --no-csv --json |
    jq_py "d['feasible']")
check docs/figures.md "momav feasibility momav --max-thrust 5.5 --grid paper:6 --no-margins: feasible orientations" 2691 "$n"

# docs/figures.md: push-only hex_fix: 3633 of 3721 orientations infeasible.
n=$("$MOMAV" -q efficiency hex_fix --unidirectional --grid paper:6 --no-csv --json |
    jq_py "d[0]['infeasible']")
check docs/figures.md "momav efficiency hex_fix --unidirectional --grid paper:6: infeasible orientations" 3633 "$n"

# docs/figures.md: the Fig. 2 min/max boxes of oct_rot (X1 0.82..0.99, X2 0.67..0.82).
v=$("$MOMAV" -q efficiency oct_rot --no-csv --json |
    jq_py "'%.2f..%.2f %.2f..%.2f' % (d[0]['X1']['min'], d[0]['X1']['max'], d[0]['X2']['min'], d[0]['X2']['max'])")
check docs/figures.md "momav efficiency oct_rot: X1 and X2 ranges" "0.82..0.99 0.67..0.82" "$v"

# docs/faults.md: MOMAV at 13 N and 2.5 kg survives every single and double motor failure.
"$MOMAV" -q faults momav --failures 2 --grid paper:10 --no-margins --json > "$tmp/f.json"
check docs/faults.md "momav faults momav --failures 2 --grid paper:10: exit status" 0 "$?"
v=$(jq_py "'%d of %d' % (d['pairs']['surviving'], d['pairs']['analysed'])" < "$tmp/f.json")
check docs/faults.md "momav faults momav --failures 2 --grid paper:10: pairs hovering everywhere" "15 of 15" "$v"

# docs/allocator.md: `momav validate momav`: run (a) 0 mismatches; run (b) 451 flagged, 43 not settled.
v=$("$MOMAV" validate momav --json --quiet |
    jq_py "'%d %d %d' % (d['mismatches'], d['as_configured']['mismatches'], d['as_configured']['not_settled'])")
check docs/allocator.md "momav validate momav: run (a) mismatches, run (b) flagged and not settled" "0 451 43" "$v"

# docs/sitl.md: the in-process orientation sweep (seed 1): orientation error mean 0.104 deg, position 15.5 mm.
{
  printf 't_s'; for k in $(seq 0 15); do printf ',ch%d' "$k"; done; printf ',link\n'
  for row in "0 0 0 0" "1 0 1 0" "3 1 1 0" "6 1 1 1" "56 0 1 0" "62 0 0 0" "63 0 0 0"; do
    set -- $row
    printf '%s' "$1"
    for k in $(seq 0 15); do
      case $k in 0) v=$2;; 9) v=$3;; 11) v=$4;; *) v=0.5;; esac
      printf ',%s' "$v"
    done
    printf ',1\n'
  done
} > "$tmp/sweep.csv"
v=$("$MOMAV" -q fly --sim --fast --remote-script "$tmp/sweep.csv" --json --no-log --seed 1 2>/dev/null |
    jq_py "'%.3f %.1f' % (d['orientation_error_deg']['mean'], d['position_error_mm']['mean'])")
check docs/sitl.md "momav fly --sim --fast --remote-script sweep.csv --seed 1: orientation (deg) and position (mm) error means" "0.104 15.5" "$v"

# docs/sitl.md: the arm-motor fit's RMS errors (needs ../shared and the board firmware).
log=../shared/reference/arm-actuator/steps-and-chirps.csv
if [ -f "$log" ] && ls "$(dirname "$MOMAV")"/firmware/libmomav_fw_mcu_servo.so >/dev/null 2>&1; then
  v=$("$MOMAV" -q arm-fit --log "$log" --json 2>/dev/null |
      jq_py "'%.4f %.4f; chirps 7/15 deg %.4f %.4f' % (d['firmware_rms_rad'], d['delay_model_rms_rad'], d['segments'][4]['firmware_rms_rad'], d['segments'][5]['firmware_rms_rad'])")
  check docs/sitl.md "momav arm-fit --log steps-and-chirps.csv: RMS firmware / delay model, firmware on the 7 and 15 deg chirps" "0.0259 0.0263; chirps 7/15 deg 0.0137 0.0322" "$v"
else
  echo "skip docs/sitl.md: arm-fit numbers (no ../shared/reference/arm-actuator or no board firmware in this build)"
fi

# docs/sizing.md: the catalog example (208 logs, 207 motor files, 206 with a voltage dependence, 0 rejected)
# and the ranking (312 candidates, 268 feasible, Lumenier RX2206-13 + 5x5.3 3-blade + 3S 5000 chosen, 14.8 min).
cat_dir=../shared/reference/thrust-stand-catalog
if [ -d "$cat_dir/rawdata" ]; then
  v=$("$MOMAV" motor catalog "$cat_dir/rawdata" --out "$tmp/catalog" --name-key "$cat_dir/name_key.csv" 2>&1 |
      grep -o '^[0-9]* logs: [0-9]* motor files ([0-9]* with a fitted voltage dependence), [0-9]* rejected')
  check docs/sizing.md "momav motor catalog ... --name-key ...: counts" \
    "208 logs: 207 motor files (206 with a fitted voltage dependence), 0 rejected" "$v"
  out=$("$MOMAV" size --geometry momav --mass 0.45 --catalog "$tmp/catalog" \
        --battery promodeler_2s_2500_liion lipo_3s_1500 lipo_3s_5000_hardcase --top 1 2>&1)
  v="$(echo "$out" | grep -o '[0-9]* candidates, [0-9]* feasible'); $(echo "$out" | grep CHOSEN | awk '{print $2, $3, $4, $5, $6, $7, $(NF-1)}')"
  check docs/sizing.md "momav size --geometry momav --mass 0.45 --catalog ... --battery ...: candidates and the chosen" \
    "312 candidates, 268 feasible; Lumenier RX2206-13 2000kv Lumenier 5x5.3 3-blade 14.8" "$v"
else
  echo "skip docs/sizing.md: catalog numbers (no ../shared/reference/thrust-stand-catalog)"
fi

exit $fail
