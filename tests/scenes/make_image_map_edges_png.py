#!/usr/bin/env python3
"""Writes tests/scenes/image_map_edges.png, the picture tests/scenes/image_map_edges.pov maps:
4×4 pixels, 8-bit sRGB, no gamma chunk. Red grows to the right and green downwards (row 0 is
the top), so every pixel differs and its boundaries (at multiples of ¼, exact in binary) can
be put on render pixel centres.

Usage: make_image_map_edges_png.py [OUTPUT]   (default: image_map_edges.png beside this script)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_file import write_png  # noqa: E402

WIDTH, HEIGHT = 4, 4


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "image_map_edges.png")
    rows = [bytes(c for x in range(WIDTH) for c in (15 + 80 * x, 15 + 80 * y, 40)) for y in range(HEIGHT)]
    write_png(out, WIDTH, HEIGHT, 2, rows)


if __name__ == "__main__":
    main()
