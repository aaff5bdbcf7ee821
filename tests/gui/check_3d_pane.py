"""Checks the trainer window test's 3-D pane screenshot: the live material (pink) fills part of
the pane's box, so the brain was ray cast into it, and no classified slice's blue ("not
material") lies there, so it is the pane and not a slicer drawn where the pane should be.

Usage: check_3d_pane.py SCREENSHOT "[x0, y0, x1, y1]" [MIN_FRACTION]
"""
import json
import sys

from check_trainer_window import read_png_rgb


def is_pink(r, g, b):
    return r > 150 and b > 90 and g < r - 40


def is_blue(r, g, b):
    return b > 150 and r < 100


def main():
    screenshot, box = sys.argv[1], json.loads(sys.argv[2])
    min_fraction = float(sys.argv[3]) if len(sys.argv) > 3 else 0.05
    width, height, rows = read_png_rgb(screenshot)
    x0, y0, x1, y1 = box
    if not (0 <= x0 < x1 <= width and 0 <= y0 < y1 <= height):
        sys.exit(f"{screenshot}: box {box} lies outside the {width} x {height} image")
    pink = blue = total = 0
    for y in range(y0, y1):
        row = rows[y]
        for x in range(x0, x1):
            total += 1
            rgb = row[3 * x], row[3 * x + 1], row[3 * x + 2]
            pink += is_pink(*rgb)
            blue += is_blue(*rgb)
    fraction = pink / total
    if blue > total // 100:
        sys.exit(f"{screenshot}: {blue / total:.1%} of the box {box} is a classified slice's blue, "
                 "not the 3-D pane")
    print(f"3-D pane: {fraction:.1%} of the box {box} shows the material")
    if fraction < min_fraction:
        sys.exit(f"{screenshot}: the 3-D pane shows almost no material ({fraction:.1%} < "
                 f"{min_fraction:.0%})")


if __name__ == "__main__":
    main()
