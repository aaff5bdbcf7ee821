"""Checks what the trainer window test left behind: the session's strokes and the screenshot.

Usage: check_trainer_window.py SESSION SCREENSHOT EXPECT_JSON
EXPECT_JSON: {"axis": 2, "slice": 90, "material": [[u, v], ...], "background": [[u, v], ...],
              "classified_box": [x0, y0, x1, y1]}
"""
import json
import struct
import sys
import zlib


def read_session(path):
    data = open(path, "rb").read()
    if data[:8] != b"VPSESS01":
        sys.exit(f"{path}: not a session file")
    json_bytes, _ = struct.unpack_from("<QQ", data, 8)
    return json.loads(data[28:28 + json_bytes])


def read_png_rgb(path):
    """Reads the 8-bit RGB PNGs volpaint writes (one IDAT stream, filter type 0 on every row)."""
    data = open(path, "rb").read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack_from(">I4s", data, pos)
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack_from(">II", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = width * 3 + 1
    rows = [raw[y * stride + 1:(y + 1) * stride] for y in range(height)]
    return width, height, rows


def main():
    session, screenshot, expect = sys.argv[1], sys.argv[2], json.loads(sys.argv[3])
    doc = read_session(session)
    strokes = doc["materials"][-1]["strokes"]
    failures = []
    for paint in ("material", "background"):
        for u, v in expect[paint]:
            near = [s for s in strokes if s["paint"] == paint and s["axis"] == expect["axis"]
                    and s["center"][expect["axis"]] == expect["slice"]
                    and abs(s["center"][0] - u) <= 3 and abs(s["center"][1] - v) <= 3]
            if not near:
                failures.append(f"no {paint} stroke near voxel ({u}, {v}) on slice {expect['slice']}")
    w, h, rows = read_png_rgb(screenshot)
    x0, y0, x1, y1 = expect["classified_box"]
    pink = blue = 0
    for y in range(max(0, y0), min(h, y1)):
        row = rows[y]
        for x in range(max(0, x0), min(w, x1)):
            r, g, b = row[3 * x], row[3 * x + 1], row[3 * x + 2]
            pink += r > 200 and b > 150 and g < 160
            blue += b > 180 and r < 80
    if pink < 200:
        failures.append(f"classified slice shows {pink} material-pink pixels: training did not change it")
    if blue < 200:
        failures.append(f"classified slice shows {blue} not-material-blue pixels")
    print(f"strokes recorded: {len(strokes)}; classified pane: {pink} pink, {blue} blue pixels")
    if failures:
        print("\n".join(failures))
        sys.exit(1)


if __name__ == "__main__":  # check_3d_pane.py imports read_png_rgb
    main()
