"""Writes the corpus's stroke files (docs/corpus.md): simulated users painting structures of the
Colin27 head the way the brain benchmark's strokes are painted, volpaint-strokes/1, into
scripts/strokes/corpus/.
Run once; the output is committed, so the benchmark never depends on this script's libraries.

Tasks: the brain (ch2bet > 0) and AAL parcels, left and right together, chosen by name prefix
from aal.nii.txt (the voxel value is its first column). Painting, per task, K and seed: on each
of 3 slices (one per axis, through the structure's centroid), K disks of radius 4 wholly inside
the structure and K wholly outside it, half of those with their centre within 10 voxels of it.
A bilateral structure's centroid can fall between its halves (hippocampus, insula), so each
slice is the one nearest the centroid on which K inside disks fit.

The ground_truth field names the mask exactly, in one of two forms the corpus benchmark reads:
"ch2bet.nii.gz > 0" or "aal.nii.gz in 3,4,5" (voxel values of the atlas). The tasks, their masks
and the writer are shared with make_drag_strokes.py (the drag corpus) in colin27_tasks.py.

Usage: /usr/bin/python3 scripts/strokes/make_corpus_strokes.py [TEMPLATES_DIR] [--masks OUT_DIR]
With --masks, writes each task's ground truth instead, as OUT_DIR/<task>.nii.gz (uint8, 1 inside,
on the volume's grid: the trainer's --ground-truth for the corrective loop); never commit those.
Needs Debian's python3-numpy, python3-scipy, python3-nibabel."""
import os
import sys

import nibabel
import numpy as np
from scipy import ndimage

import colin27_tasks
from colin27_tasks import BRUSH, TASKS, centre, dumps, fits, take

RADIUS = 4
NEAR = 10  # voxels: an outside disk whose centre is this close to the structure is "near"
KS = (10, 20)
SEEDS = (0, 1, 2)

args = sys.argv[1:]
masks_dir = None
if "--masks" in args:
    at = args.index("--masks")
    masks_dir = args[at + 1]
    del args[at:at + 2]
templates = args[0] if args else colin27_tasks.TEMPLATES
out_dir = os.path.join(sys.path[0], "corpus")


def task_mask(name):
    return colin27_tasks.task_mask(name, templates)


def choose_slice(mask, axis, k):
    centroid = int(round(np.argwhere(mask)[:, axis].mean()))
    order = sorted(range(mask.shape[axis]), key=lambda i: (abs(i - centroid), i))
    for i in order:
        if fits(take(mask, axis, i), RADIUS).sum() >= k:
            return i
    raise RuntimeError(f"no slice along axis {axis} fits {k} disks")


def pick(rng, candidates, count):
    """`count` distinct centres drawn from the True pixels of a 2-D array, in draw order."""
    coords = np.argwhere(candidates)
    if len(coords) < count:
        raise RuntimeError(f"only {len(coords)} candidate centres for {count} disks")
    return coords[rng.choice(len(coords), size=count, replace=False)]


def paint(mask, distance, k, seed, task_index):
    rng = np.random.default_rng([seed, task_index, k])
    strokes = []
    for axis in (2, 1, 0):  # the order of ../shared/bench's files
        index = choose_slice(mask, axis, k)
        inside = fits(take(mask, axis, index), RADIUS)
        outside = fits(~take(mask, axis, index), RADIUS)
        near = outside & (take(distance, axis, index) <= NEAR)
        far = outside & ~near
        groups = ((inside, k, "material"), (near, k // 2, "background"),
                  (far, k - k // 2, "background"))
        for candidates, count, label in groups:
            for uv in pick(rng, candidates, count):
                strokes.append({"axis": axis, "center": centre(axis, index, uv),
                                "radius": RADIUS, "paint": label})
    return strokes


def write_masks(folder):
    """Each task's mask as a uint8 NIfTI on the atlas's (the volume's) grid."""
    os.makedirs(folder, exist_ok=True)
    affine = nibabel.load(os.path.join(templates, "ch2bet.nii.gz")).affine
    for name in TASKS:
        mask, truth = task_mask(name)
        path = os.path.join(folder, f"{name}.nii.gz")
        nibabel.save(nibabel.Nifti1Image(mask.astype(np.uint8), affine), path)
        print(f"{path}: {int(mask.sum())} voxels, {truth[:60]}")


def main():
    os.makedirs(out_dir, exist_ok=True)
    for task_index, name in enumerate(TASKS):
        mask, truth = task_mask(name)
        distance = ndimage.distance_transform_edt(~mask)  # voxels to the structure (0 inside)
        for k in KS:
            for seed in SEEDS:
                doc = {"format": "volpaint-strokes/1", "volume": "ch2.nii.gz", "task": name,
                       "ground_truth": truth,
                       "brush": BRUSH,
                       "strokes": paint(mask, distance, k, seed, task_index)}
                path = os.path.join(out_dir, f"{name}_K{k}_seed{seed}.json")
                with open(path, "w") as f:
                    f.write(dumps(doc))
        print(f"{name}: {int(mask.sum())} voxels, {truth[:60]}")


if masks_dir:
    write_masks(masks_dir)
else:
    main()
