#!/usr/bin/env bash
# Dice against training time on the Colin27 brain strokes (K10, K20 x 3 seeds) and the head phantom.
# Headline spec: paper11 + position squared (14 inputs), the trainer's defaults (8 hidden), 10 s per
# run; the comparison specs (value, value+gradient, paper's 11) run 5 s. CSV: build/error_vs_time.csv.
# Colin27 comes from Debian's mricron-data; set COLIN_DIR to read it from elsewhere.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-error-vs-time >/dev/null
colin="${COLIN_DIR:-/usr/share/mricron/templates}"
strokes=()
for k in 10 20; do for s in 0 1 2; do strokes+=(--strokes "../shared/bench/brain_K${k}_seed${s}.json"); done; done
./build/bin/volpaint-bench-error-vs-time --volume "$colin/ch2.nii.gz" --truth "$colin/ch2bet.nii.gz" \
  "${strokes[@]}" --phantom 64 \
  --spec value --spec value_grad --spec paper11 --spec paper11_sq --headline paper11_sq \
  --seconds 10 --compare-seconds 5 --csv build/error_vs_time.csv "$@"
