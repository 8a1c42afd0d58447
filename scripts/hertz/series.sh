#!/usr/bin/env bash
# usage: series.sh BIN OUTPREFIX "h1 h2 ..." [--set ...]   (single thread, one run after another)
bin=$1; pre=$2; hs=$3; shift 3
for h in $hs; do
  end=3.2e-5; [ "$h" = "4e-4" ] && end=4e-5; [ "$h" = "2.8e-4" ] && end=3.6e-5
  OMP_NUM_THREADS=1 $bin run configs/hertz_steel.json --out ${pre}_h$h --overwrite --quiet \
    --set resolution.h=$h --set time.end_s=$end --set threads=1 "$@" > ${pre}_h$h.log 2>&1
  echo "$h rc $?"
done
