#!/usr/bin/env python3
"""Writes tests/scenes/material_map.png and material_map_rgb.png, the images
tests/scenes/material_map.pov maps: 8×4 pixels. material_map.png holds palette indices
0 … 9 (PNG colour type 3; the palette's colours do not matter to a material_map): with four
textures, 0–3 pick their own, 4 (equal to the count) the last, 5–9 their remainder modulo 4.
material_map_rgb.png (colour type 2) holds the same numbers as red samples, for an image
without a palette, with green and blue that must not matter. Row 0 at the top.

Usage: make_material_map_png.py [FOLDER]   (default: the folder of this script)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_file import write_png  # noqa: E402

WIDTH, HEIGHT = 8, 4
PALETTE = [(25 * i, 200 - 20 * i, (70 * i) % 256) for i in range(10)]


def number(x, y):
    return (x + 3 * y) % 10


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    rows = [bytes(number(x, y) for x in range(WIDTH)) for y in range(HEIGHT)]
    write_png(os.path.join(folder, "material_map.png"), WIDTH, HEIGHT, 3, rows, PALETTE)
    rgb = [bytes(c for x in range(WIDTH) for c in (number(x, y), 90 * (x % 3), 37 * y)) for y in range(HEIGHT)]
    write_png(os.path.join(folder, "material_map_rgb.png"), WIDTH, HEIGHT, 2, rgb)


if __name__ == "__main__":
    main()
