#!/usr/bin/env bash
# Volumes larger than memory: Colin27 at 1024^3 and 2048^3 uint16, the trainer on the BigDataViewer file and the raw .nii (open, slicers, wheel steps, strokes, peak memory, label export), and the renderer.
# The volumes are made once into a cache folder (16 GiB for 2048^3 as .nii, 19 GiB more as
# BigDataViewer), named on the first line, and kept: too big for CI. VOLPAINT_BENCH_LARGE_SIZES
# picks the sizes (default "1024 2048"), VOLPAINT_BENCH_LARGE_CACHE the folder. Figures are
# named large_N_..., the raw .nii's with the suffix _nii.
set -euo pipefail
cd "$(dirname "$0")/.."
cache=${VOLPAINT_BENCH_LARGE_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/volpaint/bench-large}
sizes=${VOLPAINT_BENCH_LARGE_SIZES:-"1024 2048"}
colin27=/usr/share/mricron/templates/ch2.nii.gz  # Debian package mricron-data (scripts/setup.sh)
strokes=scripts/strokes/colin27_brain.json
bin=build/bin
mkdir -p "$cache"
echo "# cache folder: $cache; load average before: $(cut -d' ' -f1-3 /proc/loadavg), $(nproc) cores"

# The brain network, trained on Colin27 itself: position inputs are normalised, so it classifies
# the resampled volumes as it does Colin27.
weights=$cache/brain.json
[ -s "$weights" ] || "$bin/volpaint-trainer" --headless --volume "$colin27" --strokes "$strokes" \
  --train-seconds 4 --seed 1 --export-weights "$weights" >"$cache/brain.log" 2>&1 ||
  { cat "$cache/brain.log"; exit 1; }

make_data() {  # $1: edge
  local n=$1 nii=$cache/colin27_$1.nii
  if [ ! -s "$nii" ]; then
    echo "# making $nii (once)"
    nice -n 19 "$bin/volpaint-bench-large" --make-volume "$colin27" --size "$n" --out "$nii.partial"
    mv "$nii.partial" "$nii"
  fi
  [ -s "$cache/colin27_${n}_brain.json" ] ||
    "$bin/volpaint-bench-large" --scale-strokes "$strokes" --from "$colin27" --size "$n" \
      --out "$cache/colin27_${n}_brain.json"
  [ -s "$cache/colin27_$n.xml" ] ||
    nice -n 19 "$bin/volpaint-trainer" --convert-to-bdv "$nii" --output "$cache/colin27_$n.xml"
}

peak_mb() {  # GNU time's report in $1
  awk '/Maximum resident/ {printf "%.0f", $6 / 1024}' "$1"
}

trainer_figures() {  # $1: edge, $2: file, $3: figure suffix
  local n=$1 log
  log=$(mktemp)
  /usr/bin/time -v "$bin/volpaint-bench-large-trainer" --volume "$2" \
    --strokes "$cache/colin27_${n}_brain.json" >"$log" 2>&1 || { cat "$log"; exit 1; }
  sed -n "s/^figure \([a-z_]*\) /figure large_${n}_\1$3 /p" "$log"
  echo "figure large_${n}_trainer_rss_mb$3 $(peak_mb "$log") MB"
  rm -f "$log"
}

export_figure() {  # $1: edge, $2: file, $3: figure suffix
  local n=$1 log out
  log=$(mktemp)
  out=$(mktemp -u -p "${TMPDIR:-/tmp}" volpaint-large-labels.XXXXXX).nii
  local start=$SECONDS
  /usr/bin/time -v "$bin/volpaint-trainer" --apply "$weights" --volume "$2" \
    --export-labels "$out" >"$log" 2>&1 || { cat "$log"; rm -f "$out"; exit 1; }
  echo "figure large_${n}_export_labels_s$3 $((SECONDS - start)) s"
  echo "figure large_${n}_export_labels_rss_mb$3 $(peak_mb "$log") MB"
  rm -f "$log" "$out"
}

for n in $sizes; do
  make_data "$n"
  trainer_figures "$n" "$cache/colin27_$n.xml" ""
  trainer_figures "$n" "$cache/colin27_$n.nii" "_nii"
  export_figure "$n" "$cache/colin27_$n.xml" ""
  export_figure "$n" "$cache/colin27_$n.nii" "_nii"
done
if [ -x scripts/bench_large_renderer.sh ]; then
  VOLPAINT_BENCH_LARGE_CACHE=$cache VOLPAINT_BENCH_LARGE_SIZES=$sizes scripts/bench_large_renderer.sh
fi
