#!/usr/bin/env bash
# Dice on the Colin27 corpora of 8 structures, network beside a 100-tree random forest: disks (K10/K20 x 3 seeds) and drags (3 testers).
# Strokes: scripts/strokes/corpus/ (disks, scripts/strokes/make_corpus_strokes.py) and scripts/strokes/drags/
# (drags as a person paints, scripts/strokes/make_drag_strokes.py; figures corpus_drags_*, among them
# corpus_drags_air_material: the share of the air around the head called material); ground truth: ch2bet and
# the AAL atlas from Debian's mricron-data (COLIN_DIR to read them from elsewhere). The network: the
# trainer's defaults (paper11 + position squared + sin/cos position encodings at 3 octaves), Dice at p >= 0.5 after 1 and 3 s of training
# (SECONDS_TO_CHECK, e.g. 1,3,10). The forest (tests/bench/corpus_forest.py, reference only) trains on
# the same painted samples' feature rows, exported by the bench; its results are cached by sample
# hash in build/corpus/forest.csv. Extra arguments go to the bench (e.g. --position-noise 0).
# CSV: build/corpus/curve.csv (every checkpoint), build/corpus/network.csv (one line per run).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build -j2 --target volpaint-bench-corpus >/dev/null
colin="${COLIN_DIR:-/usr/share/mricron/templates}"
python="${PYTHON:-/usr/bin/python3}"  # Debian's, which has python3-sklearn
out=build/corpus
mkdir -p "$out"
./build/bin/volpaint-bench-corpus --volume "$colin/ch2.nii.gz" --templates "$colin" \
  --corpus scripts/strokes/corpus --corpus scripts/strokes/drags --checkpoints "${SECONDS_TO_CHECK:-1,3}" --export "$out/export" \
  --csv "$out/curve.csv" --summary "$out/network.csv" "$@"
"$python" tests/bench/corpus_forest.py "$out/export" "$out/network.csv" "$out/forest.csv" --k 10 --k 20 --k 0
