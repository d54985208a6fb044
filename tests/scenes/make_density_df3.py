#!/usr/bin/env python3
"""Writes density_file.df3 for tests/scenes/density_file.pov: a 12 × 10 × 8 grid of 16-bit
samples, a soft ball with a ring around it (so all three interpolations differ visibly), a
row of bright voxels along one edge (where the grid wraps) and a hard step."""
import math
import struct
from pathlib import Path

nx, ny, nz = 12, 10, 8
out = bytearray(struct.pack(">HHH", nx, ny, nz))
for k in range(nz):
    for j in range(ny):
        for i in range(nx):
            x, y, z = (i + 0.5) / nx - 0.5, (j + 0.5) / ny - 0.5, (k + 0.5) / nz - 0.5
            r = math.sqrt(x * x + y * y + z * z)
            v = math.exp(-(r / 0.22) ** 2) + 0.8 * math.exp(-((math.hypot(x, y) - 0.38) / 0.06) ** 2)
            if i == nx - 1 and j % 3 == 0:
                v = 1.0
            if j == 1 and i < 4:
                v = 0.5
            out += struct.pack(">H", min(65535, int(v * 65535)))
Path(__file__).with_name("density_file.df3").write_bytes(bytes(out))
