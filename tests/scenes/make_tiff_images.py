#!/usr/bin/env python3
"""Writes the TIFF files tests/scenes/tiff_images.pov maps, each 24x16 pixels of a pattern
whose every pixel differs (red grows to the right, green downwards, blue a checkerboard):
  tiff_lzw.tif       8-bit RGB, LZW with horizontal differencing (Predictor 2), little-endian
  tiff_packbits.tif  16-bit RGB, PackBits, big-endian, two rows a strip
  tiff_alpha.tif     8-bit RGBA (unassociated alpha falling to the right), uncompressed
  tiff_grey.tif      8-bit WhiteIsZero grey, LZW
  tiff_palette.tif   8-bit palette (16-bit colour map), PackBits
TIFF's LZW here follows libtiff's encoder (codes MSB first, one bit wider once the next free
code reaches 512, 1024 and 2048; the decoder switches one code earlier, TIFF's "early
change"); POV-Ray 3.7 reads these files through libtiff.

Usage: make_tiff_images.py [FOLDER]   (default: beside this script)
"""
import os
import struct
import sys

W, H = 24, 16


def pixel(x, y):
    return (20 + 9 * x, 15 + 14 * y, 230 if (x // 3 + y // 2) % 2 else 25)


def lzw(data):
    out, bits, held, width = bytearray(), 0, 0, 9

    def put(code):
        nonlocal bits, held
        bits = (bits << width) | code
        held += width
        while held >= 8:
            out.append((bits >> (held - 8)) & 0xFF)
            held -= 8
        bits &= (1 << held) - 1

    table, nxt, w = {}, 258, None
    put(256)
    for b in data:
        if w is None:
            w = b
            continue
        if (w, b) in table:
            w = table[(w, b)]
            continue
        put(w)
        table[(w, b)] = nxt
        nxt += 1
        if nxt >= (1 << width) and width < 12:
            width += 1
        if nxt >= 4093:
            put(256)
            table, nxt, width = {}, 258, 9
        w = b
    if w is not None:
        put(w)
    put(257)
    if held:
        out.append((bits << (8 - held)) & 0xFF)
    return bytes(out)


def packbits(data):
    out, i = bytearray(), 0
    while i < len(data):
        run = 1
        while i + run < len(data) and data[i + run] == data[i] and run < 128:
            run += 1
        if run >= 3:
            out += bytes([(257 - run) & 0xFF, data[i]])
            i += run
            continue
        n = 0
        while i + n < len(data) and n < 128 and not (i + n + 2 < len(data) and data[i + n] == data[i + n + 1] == data[i + n + 2]):
            n += 1
        out.append(n - 1)
        out += data[i:i + n]
        i += n
    return bytes(out)


def write_tiff(path, samples, bits, photometric, rows, compression=1, predictor=1, big=False, colour_map=None, rows_per_strip=None):
    """rows: one list of sample values per row (samples per pixel interleaved)."""
    e = '>' if big else '<'
    rps = rows_per_strip or len(rows)
    strips = []
    for s in range(0, len(rows), rps):
        raw = bytearray()
        for row in rows[s:s + rps]:
            vals = list(row)
            if predictor == 2:
                vals = [(vals[i] - (vals[i - samples] if i >= samples else 0)) % (1 << bits) for i in range(len(vals))]
            raw += bytes(vals) if bits == 8 else struct.pack(e + 'H' * len(vals), *vals)
        strips.append(lzw(bytes(raw)) if compression == 5 else packbits(bytes(raw)) if compression == 32773 else bytes(raw))
    entries = [(256, 4, [W]), (257, 4, [len(rows)]), (258, 3, [bits] * samples), (259, 3, [compression]),
               (262, 3, [photometric]), (273, 4, [0] * len(strips)), (277, 3, [samples]), (278, 4, [rps]),
               (279, 4, [len(s) for s in strips])]
    if predictor != 1:
        entries.append((317, 3, [predictor]))
    if colour_map:
        entries.append((320, 3, colour_map))
    if samples in (2, 4):
        entries.append((338, 3, [2]))
    entries.sort()
    extra_at = 8 + 2 + 12 * len(entries) + 4
    extra_size = sum(len(v) * (2 if t == 3 else 4) for _, t, v in entries if len(v) * (2 if t == 3 else 4) > 4)
    at = extra_at + extra_size
    offsets = []
    for s in strips:
        offsets.append(at)
        at += len(s)
    entries = [(tag, t, offsets if tag == 273 else v) for tag, t, v in entries]
    head = (b'MM' if big else b'II') + struct.pack(e + 'HI', 42, 8) + struct.pack(e + 'H', len(entries))
    extra = bytearray()
    for tag, t, v in entries:
        value = struct.pack(e + ('H' if t == 3 else 'I') * len(v), *v)
        head += struct.pack(e + 'HHI', tag, t, len(v))
        if len(value) > 4:
            head += struct.pack(e + 'I', extra_at + len(extra))
            extra += value
        else:
            head += value.ljust(4, b'\0')
    head += struct.pack(e + 'I', 0)
    with open(path, 'wb') as f:
        f.write(head + extra + b''.join(strips))


def main():
    folder = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.abspath(__file__))
    rgb = [[c for x in range(W) for c in pixel(x, y)] for y in range(H)]
    write_tiff(os.path.join(folder, 'tiff_lzw.tif'), 3, 8, 2, rgb, compression=5, predictor=2)
    rgb16 = [[c * 257 + (x * 31 + y) % 200 for x in range(W) for c in pixel(x, y)] for y in range(H)]
    write_tiff(os.path.join(folder, 'tiff_packbits.tif'), 3, 16, 2, rgb16, compression=32773, big=True, rows_per_strip=2)
    rgba = [[c for x in range(W) for c in pixel(x, y) + (255 - 10 * x,)] for y in range(H)]
    write_tiff(os.path.join(folder, 'tiff_alpha.tif'), 4, 8, 2, rgba)
    grey = [[(x * 11 + y * 3) % 256 for x in range(W)] for y in range(H)]
    write_tiff(os.path.join(folder, 'tiff_grey.tif'), 1, 8, 0, grey, compression=5)
    palette = [[(x // 4 + 3 * (y // 4)) % 16 for x in range(W)] for y in range(H)]
    cmap = [257 * ((16 * i) % 256) for i in range(256)] + [257 * (255 - 15 * (i % 16)) for i in range(256)] + [257 * (80 * (i % 3)) for i in range(256)]
    write_tiff(os.path.join(folder, 'tiff_palette.tif'), 1, 8, 3, palette, compression=32773, colour_map=cmap)


if __name__ == '__main__':
    main()
