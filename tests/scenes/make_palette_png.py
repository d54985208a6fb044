#!/usr/bin/env python3
"""Writes tests/scenes/palette.png, the palette image tests/scenes/image_map_palette.pov maps:
16×8 pixels, 8-bit indices into a palette of 4 colours (PNG colour type 3), no gamma chunk.
Index 0 is white, the background; index 1 draws a ring, index 2 a bar and index 3 a
checkerboard corner, so that `transmit N, T` and `filter N, F` of each index show as holes of
their own shape. Pixels are read at their centres, row 0 at the top.

Usage: make_palette_png.py [OUTPUT]   (default: palette.png beside this script)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_file import write_png  # noqa: E402

WIDTH, HEIGHT = 16, 8
PALETTE = [(255, 255, 255), (220, 40, 30), (30, 60, 200), (250, 200, 20)]


def index(x, y):
    dx, dy = x - 4.5, y - 3.5
    if 6 <= dx * dx + dy * dy <= 12:
        return 1  # the ring round (4.5, 3.5)
    if 9 <= x <= 10 and 1 <= y <= 6:
        return 2  # the bar
    if x >= 12 and y >= 4 and (x + y) % 2 == 0:
        return 3  # the checkerboard corner
    return 0


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "palette.png")
    rows = [bytes(index(x, y) for x in range(WIDTH)) for y in range(HEIGHT)]
    write_png(out, WIDTH, HEIGHT, 3, rows, PALETTE)


if __name__ == "__main__":
    main()
