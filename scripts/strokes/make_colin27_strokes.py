"""Writes the stroke scripts that scripts/run.sh paints on the Colin27 head (run once; output kept
in this folder). Brain: disks inside ch2bet's brain (material) and outside it (not material), on
one slice per axis. Scalp: disks on the skin and scalp just inside the head's outline (material)
and in the brain and the air (not material), as a second, faint material.

Usage: python3 scripts/strokes/make_colin27_strokes.py [TEMPLATES_DIR]"""
import gzip
import json
import math
import random
import struct
import sys

templates = sys.argv[1] if len(sys.argv) > 1 else "/usr/share/mricron/templates"


def load(name):
    data = gzip.open(f"{templates}/{name}").read()
    dims = struct.unpack_from("<8h", data, 40)[1:4]
    offset = int(struct.unpack_from("<f", data, 108)[0])
    return dims, data[offset:offset + dims[0] * dims[1] * dims[2]]


(nx, ny, nz), head = load("ch2.nii.gz")
_, brain = load("ch2bet.nii.gz")


def at(vol, x, y, z):
    return vol[(z * ny + y) * nx + x]


def in_plane(axis, c, u, v):
    p = list(c)
    free = [a for a in range(3) if a != axis]
    p[free[0]], p[free[1]] = u, v
    return p


def disk_is(pred, axis, c, r):
    free = [a for a in range(3) if a != axis]
    for du in range(-r, r + 1):
        for dv in range(-r, r + 1):
            if du * du + dv * dv > r * r:
                continue
            p = list(c)
            p[free[0]] += du
            p[free[1]] += dv
            if not (0 <= p[0] < nx and 0 <= p[1] < ny and 0 <= p[2] < nz) or not pred(*p):
                return False
    return True


def sample(rng, pred, axis, slice_index, count, radius):
    free = [a for a in range(3) if a != axis]
    sizes = (nx, ny, nz)
    found, tries = [], 0
    while len(found) < count and tries < 20000:
        tries += 1
        c = [0, 0, 0]
        c[axis] = slice_index
        c[free[0]] = rng.randrange(radius, sizes[free[0]] - radius)
        c[free[1]] = rng.randrange(radius, sizes[free[1]] - radius)
        if disk_is(pred, axis, c, radius):
            found.append(c)
    return found


def is_brain(x, y, z):
    return at(brain, x, y, z) > 0


def is_scalp(x, y, z):  # bright tissue of the head, outside the brain, near the head's outline
    if at(brain, x, y, z) or at(head, x, y, z) < 60:
        return False
    for d in range(6, 9):  # air a few voxels away along some axis: we are near the surface
        for dx, dy, dz in ((d, 0, 0), (-d, 0, 0), (0, d, 0), (0, -d, 0), (0, 0, d), (0, 0, -d)):
            qx, qy, qz = x + dx, y + dy, z + dz
            if not (0 <= qx < nx and 0 <= qy < ny and 0 <= qz < nz) or at(head, qx, qy, qz) < 15:
                return True
    return False


def is_air(x, y, z):
    return at(head, x, y, z) < 15 and not at(brain, x, y, z)


def strokes(rng, material, background, per_slice, radius=4):
    out = []
    for axis, index in ((0, nx // 2 - 20), (1, ny // 2), (2, nz // 2 + 5)):
        for c in sample(rng, material, axis, index, per_slice, radius):
            out.append({"axis": axis, "center": c, "radius": radius, "paint": "material"})
        for pred, n in background:
            for c in sample(rng, pred, axis, index, n, 3):
                out.append({"axis": axis, "center": c, "radius": 3, "paint": "background"})
    return out


rng = random.Random(27)
not_brain = lambda x, y, z: not is_brain(x, y, z)
brain_doc = {"format": "volpaint-strokes/1", "volume": "ch2.nii.gz", "task": "brain",
             "ground_truth": "ch2bet.nii.gz > 0",
             "material": {"name": "brain", "colour": [1.0, 0.55, 0.75], "opacity": 1.0},
             "strokes": strokes(rng, is_brain, [(not_brain, 14), (is_scalp, 6)], 14)}
scalp_doc = {"format": "volpaint-strokes/1", "volume": "ch2.nii.gz", "task": "scalp",
             "material": {"name": "scalp", "colour": [0.95, 0.85, 0.6], "opacity": 0.06},
             "strokes": strokes(rng, is_scalp, [(is_brain, 10), (is_air, 24)], 16, radius=2)}
for name, doc in (("colin27_brain.json", brain_doc), ("colin27_scalp.json", scalp_doc)):
    with open(f"{sys.path[0]}/{name}", "w") as f:
        json.dump(doc, f, indent=1)
    print(f"wrote {name}: {len(doc['strokes'])} strokes")
