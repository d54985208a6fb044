#!/usr/bin/env python3
"""Writes tests/scenes/image_map.png, the picture tests/scenes/image_map.pov maps: 8×6 pixels,
8-bit sRGB, no gamma chunk (so POV-Ray 3.7 and solidray both decode it as sRGB). Every pixel
has its own colour — red grows to the right, green downwards (row 0 is the top), blue marks
a checkerboard — so a flipped, shifted or mirrored lookup shows in the comparison.

Usage: make_image_map_png.py [OUTPUT]   (default: image_map.png beside this script)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_file import write_png  # noqa: E402

WIDTH, HEIGHT = 8, 6


def pixel(x, y):
    return (40 + 30 * x, 30 + 40 * y, 220 if (x + y) % 2 else 20)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "image_map.png")
    rows = [bytes(c for x in range(WIDTH) for c in pixel(x, y)) for y in range(HEIGHT)]
    write_png(out, WIDTH, HEIGHT, 2, rows)


if __name__ == "__main__":
    main()
