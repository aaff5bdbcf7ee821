#!/usr/bin/env python3
"""Resamples a NIfTI volume onto an N^3 grid covering the same field of view (trilinear), and
scales stroke files with it: the large-volume data of the render benchmark (scripts/bench.sh
render), e.g. Colin27 at 512^3. Benchmark data only, never part of the product.

usage: resample.py IN.nii.gz N OUT.nii.gz [STROKES.json OUT_STROKES.json]...
"""
import json
import sys

import nibabel as nib
import numpy as np
from scipy import ndimage


def resample(path, n, out):
    img = nib.load(path)
    data = np.asanyarray(img.dataobj)
    zoom = [n / s for s in data.shape[:3]]
    big = ndimage.zoom(data.astype(np.float32), zoom, order=1)
    big = np.clip(np.rint(big), np.iinfo(data.dtype).min, np.iinfo(data.dtype).max).astype(
        data.dtype) if np.issubdtype(data.dtype, np.integer) else big.astype(data.dtype)
    affine = img.affine.copy()
    affine[:3, :3] = affine[:3, :3] @ np.diag([1 / z for z in zoom])
    out_img = nib.Nifti1Image(big, affine)
    out_img.set_qform(affine, 1)
    out_img.set_sform(affine, 1)
    nib.save(out_img, out)
    return data.shape[:3]


def scale_strokes(path, shape, n, out):
    doc = json.load(open(path))
    for s in doc["strokes"]:
        s["center"] = [int(c * n // e) for c, e in zip(s["center"], shape)]
        # In-plane radius: the slice's first in-plane axis, as the trainer bench scales it.
        s["radius"] = s["radius"] * n / shape[(s["axis"] + 1) % 3]
    doc["volume"] = f"{doc.get('volume', 'volume')} resampled to {n}^3"
    json.dump(doc, open(out, "w"), indent=1)


def main(argv):
    if len(argv) < 4 or len(argv) % 2:
        sys.exit(__doc__)
    n = int(argv[2])
    shape = resample(argv[1], n, argv[3])
    for i in range(4, len(argv), 2):
        scale_strokes(argv[i], shape, n, argv[i + 1])


if __name__ == "__main__":
    main(sys.argv)
