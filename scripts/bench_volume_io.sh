#!/usr/bin/env bash
# Volume loading: Colin27 .nii.gz load time and 256^3 phantom generation (medians of one run).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(build/bin/volpaint-bench-volume-io --benchmark_report_aggregates_only=true 2>&1)
echo "$out"
median() { echo "$out" | awk -v n="$1/" 'index($1, n) == 1 && $1 ~ /_median$/ {print $2; exit}'; }
echo "figure colin27_load_ms $(median BM_LoadColin27) ms"
echo "figure head_phantom_256_ms $(median BM_HeadPhantom256) ms"
