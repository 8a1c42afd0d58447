#!/usr/bin/env bash
# Before and after a refactor: every scene in configs/ (and configs/shapes, configs/examples) run
# for a fixed number of steps by two csph binaries, their history.csv compared byte for byte.
# A refactor that should not change the physics must give identical files; where one differs,
# the first differing row and the largest relative difference per column are printed, so a
# round-off difference (a sum in another order) can be told from a change.
#
# Usage: bash scripts/compare_history.sh BEFORE_CSPH AFTER_CSPH [STEPS=200] [SCENE...]
#   e.g. git worktree add /tmp/before HEAD~1 && cmake -S /tmp/before -B /tmp/before/build \
#        -DCSPH_RENDER=OFF && cmake --build /tmp/before/build --target csph -j2 && \
#        bash scripts/compare_history.sh /tmp/before/build/csph build/csph
# One thread a run (threads=1: the tallies are summed in a fixed order whatever the count, but
# one thread keeps two runs from fighting for the cores), no frames, history every step.
# Exit 0 when every history is identical, 1 otherwise.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n '2,14p' "$0"; exit 2; }
before=$1 after=$2 steps=${3:-200}
shift $(( $# >= 3 ? 3 : 2 ))
scenes=("$@")
[ ${#scenes[@]} -gt 0 ] || mapfile -t scenes < <(ls configs/*.json configs/shapes/*.json configs/examples/*.json 2>/dev/null)
work=$(mktemp -d /tmp/compare_history.XXXXXX)
sets=(--set threads=1 --set "time.max_steps=$steps" --set time.end_s=1 --set output.history_interval_s=1e-12
      --set output.frame_interval_s=1 --set time.end_after_perforation_s=null)
same=0 differ=0 failed=0
for s in "${scenes[@]}"; do
  name=$(basename "$s" .json)
  ok=1
  for side in before after; do
    bin=$before; [ $side = after ] && bin=$after
    if ! "$bin" run "$s" --out "$work/$side/$name" --no-render --quiet "${sets[@]}" > "$work/$side.$name.log" 2>&1; then
      # A scene without perforation checks refuses end_after_perforation_s: run without it.
      "$bin" run "$s" --out "$work/$side/$name" --overwrite --no-render --quiet "${sets[@]:0:10}" \
        > "$work/$side.$name.log" 2>&1 || { echo "$name: $side run failed: $(tail -1 "$work/$side.$name.log")"; ok=0; }
    fi
  done
  [ $ok = 1 ] || { failed=$((failed + 1)); continue; }
  a=$work/before/$name/history.csv b=$work/after/$name/history.csv
  if cmp -s "$a" "$b"; then
    same=$((same + 1)); echo "$name: identical ($(($(wc -l < "$a") - 1)) rows)"
  else
    differ=$((differ + 1))
    echo "$name: DIFFERS"
    awk -F, 'NR == FNR { if (FNR > 1) for (i = 1; i <= NF; ++i) A[FNR, i] = $i; else for (i = 1; i <= NF; ++i) H[i] = $i; n = FNR; next }
      FNR > 1 { for (i = 1; i <= NF; ++i) if ($i != A[FNR, i]) {
          if (!first) { first = FNR; print "  first differing row: " FNR - 1 }
          d = $i - A[FNR, i]; s = ($i < 0 ? -$i : $i) + (A[FNR, i] < 0 ? -A[FNR, i] : A[FNR, i])
          r = s > 0 ? (d < 0 ? -d : d) / s * 2 : 0; if (r > M[i]) M[i] = r } }
      END { for (i in M) printf "  %-32s largest relative difference %.3g\n", H[i], M[i] }' "$a" "$b"
  fi
done
echo "compare_history.sh: $same identical, $differ differ, $failed failed (runs in $work)"
[ $differ = 0 ] && [ $failed = 0 ]
