#!/bin/sh
# The default suite's validation matrix at its quick size (docs/accuracy.md):
#   every case under every preset completes (csph validate exits 0, or 1 when some completed run
#   fails its health: the other presets' known gaps, docs/known_gaps.md, shown in the table), the
#   table is written, and every run of the default preset (the one a scene without "preset" runs,
#   named in validation.md) completes healthy: no intact particle escaped, no overlap past one
#   spacing, the energy balance and the created energy within 1 %. The errors are the full size's.
# Usage: validate_quick.sh CSPH OUT_DIR MATRIX
csph=$1 out=$2 matrix=$3
rm -rf "$out"
"$csph" validate --quick --quiet --matrix "$matrix" --out "$out"
rc=$?
[ $rc -le 1 ] || { echo "validate_quick: csph validate exited $rc (a run did not complete)"; exit 1; }
[ -s "$out/validation.md" ] && grep -q 'Recommended default' "$out/validation.md" ||
  { echo "validate_quick: no table in $out/validation.md"; exit 1; }
default=$(sed -n 's/.*the default preset (a scene without `"preset"`) is \*\*\([a-z_]*\)\*\*.*/\1/p' "$out/validation.md")
[ -n "$default" ] || { echo "validate_quick: validation.md names no default preset"; exit 1; }
bad=$(awk -F, -v d="$default" 'NR > 1 && $2 == d && ($3 != "completed" || $4 != "ok") { print "  " $1 ": " $3 ", " $4 }' \
  "$out/validation.csv" | sort -u)
if [ -n "$bad" ]; then
  echo "validate_quick: runs of the default preset \"$default\" that did not complete healthy:"
  echo "$bad"
  exit 1
fi
echo "validate_quick: every case completed; the default preset \"$default\" healthy in every case"
