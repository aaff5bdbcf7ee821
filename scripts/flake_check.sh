#!/usr/bin/env bash
# Hunts flaky tests: runs the whole ctest suite N times in a row in random order, and every
# scripted test (scripts/*_test.sh) twice, then prints each test that failed at least once.
# Not part of CI.
# Usage: scripts/flake_check.sh [N]   (default 5; the build must exist: scripts/setup.sh)
# Under load: two copies at once, the second on a build tree of its own (each tree has its own
# scratch folders, build/scratch/<test>, which two copies of one tree would share):
#   cmake -S . -B build-b -DCMAKE_BUILD_TYPE=Release && cmake --build build-b -j2
#   scripts/flake_check.sh 5 & FLAKE_BUILD=build-b FLAKE_SCRIPTS=0 scripts/flake_check.sh 5
# FLAKE_BUILD: the build tree whose ctest suite runs (default build); FLAKE_SCRIPTS=0 leaves out
# the scripted tests (they run from build/ and write under build/).
# Exit status: 0 when nothing failed, 1 otherwise.
set -uo pipefail
cd "$(dirname "$0")/.."
rounds=${1:-5}
tree=${FLAKE_BUILD:-build}
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "flake_check.sh: N must be a positive count, not '$rounds'" >&2; exit 2; }
[ -f "$tree/CTestTestfile.cmake" ] || { echo "flake_check.sh: no $tree/ (run scripts/setup.sh first)" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures="$work/failures"
: >"$failures"

for round in $(seq "$rounds"); do
  log="$work/ctest_$round.log"
  start=$SECONDS
  before=$(wc -l <"$failures")
  ctest --test-dir "$tree" -j"$(nproc)" --schedule-random --timeout 900 --output-on-failure >"$log" 2>&1
  # ctest lists each failure after "The following tests FAILED:" as "  NN - Name (Failed)".
  sed -n '/The following tests FAILED:/,$p' "$log" |
    sed -nE 's/^[[:space:]]*[0-9]+ - (.+) \(([A-Za-z ]+)\)$/ctest \1 (\2)/p' >>"$failures"
  summary=$(grep -E '^[0-9]+% tests passed' "$log" | tail -1)
  echo "round $round/$rounds: ${summary:-ctest printed no summary} ($((SECONDS - start)) s)"
  [ "$(wc -l <"$failures")" -gt "$before" ] && cp "$log" "$tree/flake_check_round_$round.log"
done

passes=2
[ "${FLAKE_SCRIPTS:-1}" = 0 ] && passes=0
for pass in $(seq "$passes"); do
  for t in scripts/*_test.sh; do
    [ -e "$t" ] || continue
    name=$(basename "$t" .sh)
    if ! bash "$t" >"$work/$name.log" 2>&1; then
      echo "script $name (failed)" >>"$failures"
      cp "$work/$name.log" "build/flake_check_${name}_$pass.log"
    fi
  done
  echo "scripts pass $pass/$passes done"
done

if [ -s "$failures" ]; then
  echo "flake_check: tests that failed at least once (count, test); logs in $tree/flake_check_*.log"
  sort "$failures" | uniq -c | sort -rn
  exit 1
fi
echo "flake_check: no failures in $rounds ctest rounds ($tree) and $passes script passes"
