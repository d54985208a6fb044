"""The few lines of PNG writing that the test-image generators beside this file share: an
8-bit image without a gamma chunk, one filter-0 byte per row, zlib level 9 (so a generator
writes the same bytes every time)."""
import struct
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)


def write_png(path, width, height, colour_type, rows, palette=None):
    """rows: one bytes object per row, top first (RGB triples for colour type 2, palette
    indices for colour type 3, whose `palette` is a list of (r, g, b))."""
    raw = b"".join(b"\x00" + row for row in rows)
    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0))
    if palette is not None:
        png += chunk(b"PLTE", bytes(c for rgb in palette for c in rgb))
    png += chunk(b"IDAT", zlib.compress(raw, 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)
