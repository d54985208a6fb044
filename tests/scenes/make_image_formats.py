#!/usr/bin/env python3
"""Writes the pictures tests/scenes/image_formats.pov maps, beside this script:

  image_formats.gif        12 × 8, a 4-entry palette, entry 3 transparent (GIF89a, LZW
                           written with a clear code every few codes so the code size stays 3)
  image_formats_alpha.png  12 × 8 RGBA, colours as image_map.png's, alpha falling from 255 at
                           the left to 0 at the right
  image_formats_alpha.tga  8 × 6 32-bit TGA with 8 alpha bits, bottom row first, alpha in
                           four vertical bands (255, 170, 85, 0)
  image_formats.hdr        16 × 8 Radiance RGBE, run-length encoded scanlines, colours up to 4

image_formats.jpg is a POV-Ray render written with +FJ (tools/bless-references does not
make it; it is committed as it is).

Usage: make_image_formats.py [FOLDER]   (default: the folder of this script)
"""
import math
import os
import struct
import sys
import zlib

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from png_file import chunk  # noqa: E402


def gif(path):
    w, h = 12, 8
    palette = [(230, 40, 30), (30, 160, 60), (40, 60, 220), (255, 255, 0)]
    indices = [(x // 3 + y // 2) % 4 for y in range(h) for x in range(w)]
    min_size = 2
    clear, end, size = 1 << min_size, (1 << min_size) + 1, min_size + 1
    codes, n = [clear], 0
    for i in indices:
        if n == (1 << size) - (clear + 2) - 1:
            codes.append(clear)
            n = 0
        codes.append(i)
        n += 1
    codes.append(end)
    data, acc, bits = bytearray(), 0, 0
    for c in codes:
        acc |= c << bits
        bits += size
        while bits >= 8:
            data.append(acc & 255)
            acc >>= 8
            bits -= 8
    if bits:
        data.append(acc & 255)
    g = b"GIF89a" + struct.pack("<HHBBB", w, h, 0x81, 0, 0) + bytes(c for p in palette for c in p)
    g += b"\x21\xf9\x04" + bytes([1, 0, 0, 3, 0])
    g += b"\x2c" + struct.pack("<HHHHB", 0, 0, w, h, 0) + bytes([min_size])
    for i in range(0, len(data), 255):
        block = data[i:i + 255]
        g += bytes([len(block)]) + block
    g += b"\x00;"
    with open(path, "wb") as f:
        f.write(g)


def alpha_png(path):
    w, h = 12, 8
    rows = []
    for y in range(h):
        row = bytearray()
        for x in range(w):
            row += bytes((40 + 18 * x, 30 + 28 * y, 220 if (x + y) % 2 else 20, round(255 * (w - 1 - x) / (w - 1))))
        rows.append(bytes(row))
    raw = b"".join(b"\x00" + r for r in rows)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def alpha_tga(path):
    w, h = 8, 6
    out = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 32, 8)
    for y in range(h):  # the bottom row first
        for x in range(w):
            out += bytes((200 - 25 * y, 60 + 20 * x, 240, (255, 170, 85, 0)[x // 2]))
    with open(path, "wb") as f:
        f.write(out)


def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32:
        return bytes(4)
    mant, e = math.frexp(m)
    f = mant * 256 / m
    return bytes((int(r * f), int(g * f), int(b * f), e + 128))


def hdr(path):
    w, h = 16, 8
    out = b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (h, w)
    for y in range(h):
        pixels = [rgbe(4 * x / (w - 1), 0.5 + y / 4, 0.25 if x < 8 else 2.0) for x in range(w)]
        out += bytes((2, 2, w >> 8, w & 255))
        for c in range(4):
            plane = bytes(p[c] for p in pixels)
            i = 0
            while i < w:  # runs of equal bytes, else literals
                run = 1
                while i + run < w and plane[i + run] == plane[i] and run < 127:
                    run += 1
                if run >= 3:
                    out += bytes((128 + run, plane[i]))
                    i += run
                else:
                    j = i
                    while j < w and j - i < 128 and not (j + 2 < w and plane[j] == plane[j + 1] == plane[j + 2]):
                        j += 1
                    out += bytes((j - i,)) + plane[i:j]
                    i = j
    with open(path, "wb") as f:
        f.write(out)


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    gif(os.path.join(folder, "image_formats.gif"))
    alpha_png(os.path.join(folder, "image_formats_alpha.png"))
    alpha_tga(os.path.join(folder, "image_formats_alpha.tga"))
    hdr(os.path.join(folder, "image_formats.hdr"))


if __name__ == "__main__":
    main()
