#!/usr/bin/env python3
"""uv_sphere.py NU NV OUT.stl [NOISE [BOX]]: a closed UV sphere of radius 1 as a binary STL,
NU segments around and NV from pole to pole, 2 NU (NV - 1) triangles, outward. With NOISE,
every vertex but the poles is moved radially by up to NOISE / 2 (seed 1): a scan's noise.
With BOX > 0, the sphere is a cavity (its triangles reversed) in the cube [-BOX, BOX]^3
(12 more triangles): a body in a box, as for external flow."""
import math
import random
import struct
import sys


def main():
    nu, nv, out = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
    noise = float(sys.argv[4]) if len(sys.argv) > 4 else 0.0
    box = float(sys.argv[5]) if len(sys.argv) > 5 else 0.0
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

    tris = []
    for i in range(nv):
        for j in range(nu):
            a, b, c, d = vertex(i, j), vertex(i, j + 1), vertex(i + 1, j), vertex(i + 1, j + 1)
            tris += ([(a, c, b)] if i > 0 else []) + ([(b, c, d)] if i < nv - 1 else [])
    if box > 0:
        tris = [(t[0], t[2], t[1]) for t in tris]
        corner = [tuple(box if (k >> a) & 1 else -box for a in range(3)) for k in range(8)]
        for q in [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]:
            tris += [(corner[q[0]], corner[q[1]], corner[q[2]]), (corner[q[0]], corner[q[2]], corner[q[3]])]
    with open(out, "wb") as f:
        f.write(b"uv_sphere.py".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", 0, 0, 0))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(b"\0\0")
    print(len(tris))


if __name__ == "__main__":
    main()
