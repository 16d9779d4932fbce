#!/usr/bin/env bash
# Mutation check: applies each one-line break of tests/mutants/mutants.txt to a copy of the tree,
# rebuilds, and runs the test suite until a test fails. A break that no test notices "survives".
#
#   tests/mutants/run.sh                 every break in the list
#   tests/mutants/run.sh -k damping      only the breaks whose name contains "damping"
#   tests/mutants/run.sh -j 2            build and test jobs (default: nproc)
#
# The tests run in three rounds, each stopping at its first failure: the solver's tests, the other
# tests of `make test-fast` that are not labelled slow_under_sanitizers, then those slow ones.
# The report says which round and test caught each break. Exit 0 when every break is caught,
# 1 when one survives or an entry no longer applies (its `from:` text is not found exactly once,
# or the break does not build). Work tree: build-mutants/ (a copy of the sources and its build,
# kept between calls so that the next call rebuilds only what changed). docs/robustness.md
# says how long it takes.
set -uo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
list="$repo/tests/mutants/mutants.txt"
work="$repo/build-mutants"
jobs=$(nproc)
pattern=""
while getopts "k:j:" opt; do
  case $opt in
    k) pattern=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) sed -n '2,9p' "$0"; exit 2 ;;
  esac
done

# The list: name, file, from, to per entry.
names=() files=() froms=() tos=()
while IFS= read -r line || [ -n "$line" ]; do
  case $line in
    '#'*|'') ;;
    '['*']') names+=("${line:1:${#line}-2}"); files+=(""); froms+=(""); tos+=("") ;;
    file:*) files[${#names[@]}-1]=$(sed 's/^file:[[:space:]]*//' <<<"$line") ;;
    from:*) froms[${#names[@]}-1]=$(sed 's/^from:[[:space:]]*//' <<<"$line") ;;
    to:*) tos[${#names[@]}-1]=$(sed 's/^to:[[:space:]]*//' <<<"$line") ;;
    *) echo "mutants.txt: cannot read line: $line" >&2; exit 2 ;;
  esac
done <"$list"

# A copy of the tracked and new (not ignored) files; tar keeps their times, so an unchanged
# file is not rebuilt.
mkdir -p "$work/src"
(cd "$repo" && git ls-files -z --cached --others --exclude-standard | tar --null -T - -cf -) | tar -xf - -C "$work/src"
# A call that was interrupted while a break was applied left it built: the copy now holds the
# original again (tar), but older than the broken build's objects, so mark it new.
[ -s "$work/applied" ] && [ -f "$work/src/$(cat "$work/applied")" ] && touch "$work/src/$(cat "$work/applied")"
rm -f "$work/applied"
# Files removed from the tree since the last call go from the copy too (a source glob would find them).
(cd "$repo" && git ls-files --cached --others --exclude-standard | sort) >"$work/files.txt"
(cd "$work/src" && find . -type f | sed 's|^\./||' | sort | comm -23 - "$work/files.txt" | while IFS= read -r f; do rm -f -- "$f"; done)
cmake -S "$work/src" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DMDEM_BUILD_BENCH=OFF >"$work/configure.log" 2>&1 \
  || { echo "configure failed: $work/configure.log" >&2; exit 2; }
solver_suites=$(sed -n 's/^TEST_\{0,1\}F\{0,1\}(\([A-Za-z0-9_]*\),.*/\1/p' "$work/src"/tests/solver/*.cpp | sort -u | paste -sd'|')

# Runs the three rounds; prints "round: test" of the first failure, or nothing.
first_failure() {
  local b="$work/build"
  local -a rounds=("solver:-LE slow_under_sanitizers -R ^($solver_suites)\\." "fast:-LE slow_under_sanitizers -E ^($solver_suites)\\." "slow:-L slow_under_sanitizers")
  local r
  for r in "${rounds[@]}"; do
    local label=${r%%:*} args=${r#*:}
    rm -f "$b/Testing/Temporary/LastTestsFailed.log"
    # shellcheck disable=SC2086
    (cd "$b" && ctest $args -j "$jobs" --stop-on-failure --timeout 900 >"$work/ctest-$label.log" 2>&1)
    if [ -s "$b/Testing/Temporary/LastTestsFailed.log" ]; then
      echo "$label: $(head -1 "$b/Testing/Temporary/LastTestsFailed.log" | cut -d: -f2-)"
      return
    fi
  done
}

start=$(date +%s)
echo "building the unbroken tree ..."
cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1 || { echo "the unbroken tree does not build: $work/build.log" >&2; exit 2; }
base=$(first_failure)
if [ -n "$base" ]; then
  echo "the unbroken tree fails a test ($base): fix that first (if make test-fast passes, the incremental" \
    "build here is stale after a reorganised tree: rm -rf $work/build)" >&2
  exit 2
fi
echo "unbroken tree: every test passes ($(( $(date +%s) - start )) s)"

caught=0 survived=0 stale=0 tried=0
report="$work/report.txt"
: >"$report"
for k in "${!names[@]}"; do
  name=${names[$k]} file=${files[$k]} from=${froms[$k]} to=${tos[$k]}
  [ -n "$pattern" ] && [[ $name != *"$pattern"* ]] && continue
  tried=$((tried + 1))
  t0=$(date +%s)
  target="$work/src/$file" original="$repo/$file"
  count=$(grep -cF -- "$from" "$original" 2>/dev/null || true)
  if [ "$count" != 1 ]; then
    line="STALE     $name: '$from' is found $count times in $file"
    stale=$((stale + 1))
  else
    content=$(cat "$original"; printf x)
    content=${content%x}
    printf '%s\n' "$file" >"$work/applied"
    trap 'cp -p "$original" "$target"; touch "$target"; rm -f "$work/applied"' EXIT
    printf '%s' "${content/"$from"/"$to"}" >"$target"
    if ! cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1; then
      line="STALE     $name: does not build ($work/build.log)"
      stale=$((stale + 1))
    else
      verdict=$(first_failure)
      if [ -n "$verdict" ]; then
        line="caught    $name  [$verdict]"
        caught=$((caught + 1))
      else
        line="SURVIVED  $name"
        survived=$((survived + 1))
      fi
    fi
    cp -p "$original" "$target"
    touch "$target"  # newer than the broken build's objects: the next build compiles it again
    rm -f "$work/applied"
    trap - EXIT
  fi
  line="$line ($(( $(date +%s) - t0 )) s)"
  echo "$line" | tee -a "$report"
done
cmake --build "$work/build" -j "$jobs" >"$work/build.log" 2>&1
echo "$tried breaks: $caught caught, $survived survived, $stale stale; $(( $(date +%s) - start )) s in all (report: $report)"
[ "$survived" = 0 ] && [ "$stale" = 0 ]
