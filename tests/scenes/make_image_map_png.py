#!/usr/bin/env python3
"""Writes tests/scenes/image_map.png, the picture tests/scenes/image_map.pov maps: 8×6 pixels,
8-bit sRGB, no gamma chunk (so POV-Ray 3.7 and solidray both decode it as sRGB). Every pixel
has its own colour — red grows to the right, green downwards (row 0 is the top), blue marks
a checkerboard — so a flipped, shifted or mirrored lookup shows in the comparison.

Usage: make_image_map_png.py [OUTPUT]   (default: image_map.png beside this script)
"""
import os
import struct
import sys
import zlib

WIDTH, HEIGHT = 8, 6


def pixel(x, y):
    return (40 + 30 * x, 30 + 40 * y, 220 if (x + y) % 2 else 20)


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "image_map.png")
    raw = b"".join(b"\x00" + bytes(c for x in range(WIDTH) for c in pixel(x, y)) for y in range(HEIGHT))
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", WIDTH, HEIGHT, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(out, "wb") as f:
        f.write(png)


if __name__ == "__main__":
    main()
