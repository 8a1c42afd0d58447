#!/usr/bin/env bash
# bisect_contact_speed.sh — find the impact speed up to which a csph contact formulation
# keeps the interpenetration under half a particle spacing (issue 12, item 2).
#
# Usage:
#   bisect_contact_speed.sh CSPH CONFIG H [FORMULATION]
#     CSPH         path to the csph binary
#     CONFIG       configs/rod_impact.json (two rods, each at +-V toward the other)
#                  or configs/ball_plate.json (ball at [0,-V] onto the plate); any config
#                  whose file name contains "rod" is treated as the rods case, else ball-plate
#     H            smoothing length / spacing scale, resolution.h in metres (e.g. 2e-4)
#     FORMULATION  contact.formulation, default "paper"
#
# Environment knobs (defaults in brackets):
#   OUT_DIR     where run directories and results.tsv go [./runs]
#   COARSE      coarse sweep speeds, m/s ["10 30 100 300 1000"]
#   RATIO       stop bisecting when fail/hold <= RATIO [1.1: a +-10 % bracket such as "holds at 150, fails at 165"]
#   END_S       simulated end time [3e-6 rods, 3e-5 ball-plate]
#   EXT_END_S   rods only: if a run HOLDS but its max overlap occurred after 0.75*END_S,
#               it is re-run to EXT_END_S and that result is used [5e-6]; "" disables.
#               (A failing run needs no extension: the maximum over a longer run of the
#               same trajectory can only be larger.)
#   SWEEP_ALL   1: run every coarse speed even after a failure (checks monotonicity) [1]
#   SPEEDS      if set, just run these speeds (no sweep/bisection), e.g. for comparisons
#
# Criterion: summary.json contact.max_overlap_spacings < 0.5  -> "holds".
# Bisection: coarse sweep first; the bracket is [highest holding speed below the lowest
# failing speed, lowest failing speed]; then geometric midpoints sqrt(lo*hi) until
# hi/lo <= RATIO.  Each run appends one row to $OUT_DIR/results.tsv.
# Always single-threaded (OMP_NUM_THREADS=1, threads=1): the machine is shared.
set -euo pipefail

CSPH=${1:?csph path}; CONFIG=${2:?config}; H=${3:?h in m}; FORM=${4:-paper}
OUT_DIR=${OUT_DIR:-runs}
COARSE=${COARSE:-"10 30 100 300 1000"}
RATIO=${RATIO:-1.1}
mkdir -p "$OUT_DIR"
TSV="$OUT_DIR/results.tsv"
[[ -f $TSV ]] || printf 'case\tformulation\th_m\tv_mps\tend_s\tmax_overlap_spacings\tmax_overlap_time_s\tat_r_m\tat_z_m\tbody\tverdict\tstatus\tenergy_max_rel_err\tescaped_max\twall_s\n' > "$TSV"

if [[ $(basename "$CONFIG") == *rod* ]]; then
  CASE=rod; END_S=${END_S:-3e-6}; EXT_END_S=${EXT_END_S-5e-6}
else
  CASE=ball_plate; END_S=${END_S:-3e-5}; EXT_END_S=""
fi
TAG="${CASE}_h${H}_${FORM}"

# run_one V END -> runs csph, appends a row to results.tsv, echoes "VERDICT overlap tmax"
run_one() {
  local V=$1 END=$2 dir args
  dir="$OUT_DIR/${TAG}_v${V}_t${END}"
  args=(run "$CONFIG" --out "$dir" --overwrite --no-render --quiet
        --set threads=1 --set resolution.h="$H" --set time.dt_s=null --set time.cfl=0.3
        --set time.end_s="$END" --set "contact.formulation=\"$FORM\"" --set 'checks=[]')
  if [[ $CASE == rod ]]; then
    args+=(--set "bodies.0.velocity=[0,$V]" --set "bodies.1.velocity=[0,-$V]"
           --set output.frame_interval_s=1e-6 --set output.history_interval_s=2e-8)
  else
    args+=(--set "bodies.0.velocity=[0,-$V]" --set output.frame_interval_s=1e-5)
  fi
  local t0=$SECONDS
  OMP_NUM_THREADS=1 "$CSPH" "${args[@]}" > "$dir.log" 2>&1 || true
  local wall=$((SECONDS - t0)) S="$dir/summary.json"
  if [[ ! -f $S ]]; then
    printf '%s\t%s\t%s\t%s\t%s\tNA\tNA\tNA\tNA\tNA\tERROR\tno_summary\tNA\tNA\t%s\n' \
      "$CASE" "$FORM" "$H" "$V" "$END" "$wall" >> "$TSV"
    echo "FAIL NA NA"; return
  fi
  local ov tm row verdict
  ov=$(jq -r '.contact.max_overlap_spacings // 1e9' "$S")
  tm=$(jq -r '.contact.max_overlap_time_s // 0' "$S")
  verdict=$(awk -v o="$ov" 'BEGIN{print (o < 0.5) ? "holds" : "FAILS"}')
  row=$(jq -r --arg c "$CASE" --arg f "$FORM" --arg h "$H" --arg v "$V" --arg e "$END" --arg vd "$verdict" \
    '[$c,$f,$h,$v,$e,.contact.max_overlap_spacings,.contact.max_overlap_time_s,
      (.contact.max_overlap_at_m[0]//null),(.contact.max_overlap_at_m[1]//null),.contact.max_overlap_body,
      $vd,.status,.energy.max_relative_error,.escaped_particles.max,.wall_seconds] | map(tostring) | @tsv' "$S")
  echo "$row" >> "$TSV"
  [[ $verdict == holds ]] && echo "HOLD $ov $tm" || echo "FAIL $ov $tm"
}

# test V -> 0 if holds (after a possible extension of a late-maximum run), 1 if fails
test_speed() {
  local V=$1 r ov tm
  read -r r ov tm < <(run_one "$V" "$END_S")
  echo "  v=$V end=$END_S: $r overlap=$ov spacings at t=$tm" >&2
  if [[ $r == HOLD && -n $EXT_END_S ]] && awk -v t="$tm" -v e="$END_S" 'BEGIN{exit !(t > 0.75*e)}'; then
    read -r r ov tm < <(run_one "$V" "$EXT_END_S")
    echo "  v=$V end=$EXT_END_S (extended): $r overlap=$ov spacings at t=$tm" >&2
  fi
  [[ $r == HOLD ]]
}

echo "== $TAG  ($CONFIG)" >&2
if [[ -n ${SPEEDS:-} ]]; then
  for V in $SPEEDS; do test_speed "$V" || true; done
  exit 0
fi

# coarse sweep (ascending)
lo=""; hi=""
# every sweep speed is run (to see whether the overlap is monotone in speed); the bracket is
# taken below the LOWEST failing sweep speed. SWEEP_ALL=0 stops at the first failure.
for V in $(tr ' ' '\n' <<<"$COARSE" | sort -g); do
  if test_speed "$V"; then
    if [[ -z $hi ]]; then lo=$V; fi
  else
    if [[ -z $hi ]]; then hi=$V; fi
    if [[ ${SWEEP_ALL:-1} == 0 ]]; then break; fi
  fi
done
if [[ -z $hi ]]; then echo "RESULT $TAG holds up to $lo (every sweep speed holds)"; exit 0; fi
if [[ -z $lo ]]; then echo "RESULT $TAG fails already at $hi (lowest sweep speed)"; exit 0; fi

# geometric bisection (speeds rounded to 3 significant figures)
while awk -v a="$lo" -v b="$hi" -v r="$RATIO" 'BEGIN{exit !(b/a > r)}'; do
  mid=$(awk -v a="$lo" -v b="$hi" 'BEGIN{printf "%.3g", sqrt(a*b)}')
  if test_speed "$mid"; then lo=$mid; else hi=$mid; fi
done
echo "RESULT $TAG holds at $lo, fails at $hi"
