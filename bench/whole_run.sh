#!/bin/sh
# Whole run against step loop (issue 7): runs `mdem run` on a scenario with its own output
# cadence and prints one CSV row: scenario, discs, steps, threads, the wall time of the whole
# process, the time inside the step loop (/meta step_loop_seconds, output excluded) and their
# ratio. The ratio is the share of a run spent stepping; the target is >= 0.8.
#   bench/whole_run.sh SCENARIO [DURATION_S] [THREADS]      (from the repository root, after make)
set -eu
scenario=${1:?scenario.yaml}
duration=${2:-}
threads=${3:-1}
bin=${MDEM:-build/mdem}
out=$(mktemp -d "${TMPDIR:-/tmp}/mdem-whole-run.XXXXXX")
trap 'rm -rf "$out"' EXIT
set -- run "$scenario" -o "$out/run.h5" --threads "$threads" --quiet --checkpoint-every off
[ -n "$duration" ] && set -- "$@" --duration "$duration"
start=$(date +%s.%N)
"$bin" "$@" >"$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
end=$(date +%s.%N)
attr() { h5dump -a "/meta/$1" "$out/run.h5" | sed -n 's/^ *(0): *//p' | head -1; }
discs=$(h5dump -H -d /particles/radius "$out/run.h5" | sed -n 's/.*DATASPACE *SIMPLE { ( *\([0-9]*\) ).*/\1/p' | head -1)
steps=$(attr steps)
loop=$(attr step_loop_seconds)
echo "scenario,discs,steps,threads,whole_s,step_loop_s,step_share"
awk -v s="$scenario" -v n="$discs" -v k="$steps" -v t="$threads" -v a="$start" -v b="$end" -v l="$loop" \
  'BEGIN { w = b - a; printf "%s,%s,%s,%s,%.2f,%.2f,%.3f\n", s, n, k, t, w, l, l / w }'
