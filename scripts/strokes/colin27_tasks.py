"""The Colin27 tasks both stroke corpora paint (make_corpus_strokes.py: disks; make_drag_strokes.py:
drags), their ground truth, the slice helpers, the one-stroke-a-line JSON writer, and the
definition of "outside the head".

Templates: Debian's mricron-data, /usr/share/mricron/templates: ch2.nii.gz (the MRI, uint8,
181 x 217 x 181, 1 mm), ch2bet.nii.gz (the brain), aal.nii.gz + aal.nii.txt (the atlas).

Tasks: the brain (ch2bet > 0) and AAL parcels, left and right together, chosen by name prefix
from aal.nii.txt (the voxel value is its first column). The ground_truth string names the mask
exactly, in one of two forms the corpus benchmark reads: "ch2bet.nii.gz > 0" or
"aal.nii.gz in 3,4,5" (voxel values of the atlas).

Outside the head (the figure "share of value-0 voxels outside the head called material"),
stated without NIfTI so a C++ benchmark can reproduce it on ch2's voxel array:
  1. F = the voxels with ch2 > 0.
  2. H = the largest 6-connected component of F (face neighbours only; the component with the
     most voxels).
  3. Outside = every voxel not in H that is 6-connected, through voxels not in H, to a voxel on
     the volume's boundary (any voxel with some index 0 or dim-1 that is not in H seeds the
     flood). The head is everything else: H with its enclosed holes filled.
On Colin27 (7 109 137 voxels) ch2 is exactly 0 at 2 957 530 voxels; outside the head are
2 957 609 voxels: all 2 957 530 zeros and 79 non-zero voxels in 51 small specks (at most 8
voxels each) outside H. No zero lies inside the head (every zero is 6-connected to the boundary
through zeros), so on Colin27 the figure's denominator equals the count of zeros; the definition
keeps it honest for a volume whose head encloses zeros. (With 26-connectivity in steps 2 and 3
instead, 2 957 575 voxels are outside: use 6.)
Needs Debian's python3-numpy, python3-scipy, python3-nibabel."""
import json
import os

import nibabel
import numpy as np
from scipy import ndimage

TEMPLATES = "/usr/share/mricron/templates"
# Task name -> AAL name prefixes (None: the brain mask).
TASKS = {
    "brain": None,
    "frontal": ("Frontal_",),
    "temporal": ("Temporal_",),
    "occipital": ("Occipital_",),
    "thalamus": ("Thalamus_",),
    "caudate_putamen": ("Caudate_", "Putamen_"),
    "hippocampus": ("Hippocampus_",),
    "insula": ("Insula_",),
}
BRUSH = ("disk in the slice plane: voxels whose in-plane squared distance to center "
         "<= radius^2")


def load(name, templates=TEMPLATES):
    return np.asarray(nibabel.load(os.path.join(templates, name)).dataobj)


def atlas_labels(prefixes, templates=TEMPLATES):
    labels = []
    with open(os.path.join(templates, "aal.nii.txt")) as f:
        for line in f:
            fields = line.split()
            if len(fields) >= 2 and fields[1].startswith(prefixes):
                labels.append(int(fields[0]))
    return sorted(labels)


def task_mask(name, templates=TEMPLATES):
    """The task's ground truth as a boolean volume, and its ground_truth string."""
    prefixes = TASKS[name]
    if prefixes is None:
        return load("ch2bet.nii.gz", templates) > 0, "ch2bet.nii.gz > 0"
    labels = atlas_labels(prefixes, templates)
    truth = f"aal.nii.gz in {','.join(map(str, labels))}"
    return np.isin(load("aal.nii.gz", templates), labels), truth


def disk(radius):
    """The brush: in-plane offsets whose squared distance to the centre is <= radius^2."""
    r = np.arange(-int(radius), int(radius) + 1)
    return (r[:, None] ** 2 + r[None, :] ** 2) <= radius * radius


def fits(plane, radius):
    """Centres where a whole disk lies in `plane` (and in the volume: the border counts as not)."""
    return ndimage.binary_erosion(plane, structure=disk(radius), border_value=0)


def take(volume, axis, index):
    return np.take(volume, index, axis=axis)


def centre(axis, index, uv):
    """The voxel [i, j, k] of in-plane (u, v) on slice `index` of `axis` (u, v: the other two
    axes in increasing order)."""
    c = [0, 0, 0]
    c[axis] = int(index)
    free = [a for a in range(3) if a != axis]
    c[free[0]], c[free[1]] = int(uv[0]), int(uv[1])
    return c


def dumps(doc):
    """JSON with one stroke a line, so a diff of two paintings reads stroke by stroke."""
    head = {key: value for key, value in doc.items() if key != "strokes"}
    lines = [json.dumps(stroke) for stroke in doc["strokes"]]
    return json.dumps(head)[:-1] + ', "strokes": [\n ' + ",\n ".join(lines) + "\n]}\n"


def outside_head_mask(ch2):
    """True outside the head (the module docstring's three steps): not in the largest
    6-connected component of ch2 > 0, and reachable from the volume's boundary through voxels
    not in it (6-connected)."""
    six = ndimage.generate_binary_structure(3, 1)
    labels, count = ndimage.label(np.asarray(ch2) > 0, structure=six)
    if count == 0:
        return np.ones(np.shape(ch2), dtype=bool)
    sizes = np.bincount(labels.ravel())
    sizes[0] = 0
    head = ndimage.binary_fill_holes(labels == sizes.argmax(), structure=six)
    return ~head
