#!/usr/bin/python3
"""check_vtu.py -- what a ParaView user sees of a polydual_mesh VTU file.

Usage:
  scripts/check_vtu.py CASE_DIR [--surface MODEL.stl|.off] [--size H] [--json]

Reads CASE_DIR/VTK/mesh.vtu (VTK_POLYHEDRON cells) and reports
  cells     counts per vtkCellValidator state flag (bit flags, each counted
            separately), cells with any flag, and nonconvex_collinear_only:
            cells flagged Nonconvex whose faces are all convex to 1e-10
            relative and some face has a vertex collinear with its two
            neighbours (a point in the middle of a straight edge);
            nonconvex_cell_convex: flagged Nonconvex, yet every cell point is
            on one side of every face plane to 1e-10 of the cell diameter;
            oriented_bbox_centre_outside: flagged FacesAreOrientedIncorrectly,
            convex, and the centre of its bounding box outside it (VTK tests
            each face's normal against that centre, a polyhedron's
            parametric centre);
  volume    total volume as VTK computes it (vtkCellSizeFilter) and as the
            divergence theorem over the faces as written gives it; the
            cells where the two differ by more than 1e-9 relative, and how
            many of them are convex (VTK's volume of a polyhedron is that of
            a Delaunay tetrahedralization of its points inside a bounding
            octahedron, vtkOrderedTriangulator, which loses thin tetrahedra
            at the hull);
  hausdorff (--surface) two-sided distance between the mesh boundary
            (CASE_DIR/VTK/boundary.vtp, else the VTU's outer faces), with the
            faces between cells of different regions, and the input surface
            (internal surfaces included), sampled at vertices, triangle centroids and the
            barycentric points (2/3,1/6,1/6), (1/6,2/3,1/6), (1/6,1/6,2/3);
            max and mean both ways, and max/H with --size H.
One summary line per item; with --json these lines go to stderr and stdout
gets one JSON object.  Exit code 0, or 2 when a file cannot be read.
Needs only Debian's python3 and python3-vtk9 (no numpy).
"""
import argparse
import contextlib
import json
import math
import os
import sys

import vtk

FLAGS = ["WrongNumberOfPoints", "IntersectingEdges", "IntersectingFaces",
         "NoncontiguousEdges", "Nonconvex", "FacesAreOrientedIncorrectly"]
REL_TOL = 1e-10


def fail(msg):
    print("check_vtu.py: error: " + msg, file=sys.stderr)
    sys.exit(2)


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def norm(a):
    return math.sqrt(dot(a, a))


# ---------------------------------------------------------------- reading
def run_reader(reader, path):
    """Update a VTK reader, failing (exit 2) on a missing file or VTK error."""
    if not os.path.isfile(path):
        fail("cannot read %s: no such file" % path)
    errors = []
    reader.AddObserver("ErrorEvent", lambda obj, ev: errors.append(ev))
    reader.SetFileName(path)
    reader.Update()
    out = reader.GetOutput()
    if errors or out is None or out.GetNumberOfPoints() == 0:
        fail("cannot read %s: VTK reader failed or the data is empty" % path)
    return out


def read_off(path):
    """Tiny OFF parser: one vertex / face per line, '#' comments, extra
    numbers (colours) after a face's point ids ignored."""
    try:
        with open(path) as f:
            lines = [l.split("#")[0].split() for l in f]
    except (OSError, UnicodeDecodeError) as e:
        fail("cannot read %s: %s" % (path, e))
    lines = [l for l in lines if l]
    if not lines or not lines[0][0].endswith("OFF"):
        fail("cannot read %s: not an OFF file" % path)
    if len(lines[0]) == 1:                      # counts on their own line
        lines = [lines[0] + lines[1]] + lines[2:]
    pts, polys = vtk.vtkPoints(), vtk.vtkCellArray()
    try:
        nv, nf = int(lines[0][1]), int(lines[0][2])
        for l in lines[1:1 + nv]:
            pts.InsertNextPoint(float(l[0]), float(l[1]), float(l[2]))
        for l in lines[1 + nv:1 + nv + nf]:
            ids = [int(w) for w in l[1:1 + int(l[0])]]
            if len(ids) != int(l[0]) or min(ids) < 0 or max(ids) >= nv:
                raise ValueError("bad face " + " ".join(l))
            polys.InsertNextCell(len(ids), ids)
        if pts.GetNumberOfPoints() != nv or polys.GetNumberOfCells() != nf:
            raise ValueError("file ends early")
    except (ValueError, IndexError) as e:
        fail("cannot read %s: malformed OFF (%s)" % (path, e))
    pd = vtk.vtkPolyData()
    pd.SetPoints(pts)
    pd.SetPolys(polys)
    return pd


def read_surface(path):
    ext = os.path.splitext(path)[1].lower()
    if ext == ".stl":
        return run_reader(vtk.vtkSTLReader(), path)
    if ext == ".off":
        if not os.path.isfile(path):
            fail("cannot read %s: no such file" % path)
        return read_off(path)
    if ext == ".vtp":
        return run_reader(vtk.vtkXMLPolyDataReader(), path)
    fail("cannot read %s: unknown surface format (want .stl, .off)" % path)


# ---------------------------------------------------------------- cells
@contextlib.contextmanager
def quiet_fds():
    """Send the C++ side's stdout and stderr to /dev/null for a while."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    try:
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved + [null]:
            os.close(fd)


def validity(ug):
    """Counts per vtkCellValidator flag, 'any', and the per-cell states."""
    val = vtk.vtkCellValidator()
    val.SetInputData(ug)
    with quiet_fds():                   # it prints every invalid cell
        val.Update()
    arr = val.GetOutput().GetCellData().GetArray("ValidityState")
    states = [int(arr.GetTuple1(i)) for i in range(arr.GetNumberOfTuples())]
    counts = {"cells": len(states),
              "Valid": sum(1 for s in states if s == 0),
              "any_flag": sum(1 for s in states if s != 0)}
    for name in FLAGS:
        bit = int(getattr(vtk.vtkCellValidator, name))
        counts[name] = sum(1 for s in states if s & bit)
    return counts, states


def cell_faces(ug, cid, ids):
    """Faces of cell cid as lists of point ids (as written, for polyhedra)."""
    if ug.GetCellType(cid) == vtk.VTK_POLYHEDRON:
        ug.GetFaceStream(cid, ids)
        s = [ids.GetId(i) for i in range(ids.GetNumberOfIds())]
        faces, k = [], 1
        for _ in range(s[0]):
            faces.append(s[k + 1:k + 1 + s[k]])
            k += 1 + s[k]
        return faces
    cell = ug.GetCell(cid)
    return [[cell.GetFace(j).GetPointId(i)
             for i in range(cell.GetFace(j).GetNumberOfPoints())]
            for j in range(cell.GetNumberOfFaces())]


def face_turns(pts, n):
    """(convex, has_collinear) of a face with points pts, Newell normal n."""
    convex, collinear, m = True, False, len(pts)
    for i in range(m):
        e1 = sub(pts[i], pts[i - 1])
        e2 = sub(pts[(i + 1) % m], pts[i])
        c, scale = cross(e1, e2), norm(e1) * norm(e2)
        if norm(c) <= REL_TOL * scale:
            collinear = True
        elif dot(c, n) < -REL_TOL * scale * norm(n):
            convex = False
    return convex, collinear


def analyse_cell(P, faces):
    """Signed volume (divergence theorem), faces convex, has collinear
    vertex, cell convex, bounding-box centre outside -- all relative to the
    cell's first point."""
    o = P[faces[0][0]]
    cids = sorted({i for f in faces for i in f})
    cpts = {i: sub(P[i], o) for i in cids}
    diam = max(norm(p) for p in cpts.values()) * 2.0
    box_centre = tuple((min(p[k] for p in cpts.values())
                        + max(p[k] for p in cpts.values())) / 2.0
                       for k in range(3))
    vol, fconvex, fcoll, cconvex, outside = 0.0, True, False, True, False
    for f in faces:
        q = [cpts[i] for i in f]
        n = (0.0, 0.0, 0.0)
        for i in range(len(q)):                 # Newell normal (x2 area)
            n = tuple(a + b for a, b in zip(n, cross(q[i - 1], q[i])))
        for i in range(1, len(q) - 1):          # fan from the first point
            vol += dot(q[0], cross(q[i], q[i + 1])) / 6.0
        cv, cl = face_turns(q, n)
        fconvex, fcoll = fconvex and cv, fcoll or cl
        nn = norm(n)
        if nn > 0.0:
            d = [dot(sub(p, q[0]), n) / nn for p in cpts.values()]
            tol = REL_TOL * diam
            cconvex = cconvex and (max(d) <= tol or min(d) >= -tol)
            outside = outside or dot(sub(box_centre, q[0]), n) > 0.0
    return vol, fconvex, fcoll, cconvex, outside


def geometry(ug, states):
    """Own volume sum, the per-cell volumes and convexity, and the
    classification of the Nonconvex and FacesAreOrientedIncorrectly flags."""
    pts = ug.GetPoints()
    P = [pts.GetPoint(i) for i in range(ug.GetNumberOfPoints())]
    bit = int(vtk.vtkCellValidator.Nonconvex)
    oriented = int(vtk.vtkCellValidator.FacesAreOrientedIncorrectly)
    ids, total, nonpos, coll_only, cell_cvx, box_out = \
        vtk.vtkIdList(), 0.0, 0, 0, 0, 0
    volumes, convex = [None] * ug.GetNumberOfCells(), [False] * ug.GetNumberOfCells()
    for cid in range(ug.GetNumberOfCells()):
        faces = cell_faces(ug, cid, ids)
        if not faces:
            continue
        vol, fconvex, fcoll, cconvex, outside = analyse_cell(P, faces)
        volumes[cid], convex[cid] = vol, cconvex
        total += vol
        nonpos += vol <= 0.0
        if states[cid] & bit:
            coll_only += fconvex and fcoll
            cell_cvx += cconvex
        if states[cid] & oriented:
            box_out += cconvex and outside
    return {"divergence": total, "nonpositive_cells": nonpos}, \
        {"nonconvex_collinear_only": coll_only,
         "nonconvex_cell_convex": cell_cvx,
         "oriented_bbox_centre_outside": box_out}, volumes, convex


def vtk_volume(ug):
    f = vtk.vtkCellSizeFilter()
    f.SetInputData(ug)
    for off in ("SetComputeVertexCount", "SetComputeLength",
                "SetComputeArea"):
        getattr(f, off)(False)
    f.SetComputeVolume(True)
    f.Update()
    arr = f.GetOutput().GetCellData().GetArray("Volume")
    return [arr.GetTuple1(i) for i in range(arr.GetNumberOfTuples())]


def volume_differences(vtk_volumes, volumes, convex, vol):
    """Into vol: VTK's total and the cells where VTK's volume differs from
    the divergence theorem's by more than 1e-9 relative (and how many of
    them are convex)."""
    vol["vtk"] = math.fsum(vtk_volumes)
    differ = [c for c, v in enumerate(volumes) if v is not None
              and abs(vtk_volumes[c] - v) > 1e-9 * abs(v)]
    vol["cells_differ"] = len(differ)
    vol["cells_differ_convex"] = sum(1 for c in differ if convex[c])


# ---------------------------------------------------------------- surfaces
def triangles(pd):
    f = vtk.vtkTriangleFilter()
    f.SetInputData(pd)
    f.PassVertsOff()
    f.PassLinesOff()
    f.Update()
    return f.GetOutput()


def boundary_of(case, ug):
    path = os.path.join(case, "VTK", "boundary.vtp")
    if os.path.isfile(path):
        return run_reader(vtk.vtkXMLPolyDataReader(), path), path
    g = vtk.vtkGeometryFilter()
    g.SetInputData(ug)
    g.Update()
    return g.GetOutput(), "outer faces of mesh.vtu"


BARY = [(1 / 3, 1 / 3, 1 / 3), (2 / 3, 1 / 6, 1 / 6),
        (1 / 6, 2 / 3, 1 / 6), (1 / 6, 1 / 6, 2 / 3)]


def samples(tri):
    """Vertices, centroids and (2/3,1/6,1/6)-points of a triangle mesh."""
    out = vtk.vtkDoubleArray()
    out.SetNumberOfComponents(3)
    for i in range(tri.GetNumberOfPoints()):
        out.InsertNextTuple(tri.GetPoint(i))
    ids = vtk.vtkIdList()
    for c in range(tri.GetNumberOfCells()):
        tri.GetCellPoints(c, ids)
        if ids.GetNumberOfIds() != 3:
            continue
        a, b, d = (tri.GetPoint(ids.GetId(k)) for k in range(3))
        for w in BARY:
            out.InsertNextTuple([w[0] * a[k] + w[1] * b[k] + w[2] * d[k]
                                 for k in range(3)])
    return out


def distances(src, dst):
    """max and mean distance from the samples of src to the surface dst."""
    imp = vtk.vtkImplicitPolyDataDistance()
    imp.SetInput(dst)
    pts = samples(src)
    vals = vtk.vtkDoubleArray()
    imp.FunctionValue(pts, vals)
    d = [abs(vals.GetValue(i)) for i in range(vals.GetNumberOfTuples())]
    return {"max": max(d), "mean": math.fsum(d) / len(d), "samples": len(d)}


def region_interfaces(ug):
    """The faces between cells of different regions (cell data `region`), as
    polygons: with the boundary, the surfaces a multi-region input describes."""
    reg = ug.GetCellData().GetArray("region")
    out = vtk.vtkPolyData()
    out.SetPoints(ug.GetPoints())
    polys = vtk.vtkCellArray()
    out.SetPolys(polys)
    if reg is None:
        return out
    ids, seen = vtk.vtkIdList(), {}
    for cid in range(ug.GetNumberOfCells()):
        for face in cell_faces(ug, cid, ids):
            key = tuple(sorted(face))
            other = seen.pop(key, None)
            if other is None:
                seen[key] = (cid, face)
            elif reg.GetValue(other[0]) != reg.GetValue(cid):
                polys.InsertNextCell(len(face), face)
    used = vtk.vtkCleanPolyData()     # only the faces' points (all are sampled)
    used.SetInputData(out)
    used.PointMergingOff()
    used.Update()
    return used.GetOutput()


def hausdorff(case, ug, surface, size):
    bnd, src = boundary_of(case, ug)
    interfaces = region_interfaces(ug)
    if interfaces.GetNumberOfCells() > 0:
        both = vtk.vtkAppendPolyData()
        both.AddInputData(bnd)
        both.AddInputData(interfaces)
        both.Update()
        bnd, src = both.GetOutput(), src + " and the faces between regions"
    a, b = triangles(bnd), triangles(read_surface(surface))
    if a.GetNumberOfCells() == 0 or b.GetNumberOfCells() == 0:
        fail("no triangles in the mesh boundary or in %s" % surface)
    res = {"boundary": src, "surface": surface,
           "mesh_to_surface": distances(a, b),
           "surface_to_mesh": distances(b, a)}
    res["max"] = max(res["mesh_to_surface"]["max"],
                     res["surface_to_mesh"]["max"])
    if size:
        res["size"], res["max_over_h"] = size, res["max"] / size
    return res


# ---------------------------------------------------------------- output
def summary_lines(r):
    c, g, v = r["cells"], r["nonconvex"], r["volume"]
    lines = ["cells: %d  valid %d  any flag %d  " % (c["cells"], c["Valid"],
                                                     c["any_flag"])
             + "  ".join("%s %d" % (k, c[k]) for k in FLAGS),
             "nonconvex: flagged %d  collinear-only %d  cell convex to 1e-10 %d"
             % (c["Nonconvex"], g["nonconvex_collinear_only"],
                g["nonconvex_cell_convex"]),
             "oriented incorrectly: flagged %d  convex with the bounding-box "
             "centre outside %d" % (c["FacesAreOrientedIncorrectly"],
                                    g["oriented_bbox_centre_outside"]),
             "volume: vtk %.10g  divergence %.10g  (diff %.3g)  "
             "non-positive cells %d  cells differing %d (convex %d)"
             % (v["vtk"], v["divergence"], v["vtk"] - v["divergence"],
                v["nonpositive_cells"], v["cells_differ"],
                v["cells_differ_convex"])]
    h = r.get("hausdorff")
    if h:
        ms, sm = h["mesh_to_surface"], h["surface_to_mesh"]
        line = ("hausdorff: max %.6g  mesh->surface max %.6g mean %.3g  "
                "surface->mesh max %.6g mean %.3g"
                % (h["max"], ms["max"], ms["mean"], sm["max"], sm["mean"]))
        if "max_over_h" in h:
            line += "  max/H %.4g" % h["max_over_h"]
        lines.append(line)
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("case", metavar="CASE_DIR")
    ap.add_argument("--surface", metavar="MODEL")
    ap.add_argument("--size", type=float, metavar="H")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    path = os.path.join(args.case, "VTK", "mesh.vtu")
    ug = run_reader(vtk.vtkXMLUnstructuredGridReader(), path)
    counts, states = validity(ug)
    vol, nonconvex, volumes, convex = geometry(ug, states)
    volume_differences(vtk_volume(ug), volumes, convex, vol)
    r = {"file": path, "cells": counts, "nonconvex": nonconvex, "volume": vol}
    if args.surface:
        r["hausdorff"] = hausdorff(args.case, ug, args.surface, args.size)
    out = sys.stderr if args.json else sys.stdout
    for line in summary_lines(r):
        print(line, file=out)
    if args.json:
        print(json.dumps(r))
    return 0


if __name__ == "__main__":
    sys.exit(main())
