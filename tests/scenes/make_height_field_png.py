#!/usr/bin/env python3
"""Writes the height maps tests/scenes/height_field.pov raises: height_field.png, 33×25 pixels of
8-bit grey (two hills and a ridge, with a flat low corner for water_level), the same hills as
a binary PGM, height_field.pgm, and height_field16.png, 21×17 pixels of 16-bit grey (a ripple). Row 0 is the image's top, which
POV-Ray puts at z = 1; the two sizes differ along x and z, so a transposed or flipped field
shows in the comparison.

Usage: make_height_field_png.py [FOLDER]   (default: beside this script)
"""
import math
import os
import struct
import sys
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_grey(path, width, height, bits, value):
    raw = b""
    for y in range(height):
        raw += b"\x00"
        for x in range(width):
            v = value(x, y)
            raw += struct.pack(">H", v) if bits == 16 else bytes([v])
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, bits, 0, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def write_pgm(path, width, height, value):
    with open(path, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (width, height))
        f.write(bytes(value(x, y) for y in range(height) for x in range(width)))


def hills(x, y):
    u, v = x / 32, y / 24
    h = 0.8 * math.exp(-((u - 0.3) ** 2 + (v - 0.35) ** 2) / 0.03)
    h += 0.55 * math.exp(-((u - 0.72) ** 2 + (v - 0.6) ** 2) / 0.05)
    h += 0.25 * max(0.0, 1 - abs(u + v - 1.1) * 6)
    return min(255, int(round(255 * h)))


def ripple(x, y):
    u, v = x / 20 - 0.5, y / 16 - 0.5
    r = math.hypot(u, v * 1.3)
    return int(round(65535 * (0.5 + 0.45 * math.cos(r * 14) * math.exp(-r * 2))))


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    write_grey(os.path.join(folder, "height_field.png"), 33, 25, 8, hills)
    write_pgm(os.path.join(folder, "height_field.pgm"), 33, 25, hills)
    write_grey(os.path.join(folder, "height_field16.png"), 21, 17, 16, ripple)


if __name__ == "__main__":
    main()
