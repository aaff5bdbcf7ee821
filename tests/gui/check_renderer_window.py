#!/usr/bin/env python3
"""Checks frames volpaint-renderer wrote from its window (scripts/renderer_window_test.sh).

Usage: check_renderer_window.py IDLE HELP BEFORE_DRAG AFTER_DRAG
IDLE: a frame before any input; HELP: one with the help panel up; BEFORE_DRAG / AFTER_DRAG: the
frames either side of one quick drag. Exits 1 naming the first check that fails.
"""
import struct
import sys
import zlib

STATUS_ROWS = 30  # the status line's band; its fps differ from frame to frame


def read_png(path):
    """RGB8 rows of a PNG as png_writer writes it (filter 0 on every row)."""
    data = open(path, "rb").read()
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height = struct.unpack(">II", body[:8])
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw = zlib.decompress(idat)
    stride = 1 + 3 * width
    rows = [raw[y * stride + 1:(y + 1) * stride] for y in range(height)]
    if any(raw[y * stride] != 0 for y in range(height)):
        sys.exit(f"{path}: a row uses a PNG filter this checker does not decode")
    return width, rows


def white_below_status(rows):
    return sum(row[i:i + 3] == b"\xff\xff\xff" for row in rows[STATUS_ROWS:]
               for i in range(0, len(row), 3))


def main():
    idle, help_, before, after = (read_png(p)[1] for p in sys.argv[1:5])
    checks = [
        ("no white text below the status line before h", white_below_status(idle) == 0),
        ("h shows the help panel", white_below_status(help_) > 300),
        ("h again hides it and nothing moved without input",
         before[STATUS_ROWS:] == idle[STATUS_ROWS:]),
        ("a quick drag (press, moves, release between two frames) turns the view",
         after[STATUS_ROWS:] != before[STATUS_ROWS:]),
    ]
    for what, ok in checks:
        print(("ok   " if ok else "FAIL ") + what)
    sys.exit(0 if all(ok for _, ok in checks) else 1)


main()
