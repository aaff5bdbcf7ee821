#!/usr/bin/env bash
# scripts/run.sh's own two-material scene, headless: how much of the box corners is called material.
# The headless trainer paints the bundled strokes (the brain, then the scalp) and trains as run.sh
# does; tests/bench/corner_material.py then prints, per material, the share of the voxels within
# 10 voxels of a box corner with p >= 0.4, and the figure run_scene_corner_material (the largest).
# TRAIN_FLAGS adds trainer flags (e.g. "--position-box-margin -1" for no position box).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-trainer >/dev/null
volume=/usr/share/mricron/templates/ch2.nii.gz
out=build/run_scene
rm -rf "$out"; mkdir -p "$out"
# shellcheck disable=SC2086  # TRAIN_FLAGS is a list of flags
build/bin/volpaint-trainer --headless --volume "$volume" \
  --strokes scripts/strokes/colin27_brain.json --strokes scripts/strokes/colin27_scalp.json \
  --train-seconds 4 --export-probability "$out/probability.nii.gz" ${TRAIN_FLAGS:-} >"$out/trainer.log" 2>&1 ||
  { tail "$out/trainer.log"; exit 1; }
"${PYTHON:-/usr/bin/python3}" tests/bench/corner_material.py "$out"/probability*.nii.gz
