"""Writes the drag corpus: simulated testers painting the 8 Colin27 tasks of the disk corpus
(colin27_tasks.py: same TASKS, same ground_truth strings) the way a person paints in the trainer
window, by dragging the mouse, into scripts/strokes/drags/<task>_<style>_seed<s>.json, 24 files
(volpaint-strokes/1, one dab a line). Run once; the output is committed.

The tester modelled (measured in the trainer: 27 drags with the default brush, 376 material and
917 not-material dabs on two or three slices: long strokes through the brain, then strokes on
the air and scalp that looked wrong):

Slices: axis-aligned, near the structure's middle: for each chosen axis the slice nearest the
  centroid (jittered by up to 3 slices, as a person scrolls "to about the middle") on which the
  structure has real area: at least a quarter of the most brush centres any slice of that axis
  fits, and at least 20.
Brush: one radius per file (3, the trainer's default, half the time; else 2, 4 or 5); a slice
  where the structure fits fewer than 40 brush centres is painted with a smaller brush (down
  to 2), as a person shrinks the brush for a small structure.
A drag: the mouse moves at 60 Hz along a smooth path (heading with inertia, a random turn rate,
  speed 0.8-3 voxels a frame, started in the direction of the longest straight run); each frame
  leaves dabs exactly as the trainer's paint_drag does (trainer/window/trainer_app.cpp: a dab every
  max(0.5, radius/2) voxels from the last dab, centres floored; a frame that moved less than
  that adds nothing), except that the press leaves one dab (the trainer's leaves the same dab
  twice). When the next frame would put a dab where the whole disk does not fit the drag's
  region, the person steers (the smallest turn, up to 2 radians, that keeps it in) or, if no
  turn does, lets go. Every dab is one stroke with "drag": N, the drag's index in the file
  (0, 1, ...), so a benchmark can hold out a whole drag as the trainer's undo does.
Material: drags through the structure's interior (region: the slice of the mask; each disk
  wholly inside it), 20-90 voxels of path each, shorter where the structure is small.
Not material (paint "background"), each disk wholly outside the structure and wholly in one of:
  air     outside the head (colin27_tasks.outside_head_mask), 30-100 voxels of path;
  scalp   the head outside ch2bet (scalp, skull, neck), 20-70;
  csf     dark brain: ch2bet with ch2 < 45 (ventricles, big sulci), 8-25; atlas tasks only
          (for the brain task it is brain);
  near    other brain (ch2bet, ch2 >= 45) with the dab's centre within 10 voxels of the
          structure, 15-50; atlas tasks only;
  far     other brain farther than 10 voxels, 15-50; atlas tasks only.
  Each slice's first two background drags are air and scalp (in random order), then drawn with
  weights air 3, scalp 3 (brain task: air 1, scalp 1), near 3, far 1, csf 1.
Order: slice by slice, the material drags, then the background drags; then the corrections:
  1-3 short drags (6-20 voxels of path) on the air within 15 voxels of the head or on the
  scalp, on the painted slices, as a person paints after looking at the result. Their drag
  indices are the file's "correction_drags"; "drag_regions" names each drag's region
  (material, air, scalp, csf, near, far, correction); the reader ignores those keys and
  "style", "seed".
The figure "share of value-0 voxels outside the head called material" counts outside the head
  as colin27_tasks.outside_head_mask does; colin27_tasks.py's docstring states it for C++.
Styles (seed 0 more_background, seed 1 more_material, seed 2 one_slice: STYLE_OF_SEED):
  more_background  2 or 3 slices (axes drawn), 2-4 material drags a slice, background dabs
                   about 2.5-3.5 times the material dabs (the measured tester);
  more_material    2 or 3 slices, 4-6 material drags a slice, background dabs about 0.25-0.4
                   times the material dabs;
  one_slice        everything on one slice (axis drawn), 3-6 material drags, background about
                   1-3 times the material dabs.
Deterministic: numpy default_rng([task index, style index, seed]).

At the end every file written is checked (check_files): it parses as JSON with the disk
corpus's shape (format, volume, task, ground_truth, brush, strokes; each stroke axis, center,
radius, paint, plus drag), drags are numbered 0, 1, ... in file order, one drag stays on one
slice with one paint and one radius, every material disk lies wholly inside the task's mask and
every background disk wholly outside it, both wholly inside the volume; a failure raises.

Usage: /usr/bin/python3 scripts/strokes/make_drag_strokes.py [TEMPLATES_DIR]
Needs Debian's python3-numpy, python3-scipy, python3-nibabel."""
import glob
import json
import math
import os
import sys

import numpy as np
from scipy import ndimage

import colin27_tasks
from colin27_tasks import BRUSH, TASKS, centre, dumps, fits, take

STYLES = {
    # name: (slice counts, material drags a slice, background dabs / material dabs)
    "more_background": ((2, 3), (2, 4), (2.5, 3.5)),
    "more_material": ((2, 3), (4, 6), (0.25, 0.4)),
    "one_slice": ((1,), (3, 6), (1.0, 3.0)),
}
SEEDS = (0, 1, 2)
# Each seed paints in one style, so a task has three testers (and the benchmark 24 runs, not 72:
# its forest reference costs most of a minute a run).
STYLE_OF_SEED = {0: "more_background", 1: "more_material", 2: "one_slice"}
NEAR = 10         # voxels: "near" other brain has the dab centre this close to the structure
DARK = 45         # ch2 below this inside ch2bet is CSF a person sees as dark
HEAD_NEAR = 15    # voxels: correction drags on the air stay this close to the head
JITTER = 3        # slices a person's "middle" is off the centroid
MIN_CENTRES = 40  # a slice fitting fewer material brush centres gets a smaller brush
# Path length ranges (voxels) per region.
LENGTH = {"material": (20, 90), "air": (30, 100), "scalp": (20, 70), "csf": (8, 25),
          "near": (15, 50), "far": (15, 50), "correction": (6, 20)}
WEIGHT = {"air": 3, "scalp": 3, "near": 3, "far": 1, "csf": 1}
BRAIN_WEIGHT = {"air": 1, "scalp": 1}
MAX_BACKGROUND_DRAGS = 12  # a slice

templates = colin27_tasks.TEMPLATES  # main() takes TEMPLATES_DIR from the command line
out_dir = os.path.join(os.path.dirname(os.path.abspath(__file__)), "drags")


def choose_slice(rng, mask, axis, radius):
    """The slice nearest the (jittered) centroid where the mask fits real area of brush
    centres; None if no slice fits any."""
    counts = np.array([fits(take(mask, axis, i), radius).sum() for i in range(mask.shape[axis])])
    if counts.max() == 0:
        return None
    need = max(20, counts.max() // 4)
    middle = int(round(np.argwhere(mask)[:, axis].mean())) + int(rng.integers(-JITTER, JITTER + 1))
    order = sorted(range(mask.shape[axis]), key=lambda i: (abs(i - middle), i))
    return next(i for i in order if counts[i] >= need)


def straight_run(region, p, theta, limit):
    """Voxels a straight path from p in direction theta stays in `region` (up to limit)."""
    h, w = region.shape
    dx, dy = math.cos(theta), math.sin(theta)
    for s in range(1, int(limit) + 1):
        u, v = math.floor(p[0] + s * dx), math.floor(p[1] + s * dy)
        if not (0 <= u < h and 0 <= v < w and region[u, v]):
            return s - 1
    return int(limit)


def segment_dabs(last, p, step):
    """The trainer's dabs from the last dab `last` to the mouse at p (continuing drag)."""
    dx, dy = p[0] - last[0], p[1] - last[1]
    distance = math.hypot(dx, dy)
    if distance < step:
        return []
    n = max(1, math.ceil(distance / step))
    return [(math.floor(last[0] + dx * i / n), math.floor(last[1] + dy * i / n))
            for i in range(1, n + 1)]


def drag(rng, region, radius, length):
    """One drag's dab centres (in-plane (u, v)) inside `region` (centres whose whole disk fits),
    or [] if the region is empty."""
    starts = np.argwhere(region)
    if len(starts) == 0:
        return []
    h, w = region.shape
    inside = lambda c: 0 <= c[0] < h and 0 <= c[1] < w and region[c[0], c[1]]
    start = starts[rng.integers(len(starts))]
    p = (start[0] + rng.uniform(0, 1), start[1] + rng.uniform(0, 1))
    # A person starts the way the structure extends: the heading of the longest straight run
    # among 24, drawn among the best three.
    headings = rng.uniform(0, 2 * math.pi) + np.arange(24) * (2 * math.pi / 24)
    runs = np.array([straight_run(region, p, t, length) for t in headings])
    theta = float(headings[rng.choice(np.argsort(-runs, kind="stable")[:3])])
    speed = rng.uniform(0.8, 3.0)
    step = max(0.5, radius * 0.5)
    dabs = [(math.floor(p[0]), math.floor(p[1]))]
    last, travelled, omega = p, 0.0, 0.0
    while travelled < length:
        omega = 0.8 * omega + rng.normal(0, 0.05)
        theta += omega + rng.normal(0, 0.05)
        for turn in [0.0] + [s * 0.25 * k for k in range(1, 9) for s in (1, -1)]:
            t = theta + turn
            q = (p[0] + speed * math.cos(t), p[1] + speed * math.sin(t))
            new = segment_dabs(last, q, step)
            if all(inside(c) for c in new) and inside((math.floor(q[0]), math.floor(q[1]))):
                break
        else:
            break  # no turn keeps the brush in: the person lets go
        if turn:
            theta, omega = t, 0.0
        p = q
        travelled += speed
        if new:
            dabs.extend(new)
            last = q
    return dabs


class Slice:
    """The regions a person paints on one slice, as centres where the brush wholly fits."""

    def __init__(self, volumes, axis, index, radius, atlas):
        mask, bet, outside, dark, distance, head_distance = (take(v, axis, index) for v in volumes)
        self.axis, self.index, self.radius = axis, index, radius
        clear = ~mask
        self.material = fits(mask, radius)
        self.regions = {"air": fits(outside & clear, radius),
                        "scalp": fits(~outside & ~bet & clear, radius)}
        if atlas:
            tissue = fits(bet & ~dark & clear, radius)
            self.regions["csf"] = fits(dark & clear, radius)
            self.regions["near"] = tissue & (distance <= NEAR)
            self.regions["far"] = tissue & (distance > NEAR)
        self.correction = {"air": self.regions["air"] & (head_distance <= HEAD_NEAR),
                           "scalp": self.regions["scalp"]}


def paint(rng, volumes, mask, style, brush, atlas):
    """The file's strokes, its correction drags' indices, each drag's region, the slices."""
    slice_counts, material_drags, ratio = STYLES[style]
    count = int(rng.choice(slice_counts))
    axes = [int(a) for a in rng.permutation(3)[:count]]
    strokes, corrections, slices, kinds_of = [], [], [], []

    def add(kind, s, centres):
        number = len(kinds_of)
        kinds_of.append(kind)
        paint_ = "material" if kind == "material" else "background"
        for uv in centres:
            strokes.append({"axis": s.axis, "center": centre(s.axis, s.index, uv),
                            "radius": s.radius, "paint": paint_, "drag": number})
        return number

    def one(kind, region, s, tries=8):
        """A drag of at least 3 dabs (a few starts tried), or none."""
        lo, hi = LENGTH[kind]
        for _ in range(tries):
            centres = drag(rng, region, s.radius, rng.uniform(lo, hi))
            if len(centres) >= 3:
                return centres
        return []

    for axis in axes:
        radius = brush
        while True:
            index = choose_slice(rng, mask, axis, radius)
            if index is not None and (fits(take(mask, axis, index), radius).sum() >= MIN_CENTRES
                                      or radius == 2):
                break
            radius -= 1
        if index is None:
            raise RuntimeError(f"no slice along axis {axis} fits a brush of radius 2")
        s = Slice(volumes, axis, index, radius, atlas)
        slices.append(s)
        material = 0
        for _ in range(int(rng.integers(material_drags[0], material_drags[1] + 1))):
            centres = one("material", s.material, s)
            if centres:
                add("material", s, centres)
                material += len(centres)
        budget = rng.uniform(*ratio) * material
        weights = {k: w for k, w in (BRAIN_WEIGHT if not atlas else WEIGHT).items()
                   if s.regions[k].any()}
        kinds = list(weights)
        first = [k for k in rng.permutation(["air", "scalp"]) if k in weights]
        background, drags = 0, 0
        while background < budget and drags < MAX_BACKGROUND_DRAGS and kinds:
            if first:
                kind = str(first.pop(0))
            else:
                w = np.array([weights[k] for k in kinds], dtype=float)
                kind = kinds[rng.choice(len(kinds), p=w / w.sum())]
            drags += 1
            centres = one(kind, s.regions[kind], s)
            if centres:
                add(kind, s, centres)
                background += len(centres)
    for _ in range(int(rng.integers(1, 4))):
        s = slices[rng.integers(len(slices))]
        kind = "air" if rng.uniform() < 0.6 or not s.correction["scalp"].any() else "scalp"
        centres = one("correction", s.correction[kind], s)
        if centres:
            corrections.append(add("correction", s, centres))
    return strokes, corrections, kinds_of, slices


def summary(path, strokes, corrections):
    material = sum(st["paint"] == "material" for st in strokes)
    drags = {st["drag"]: st for st in strokes}
    md = sum(st["paint"] == "material" for st in drags.values())
    slices = sorted({(st["axis"], st["center"][st["axis"]], st["radius"]) for st in strokes})
    where = " ".join(f"{'ijk'[a]}={i}(r{r})" for a, i, r in slices)
    print(f"{os.path.basename(path)}: {material} material dabs, {len(strokes) - material} "
          f"background dabs, {len(drags)} drags ({md} material, {len(drags) - md} background of "
          f"which {len(corrections)} corrections), slices {where}")


def disk_voxels(stroke, shape):
    """The voxels the stroke paints (the reader's rule), and whether the disk lies wholly in
    the volume."""
    axis, c, r = stroke["axis"], stroke["center"], stroke["radius"]
    free = [a for a in range(3) if a != axis]
    span = np.arange(-int(math.floor(r)), int(math.floor(r)) + 1)
    du, dv = np.meshgrid(span, span, indexing="ij")
    keep = du ** 2 + dv ** 2 <= r * r
    idx = [np.full(int(keep.sum()), c[axis])] * 3
    idx[free[0]] = c[free[0]] + du[keep]
    idx[free[1]] = c[free[1]] + dv[keep]
    within = all((idx[a] >= 0).all() and (idx[a] < shape[a]).all() for a in range(3))
    return tuple(idx), within


def require(condition, message):
    """A check that python -O does not remove."""
    if not condition:
        raise SystemExit(f"make_drag_strokes.py: check failed: {message}")


def check_files(paths):
    """Fails loudly unless every file is a well-formed drag file whose material disks lie
    wholly inside the task's mask and background disks wholly outside it."""
    masks = {}
    head_keys = {"format", "volume", "task", "ground_truth", "brush", "strokes"}
    for path in paths:
        with open(path) as f:
            doc = json.load(f)
        where = os.path.basename(path)
        require(isinstance(doc, dict) and head_keys <= set(doc), f"{where}: keys {sorted(doc)}")
        require(doc["format"] == "volpaint-strokes/1" and doc["volume"] == "ch2.nii.gz", where)
        task = doc["task"]
        if task not in masks:
            masks[task] = colin27_tasks.task_mask(task, templates)
        mask, truth = masks[task]
        require(doc["ground_truth"] == truth, f"{where}: ground_truth {doc['ground_truth']}")
        strokes = doc["strokes"]
        require(isinstance(strokes, list) and strokes, f"{where}: no strokes")
        last, first_of = -1, {}
        for n, st in enumerate(strokes):
            at = f"{where}: stroke {n}"
            require(set(st) == {"axis", "center", "radius", "paint", "drag"}, f"{at}: {sorted(st)}")
            require(st["axis"] in (0, 1, 2) and isinstance(st["axis"], int), at)
            require((isinstance(st["center"], list) and len(st["center"]) == 3
                    and all(isinstance(x, int) for x in st["center"])), at)
            require(isinstance(st["radius"], (int, float)) and 2 <= st["radius"] <= 5, at)
            require(st["paint"] in ("material", "background"), at)
            d = st["drag"]
            require(isinstance(d, int) and d in (last, last + 1), f"{at}: drag {d} after {last}")
            last = d
            key = (st["axis"], st["center"][st["axis"]], st["radius"], st["paint"])
            require(first_of.setdefault(d, key) == key, f"{at}: drag {d} changes slice or paint")
            idx, within = disk_voxels(st, mask.shape)
            require(within, f"{at}: disk leaves the volume")
            if st["paint"] == "material":
                require(mask[idx].all(), f"{at}: material disk not wholly inside {task}")
            else:
                require(not mask[idx].any(), f"{at}: background disk touches {task}")
        require(set(doc["correction_drags"]) <= set(first_of), f"{where}: corrections")
        regions = doc["drag_regions"]
        require(len(regions) == len(first_of), f"{where}: drag_regions")
        for d, key in first_of.items():
            require((key[3] == "material") == (regions[d] == "material"), f"{where}: drag {d}")
            require((d in doc["correction_drags"]) == (regions[d] == "correction"), where)
    print(f"checked {len(paths)} files: shapes, drags, material inside, background outside")


def main():
    global templates
    if len(sys.argv) > 1:
        templates = sys.argv[1]
    ch2 = colin27_tasks.load("ch2.nii.gz", templates)
    bet = colin27_tasks.load("ch2bet.nii.gz", templates) > 0
    outside = colin27_tasks.outside_head_mask(ch2)
    dark = bet & (ch2 < DARK)
    head_distance = ndimage.distance_transform_edt(outside)  # voxels to the head (0 inside)
    zeros = int((ch2 == 0).sum())
    print(f"ch2: {ch2.size} voxels, {zeros} exactly 0; outside the head {int(outside.sum())}, "
          f"of them {int((outside & (ch2 == 0)).sum())} are 0; zeros inside the head "
          f"{int((~outside & (ch2 == 0)).sum())}")
    os.makedirs(out_dir, exist_ok=True)
    for old in glob.glob(os.path.join(out_dir, "*.json")):
        os.remove(old)
    written = []
    for task_index, name in enumerate(TASKS):
        mask, truth = colin27_tasks.task_mask(name, templates)
        distance = ndimage.distance_transform_edt(~mask)  # voxels to the structure (0 inside)
        volumes = (mask, bet, outside, dark, distance, head_distance)
        for style_index, style in enumerate(STYLES):
            for seed in (s for s in SEEDS if STYLE_OF_SEED[s] == style):
                rng = np.random.default_rng([task_index, style_index, seed])
                brush = int(rng.choice([3, 3, 3, 2, 4, 5]))
                strokes, corrections, kinds, _ = paint(rng, volumes, mask, style, brush,
                                                TASKS[name] is not None)
                doc = {"format": "volpaint-strokes/1", "volume": "ch2.nii.gz", "task": name,
                       "ground_truth": truth, "brush": BRUSH, "style": style, "seed": seed,
                       "correction_drags": corrections, "drag_regions": kinds,
                       "strokes": strokes}
                path = os.path.join(out_dir, f"{name}_{style}_seed{seed}.json")
                with open(path, "w") as f:
                    f.write(dumps(doc))
                summary(path, strokes, corrections)
                written.append(path)
    check_files(written)


if __name__ == "__main__":
    main()
