#!/usr/bin/env bash
# Does the stored type change the classification? Colin27 (uint8) written as an axial DICOM series,
# converted by dcm2niix (a uint16 NIfTI, rows stored bottom-up), and both trained headless with
# the bundled brain strokes; prints the Dice of the two probability exports (p >= 0.5) against
# two runs on the same file. --keep-file-axes keeps each file's own axis order (no RAS reordering).
# Usage: scripts/volumes/stored_type_dice.sh [OUT_DIR] [--keep-file-axes]
set -euo pipefail
cd "$(dirname "$0")/../.."
out="${1:-build/scratch/stored_type}"; shift || true
extra=("$@")
colin=/usr/share/mricron/templates/ch2.nii.gz
rm -rf "$out" && mkdir -p "$out/dcm2niix"
/usr/bin/python3 tests/data/write_colin27_formats.py "$colin" "$out/formats" >/dev/null
dcm2niix -o "$out/dcm2niix" -f colin "$out/formats/dicom_axial" >/dev/null
train() {
  build/bin/volpaint-trainer --headless --volume "$1" --strokes scripts/strokes/colin27_brain.json \
    --features value --hidden 8 --train-seconds 1 --export-probability "$2" "${extra[@]}" >/dev/null
}
train "$colin" "$out/a.nii.gz"
train "$colin" "$out/b.nii.gz"
train "$out/dcm2niix/colin.nii" "$out/c.nii.gz"
/usr/bin/python3 - "$out" <<'PY'
import sys
import nibabel as nib
import numpy as np
out = sys.argv[1]
# The exports share the grid they were trained on; compare them in world space via nibabel's
# closest-canonical order, so a flipped export is compared voxel for voxel with the original.
mask = lambda f: np.asanyarray(nib.as_closest_canonical(nib.load(f)).dataobj) >= 0.5
dice = lambda a, b: 2 * (a & b).sum() / (a.sum() + b.sum())
a, b, c = (mask("%s/%s.nii.gz" % (out, n)) for n in "abc")
print("figure stored_type_dice_same_file %.4f" % dice(a, b))
print("figure stored_type_dice_uint8_vs_dcm2niix_uint16 %.4f" % dice(a, c))
PY
