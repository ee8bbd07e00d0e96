#!/usr/bin/env python3
# cell_volumes.py CASE [HIST.tsv] -- cell-size measures of an OpenFOAM case (ASCII
# constant/polyMesh), computed the same way for any mesher's output:
#   cells, the smallest cell volume over the median volume of its face neighbours
#   (min_relative), the max neighbour volume ratio over internal faces (max_ratio), and,
#   if the case has a cellZone "cones", the same relative volume over those cells
#   (cones: count, min, median) and against the median of its neighbours that are no cones
#   (cones_vs_intact: min, median; the paper's comparison). Volumes by the divergence theorem on face triangle fans
#   around each face's average point (as OpenFOAM computes them).
# Prints one line "key=value ..."; with HIST.tsv, writes the neighbour volume ratio of
# every internal face (one per line) there for the histograms.
import os, re, sys


def read_list(path):
    """The items of an OpenFOAM ASCII list file: ints, floats, vectors or int lists."""
    text = open(path).read()
    if "format      binary" in text or "format binary" in text:
        sys.exit("cell_volumes.py: %s is binary (run foamFormatConvert, or write ASCII)" % path)
    body = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    body = re.sub(r"FoamFile\s*\{.*?\}", "", body, flags=re.S)
    body = re.sub(r"//.*", "", body)
    start = re.search(r"(\d+)\s*\(", body)
    n = int(start.group(1))
    rest = body[start.end():]
    if "points" in os.path.basename(path):
        nums = re.findall(r"\(([^()]*)\)", rest)[:n]
        return [tuple(float(x) for x in t.split()) for t in nums]
    if "faces" in os.path.basename(path):
        out = []
        for m in re.finditer(r"(\d+)\s*\(([^()]*)\)", rest):
            out.append([int(x) for x in m.group(2).split()])
            if len(out) == n: break
        return out
    vals = rest.split(")")[0].split()
    return [int(x) for x in vals[:n]]


def cell_zone(path, name):
    if not os.path.exists(path): return None
    text = open(path).read()
    m = re.search(r"\b%s\s*\{.*?cellLabels\s+List<label>\s+(\d+)\s*\(([^)]*)\)" % re.escape(name), text, flags=re.S)
    if not m: return None
    return [int(x) for x in m.group(2).split()]


def main():
    case = sys.argv[1]
    mesh = os.path.join(case, "constant", "polyMesh")
    points = read_list(os.path.join(mesh, "points"))
    faces = read_list(os.path.join(mesh, "faces"))
    owner = read_list(os.path.join(mesh, "owner"))
    neighbour = read_list(os.path.join(mesh, "neighbour"))
    cells = max(max(owner), max(neighbour) if neighbour else 0) + 1
    volume = [0.0] * cells
    for f, face in enumerate(faces):
        ps = [points[i] for i in face]
        c = [sum(p[k] for p in ps) / len(ps) for k in range(3)]
        v = 0.0
        for i in range(len(ps)):
            a, b = ps[i], ps[(i + 1) % len(ps)]
            # (a - c) x (b - c) . c / 6: the signed volume of the tetrahedron (origin, c, a, b)
            ax, ay, az = a[0] - c[0], a[1] - c[1], a[2] - c[2]
            bx, by, bz = b[0] - c[0], b[1] - c[1], b[2] - c[2]
            v += ((ay * bz - az * by) * c[0] + (az * bx - ax * bz) * c[1] + (ax * by - ay * bx) * c[2]) / 6.0
        volume[owner[f]] += v
        if f < len(neighbour): volume[neighbour[f]] -= v
    near = [[] for _ in range(cells)]
    ratios = []
    for f, n in enumerate(neighbour):
        o = owner[f]
        near[o].append(n)
        near[n].append(o)
        small, large = sorted((abs(volume[o]), abs(volume[n])))
        ratios.append(large / small if small > 0 else float("inf"))

    def relative(c):
        vs = sorted(abs(volume[x]) for x in near[c])
        if not vs: return 1.0
        m = vs[len(vs) // 2]
        return abs(volume[c]) / m if m > 0 else 1.0

    rel = [relative(c) for c in range(cells)]
    out = {"cells": cells, "min_relative": "%.3g" % min(rel), "max_ratio": "%.3g" % max(ratios or [1])}
    cones = cell_zone(os.path.join(mesh, "cellZones"), "cones")
    if cones:
        cr = sorted(rel[c] for c in cones)
        out.update(cones=len(cones), cones_min_relative="%.3g" % cr[0], cones_median_relative="%.3g" % cr[len(cr) // 2])
        # the paper's measure: a cone against the intact cells around it
        is_cone = set(cones)
        vs_intact = []
        for c in cones:
            vs = sorted(abs(volume[x]) for x in near[c] if x not in is_cone)
            if vs and vs[len(vs) // 2] > 0: vs_intact.append(abs(volume[c]) / vs[len(vs) // 2])
        vs_intact.sort()
        if vs_intact:
            out.update(cones_vs_intact_min="%.3g" % vs_intact[0], cones_vs_intact_median="%.3g" % vs_intact[len(vs_intact) // 2])
    print(" ".join("%s=%s" % kv for kv in out.items()))
    if len(sys.argv) > 2:
        with open(sys.argv[2], "w") as h:
            h.write("\n".join("%.6g" % r for r in ratios) + "\n")


if __name__ == "__main__":
    main()
