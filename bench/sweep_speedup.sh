#!/bin/sh
# Sweep speed-up (issue 18): the same 12 short runs of the demo pier (3 records x 4 levels,
# scenarios/rc-pier-elcentro.yaml shortened to DURATION) as `mdem sweep --jobs 1` (one after
# another on one core), `--jobs 2`, and `mpirun -n 2 mdem sweep` (when mpirun is installed).
# Prints the three wall times, the ratio jobs2/jobs1 (target <= 0.55 on 2 cores) and what MPI
# adds per run against --jobs 2 (target < 1 s). Run it on a quiet machine; nothing is kept.
#   bench/sweep_speedup.sh [DURATION]      (from the repository root, after make; default 1 s)
set -eu
root=$(pwd)
duration=${1:-1 s}
bin=${MDEM:-$root/build/mdem}
out=$(mktemp -d "${TMPDIR:-/tmp}/mdem-sweep-speedup.XXXXXX")
trap 'rm -rf "$out"' EXIT
cat >"$out/sweep.yaml" <<EOF2
scenario: $root/scenarios/rc-pier-elcentro.yaml
records: {folder: $root/records/data, unit: g}
intensity: {measure: PGA, levels: [0.2 g, 0.4 g, 0.6 g, 0.8 g]}
duration: $duration
EOF2
now() { date +%s.%N; }
# wall time of "$@" in seconds; the sweep's own output goes to $out/NAME.log
timed() {
  name=$1
  shift
  a=$(now)
  "$@" >"$out/$name.log" 2>&1 || { cat "$out/$name.log" >&2; exit 1; }
  b=$(now)
  awk -v a="$a" -v b="$b" 'BEGIN { printf "%.2f", b - a }'
}
runs=12
t1=$(timed jobs1 "$bin" sweep "$out/sweep.yaml" -o "$out/jobs1" --jobs 1)
t2=$(timed jobs2 "$bin" sweep "$out/sweep.yaml" -o "$out/jobs2" --jobs 2)
tm=""
if command -v mpirun >/dev/null 2>&1; then
  root_flag=""
  [ "$(id -u)" = 0 ] && root_flag=--allow-run-as-root
  tm=$(timed mpi mpirun -n 2 --oversubscribe $root_flag "$bin" sweep "$out/sweep.yaml" -o "$out/mpi")
fi
echo "runs,duration,jobs1_s,jobs2_s,mpi2_s,jobs2_over_jobs1,mpi_added_per_run_s"
awk -v n="$runs" -v d="$duration" -v t1="$t1" -v t2="$t2" -v tm="$tm" 'BEGIN {
  added = tm == "" ? "" : sprintf("%.2f", (tm - t2) * 2 / n);
  printf "%d,%s,%.2f,%.2f,%s,%.3f,%s\n", n, d, t1, t2, tm, t2 / t1, added }'
