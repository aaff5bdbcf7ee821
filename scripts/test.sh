#!/usr/bin/env bash
# Installs what is missing, builds, runs the whole test suite; ends with the runner's summary line.
set -uo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh || { echo "test.sh: setup or build failed"; exit 1; }
log=$(mktemp)
ctest --test-dir build --output-on-failure -j"$(nproc)" --timeout 900 2>&1 | tee "$log"
status=${PIPESTATUS[0]}
# Scripted end-to-end checks live in scripts/*_test.sh; each prints "PASS name" or "SKIP name: why".
for t in scripts/*_test.sh; do
  [ -e "$t" ] || continue
  if bash "$t"; then :; else echo "FAIL $(basename "$t")"; status=1; fi
done
summary=$(grep -E '^[0-9]+% tests passed' "$log" | tail -1)
rm -f "$log"
echo "${summary:-ctest printed no summary}"
exit "$status"
