#!/bin/sh
# Threads under competition (issue 17): each case through `mdem run` with --threads 1, --threads 2
# (at most 2: the governor may step down) and --threads 2 --fixed-threads, first on a quiet
# machine, then with one competing CPU-bound process that this script starts itself (a shell
# busy loop) and stops after the case. With 2 usable cores, --threads auto is the same code path
# as --threads 2. Prints and appends CSV rows to bench/results/threads-competition.csv: the step-
# loop seconds (/meta step_loop_seconds), the speed relative to --threads 1 under the same load,
# and the governor's history (/meta thread_history). Targets (issue 17): under competition every
# setting >= 0.8 x --threads 1; quiet, 2 threads >= 1.8 x on the lattice and the wall.
#   bench/threads_competition.sh [CASES]     (from the repository root, after make; nothing else running)
#   CASES: a space-separated subset of: wall pier lattice (default: all three)
#   RESULTS=FILE: append the rows there instead
set -eu
root=$(pwd)
bin=${MDEM:-$root/build/mdem}
results=${RESULTS:-$root/bench/results/threads-competition.csv}
cases=${1:-wall pier lattice}
out=$(mktemp -d "${TMPDIR:-/tmp}/mdem-threads.XXXXXX")
hog=""
cleanup() { [ -n "$hog" ] && kill "$hog" 2>/dev/null; rm -rf "$out"; }
trap cleanup EXIT INT TERM
unset OMP_NUM_THREADS
attr() { h5dump -a "/meta/$2" "$1" | sed -n 's/^ *(0): *//p' | head -1 | tr -d '"'; }
[ -f "$results" ] || echo "date,case,discs,steps,load,threads,step_loop_s,speed_vs_threads1,thread_history" >"$results"
echo "date,case,discs,steps,load,threads,step_loop_s,speed_vs_threads1,thread_history"
for c in $cases; do
  case $c in
    wall) scenario=scenarios/paper/fig7-wall-random-sine.yaml duration=0.05 ;;
    pier) scenario=scenarios/rc-pier-elcentro.yaml duration=0.5 ;;
    lattice) scenario=scenarios/bench/lattice100k.yaml duration=0.6ms ;;
    *) echo "unknown case $c (wall, pier, lattice)" >&2; exit 2 ;;
  esac
  duration=${DURATION:-$duration}  # DURATION=...: a quick try of the script, not a measurement
  for load in quiet competing; do
    if [ "$load" = competing ]; then
      sh -c 'while :; do :; done' &
      hog=$!
    fi
    one=""
    for setting in 1 2 2fixed; do
      case $setting in
        2fixed) flags="--threads 2 --fixed-threads" ;;
        *) flags="--threads $setting" ;;
      esac
      h5="$out/$c-$load-$setting.h5"
      # shellcheck disable=SC2086
      "$bin" run "$root/$scenario" -o "$h5" --force --quiet --checkpoint-every off --duration "$duration" $flags \
        >"$out/log" 2>&1 || { cat "$out/log" >&2; exit 1; }
      loop=$(attr "$h5" step_loop_seconds)
      [ -z "$one" ] && one=$loop
      discs=$(h5dump -H -d /particles/radius "$h5" | sed -n 's/.*DATASPACE *SIMPLE { ( *\([0-9]*\) ).*/\1/p' | head -1)
      row=$(awk -v d="$(date -u +%Y-%m-%dT%H:%MZ)" -v c="$c" -v n="$discs" -v k="$(attr "$h5" steps)" -v l="$load" \
        -v t="$setting" -v s="$loop" -v o="$one" -v h="$(attr "$h5" thread_history)" \
        'BEGIN { printf "%s,%s,%s,%s,%s,%s,%.2f,%.2f,\"%s\"\n", d, c, n, k, l, t, s, o / s, h }')
      echo "$row"
      echo "$row" >>"$results"
    done
    if [ -n "$hog" ]; then
      kill "$hog"
      wait "$hog" 2>/dev/null || true
      hog=""
    fi
  done
done
