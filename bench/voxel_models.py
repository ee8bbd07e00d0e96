#!/usr/bin/env python3
# voxel_models.py OUTDIR -- two planar models made of cubes, written as OFF, with the
# concave model vertices the shared models lack:
#   octantRemovedCube.off  a cube of side 1 less one octant: a vertex of three concave edges;
#   barOnWall.off          a bar standing out of a wall: a vertex of two concave edges and a
#                          convex one.
# (the same solids as test_dual_mesh.cpp's voxel_solid() builds)
import os, sys


def voxel_off(voxels, h, path):
    solid = set(voxels)
    ids, triangles = {}, []

    def point(p):
        return ids.setdefault(p, len(ids))

    for v in sorted(solid):
        for axis in range(3):
            for side in (1, -1):
                n = list(v); n[axis] += side
                if tuple(n) in solid: continue
                o = list(v)
                if side > 0: o[axis] += 1
                u, w = (axis + 1) % 3, (axis + 2) % 3

                def corner(a, b):
                    q = list(o); q[u] += a; q[w] += b
                    return tuple(q)

                quad = [corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)]
                if side < 0: quad.reverse()
                i = [point(q) for q in quad]
                triangles += [(i[0], i[1], i[2]), (i[0], i[2], i[3])]
    with open(path, "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(ids), len(triangles)))
        for p in sorted(ids, key=ids.get): f.write("%.17g %.17g %.17g\n" % tuple(h * x for x in p))
        for t in triangles: f.write("3 %d %d %d\n" % t)


out = sys.argv[1]
os.makedirs(out, exist_ok=True)
voxel_off([(0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0), (0, 0, 1), (1, 0, 1), (0, 1, 1)], 0.5,
          os.path.join(out, "octantRemovedCube.off"))
voxel_off([(0, 0, 0), (0, 1, 0), (0, 0, 1), (0, 1, 1), (1, 0, 0)], 0.5, os.path.join(out, "barOnWall.off"))
