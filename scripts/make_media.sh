#!/usr/bin/env bash
# Makes the README's figures in media/ (listed in media/README.md) from two runs of the rod
# impact at the paper's resolution that it makes itself, with the project's own commands:
#
#   runs/rod_csph   configs/rod_impact.json (CSPH contact); about 4 min on 2 idle cores, 10-20 min
#                   on a busy machine, RSPH about half that
#   runs/rod_rsph   configs/rod_impact_rsph.json (conventional SPH), or rod_impact.json with
#                   --set 'contact.method="rsph"' where that file does not exist
#
# Usage: bash scripts/make_media.sh [--reuse]
#   --reuse   keep a run whose DIR/summary.json says "completed" instead of running it again
# Environment: CSPH (default build/csph), RUNS (default runs), MEDIA (default media).
# Runs one simulation at a time. Needs a built csph (cmake --build build -j2).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

CSPH=${CSPH:-build/csph}
RUNS=${RUNS:-runs}
MEDIA=${MEDIA:-media}
REUSE=0
for arg in "$@"; do
  case "$arg" in
    --reuse) REUSE=1 ;;
    -h|--help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_media.sh: unknown argument '$arg' (try --help)" >&2; exit 2 ;;
  esac
done
if [[ ! -x "$CSPH" ]]; then
  echo "make_media.sh: no csph executable at $CSPH (build it: cmake --build build -j2)" >&2
  exit 1
fi
mkdir -p "$RUNS" "$MEDIA"

# run DIR SCENE [csph run options…]: runs SCENE into DIR unless --reuse finds it completed.
run() {
  local dir=$1 scene=$2
  shift 2
  if [[ $REUSE == 1 && -f $dir/summary.json ]] && grep -q '"status": *"completed"' "$dir/summary.json"; then
    echo "== $dir: reusing the completed run"
    return
  fi
  echo "== $CSPH run $scene --out $dir${*:+ $*} --overwrite --quiet"
  local t0=$SECONDS
  "$CSPH" run "$scene" --out "$dir" "$@" --overwrite --quiet
  echo "   done in $((SECONDS - t0)) s"
}

run "$RUNS/rod_csph" configs/rod_impact.json
if [[ -f configs/rod_impact_rsph.json ]]; then
  run "$RUNS/rod_rsph" configs/rod_impact_rsph.json
else
  run "$RUNS/rod_rsph" configs/rod_impact.json --set 'contact.method="rsph"'
fi

CSPH_DIR=$RUNS/rod_csph
RSPH_DIR=$RUNS/rod_rsph

# Paper Fig. 6: axial velocity at the middle of each rod against 1D wave theory.
"$CSPH" plot "$CSPH_DIR" --y probe.left_mid.vz_mps --y probe.right_mid.vz_mps --theory rod1d \
  --title "Rod impact, CSPH: axial velocity at mid-rod (paper Fig. 6)" \
  --ylabel "axial velocity v_z at mid-rod [m/s]" --legend bottom-left --yrange -20 14 \
  --out "$MEDIA/rod_velocity_mid.png"

# Paper Fig. 7: axial stress at the middle of the left rod against 1D wave theory.
"$CSPH" plot "$CSPH_DIR" --y probe.left_mid.stress_zz_Pa --y probe.right_mid.stress_zz_Pa --theory rod1d \
  --title "Rod impact, CSPH: axial stress at mid-rod (paper Fig. 7)" \
  --ylabel "axial stress σ_zz at mid-rod [MPa]" --legend bottom-right \
  --out "$MEDIA/rod_stress_mid.png"

# Paper Fig. 8: mean axial velocity of each rod, CSPH and RSPH (theory: CSPH's separation).
"$CSPH" plot "$CSPH_DIR" "$RSPH_DIR" --label CSPH --label RSPH \
  --y left.mean_vz_mps --y right.mean_vz_mps --theory rod1d \
  --title "Rod impact: mean axial velocity of each rod, RSPH vs CSPH (paper Fig. 8)" \
  --ylabel "mean axial velocity of the rod [m/s]" --legend bottom-left --yrange -20 12 \
  --out "$MEDIA/rod_mean_velocity_rsph_vs_csph.png"

# Paper Fig. 9: axial velocity along the axis at 12 µs, both runs (points also as CSV).
"$CSPH" plot "$CSPH_DIR" "$RSPH_DIR" --label CSPH --label RSPH --profile-at 12us --y velocity.z \
  --theory rod1d --title "Rod impact: axial velocity along the axis at 12 µs (paper Fig. 9)" \
  --ylabel "axial velocity v_z [m/s]" --legend top-left \
  --out "$MEDIA/rod_velocity_profile_12us.png" --csv "$RUNS/rod_velocity_profile_12us.csv"

# A rendered frame: pressure of the CSPH run at 6 µs. Portrait (the rods are 40 mm by 2 mm), and
# a fixed ±200 MPa range: the run's own min/max is set by a few particles at the contact face.
"$CSPH" render "$CSPH_DIR" --field pressure --range -2e8 2e8 --size 560x1280
frame=$(awk -v t=6e-6 '
  /<DataSet/ { if (match($0, /timestep="[^"]*"/)) {
      ts = substr($0, RSTART + 10, RLENGTH - 11) + 0; d = ts - t; if (d < 0) d = -d;
      if (n == 0 || d < best) { best = d; k = n } n++ } }
  END { printf "%05d", k }' "$CSPH_DIR/frames.pvd")
cp "$CSPH_DIR/png/pressure_$frame.png" "$MEDIA/rod_pressure_csph_6us.png"
echo "csph render: copied $CSPH_DIR/png/pressure_$frame.png to $MEDIA/rod_pressure_csph_6us.png"

# RSPH and CSPH side by side at 10 µs, after the CSPH rods have separated.
"$CSPH" compare "$RSPH_DIR" "$CSPH_DIR" --label RSPH --label CSPH --time 10us --field velocity.z \
  --out "$MEDIA/rod_compare_rsph_csph_10us.png"

# The numbers behind the figures.
for d in "$CSPH_DIR" "$RSPH_DIR"; do
  awk -F, -v name="$d" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { t = $col["time_s"]; l = $col["left.mean_vz_mps"]; r = $col["right.mean_vz_mps"] }
    END { printf "%s: at t = %.3g us, mean v_z left %.3f m/s, right %.3f m/s\n", name, t * 1e6, l, r }' \
    "$d/history.csv"
done
echo "figures in $MEDIA/ (see $MEDIA/README.md)"
