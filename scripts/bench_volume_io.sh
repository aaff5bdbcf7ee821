#!/usr/bin/env bash
# Volume loading: Colin27 .nii.gz load time and 256^3 phantom generation; the child process DICOM
# is read in: its fork from a parent holding 1 GiB, the extra time to hand a 256^3 float volume
# back, a small DICOM file's whole load (medians of one run).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(build/bin/volpaint-bench-volume-io --benchmark_report_aggregates_only=true 2>&1)
echo "$out"
median() { echo "$out" | awk -v n="$1/" 'index($1, n) == 1 && $1 ~ /_median$/ {print $2; exit}'; }
echo "figure colin27_load_ms $(median BM_LoadColin27) ms"
echo "figure head_phantom_256_ms $(median BM_HeadPhantom256) ms"
echo "figure child_read_fork_1gib_parent_ms $(median BM_ChildReadFrom1GiBParent) ms"
echo "figure child_read_256_extra_ms $(echo "$(median BM_Volume256InChild) - $(median BM_Volume256InProcess)" | bc) ms"
echo "figure dicom_ct_small_load_ms $(median BM_LoadCtSmallDicom) ms"
