#!/bin/sh
# Runs every libFuzzer harness of a sanitized build: first each saved regression input on its
# own, then a bounded fuzzing session on a fresh copy of the seed corpus (plus the regressions
# that pass). Fails if any of them reports a crash, a hang, an out-of-memory or a sanitizer
# error (docs/robustness.md, "Fuzzing and sanitizers").
#   fuzz/run_fuzzers.sh BUILD_DIR SECONDS [JOBS]
# JOBS harnesses run at the same time (default 2; libFuzzer itself uses one core), each
# printing its lines when it ends. SECONDS=0 runs the saved regressions only.
# Findings land in BUILD_DIR/fuzz/findings/<fuzzer>/ (crash-*, timeout-*, oom-*) with the log;
# copy a finding into fuzz/regressions/ (named <corpus>-what.ext) to keep it as a seed.
set -u
build=${1:?build dir}
seconds=${2:-60}
jobs=${3:-2}
src=$(cd "$(dirname "$0")/.." && pwd)
fuzzbin=$build/fuzz
findings=$build/fuzz/findings
status=0
logs=$(mktemp -d "${TMPDIR:-/tmp}/mdem-fuzz-logs.XXXXXX")

# run HARNESS CORPUS MAX_LEN BUNDLED...: CORPUS names the seed folder fuzz/seeds/CORPUS/, the
# prefix of fuzz/regressions/CORPUS-* and the dictionary fuzz/CORPUS.dict; MAX_LEN is the
# largest input worth trying; BUNDLED are the repository's own files of that kind.
# It runs in a subshell of its own (see start below): its exit status is its verdict.
run() {
  name=$1 corpus=$2 max_len=$3
  shift 3
  status=0
  exe=$fuzzbin/$name
  if [ ! -x "$exe" ]; then
    echo "fuzz: $name not built, skipped"
    return 0
  fi
  work=$(mktemp -d "${TMPDIR:-/tmp}/mdem-$name.XXXXXX")
  mkdir -p "$work/corpus" "$findings/$name"
  for f in "$@" "$src/fuzz/seeds/$corpus"/*; do
    [ -f "$f" ] && cp "$f" "$work/corpus/"
  done
  # Regressions one by one, so that the log lists every one still failing; libFuzzer would
  # stop at the first. The ones that pass become seeds.
  for f in "$src/fuzz/regressions/$corpus"-*; do
    [ -f "$f" ] || continue
    if TMPDIR=$work "$exe" -timeout=10 -rss_limit_mb=2048 "$f" >"$work/regression.log" 2>&1; then
      cp "$f" "$work/corpus/"
    else
      echo "fuzz: $name FAILED on regression fuzz/regressions/$(basename "$f"):"
      grep -E 'SUMMARY|escaped|runtime error' "$work/regression.log" | head -3
      status=1
    fi
  done
  if [ "$seconds" -eq 0 ]; then  # libFuzzer would take -max_total_time=0 as "for ever"
    echo "fuzz: $name regressions done, no fuzzing (0 s)"
    rm -rf "$work"
    return $status
  fi
  dict=
  [ -f "$src/fuzz/$corpus.dict" ] && dict="-dict=$src/fuzz/$corpus.dict"
  log=$findings/$name/log.txt
  start=$(date +%s)
  # -timeout: one input taking longer is a hang; -rss_limit_mb also caps any single malloc.
  # TMPDIR: the record harnesses' scratch folders go with $work even when a harness aborts.
  TMPDIR=$work \
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1} \
  UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    "$exe" "$work/corpus" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
      $dict -artifact_prefix="$findings/$name/" -print_final_stats=1 -print_funcs=0 >"$log" 2>&1
  rc=$?
  end=$(date +%s)
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  if [ "$rc" -ne 0 ]; then
    echo "fuzz: $name FAILED after $((end - start)) s (exit $rc); log and input in $findings/$name/"
    grep -E 'ERROR|SUMMARY|escaped|runtime error|Test unit written|deadly signal' "$log" | head -20
    status=1
  else
    echo "fuzz: $name ok, ${runs:-?} inputs in $((end - start)) s"
  fi
  rm -rf "$work"
  return $status
}

# start HARNESS ...: run it in the background, first waiting for the oldest one when $jobs
# are running. finish: wait for the oldest, print its lines, keep its verdict.
running=   # " pid:harness" per harness still running, oldest first
count=0
start() {
  [ "$count" -ge "$jobs" ] && finish
  (run "$@") >"$logs/$1.out" 2>&1 &
  running="$running $!:$1"
  count=$((count + 1))
}
finish() {
  oldest=${running# }
  oldest=${oldest%% *}
  running=${running#*"$oldest"}
  count=$((count - 1))
  wait "${oldest%%:*}" || status=1
  cat "$logs/${oldest#*:}.out"
}

start fuzz_scenario scenario 4096 "$src"/scenarios/*.yaml "$src"/scenarios/paper/*.yaml "$src"/tests/data/*.yaml \
  "$src"/materials/*.yaml
start fuzz_mix mix 4096 "$src"/materials/*.yaml "$src"/tests/data/*mix*.yaml
start fuzz_at2 at2 8192 "$src"/records/data/*.AT2 "$src"/records/data/*.at2
start fuzz_text_record text 8192 "$src"/records/data/*.dat "$src"/records/data/*.csv "$src"/records/data/*.txt
while [ "$count" -gt 0 ]; do finish; done
rm -rf "$logs"
exit $status
