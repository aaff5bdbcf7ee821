"""Checks what scripts/trainer_next_test.sh left behind: after "next" on zoomed slicers, the ring
lies inside each zoomed slicer's pane (panned there when it was out of view, the zoom kept), every
slicer's classified pane shows the same field of view as its slice pane, and the screen shows the
ring, green, on each slice and on its classification.

Usage: check_next_suggestion.py LOG CLICK_LINE SCREEN_PPM [GRAB_LINE]
LOG: the trainer's stdout with --print-layout; CLICK_LINE: how many lines it had when "next" was
clicked (what came before is the view before the jump, the first suggestion after it is the one
checked); SCREEN_PPM: the screen grabbed after it; GRAB_LINE: how many lines the log had then
(the whole log when left out).
"""
import re
import sys


NUMBER = r"(-?[0-9.]+)"
RECT = " ".join([NUMBER] * 4)
VIEW = re.compile(rf"layout view (\d) zoom {NUMBER} pan {NUMBER} {NUMBER} pane {RECT} image {RECT} "
                  rf"classified_pane {RECT} classified_image {RECT}")
RING = re.compile(rf"layout ring (\d) at {NUMBER} {NUMBER} radius {NUMBER}")
SLICER = re.compile(rf"layout slicer (\d) slice \d+ image {RECT} voxels (\d+) (\d+) turned (\d) "
                    r"flips (\d) (\d)")
SUGGESTION = re.compile(r"suggestion \d+ of \d+: axis (\d), voxel (\d+) (\d+) (\d+)")


def last(pattern, lines, axis=None):
    found = None
    for line in lines:
        m = pattern.match(line)
        if m and (axis is None or int(m.group(1)) == axis):
            found = m
    return found


def view_of(m):
    v = [float(x) for x in m.groups()[1:]]
    return {"zoom": v[0], "pan": v[1:3], "pane": v[3:7], "image": v[7:11],
            "classified_pane": v[11:15], "classified_image": v[15:19]}


def seen_fractions(pane, image):
    """The part of the picture a pane shows, as fractions of the picture's width and height."""
    w, h = image[2] - image[0], image[3] - image[1]
    return [(pane[0] - image[0]) / w, (pane[1] - image[1]) / h,
            (pane[2] - image[0]) / w, (pane[3] - image[1]) / h]


def voxel_on_screen(slicer, axis, voxel):
    """Where the slicer, as its layout line says it was drawn, shows the voxel's centre
    (scripts/slicer_screen.sh's arithmetic)."""
    x0, y0, x1, y1 = (float(g) for g in slicer.groups()[1:5])
    w, h, turned, flip_right, flip_up = (int(g) for g in slicer.groups()[5:10])
    lower, higher = (1 if axis == 0 else 0), (1 if axis == 2 else 2)
    fa, fb = (voxel[lower] + 0.5) / w, (voxel[higher] + 0.5) / h
    right, up = (fb, fa) if turned else (fa, fb)
    fx = 1 - right if flip_right else right
    fy = up if flip_up else 1 - up
    return x0 + fx * (x1 - x0), y0 + fy * (y1 - y0)


def inside(rect, x, y, margin=0.0):
    return rect[0] + margin <= x <= rect[2] - margin and rect[1] + margin <= y <= rect[3] - margin


def green_on_circle(rows, cx, cy, r):
    """How many of 16 points around the circle have a ring-green pixel within 2 pixels."""
    import math
    hits = 0
    for k in range(16):
        a = 2 * math.pi * k / 16
        px, py = int(round(cx + r * math.cos(a))), int(round(cy + r * math.sin(a)))
        near = [rows[y][3 * x:3 * x + 3] for y in range(py - 2, py + 3) for x in range(px - 2, px + 3)
                if 0 <= y < len(rows) and 0 <= x < len(rows[0]) // 3]
        hits += any(g > 200 and r_ < 160 and b < 180 for r_, g, b in near)
    return hits


def read_ppm_rgb(path):
    """Reads a binary PPM (P6, 8 bits), as ImageMagick's convert writes the screen grab."""
    data = open(path, "rb").read()
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    width, height = int(fields[1]), int(fields[2])
    pixels = data[pos + 1:]
    return width, height, [pixels[y * width * 3:(y + 1) * width * 3] for y in range(height)]


def check_ring(axis, voxel, before, after, rows, problems):
    """The ring on one slicer: inside its pane, the zoom kept, panned only when it had to be,
    and on screen on the slice and on its classification."""
    old_view, new_view = last(VIEW, before, axis), last(VIEW, after, axis)
    old_slicer, new_slicer = last(SLICER, before, axis), last(SLICER, after, axis)
    ring = last(RING, after, axis)
    if not (old_view and new_view and old_slicer and new_slicer and ring):
        problems.append(f"slicer {axis} printed no view, layout or ring before and after the click")
        return
    old, new = view_of(old_view), view_of(new_view)
    if old["zoom"] < 1.5:
        problems.append(f"slicer {axis} was not zoomed by the wheel (zoom {old['zoom']})")
    if abs(new["zoom"] - old["zoom"]) > 1e-3:
        problems.append(f"'next' changed slicer {axis}'s zoom: {old['zoom']} then {new['zoom']}")
    was_x, was_y = voxel_on_screen(old_slicer, axis, voxel)
    # The trainer's rule (SlicerView::bring_into_view): the ring and 8 pixels beyond it inside.
    x0, _, x1, _ = (float(g) for g in old_slicer.groups()[1:5])
    across = int(old_slicer.group(7 if int(old_slicer.group(8)) else 6))
    was_out = not inside(old["pane"], was_x, was_y, max(6.0, 4 * (x1 - x0) / across) + 8)
    rx, ry, radius = (float(g) for g in ring.groups()[1:])
    if not inside(new["pane"], rx, ry, radius):
        problems.append(f"the ring at ({rx:.0f}, {ry:.0f}) r {radius:.0f} is not inside slicer "
                        f"{axis}'s pane {new['pane']}")
    at_x, at_y = voxel_on_screen(new_slicer, axis, voxel)
    if abs(at_x - rx) > 1.5 or abs(at_y - ry) > 1.5:
        problems.append(f"slicer {axis}'s ring ({rx:.0f}, {ry:.0f}) is not on the suggested voxel "
                        f"({at_x:.0f}, {at_y:.0f})")
    moved = new["pan"] != old["pan"]
    if was_out and not moved:
        problems.append(f"the suggestion lay out of slicer {axis}'s view and it did not pan")
    if not was_out and moved:
        problems.append(f"the suggestion was in slicer {axis}'s view, yet it panned")
    on_slice = green_on_circle(rows, rx, ry, radius)
    cp, pp = new["classified_pane"], new["pane"]
    scale = (cp[2] - cp[0]) / (pp[2] - pp[0])
    cx, cy = cp[0] + (rx - pp[0]) * scale, cp[1] + (ry - pp[1]) * scale
    on_classified = green_on_circle(rows, cx, cy, radius * scale)
    print(f"slicer {axis}: zoom {new['zoom']:.2f}, the suggestion "
          f"{'out of view before, panned to' if was_out else 'in view, not panned'}, ring at "
          f"({rx:.0f}, {ry:.0f}); ring pixels {on_slice} of 16 on the slice, {on_classified} of 16 "
          f"on its classification")
    if on_slice < 10 or on_classified < 10:
        problems.append(f"the screen does not show slicer {axis}'s ring on both panes")


def check_field_of_view(axis, after, problems):
    m = last(VIEW, after, axis)
    if not m:
        problems.append(f"slicer {axis} printed no view")
        return
    v = view_of(m)
    slice_seen = seen_fractions(v["pane"], v["image"])
    classified_seen = seen_fractions(v["classified_pane"], v["classified_image"])
    off = max(abs(p - q) for p, q in zip(slice_seen, classified_seen))
    print(f"slicer {axis}: the slice pane sees {[round(f, 3) for f in slice_seen]} of the slice, "
          f"the classified pane {[round(f, 3) for f in classified_seen]}")
    if off > 0.005:
        problems.append(f"slicer {axis}'s classified pane shows another field of view than its "
                        f"slice pane (off by {off:.3f} of the slice)")


def main():
    log, click_line, screen = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    lines = open(log).read().splitlines()
    if len(sys.argv) > 4:  # the log as it stood when the screen was grabbed
        lines = lines[:int(sys.argv[4])]
    before = lines[:click_line]
    s = next((m for m in map(SUGGESTION.match, lines[click_line:]) if m), None)
    if not s:
        sys.exit("check: 'next' printed no suggestion after the click")
    voxel = [int(g) for g in s.groups()[1:]]
    _, _, rows = read_ppm_rgb(screen)
    problems = []
    # The suggested voxel lies on all three slices through it: each slicer rings it.
    for axis in range(3):
        check_ring(axis, voxel, before, lines, rows, problems)
        check_field_of_view(axis, lines, problems)
    for p in problems:
        print("check:", p)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
