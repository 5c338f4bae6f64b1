#!/usr/bin/env bash
# Ten fresh launches of the application under Xvfb, one Robot drag each: prints each first-drag time and the median.
# Usage: scripts/first-drag-timing.sh DATASET [extra JVM options, e.g. -Dvolvis.warmUp=false]
set -euo pipefail
cd "$(dirname "$0")/.."
dataset="$1"; shift
cp="target/test-classes:target/classes:$(ls target/lib/*.jar | tr '\n' ':')"
for i in $(seq 10); do
    xvfb-run -a -s "-screen 0 1400x900x24" java "$@" -Djava.util.prefs.userRoot=target/test-prefs -cp "$cp" \
        volvis.gui.FirstDragTiming "$dataset" | grep first-drag-ms
done | tee /dev/stderr | awk '{print $2}' | sort -n | awk '{v[NR]=$1} END {print "median", (NR%2)?v[(NR+1)/2]:(v[NR/2]+v[NR/2+1])/2}'
