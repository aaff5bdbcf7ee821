#!/usr/bin/env bash
# A 512^3 uint16 volume (256 MiB: Colin27 resampled, volpaint-bench-large) under
# --memory-budget 64M is read in pieces: the label export (--apply) and the trainer window (under
# Xvfb, the brain strokes scaled to it painted, 8 s of training) stay under the budget plus a
# stated overhead, peak RSS measured with GNU time, and the labels equal those of the volume held
# whole. Measured: the export peaks at 190 MB (465 MB held whole), the window at 666 MB (1283 MB
# held whole; the window alone on Colin27 takes 320 MB). The overheads allowed: 192 MB for the
# export (the classifier's windows, HDF5 and the program), 704 MB for the window (the window's
# own, its overview and that overview's 3-D textures, the samples). Prints PASS or SKIP.
set -uo pipefail
cd "$(dirname "$0")/.."
name=memory_budget
source scripts/xvfb.sh
skip_without "$name" Xvfb
[ -x /usr/bin/time ] || { echo "SKIP $name: GNU time (/usr/bin/time) is not installed"; exit 0; }
bin=build/bin
colin27=/usr/share/mricron/templates/ch2.nii.gz
out=${VOLPAINT_TEST_OUT:-build/test-out}/$name
rm -rf "$out"; mkdir -p "$out"
trap 'rm -rf "$out"; [ -n "${xvfb:-}" ] && kill "$xvfb" 2>/dev/null' EXIT
fail() { echo "FAIL $name: $*"; exit 1; }
budget_mb=64

"$bin/volpaint-bench-large" --make-volume "$colin27" --size 512 --out "$out/head.nii" \
  >"$out/make.log" 2>&1 || fail "could not make the volume: $(tail -2 "$out/make.log")"
"$bin/volpaint-bench-large" --scale-strokes scripts/strokes/colin27_brain.json --from "$colin27" \
  --size 512 --out "$out/brain.json" >>"$out/make.log" 2>&1 || fail "could not scale the strokes"
"$bin/volpaint-trainer" --headless --volume "$colin27" --strokes scripts/strokes/colin27_brain.json \
  --train-seconds 2 --seed 1 --export-weights "$out/weights.json" >"$out/train.log" 2>&1 ||
  fail "could not train: $(tail -2 "$out/train.log")"

peak_mb() { awk '{ printf "%d", $1 / 1024 }' "$1"; }

/usr/bin/time -o "$out/apply.time" -f '%M' "$bin/volpaint-trainer" --headless \
  --apply "$out/weights.json" --volume "$out/head.nii" --memory-budget ${budget_mb}M \
  --export-labels "$out/labels.nii" >"$out/apply.log" 2>&1 ||
  fail "--apply under the budget failed: $(tail -2 "$out/apply.log")"
grep -q "read in pieces" "$out/apply.log" || fail "--apply did not read the volume in pieces"
apply_mb=$(peak_mb "$out/apply.time")
[ "$apply_mb" -le $((budget_mb + 192)) ] ||
  fail "--apply peaked at $apply_mb MB, over the budget of $budget_mb MB + 192 MB"
"$bin/volpaint-trainer" --headless --apply "$out/weights.json" --volume "$out/head.nii" \
  --export-labels "$out/labels_whole.nii" >"$out/whole.log" 2>&1 || fail "--apply held whole failed"
cmp -s "$out/labels.nii" "$out/labels_whole.nii" || fail "labels read in pieces differ from whole"

start_xvfb "$out/xvfb.log" || fail "Xvfb did not start"
/usr/bin/time -o "$out/window.time" -f '%M' "$bin/volpaint-trainer" "$out/head.nii" \
  --memory-budget ${budget_mb}M --strokes "$out/brain.json" --exit-after 8 \
  --session "$out/session.vps" >"$out/window.log" 2>&1 ||
  fail "the window failed: $(tail -3 "$out/window.log")"
grep -q "read in pieces" "$out/window.log" || fail "the window did not read the volume in pieces"
window_mb=$(peak_mb "$out/window.time")
[ "$window_mb" -le $((budget_mb + 704)) ] ||
  fail "the window peaked at $window_mb MB, over the budget of $budget_mb MB + 704 MB"
echo "PASS $name (budget $budget_mb MB: --apply peak $apply_mb MB, labels equal to held whole; window peak $window_mb MB)"
