#!/usr/bin/env bash
# Makes the README's figures in media/ (listed in media/README.md) from runs at the paper's
# resolution that it makes itself, with the project's own commands:
#
#   runs/rod_csph   configs/rod_impact.json (CSPH contact); about 4 min on 2 idle cores, 10-20 min
#                   on a busy machine, RSPH about half that
#   runs/rod_rsph   configs/rod_impact_rsph.json (conventional SPH), or rod_impact.json with
#                   --set 'contact.method="rsph"' where that file does not exist
#   runs/bp_csph    configs/ball_plate.json to its end, CFL steps (cfl 0.5, dt about 4.9 ns
#                   instead of the scene's 1 ns: 5x fewer steps); 7,606 particles
#   runs/bp_rsph    the same with --set 'contact.method="rsph"'
#   runs/taylor_cu_ring, runs/taylor_cu_wendland
#                   configs/taylor_copper.json (h = 0.2 mm, 90 us) with its ring kernel (the
#                   paper's, 2h) and with Wendland C2; about 10 and 5 min on 2 idle cores
#
#   runs/bp_seq_csph, runs/bp_seq_rsph
#                   the paper-figure kinds (time sequences, revolved cut-away views, PDF/SVG,
#                   outlines, ParaView): ball_plate.json coarser (h = 0.4 mm, 1,904 particles)
#                   to 100 µs, CFL steps; about 4 CPU minutes each
#
#   runs/shape_*    configs/shapes/*.json: three steps each, the first frame is the picture of
#                   a shape (tube, polygon, conical and ogive rods); seconds
#
#   runs/vbl_weldox, runs/weldox_300, runs/hemi_{250,300}; runs/vbl_ball_plate, runs/bp_jc{,_rsph}
#                   the perforation studies and runs of docs/perforation.md (--only perforation:
#                   both; --only weldox, --only ball_plate_jc: one): about 80 minutes with both cores
#
# Usage: bash scripts/make_media.sh [--reuse] [--only rod|ball_plate|taylor|figures|shapes|perforation|weldox|ball_plate_jc]
#   --reuse   keep a run whose DIR/summary.json says "completed" instead of running it again
#   --only    make one case's figures only
# Environment: CSPH (default build/csph), RUNS (default runs), MEDIA (default media).
# Runs one simulation at a time. Needs a built csph (cmake --build build -j2), and ImageMagick
# (convert) and ffmpeg for the ball-plate side-by-side figures and animation.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

CSPH=${CSPH:-build/csph}
RUNS=${RUNS:-runs}
MEDIA=${MEDIA:-media}
REUSE=0
ONLY=all
while [[ $# -gt 0 ]]; do
  case "$1" in
    --reuse) REUSE=1 ;;
    --only)
      ONLY=${2:-}
      [[ $ONLY == rod || $ONLY == ball_plate || $ONLY == taylor || $ONLY == figures || $ONLY == shapes ||
         $ONLY == perforation || $ONLY == weldox || $ONLY == ball_plate_jc ]] ||
        { echo "make_media.sh: --only takes rod, ball_plate, taylor, figures, shapes, perforation, weldox or ball_plate_jc" >&2
          exit 2; }
      shift ;;
    -h|--help) sed -n '2,33p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "make_media.sh: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
  shift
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

# frame_index DIR T: the index (NNNNN) of DIR's frame nearest T seconds, from DIR/frames.pvd;
# T = end: its last frame.
frame_index() {
  awk -v t="$2" '
    /<DataSet/ { if (match($0, /timestep="[^"]*"/)) {
        ts = substr($0, RSTART + 10, RLENGTH - 11) + 0; d = ts - t; if (d < 0) d = -d;
        if (t == "end" || n == 0 || d < best) { best = d; k = n } n++ } }
    END { printf "%05d", k }' "$1/frames.pvd"
}

# frame_time DIR NNNNN: the simulated time of that frame, in µs.
frame_time() {
  awk -v k="$2" '
    /<DataSet/ { if (n == k + 0 && match($0, /timestep="[^"]*"/)) printf "%.0f", substr($0, RSTART + 10, RLENGTH - 11) * 1e6; n++ }' \
    "$1/frames.pvd"
}

# ---- Rod impact (paper Tables 1-2, Figs. 6-9) ----
rod_media() {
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
frame=$(frame_index "$CSPH_DIR" 6e-6)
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
}

# ---- Steel ball into a clamped steel plate (paper Tables 3-4, Figs. 10-14) ----
# side_by_side RSPH_DIR CSPH_DIR FIELD NNNNN OUT: the two runs' own frames of FIELD (rendered
# while running, zoomed on the contact by output.render.region, fixed colour ranges) next to
# each other, each titled with its method.
side_by_side() {
  local rsph=$1 csph=$2 field=$3 k=$4 out=$5
  convert "$rsph/png/${field}_$k.png" -gravity north -pointsize 30 -annotate +0+8 RSPH "$RUNS/_left.png"
  convert "$csph/png/${field}_$k.png" -gravity north -pointsize 30 -annotate +0+8 CSPH "$RUNS/_right.png"
  convert "$RUNS/_left.png" "$RUNS/_right.png" +append "$out"
  rm -f "$RUNS/_left.png" "$RUNS/_right.png"
  echo "side by side: wrote $out"
}

ball_plate_media() {
# The scene's fixed 1 ns step (the paper's) is 5x the steps of CFL 0.5 at this resolution; the
# two agree (ball velocity and centre deflection at 25 µs within 1 %, media/README.md).
local steps=(--set time.dt_s=null --set time.cfl=0.5)
run "$RUNS/bp_csph" configs/ball_plate.json "${steps[@]}"
run "$RUNS/bp_rsph" configs/ball_plate.json "${steps[@]}" --set 'contact.method="rsph"'
local C=$RUNS/bp_csph R=$RUNS/bp_rsph
local k5 kend tend
k5=$(frame_index "$C" 5e-6)
kend=$(frame_index "$C" end)
tend=$(frame_time "$C" "$kend")

# Paper Figs. 11-13: RSPH and CSPH at 5 µs and at the end, plastic strain and pressure.
for field in plastic_strain pressure; do
  side_by_side "$R" "$C" $field "$k5" "$MEDIA/ball_plate_${field}_5us.png"
  side_by_side "$R" "$C" $field "$kend" "$MEDIA/ball_plate_${field}_${tend}us.png"
done

# The whole plate at the end, both runs, one scale and colour range.
"$CSPH" compare "$R" "$C" --label RSPH --label CSPH --time "${tend}us" --field plastic_strain \
  --panel-height 560 --out "$MEDIA/ball_plate_compare_${tend}us.png"

# The final plate profiles of both runs (paper Fig. 14): each run's DIR/profile_plate.csv (r,
# upper and lower surface z, mm), handed to csph plot as the table of a directory of its own.
local d
for d in "$C" "$R"; do
  mkdir -p "${d}_profile"
  cp "$d/profile_plate.csv" "${d}_profile/history.csv"
done
"$CSPH" plot "${C}_profile" "${R}_profile" --label CSPH --label RSPH -x r_mm --y z_upper_mm --y z_lower_mm \
  --title "Ball into plate: plate profile at ${tend} µs, outer (upper) and inner (lower) surface" \
  --ylabel "z [mm]" --legend bottom-right --out "$MEDIA/ball_plate_profile_${tend}us.png"

# Ball velocity and plate-centre deflection against time, both runs (paper Fig. 10's quantities).
"$CSPH" plot "$C" "$R" --label CSPH --label RSPH --y ball.mean_vz_mps --y probe.plate_centre.vz_mps \
  --title "Ball into plate: mean axial velocity of the ball, axial velocity of the plate centre" \
  --ylabel "axial velocity v_z [m/s]" --legend bottom-right \
  --out "$MEDIA/ball_plate_velocity.png"
"$CSPH" plot "$C" "$R" --label CSPH --label RSPH --y probe.plate_centre.uz_m \
  --title "Ball into plate: axial displacement of the plate centre (mid-thickness, on the axis)" \
  --ylabel "plate centre displacement u_z [m]" --legend top-right \
  --out "$MEDIA/ball_plate_centre_deflection.png"

# The animation: plastic strain, RSPH beside CSPH, every frame of the runs (one per 5 µs).
local tmp=$RUNS/_bp_movie
rm -rf "$tmp"
mkdir -p "$tmp"
local f k
for f in "$C"/png/plastic_strain_*.png; do
  k=${f##*_}
  k=${k%.png}
  [[ -f $R/png/plastic_strain_$k.png ]] || continue
  side_by_side "$R" "$C" plastic_strain "$k" "$tmp/frame_$k.png" > /dev/null
done
ffmpeg -loglevel error -y -framerate 6 -pattern_type glob -i "$tmp/frame_*.png" \
  -vf "scale=1280:-2:flags=lanczos,split[a][b];[a]palettegen=max_colors=128[p];[b][p]paletteuse" \
  "$MEDIA/ball_plate_rsph_csph.gif"
rm -rf "$tmp"
echo "ffmpeg: wrote $MEDIA/ball_plate_rsph_csph.gif"

# The numbers behind the figures.
for d in "$C" "$R"; do
  awk -F, -v name="$d" '
    NR == 1 { for (i = 1; i <= NF; i++) col[$i] = i; next }
    { t = $col["time_s"]; v = $col["ball.mean_vz_mps"]; u = $col["probe.plate_centre.uz_m"]
      f = $col["failed_count"]; ep = $col["max_plastic_strain"]
      if (v > 0 && t_up == "") t_up = t * 1e6 }
    END { printf "%s: at t = %.4g us, ball mean v_z %.2f m/s, plate centre u_z %.2f mm, max plastic strain %.3f, failed %d; ball velocity turned upward at %s us\n",
                 name, t * 1e6, v, u * 1e3, ep, f, t_up == "" ? "(never)" : t_up }' "$d/history.csv"
done
}

# ---- Taylor impact (docs/accuracy.md): OFHC copper at 190 m/s against the measured profile ----
taylor_media() {
local ring=$RUNS/taylor_cu_ring wend=$RUNS/taylor_cu_wendland
run "$ring" configs/taylor_copper.json
run "$wend" configs/taylor_copper.json --set 'kernel={"type":"wendland_c2"}'
# The final shapes, one colour range, with the digitised outline of the recovered specimen
# (configs/experiments/README.md) drawn over both, mirrored about the axis like the particles.
"$CSPH" compare "$ring" "$wend" --label "ring kernel (2h, the paper's)" --label "Wendland C2" \
  --time 90us --field plastic_strain --profile configs/experiments/taylor_copper_190ms_profile.csv \
  --panel-height 620 --out "$MEDIA/taylor_copper_profile.png"
# Length and foot radius against time, both runs.
"$CSPH" plot "$ring" "$wend" --label "ring kernel" --label "Wendland C2" --y bar.length_m --y bar.max_radius_m \
  --title "Taylor impact, OFHC copper at 190 m/s: bar length and foot radius (measured: 16.21 mm, 6.78 mm)" \
  --ylabel "m" --legend top-right --out "$MEDIA/taylor_copper_length_radius.png"
}

# ---- The kinds of paper figure, from coarse ball-plate runs (paper Figs. 12-14) ----
figure_media() {
# h = 0.4 mm (the scene's 0.2 mm costs about 7 min of two idle cores a run, 30 on the shared
# machine) and 100 µs: the ball is still pressing the dish in (CSPH -24 m/s at 100 µs at 0.2 mm).
local coarse=(--set resolution.h=4e-4 --set time.end_s=1e-4 --set time.dt_s=null --set time.cfl=0.5 --no-render)
run "$RUNS/bp_seq_csph" configs/ball_plate.json "${coarse[@]}"
run "$RUNS/bp_seq_rsph" configs/ball_plate.json "${coarse[@]}" --set 'contact.method="rsph"'
local C=$RUNS/bp_seq_csph R=$RUNS/bp_seq_rsph
local region=(--region -16 16 -14 11)   # mm: the ball and the dish

# Time sequence (paper Figs. 12-13, "simulated penetration with time"): RSPH and CSPH as rows.
"$CSPH" compare "$R" "$C" --label RSPH --label CSPH --times 0,20us,60us,100us --field plastic_strain \
  "${region[@]}" --panel-height 420 --out "$MEDIA/ball_plate_sequence_plastic_strain.png"
# The same figure as vector graphics (text and lines as such, the particles an embedded image).
"$CSPH" compare "$R" "$C" --label RSPH --label CSPH --times 0,20us,60us,100us --field plastic_strain \
  "${region[@]}" --panel-height 300 --out "$MEDIA/ball_plate_sequence_plastic_strain.pdf"

# 3D cut-away views: the bodies revolved about the axis, three quarters drawn, lit.
"$CSPH" compare "$R" "$C" --label RSPH --label CSPH --times 20us,100us --field pressure --range -1e9 1e9 \
  --view revolved --region -14 14 -14 11 --panel-height 400 --out "$MEDIA/ball_plate_revolved_pressure.png"

# A line chart as SVG: the ball's mean velocity, both runs.
"$CSPH" plot "$C" "$R" --label CSPH --label RSPH --y ball.mean_vz_mps \
  --title "Ball into plate (h = 0.4 mm): mean axial velocity of the ball" \
  --ylabel "axial velocity v_z [m/s]" --legend bottom-right --out "$MEDIA/ball_plate_velocity_coarse.svg"

# Outlines (paper Fig. 14): each body's outline as CSV; the CSPH frame at 100 µs with its own
# outlines (magenta) and the RSPH run's plate outline as the overlaid profile (black).
"$CSPH" outline "$C" --time 100us
"$CSPH" outline "$R" --time 100us
"$CSPH" compare "$C" --times 100us --label CSPH --field plastic_strain --outline --profile "$R/outline_plate_100us.csv" \
  --region -16 16 -14 6 --panel-height 560 --out "$MEDIA/ball_plate_outline_100us.png"

# ParaView (when a pvpython is at hand: $CSPH_PVPYTHON or on PATH): the run's own paraview.py.
local pv=${CSPH_PVPYTHON:-$(command -v pvpython || true)}
if [[ -n $pv ]]; then
  local runner=()
  [[ -z ${DISPLAY:-} ]] && command -v xvfb-run > /dev/null && runner=(xvfb-run -a -s "-screen 0 1280x1024x24")
  # Twice at most: xvfb-run's X server is sometimes not up in time on a loaded machine.
  "${runner[@]}" "$pv" "$C/paraview.py" --screenshot "$MEDIA/ball_plate_paraview.png" ||
    "${runner[@]}" "$pv" "$C/paraview.py" --screenshot "$MEDIA/ball_plate_paraview.png" ||
    echo "make_media.sh: pvpython failed; no $MEDIA/ball_plate_paraview.png" >&2
else
  echo "make_media.sh: no pvpython (CSPH_PVPYTHON or PATH): $MEDIA/ball_plate_paraview.png not made"
fi
}


# The shapes' pictures (docs/scene.md): each scene's first frame, rendered while running.
shape_media() {
  local name field
  for name in ogive_rod conical_rod tube polygon; do
    run "$RUNS/shape_$name" "configs/shapes/$name.json"
    field=$(awk -F'"' '/"fields"/ { print $6; exit }' "configs/shapes/$name.json")
    cp "$RUNS/shape_$name/png/${field}_00000.png" "$MEDIA/shape_$name.png"
    echo "   copied $RUNS/shape_$name/png/${field}_00000.png to $MEDIA/shape_$name.png"
  done
}

# Perforation with Johnson–Cook damage (docs/perforation.md): the residual-velocity curves from
# two studies (the Weldox one: exactly the [long] test's study, six speeds at h = 0.3 mm, about 45 minutes
# on two cores; with --reuse, a copy of that test's output, build/tests/perforation_h03, serves),
# the damage pictures from a 300 m/s run at the scene's h = 0.6 mm, and the hemispherical nose
# at 250 and 300 m/s (h = 0.6 mm, about 4 minutes each).
weldox_media() {
  local W=$RUNS/vbl_weldox
  [[ $REUSE == 1 && -f $W/study.csv ]] ||
    { rm -rf "$W"; "$CSPH" study configs/perforation_weldox_blunt.json --out "$W" -q \
        --set resolution.h=3e-4 --set time.end_s=3e-4 \
        --vary 'bodies.0.velocity=[0,-200],[0,-202.95],[0,-225],[0,-250],[0,-300],[0,-350]'; }
  printf "impact_mps,residual_mps\n184.5,0\n" > "$RUNS/borvik_limit.csv"
  "$CSPH" plot --study "$W" --x bodies.0.velocity --y residual_velocity.value --fit recht_ipson \
    --measured "$RUNS/borvik_limit.csv" --measured-label "Børvik et al. 2002: v_bl = 184.5 m/s" \
    --label "csph, h = 0.3 mm, normalized gradient, colour-potential contact" \
    --title "Blunt projectile, 12 mm Weldox 460 E: residual velocity" \
    --out "$MEDIA/perforation_weldox_residual.png"
  run "$RUNS/weldox_300" configs/perforation_weldox_blunt.json --set 'bodies.0.velocity=[0,-300]' \
    --set time.end_s=1.5e-4 --set time.end_after_perforation_s=null --set output.render.width=1000 \
    --set output.render.height=800
  cp "$RUNS/weldox_300/png/damage_00008.png" "$MEDIA/perforation_weldox_300_damage_80us.png"
  cp "$RUNS/weldox_300/png/damage_00014.png" "$MEDIA/perforation_weldox_300_damage_140us.png"
  run "$RUNS/hemi_250" configs/perforation_weldox_hemispherical.json --no-render --set 'bodies.0.velocity=[0,-250]' \
    --set time.end_s=1.5e-4
  run "$RUNS/hemi_300" configs/perforation_weldox_hemispherical.json --no-render --set 'bodies.0.velocity=[0,-300]' \
    --set time.end_s=1.5e-4
  "$CSPH" compare "$RUNS/hemi_250" "$RUNS/hemi_300" --label "250 m/s" --label "300 m/s" --times 0,40us,80us,140us \
    --field damage --region -25 25 -35 15 --out "$MEDIA/perforation_weldox_hemispherical_damage_h06.png"
}

# The paper's ball-plate case with Johnson-Cook damage (docs/perforation.md): its residual-velocity
# curve (h = 0.4 mm) and the RSPH/CSPH damage picture at 200 m/s.
ball_plate_jc_media() {
  local B=$RUNS/vbl_ball_plate
  [[ $REUSE == 1 && -f $B/study.csv ]] ||
    { rm -rf "$B"; "$CSPH" study configs/ball_plate_jc.json --set resolution.h=4e-4 --out "$B" -q \
        --vary 'bodies.0.velocity=[0,-100],[0,-125],[0,-150],[0,-175],[0,-200],[0,-300]'; }
  "$CSPH" plot --study "$B" --x bodies.0.velocity --y residual_velocity.value --fit recht_ipson \
    --label "csph CSPH, h = 0.4 mm" \
    --title "Ball (10 mm, steel) into the 1 mm plate, 4340 Johnson-Cook damage: residual velocity" \
    --out "$MEDIA/ball_plate_jc_residual.png"
  run "$RUNS/bp_jc" configs/ball_plate_jc.json --no-render --set time.end_s=1.2e-4
  run "$RUNS/bp_jc_rsph" configs/ball_plate_jc.json --no-render --set time.end_s=1.2e-4 --set 'contact.method="rsph"'
  "$CSPH" compare "$RUNS/bp_jc_rsph" "$RUNS/bp_jc" --label RSPH --label CSPH --times 0,20us,40us,80us \
    --field damage --region -15 15 -20 10 --out "$MEDIA/ball_plate_jc_damage_200mps.png"
}

case $ONLY in
  perforation) weldox_media; ball_plate_jc_media ;;
  weldox) weldox_media ;;
  ball_plate_jc) ball_plate_jc_media ;;
  shapes) shape_media ;;
  rod) rod_media ;;
  ball_plate) ball_plate_media ;;
  taylor) taylor_media ;;
  figures) figure_media ;;
  all) rod_media; ball_plate_media; taylor_media; figure_media; shape_media; weldox_media; ball_plate_jc_media ;;
esac
echo "figures in $MEDIA/ (see $MEDIA/README.md)"
