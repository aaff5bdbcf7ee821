"""How much of a volume's box corners a classification calls material: the share of the voxels
within 10 voxels (Euclidean, voxel units) of one of the 8 corners of the grid whose probability
is at least 0.4 (the default opacity ramp's start, so what a renderer begins to draw). Corners
are air in a head scan: a classifier that fills them has extrapolated by position alone.

Usage: /usr/bin/python3 tests/bench/corner_material.py PROBABILITY.nii.gz [...]
Prints one line per file and `figure run_scene_corner_material VALUE share`, the largest share.
Needs Debian's python3-numpy and python3-nibabel. A reference only: nothing in the product runs it.
"""
import sys

import nibabel
import numpy as np

RADIUS = 10
THRESHOLD = 0.4


def probability(path):
    p = np.asarray(nibabel.load(path).get_fdata(dtype=np.float32))
    return p / 255.0 if p.max() > 1.0 + 1e-6 else p  # a uint8 export without scaling


def corner_mask(shape):
    grids = np.ogrid[tuple(slice(0, n) for n in shape)]
    mask = np.zeros(shape, bool)
    for corner in range(8):
        d2 = 0
        for axis, g in enumerate(grids):
            end = 0 if not corner >> axis & 1 else shape[axis] - 1
            d2 = d2 + (g - end) ** 2
        mask |= d2 <= RADIUS * RADIUS
    return mask


def main():
    worst = 0.0
    for path in sys.argv[1:]:
        p = probability(path)
        corners = corner_mask(p.shape)
        share = float(np.count_nonzero(p[corners] >= THRESHOLD)) / np.count_nonzero(corners)
        print(f"{path}: {share:.6f} of {np.count_nonzero(corners)} corner voxels at p >= "
              f"{THRESHOLD}")
        worst = max(worst, share)
    print(f"figure run_scene_corner_material {worst:.6f} share")


if __name__ == "__main__":
    main()
