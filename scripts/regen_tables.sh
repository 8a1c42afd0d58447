#!/usr/bin/env bash
# The studies whose tables the docs show, rerun, and their tables spliced into the docs from the
# studies' own output (csph study's DIR/study.md), never typed. Each study NAME has a block
#   <!-- study:NAME -->
#   ...                      (rewritten: the study's table, then its convergence table if any)
#   <!-- study:end -->
# in its doc, and its study.csv and study.png are kept as docs/study/NAME.csv and .png.
# The validation matrix's tables are scripts/validate.sh's.
#
# Usage: bash scripts/regen_tables.sh [--list] [--reuse] [NAME ...]   (no NAME: every study)
#   --reuse  splice from runs/tables/NAME/ where it holds a finished study, run the others
# Runs in runs/tables/NAME/ with two single-thread runs at a time (--jobs 2).
set -euo pipefail
cd "$(dirname "$0")/.."

# Each study: its doc, its csph study arguments, about how long it takes on 2 idle cores.
declare -A DOC ARGS MINUTES
# The rod impact's kernels over resolution (docs/accuracy.md, "Speed and accuracy: the rod-impact
# study"): CFL steps, 14 µs, one thread a run.
ROD="configs/rod_impact.json --set time.dt_s=null --set time.cfl=0.3 --set time.end_s=1.4e-5 --set threads=1"
DOC[rod_ring]=docs/accuracy.md
ARGS[rod_ring]="$ROD --vary resolution.h=4e-4,2.8e-4,2e-4,1.4e-4 --vary kernel.cutoff=2,3 --vary 'kernel.gradient_correction=\"none\",\"normalized\"'"
MINUTES[rod_ring]=5
DOC[rod_compact]=docs/accuracy.md
ARGS[rod_compact]="$ROD --vary resolution.h=4e-4,2.8e-4,2e-4,1.4e-4 --vary 'kernel.type=\"cubic_spline\",\"wendland_c2\"' --vary 'kernel.gradient_correction=\"none\",\"normalized\"'"
MINUTES[rod_compact]=3
DOC[rod_fine]=docs/accuracy.md
ARGS[rod_fine]="$ROD --vary resolution.h=1e-4 --vary 'kernel={\"type\":\"wendland_c2\",\"gradient_correction\":\"normalized\"},{\"type\":\"gaussian_ring\",\"cutoff\":2}'"
MINUTES[rod_fine]=2
# The Taylor bars under every kernel option over resolution (docs/accuracy.md, Taylor section).
KERNELS='kernel={"type":"gaussian_ring","cutoff":2},{"type":"gaussian_ring","cutoff":2,"gradient_correction":"normalized"},{"type":"cubic_spline"},{"type":"cubic_spline","gradient_correction":"normalized"},{"type":"wendland_c2"},{"type":"wendland_c2","gradient_correction":"normalized"}'
for c in taylor_copper taylor_4340; do
  DOC[${c}_kernels]=docs/accuracy.md
  ARGS[${c}_kernels]="configs/$c.json --set threads=1 --vary resolution.h=4e-4,2.8e-4,2e-4 --vary '$KERNELS'"
  MINUTES[${c}_kernels]=6
done
# The flyer plate's plateau on and off the axis: the ring kernel's cut-off and axis correction.
DOC[flyer_axis]=docs/accuracy.md
ARGS[flyer_axis]="configs/flyer_plate.json --set threads=1 --vary 'kernel={\"cutoff\":2},{\"cutoff\":3},{\"cutoff\":3,\"axis_correction\":\"uniform_stress\"}'"
MINUTES[flyer_axis]=1
# Balsara's switch on the Taylor bars and the rods (docs/accuracy.md, Taylor section): the
# scenes' own numerics, with and without the switch, at h = 0.4 mm (the rods at 0.2 mm).
for c in taylor_copper taylor_4340; do
  DOC[${c}_balsara]=docs/accuracy.md
  ARGS[${c}_balsara]="configs/$c.json --set resolution.h=4e-4 --set threads=1 --vary 'viscosity.shear_correction=\"none\",\"balsara\"'"
  MINUTES[${c}_balsara]=4
done
DOC[rod_balsara]=docs/accuracy.md
ARGS[rod_balsara]="$ROD --set resolution.h=2e-4 --vary 'viscosity.shear_correction=\"none\",\"balsara\"'"
MINUTES[rod_balsara]=1
# Hertz: the three contact formulations over resolution (docs/accuracy.md, Hertz section), the
# scene's numerics (area-weighted Wendland C2, normalized gradient).
DOC[hertz_contact]=docs/accuracy.md
ARGS[hertz_contact]="configs/hertz_steel.json --set threads=1 --set time.end_s=3.5e-5 --vary resolution.h=4e-4,2.8e-4,2e-4 --vary 'contact.formulation=\"paper\",\"signed_gap\",\"colour_potential\"'"
MINUTES[hertz_contact]=10
ALL=(rod_ring rod_compact rod_fine rod_balsara taylor_copper_kernels taylor_4340_kernels taylor_copper_balsara
     taylor_4340_balsara hertz_contact flyer_axis)

reuse=0
names=()
for a in "$@"; do
  case "$a" in
    --list)
      for n in "${ALL[@]}"; do echo "$n  ${DOC[$n]}  about ${MINUTES[$n]} min on 2 cores: csph study ${ARGS[$n]}"; done
      exit 0 ;;
    --reuse) reuse=1 ;;
    *) [ -n "${DOC[$a]:-}" ] || { echo "regen_tables.sh: no study named \"$a\" (--list)" >&2; exit 2; }
       names+=("$a") ;;
  esac
done
[ ${#names[@]} -gt 0 ] || names=("${ALL[@]}")
[ -x build/csph ] || bash scripts/build.sh

for n in "${names[@]}"; do
  dir=runs/tables/$n
  if [ $reuse = 1 ] && [ -s "$dir/study.md" ]; then
    echo "regen_tables.sh: $n: reusing $dir"
  else
    rm -rf "$dir"
    echo "regen_tables.sh: $n (about ${MINUTES[$n]} min): csph study ${ARGS[$n]}"
    eval "./build/csph study ${ARGS[$n]}" --jobs 2 --quiet --out "$dir"
  fi
  cp "$dir/study.csv" "docs/study/$n.csv"
  [ -f "$dir/study.png" ] && cp "$dir/study.png" "docs/study/$n.png"
  doc=${DOC[$n]}
  grep -q "<!-- study:$n -->" "$doc" || { echo "regen_tables.sh: $doc has no <!-- study:$n --> block" >&2; exit 1; }
  awk -v name="$n" -v md="$dir/study.md" '
    $0 ~ "<!-- study:" name " -->" {
      print
      print "<!-- Generated by scripts/regen_tables.sh from " md "; do not edit: rerun the script. -->"
      while ((getline line < md) > 0) print (line ~ /^## / ? "**" substr(line, 4) "**" : line)
      skip = 1; next
    }
    skip && /<!-- study:end -->/ { skip = 0 }
    !skip { print }' "$doc" > "$doc.tmp" && mv "$doc.tmp" "$doc"
  echo "regen_tables.sh: $n spliced into $doc"
done
