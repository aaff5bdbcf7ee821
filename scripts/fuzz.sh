#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz/*_fuzz.cpp) with clang and runs each for a bounded time.
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET (default 60)] [TARGET ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"; shift || true
bash scripts/setup.sh --no-build
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOLPAINT_FUZZ=ON >/dev/null
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in tests/fuzz/*_fuzz.cpp; do n=$(basename "$f" _fuzz.cpp); targets+=("$n"); done
fi
status=0
for t in "${targets[@]}"; do
  cmake --build build-fuzz -j"$(nproc)" --target "volpaint-fuzz-$t" >/dev/null
  corpus="build-fuzz/corpus/$t"; mkdir -p "$corpus"
  [ -d "tests/fuzz/seeds/$t" ] && cp -n tests/fuzz/seeds/"$t"/* "$corpus"/ 2>/dev/null || true
  echo "fuzz: $t for ${seconds}s"
  if build-fuzz/bin/volpaint-fuzz-"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -max_len=65536 \
       -print_final_stats=1 "$corpus" > "build-fuzz/$t.log" 2>&1; then
    echo "fuzz: $t ok: $(grep -E 'stat::number_of_executed_units' "build-fuzz/$t.log" | awk '{print $2}') runs, no crash"
  else
    echo "fuzz: $t FAILED, see build-fuzz/$t.log"; tail -30 "build-fuzz/$t.log"; status=1
  fi
done
exit $status
