#!/usr/bin/env python3
"""uv_sphere.py NU NV OUT.stl [NOISE]: a closed UV sphere of radius 1 as a binary STL,
NU segments around and NV from pole to pole, 2 NU (NV - 1) triangles, outward. With NOISE,
every vertex but the poles is moved radially by up to NOISE / 2 (seed 1): a scan's noise."""
import math
import random
import struct
import sys


def main():
    nu, nv, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    noise = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
    if nu < 3 or nv < 2:
        sys.exit("uv_sphere.py: NU >= 3 and NV >= 2")
    rng = random.Random(1)
    rows = [[(0.0, 0.0, 1.0)]]
    for i in range(1, nv):
        th = math.pi * i / nv
        row = []
        for j in range(nu):
            ph = 2 * math.pi * j / nu
            r = 1.0 + noise * (rng.random() - 0.5)
            row.append((r * math.sin(th) * math.cos(ph), r * math.sin(th) * math.sin(ph), r * math.cos(th)))
        rows.append(row)
    rows.append([(0.0, 0.0, -1.0)])

    def vertex(i, j):
        return rows[i][0] if i in (0, nv) else rows[i][j % nu]

    count = 2 * nu * (nv - 1)
    with open(out, "wb") as f:
        f.write(b"uv_sphere.py".ljust(80, b" "))
        f.write(struct.pack("<I", count))
        for i in range(nv):
            for j in range(nu):
                a, b, c, d = vertex(i, j), vertex(i, j + 1), vertex(i + 1, j), vertex(i + 1, j + 1)
                tris = ([(a, c, b)] if i > 0 else []) + ([(b, c, d)] if i < nv - 1 else [])
                for t in tris:
                    f.write(struct.pack("<3f", 0, 0, 0))
                    for p in t:
                        f.write(struct.pack("<3f", *p))
                    f.write(b"\0\0")
    print(count)


if __name__ == "__main__":
    main()
