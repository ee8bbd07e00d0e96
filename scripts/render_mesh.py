#!/usr/bin/env python3
"""render_mesh.py -- off-screen PNG picture of an OpenFOAM polyhedral mesh.

Draws a "clipped view" for the user manual: the cells whose centroid lies
behind a clip plane are kept and drawn with their full faces (ParaView
"crinkle clip"), flat shaded with a head light, with every cell edge drawn as
a thin dark line.  Boundary faces are coloured by patch; the internal faces
exposed by the clip get a neutral colour, or one colour per cellZone when the
mesh has two or more cellZones.  A legend, an axes triad and an optional
title are drawn with a built-in 5x7 bitmap font.

Pure Python 3 standard library (no numpy/vtk/matplotlib): the PNG is written
with zlib+struct, the faces are filled by a z-buffered scan-line polygon
rasterizer (even-odd rule, so convex and non-convex faces alike) on a
supersampled buffer, the edges are drawn as depth-tested lines with a depth
offset, and the supersampled buffer is box-filtered down (anti-aliasing).
Only what can be seen is rasterized: the boundary faces of the kept cell set
that face the camera.  Uses one core.

Usage:
  render_mesh.py CASE [-o out.png] [--clip nx,ny,nz[,offset] | --no-clip]
                      [--view AZ,EL] [--size WxH] [--title TEXT] ...

  CASE    OpenFOAM case directory (reads CASE/constant/polyMesh), or a
          polyMesh directory itself.  ASCII or binary, optionally .gz files;
          points, faces, owner, neighbour, boundary and, if present,
          cellZones.

Clip plane: normal (nx,ny,nz) through the centre of the mesh bounding box,
moved by OFFSET (length units) along the unit normal; --clip-origin X,Y,Z
puts it through a given point instead.  The cells on the side the normal
points AWAY from are kept, so the cut is seen by a camera on the normal's
side.  Default normal: the coordinate axis direction pointing most towards
the camera (-y for the default view), skipping axes along which the mesh is
thin (2D cases); if none faces the camera, or the default plane keeps no
cell, the mesh is drawn unclipped.  A crinkle clip keeps whole cells: the
cut surface is made of the faces between kept and dropped cells.

View: camera azimuth and elevation in degrees.  The up axis (--up, default z)
points up in the picture.  AZ=0, EL=0 puts the camera on the -y side with x
to the right (up=z), on the +z side with x to the right (up=y: 2D cases in
the x-y plane), on the -z side with y to the right (up=x).  Positive AZ turns
the camera anti-clockwise seen from above (towards +x for up=z), positive EL
raises it.  Default 30,25: a three-quarter view.  Orthographic projection
unless --perspective DEG.
"""

import argparse
import gzip
import math
import operator
import os
import re
import struct
import sys
import time
import zlib
from array import array

# --------------------------------------------------------------------------
# OpenFOAM file reading
# --------------------------------------------------------------------------

_HDR_RE = re.compile(rb'FoamFile\s*\{(.*?)\}', re.S)
_HDR_KV_RE = re.compile(rb'(\w+)\s+([^;]*);')
_COMMENT_RE = re.compile(rb'//[^\n]*|/\*.*?\*/', re.S)
_SKIP_RE = re.compile(rb'(?:\s+|//[^\n]*|/\*.*?\*/)*', re.S)
_LIST_START_RE = re.compile(rb'(?:List<\w+>\s*)?(\d+)?\s*([({])')
_VECLIST_END_RE = re.compile(rb'(?:\s*\([^()]*\))*\s*\)')
_FACELIST_END_RE = re.compile(rb'(?:\s*\d*\s*\([^()]*\))*\s*\)')
_INNER_RE = re.compile(rb'\(([^()]*)\)')


class FoamError(Exception):
    pass


class FoamFile:
    """One OpenFOAM file: header dictionary plus a cursor into the body."""

    def __init__(self, path):
        for p in (path, path + '.gz'):
            if os.path.isfile(p):
                break
        else:
            raise FoamError('missing file %s' % path)
        self.path = p
        with open(p, 'rb') as fh:
            data = fh.read()
        if p.endswith('.gz') or data[:2] == b'\x1f\x8b':
            data = gzip.decompress(data)
        self.header = {}
        m = _HDR_RE.search(data)
        pos = 0
        if m:
            for kv in _HDR_KV_RE.finditer(m.group(1)):
                self.header[kv.group(1).decode('latin-1')] = \
                    kv.group(2).strip().strip(b'"').decode('latin-1')
            pos = m.end()
        self.binary = self.header.get('format', 'ascii').strip() == 'binary'
        arch = self.header.get('arch', '')
        m2 = re.search(r'label\s*=\s*(\d+)', arch)
        self.lsize = int(m2.group(1)) // 8 if m2 else 4
        m2 = re.search(r'scalar\s*=\s*(\d+)', arch)
        self.ssize = int(m2.group(1)) // 8 if m2 else 8
        self.swap = ('MSB' in arch) != (sys.byteorder == 'big')
        if self.binary:
            self.data = data
            self.pos = pos
        else:   # comments never occur inside the numeric data of ASCII lists
            self.data = _COMMENT_RE.sub(b' ', data[pos:])
            self.pos = 0
        self.cls = self.header.get('class', '')

    # -- low level ---------------------------------------------------------
    def skip(self, pos):
        return _SKIP_RE.match(self.data, pos).end()

    def _numbers(self, raw, kind, n):
        """Binary block -> list of numbers."""
        if kind == 'label':
            code = {4: 'i', 8: 'q'}.get(self.lsize)
        else:
            code = {4: 'f', 8: 'd'}.get(self.ssize)
        if code is None:
            raise FoamError('%s: unsupported arch %r' %
                            (self.path, self.header.get('arch')))
        a = array(code)
        if a.itemsize * n != len(raw):
            # array type sizes are platform dependent; fall back to struct
            fmt = ('>' if self.swap != (sys.byteorder == 'big') else '<')
            fmt += '%d%s' % (n, code)
            return list(struct.unpack(fmt, raw))
        a.frombytes(raw)
        if self.swap:
            a.byteswap()
        return a.tolist()

    def _esize(self, kind):
        return {'label': self.lsize, 'scalar': self.ssize,
                'vector': 3 * self.ssize}[kind]

    def read_list(self, kind, pos=None):
        """Parse one list (kind: label, scalar, vector) at pos.

        Returns (flat list of numbers, position after the list).  Vectors
        come back flat: [x0, y0, z0, x1, ...].  Handles N(...), (...) and
        the uniform N{value} form.
        """
        data = self.data
        pos = self.skip(self.pos if pos is None else pos)
        m = _LIST_START_RE.match(data, pos)
        if not m:
            raise FoamError('%s: expected a list at byte %d: %r' %
                            (self.path, pos, data[pos:pos + 40]))
        n = int(m.group(1)) if m.group(1) else None
        start = m.end()
        ncomp = 3 if kind == 'vector' else 1
        conv = int if kind == 'label' else float
        if m.group(2) == b'{':                       # uniform list
            if n is None:
                raise FoamError('%s: uniform list without size' % self.path)
            if self.binary:
                es = self._esize(kind)
                raw = data[start:start + es]
                val = self._numbers(raw, 'label' if kind == 'label'
                                    else 'scalar', ncomp)
                end = data.index(b'}', start + es) + 1
            else:
                end = data.index(b'}', start)
                val = [conv(t) for t in
                       data[start:end].translate(None, b'()').split()]
                end += 1
            if len(val) != ncomp:
                raise FoamError('%s: bad uniform value' % self.path)
            return val * n, end
        # '(' list
        if self.binary and n is not None and n > 0 and kind != 'face':
            nb = n * self._esize(kind)
            vals = self._numbers(data[start:start + nb],
                                 'label' if kind == 'label' else 'scalar',
                                 n * ncomp)
            end = self.skip(start + nb)
            if data[end:end + 1] != b')':
                raise FoamError('%s: binary list not closed' % self.path)
            return vals, end + 1
        if kind == 'vector':
            me = _VECLIST_END_RE.match(data, start)
            end = me.end()
            vals = [float(t) for t in
                    data[start:end - 1].translate(None, b'()').split()]
        else:
            end = data.index(b')', start) + 1
            vals = [conv(t) for t in data[start:end - 1].split()]
        if n is not None and len(vals) != n * ncomp:
            raise FoamError('%s: list size %d but %d values' %
                            (self.path, n, len(vals) // ncomp))
        return vals, end

    def read_faces(self):
        """faceList / faceCompactList -> list of label lists."""
        if 'Compact' in self.cls or self.binary:
            offs, pos = self.read_list('label')
            labels, pos = self.read_list('label', pos)
            return [labels[offs[i]:offs[i + 1]] for i in range(len(offs) - 1)]
        data = self.data
        pos = self.skip(self.pos)
        m = _LIST_START_RE.match(data, pos)
        if not m or m.group(2) != b'(':
            raise FoamError('%s: expected a face list' % self.path)
        n = int(m.group(1)) if m.group(1) else None
        me = _FACELIST_END_RE.match(data, m.end())
        body = data[m.end():me.end() - 1]
        faces = [[int(t) for t in g.split()] for g in _INNER_RE.findall(body)]
        if n is not None and len(faces) != n:
            raise FoamError('%s: %d faces announced, %d read' %
                            (self.path, n, len(faces)))
        return faces


_TOKEN_RE = re.compile(rb'[{}();]|"[^"]*"|[^\s{}();"]+')


def read_boundary(path):
    """-> list of (name, type, nFaces, startFace)."""
    f = FoamFile(path)
    toks = _TOKEN_RE.findall(f.data[f.pos:] if f.binary else f.data)
    toks = [t.decode('latin-1') for t in toks]
    i = 0
    while i < len(toks) and toks[i] != '(':
        i += 1
    i += 1
    patches = []
    while i < len(toks) and toks[i] != ')':
        name = toks[i].strip('"')
        i += 1
        if i >= len(toks) or toks[i] != '{':
            raise FoamError('%s: bad patch entry near %r' % (path, name))
        i += 1
        d = {}
        key, val, depth = None, [], 0
        while i < len(toks):
            t = toks[i]
            i += 1
            if depth == 0 and t == '}':
                break
            if t in '{(':
                depth += 1
            elif t in '})':
                depth -= 1
            if depth == 0 and t == ';':
                if key is not None:
                    d[key] = val
                key, val = None, []
            elif key is None and depth == 0:
                key = t
            else:
                val.append(t)
        try:
            patches.append((name, d.get('type', ['patch'])[0],
                            int(d['nFaces'][0]), int(d['startFace'][0])))
        except (KeyError, ValueError, IndexError):
            raise FoamError('%s: patch %s lacks nFaces/startFace' %
                            (path, name))
    return patches


_ZONE_RE = re.compile(rb'\s*([^\s{}();]+)\s*\{')
_CELL_LABELS_RE = re.compile(rb'cellLabels\s*')


def read_cell_zones(path):
    """-> list of (name, [cell labels]); [] if the file is absent."""
    if not (os.path.isfile(path) or os.path.isfile(path + '.gz')):
        return []
    f = FoamFile(path)
    data = f.data
    pos = f.skip(f.pos)
    m = re.compile(rb'(\d+)?\s*\(').match(data, pos)
    if not m:
        return []
    pos = m.end()
    zones = []
    while True:
        pos = f.skip(pos)
        if data[pos:pos + 1] in (b')', b''):
            break
        mz = _ZONE_RE.match(data, pos)
        if not mz:
            raise FoamError('%s: bad zone entry at byte %d' % (path, pos))
        name = mz.group(1).decode('latin-1')
        pos = mz.end()
        mk = _CELL_LABELS_RE.search(data, pos)
        if not mk:
            raise FoamError('%s: zone %s without cellLabels' % (path, name))
        labels, pos = f.read_list('label', mk.end())
        pos = data.index(b'}', pos) + 1
        zones.append((name, labels))
    return zones


class Mesh:
    def __init__(self, case):
        d = case
        for cand in (os.path.join(case, 'constant', 'polyMesh'),
                     os.path.join(case, 'polyMesh'), case):
            if os.path.isfile(os.path.join(cand, 'owner')) or \
               os.path.isfile(os.path.join(cand, 'owner.gz')):
                d = cand
                break
        else:
            raise FoamError('no polyMesh (owner file) under %s' % case)
        self.dir = d
        pts, _ = FoamFile(os.path.join(d, 'points')).read_list('vector')
        self.px, self.py, self.pz = pts[0::3], pts[1::3], pts[2::3]
        self.faces = FoamFile(os.path.join(d, 'faces')).read_faces()
        self.owner, _ = FoamFile(os.path.join(d, 'owner')).read_list('label')
        self.neighbour, _ = FoamFile(
            os.path.join(d, 'neighbour')).read_list('label')
        self.patches = read_boundary(os.path.join(d, 'boundary'))
        self.zones = read_cell_zones(os.path.join(d, 'cellZones'))
        self.n_internal = len(self.neighbour)
        if len(self.owner) != len(self.faces):
            raise FoamError('owner has %d entries, faces %d' %
                            (len(self.owner), len(self.faces)))
        self.n_cells = max(max(self.owner, default=-1),
                           max(self.neighbour, default=-1)) + 1


# --------------------------------------------------------------------------
# geometry helpers
# --------------------------------------------------------------------------

def norm(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if n == 0:
        raise ValueError('zero vector')
    return (v[0] / n, v[1] / n, v[2] / n)


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0])


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cell_centroids(mesh):
    """Area-weighted mean of the face centres of every cell."""
    px, py, pz = mesh.px, mesh.py, mesh.pz
    nc = mesh.n_cells
    cx = [0.0] * nc
    cy = [0.0] * nc
    cz = [0.0] * nc
    cw = [0.0] * nc
    own, nei, nint = mesh.owner, mesh.neighbour, mesh.n_internal
    sqrt = math.sqrt
    for fi, f in enumerate(mesh.faces):
        n = len(f)
        xs = [px[i] for i in f]
        ys = [py[i] for i in f]
        zs = [pz[i] for i in f]
        mx, my, mz = sum(xs) / n, sum(ys) / n, sum(zs) / n
        ax = ay = az = 0.0
        xp, yp, zp = xs[-1], ys[-1], zs[-1]
        for x, y, z in zip(xs, ys, zs):
            ax += (yp - y) * (zp + z)
            ay += (zp - z) * (xp + x)
            az += (xp - x) * (yp + y)
            xp, yp, zp = x, y, z
        w = sqrt(ax * ax + ay * ay + az * az) + 1e-300
        c = own[fi]
        cx[c] += w * mx
        cy[c] += w * my
        cz[c] += w * mz
        cw[c] += w
        if fi < nint:
            c = nei[fi]
            cx[c] += w * mx
            cy[c] += w * my
            cz[c] += w * mz
            cw[c] += w
    for c in range(nc):
        w = cw[c] or 1.0
        cx[c] /= w
        cy[c] /= w
        cz[c] /= w
    return cx, cy, cz


# --------------------------------------------------------------------------
# colours
# --------------------------------------------------------------------------

PATCH_COLOURS = [  # ColorBrewer Set2 (+ a few), colour-blind friendly-ish
    (102, 194, 165), (252, 141, 98), (141, 160, 203), (231, 138, 195),
    (166, 216, 84), (255, 217, 47), (229, 196, 148), (179, 179, 179),
    (128, 177, 211), (253, 180, 98), (190, 186, 218), (251, 128, 114)]
ZONE_COLOURS = [  # ColorBrewer Pastel1-ish, distinct from Set2
    (251, 180, 174), (179, 205, 227), (204, 235, 197), (222, 203, 228),
    (254, 217, 166), (255, 255, 204), (229, 216, 189), (253, 218, 236)]
NEUTRAL = (218, 218, 212)


def parse_colour(s):
    s = s.strip().lstrip('#')
    if ',' in s:
        return tuple(int(v) for v in s.split(','))
    return (int(s[0:2], 16), int(s[2:4], 16), int(s[4:6], 16))


def colour_cycle(table, i):
    if i < len(table):
        return table[i]
    h = (i * 0.618033988749895) % 1.0          # golden-ratio hues
    r, g, b = [min(255, int(255 * (0.55 + 0.35 * math.cos(
        2 * math.pi * (h + k / 3.0))))) for k in range(3)]
    return (r, g, b)


# --------------------------------------------------------------------------
# 5x7 bitmap font (classic column-major glcd font, bit 0 = top row), 0x20-0x7e
# --------------------------------------------------------------------------

_FONT_HEX = (
    '0000000000' '00005f0000' '0007000700' '147f147f14' '242a7f2a12'
    '2313086462' '3649552250' '0005030000' '001c224100' '0041221c00'
    '14083e0814' '08083e0808' '0050300000' '0808080808' '0060600000'
    '2010080402' '3e5149453e' '00427f4000' '4261514946' '2141454b31'
    '1814127f10' '2745454539' '3c4a494930' '0171090503' '3649494936'
    '064949291e' '0036360000' '0056360000' '0814224100' '1414141414'
    '0041221408' '0201510906' '324979413e' '7e1111117e' '7f49494936'
    '3e41414122' '7f4141221c' '7f49494941' '7f09090901' '3e4149497a'
    '7f0808087f' '00417f4100' '2040413f01' '7f08142241' '7f40404040'
    '7f020c027f' '7f0408107f' '3e4141413e' '7f09090906' '3e4151215e'
    '7f09192946' '4649494931' '01017f0101' '3f4040403f' '1f2040201f'
    '3f4038403f' '6314081463' '0708700807' '6151494543' '007f414100'
    '0204081020' '0041417f00' '0402010204' '4040404040' '0001020400'
    '2054545478' '7f48444438' '3844444420' '384444487f' '3854545418'
    '087e090102' '0c5252523e' '7f08040478' '00447d4000' '2040443d00'
    '7f10284400' '00417f4000' '7c04180478' '7c08040478' '3844444438'
    '7c14141408' '081414187c' '7c08040408' '4854545420' '043f444020'
    '3c4040207c' '1c2040201c' '3c4030403c' '4428102844' '0c5050503c'
    '4464544c44' '0008364100' '00007f0000' '0041360800' '1008081008')
FONT = [list(bytes.fromhex(_FONT_HEX[i:i + 10]))
        for i in range(0, len(_FONT_HEX), 10)]
# lower-case letters with real descenders (rows 7-8 below the baseline)
FONT[ord('g') - 32] = [0x038, 0x144, 0x144, 0x144, 0x0fc]
FONT[ord('j') - 32] = [0x080, 0x100, 0x100, 0x0fd, 0x000]
FONT[ord('p') - 32] = [0x1fc, 0x044, 0x044, 0x044, 0x038]
FONT[ord('q') - 32] = [0x038, 0x044, 0x044, 0x044, 0x1fc]
FONT[ord('y') - 32] = [0x03c, 0x140, 0x140, 0x120, 0x0fc]
FONT[ord(',') - 32] = [0x000, 0x100, 0x0c0, 0x000, 0x000]
FONT[ord(';') - 32] = [0x000, 0x100, 0x0cc, 0x000, 0x000]
FONT_ROWS = 9


def text_width(s, k):
    return max(0, len(s) * 6 * k - k)


def draw_text(img, W, H, x0, y0, s, k, col):
    """Bitmap text into the RGB bytearray, top-left (x0, y0), scale k."""
    cb = bytes(col) * k
    for ci, ch in enumerate(s):
        o = ord(ch) - 32
        glyph = FONT[o] if 0 <= o < len(FONT) else FONT[ord('?') - 32]
        gx = x0 + ci * 6 * k
        for c in range(5):
            bits = glyph[c]
            if not bits:
                continue
            x = gx + c * k
            if x < 0 or x + k > W:
                continue
            for r in range(FONT_ROWS):
                if bits >> r & 1:
                    for dy in range(k):
                        y = y0 + r * k + dy
                        if 0 <= y < H:
                            i = (y * W + x) * 3
                            img[i:i + 3 * k] = cb


def fill_rect(img, W, H, x0, y0, w, h, col):
    x0c, x1c = max(0, x0), min(W, x0 + w)
    if x1c <= x0c:
        return
    row = bytes(col) * (x1c - x0c)
    for y in range(max(0, y0), min(H, y0 + h)):
        i = (y * W + x0c) * 3
        img[i:i + len(row)] = row


def aa_line(img, W, H, x0, y0, x1, y1, width, col):
    """Anti-aliased line (coverage by distance to the segment)."""
    hw = width / 2.0
    xa, xb = int(math.floor(min(x0, x1) - hw - 1)), int(math.ceil(max(x0, x1) + hw + 1))
    ya, yb = int(math.floor(min(y0, y1) - hw - 1)), int(math.ceil(max(y0, y1) + hw + 1))
    dx, dy = x1 - x0, y1 - y0
    L2 = dx * dx + dy * dy or 1e-12
    for y in range(max(0, ya), min(H, yb + 1)):
        for x in range(max(0, xa), min(W, xb + 1)):
            cx, cy = x + 0.5, y + 0.5
            t = ((cx - x0) * dx + (cy - y0) * dy) / L2
            t = 0.0 if t < 0 else (1.0 if t > 1 else t)
            ex, ey = x0 + t * dx - cx, y0 + t * dy - cy
            a = hw + 0.5 - math.sqrt(ex * ex + ey * ey)
            if a <= 0:
                continue
            a = min(1.0, a)
            i = (y * W + x) * 3
            for k in range(3):
                img[i + k] = int(img[i + k] * (1 - a) + col[k] * a + 0.5)


# --------------------------------------------------------------------------
# PNG
# --------------------------------------------------------------------------

def write_png(path, W, H, rgb):
    def chunk(tag, payload):
        c = struct.pack('>I', len(payload)) + tag + payload
        return c + struct.pack('>I', zlib.crc32(tag + payload) & 0xffffffff)
    stride = 3 * W
    raw = b''.join(b'\x00' + bytes(rgb[y * stride:(y + 1) * stride])
                   for y in range(H))
    png = (b'\x89PNG\r\n\x1a\n' +
           chunk(b'IHDR', struct.pack('>IIBBBBB', W, H, 8, 2, 0, 0, 0)) +
           chunk(b'IDAT', zlib.compress(raw, 6)) + chunk(b'IEND', b''))
    tmp = path + '.tmp'
    with open(tmp, 'wb') as fh:
        fh.write(png)
    os.replace(tmp, path)


# --------------------------------------------------------------------------
# renderer
# --------------------------------------------------------------------------

def parse_floats(s, n_min, n_max, what):
    try:
        v = [float(t) for t in s.replace(' ', '').split(',') if t != '']
    except ValueError:
        raise SystemExit('render_mesh: bad %s %r' % (what, s))
    if not n_min <= len(v) <= n_max:
        raise SystemExit('render_mesh: %s needs %d..%d numbers' %
                         (what, n_min, n_max))
    return v


def log(args, msg):
    if not args.quiet:
        print('render_mesh: ' + msg, file=sys.stderr)


def render(args):
    t0 = time.time()
    mesh = Mesh(args.case)
    t_read = time.time() - t0
    log(args, '%s: %d points, %d faces (%d internal), %d cells, %d patches, '
        '%d cellZones; read in %.2fs' % (
            mesh.dir, len(mesh.px), len(mesh.faces), mesh.n_internal,
            mesh.n_cells, len(mesh.patches), len(mesh.zones), t_read))
    px, py, pz = mesh.px, mesh.py, mesh.pz
    faces, own, nei = mesh.faces, mesh.owner, mesh.neighbour
    nint = mesh.n_internal
    if not px or not faces:
        raise FoamError('empty mesh')
    bmin = (min(px), min(py), min(pz))
    bmax = (max(px), max(py), max(pz))
    bc = tuple(0.5 * (a + b) for a, b in zip(bmin, bmax))
    diag = math.sqrt(sum((b - a) ** 2 for a, b in zip(bmin, bmax))) or 1.0

    # ---- camera ----------------------------------------------------------
    az, el = [math.radians(v) for v in parse_floats(args.view, 2, 2, '--view')]
    upw = {'x': (1.0, 0.0, 0.0), 'y': (0.0, 1.0, 0.0), 'z': (0.0, 0.0, 1.0),
           '-x': (-1.0, 0.0, 0.0), '-y': (0.0, -1.0, 0.0),
           '-z': (0.0, 0.0, -1.0)}[args.up]
    # right-handed world frame (e1, e2, upw); az=el=0 puts the camera on
    # the -e2 side with e1 pointing right: up=z: camera at -y, x right;
    # up=y: camera at +z, x right; up=x: camera at -z, y right
    e1 = {'z': (1, 0, 0), '-z': (1, 0, 0), 'y': (1, 0, 0), '-y': (1, 0, 0),
          'x': (0, 1, 0), '-x': (0, 1, 0)}[args.up]
    e1 = tuple(float(v) for v in e1)
    e2 = cross(upw, e1)                    # e1 x e2 = up
    dvec = tuple(math.cos(el) * math.sin(az) * e1[k]
                 - math.cos(el) * math.cos(az) * e2[k]
                 + math.sin(el) * upw[k] for k in range(3))   # towards eye
    fwd = tuple(-v for v in dvec)
    upref = upw if abs(dot(upw, dvec)) < 0.999 else e2
    right = norm(cross(fwd, upref))
    camup = cross(right, fwd)

    # ---- kept cells ------------------------------------------------------
    t1 = time.time()
    plane_n = None
    if not args.no_clip:
        if args.clip:
            v = parse_floats(args.clip, 3, 4, '--clip')
            try:
                plane_n = norm(v[:3])
            except ValueError:
                raise SystemExit('render_mesh: zero clip normal')
            off = v[3] if len(v) > 3 else 0.0
        else:
            # the axis direction facing the camera most, among the axes
            # along which the mesh is not thin (2D cases)
            ext = [b - a for a, b in zip(bmin, bmax)]
            axes = []
            for k in range(3):
                if ext[k] >= 0.1 * max(ext):
                    for sgn in (1.0, -1.0):
                        a = [0.0, 0.0, 0.0]
                        a[k] = sgn
                        axes.append(tuple(a))
            plane_n = max(axes, key=lambda a: dot(a, dvec))
            off = 0.0
            if dot(plane_n, dvec) < 0.2:
                log(args, 'no axis clip plane faces the camera: drawing '
                    'without clip (use --clip)')
                plane_n = None
    if plane_n is None:
        keep = None
    else:
        origin = bc
        if args.clip_origin:
            origin = tuple(parse_floats(args.clip_origin, 3, 3,
                                        '--clip-origin'))
        # cells with the centroid on the plane (up to round-off) are dropped
        d0 = dot(plane_n, origin) + off - 1e-9 * diag
        cx, cy, cz = cell_centroids(mesh)
        nx, ny, nz = plane_n
        keep = bytearray(1 if nx * x + ny * y + nz * z < d0 else 0
                         for x, y, z in zip(cx, cy, cz))
        log(args, 'clip plane n=(%.3g,%.3g,%.3g) through (%.4g,%.4g,%.4g): '
            'keeping %d of %d cells' % (
                nx, ny, nz, origin[0] + off * nx, origin[1] + off * ny,
                origin[2] + off * nz, sum(keep), mesh.n_cells))
        if not any(keep):
            if args.clip or args.clip_origin:
                raise SystemExit('render_mesh: the clip plane keeps no cell')
            log(args, 'default clip keeps no cell (mesh one cell thick?): '
                'drawing without clip')
            keep = None

    # ---- visible face set: (face index, reversed?, colour group) --------
    patch_of = [0] * (len(faces) - nint)
    for pi, (_, _, n, s) in enumerate(mesh.patches):
        for f in range(s - nint, s - nint + n):
            if 0 <= f < len(patch_of):
                patch_of[f] = pi
    zone_of = None
    use_zones = args.zones == 'on' or (args.zones == 'auto' and
                                       len(mesh.zones) >= 2)
    if use_zones and mesh.zones:
        zone_of = [-1] * mesh.n_cells
        for zi, (_, labels) in enumerate(mesh.zones):
            for c in labels:
                if 0 <= c < mesh.n_cells:
                    zone_of[c] = zi
    npatch = len(mesh.patches)
    G_CUT = npatch                       # neutral cut colour
    # group ids: 0..npatch-1 patches, npatch: neutral cut, npatch+1+z zones
    shown = []                           # (face, reversed, group)
    if keep is None:
        for f in range(nint, len(faces)):
            shown.append((f, False, patch_of[f - nint]))
    else:
        for f in range(nint):
            a, b = keep[own[f]], keep[nei[f]]
            if a != b:
                c = own[f] if a else nei[f]
                g = G_CUT
                if zone_of is not None and zone_of[c] >= 0:
                    g = npatch + 1 + zone_of[c]
                shown.append((f, not a, g))
        for f in range(nint, len(faces)):
            if keep[own[f]]:
                shown.append((f, False, patch_of[f - nint]))

    # ---- projection ------------------------------------------------------
    try:
        W, H = [int(v) for v in args.size.lower().split('x')]
        if W < 16 or H < 16:
            raise ValueError
    except ValueError:
        raise SystemExit('render_mesh: bad --size %r (WxH)' % args.size)
    ss = max(1, min(4, args.ss))
    used = bytearray(len(px))
    for f, _, _ in shown:
        for i in faces[f]:
            used[i] = 1
    rx, ry, rz = right
    ux, uy, uz = camup
    fx, fy, fz = fwd
    persp = args.perspective > 0
    if persp:
        half = math.radians(args.perspective) / 2
        dist = 0.5 * diag / math.sin(half)
        eye = tuple(bc[k] + dist * dvec[k] for k in range(3))
    else:
        eye = bc
    ex, ey, ez = eye
    SX = [0.0] * len(px)
    SY = [0.0] * len(px)
    SZ = [0.0] * len(px)
    for i in range(len(px)):
        if not used[i]:
            continue
        x, y, z = px[i] - ex, py[i] - ey, pz[i] - ez
        a = rx * x + ry * y + rz * z
        b = ux * x + uy * y + uz * z
        c = fx * x + fy * y + fz * z
        if persp:
            c = max(c, 1e-9 * diag)
            SX[i], SY[i], SZ[i] = a / c, b / c, -1.0 / c
        else:
            SX[i], SY[i], SZ[i] = a, b, c
    ids = [i for i in range(len(px)) if used[i]]
    # back-face culling in camera coordinates (x right, y up): a face seen
    # from outside winds anti-clockwise
    front = []                            # (face, group, oriented vertices)
    ncull = 0
    tiny = 1e-14 * (diag * diag if not persp else 1.0)
    for f, rev, g in shown:
        vs = faces[f]
        if rev:
            vs = vs[::-1]
        if len(vs) < 3:
            continue
        C = 0.0
        j = vs[-1]
        for i in vs:
            C += (SX[j] - SX[i]) * (SY[j] + SY[i])
            j = i
        if C > tiny:
            front.append((f, g, vs))
        else:
            ncull += 1
    groups_used = sorted(set(g for _, g, _ in front))
    xmin = min(SX[i] for i in ids)
    xmax = max(SX[i] for i in ids)
    ymin = min(SY[i] for i in ids)
    ymax = max(SY[i] for i in ids)
    zmin = min(SZ[i] for i in ids)
    zmax = max(SZ[i] for i in ids)

    # ---- layout: title band on top, legend band at the bottom ----------
    k_txt = max(1, int(round(min(W, H) / 380.0)))       # legend font scale
    k_title = k_txt + 1
    margin = int(0.035 * min(W, H)) + 2
    top = margin
    if args.title:
        top += 7 * k_title + margin // 2
    legend = []                          # (label, colour)
    for g in groups_used:
        if g < npatch:
            legend.append((mesh.patches[g][0],
                           colour_cycle(PATCH_COLOURS, g)))
        elif g == G_CUT:
            legend.append(('clip section', args.cut_colour))
        else:
            zi = g - npatch - 1
            legend.append(('cellZone ' + mesh.zones[zi][0],
                           colour_cycle(ZONE_COLOURS, zi)))
    if args.no_legend:
        legend = []
    sw = 7 * k_txt                                      # swatch size
    gap = 3 * sw
    legend_rows = []
    row, roww = [], 0
    for lab, col in legend:
        w = sw + k_txt * 4 + text_width(lab, k_txt)
        if row and roww + gap + w > W - 2 * margin:
            legend_rows.append(row)
            row, roww = [], 0
        roww += (gap if row else 0) + w
        row.append((lab, col, w))
    if row:
        legend_rows.append(row)
    row_h = sw + 3 * k_txt
    bottom = margin + (len(legend_rows) * row_h + margin // 2
                       if legend_rows else 0)
    area_w = W - 2 * margin
    area_h = H - top - bottom
    if area_w < 10 or area_h < 10:
        raise SystemExit('render_mesh: image too small')
    sx_range = (xmax - xmin) or 1e-12
    sy_range = (ymax - ymin) or 1e-12
    scale = min(area_w / sx_range, area_h / sy_range)
    ocx = margin + area_w / 2.0
    ocy = top + area_h / 2.0
    mx, my = 0.5 * (xmin + xmax), 0.5 * (ymin + ymax)
    Ws, Hs = W * ss, H * ss
    sc = scale * ss
    ox, oy = ocx * ss - sc * mx, ocy * ss + sc * my
    for i in ids:
        SX[i] = ox + sc * SX[i]
        SY[i] = oy - sc * SY[i]

    # ---- light & face colours ----------------------------------------------
    lc = norm((-0.15, 0.5, 1.0))             # camera frame: right, up, back
    light = tuple(lc[0] * right[k] + lc[1] * camup[k] + lc[2] * dvec[k]
                  for k in range(3))
    amb, dif = 0.6, 0.4

    def base_colour(g):
        if g < npatch:
            return colour_cycle(PATCH_COLOURS, g)
        if g == G_CUT:
            return args.cut_colour
        return colour_cycle(ZONE_COLOURS, g - npatch - 1)
    base = [base_colour(g) for g in range(npatch + 1 + len(mesh.zones))]

    # ---- per face setup: cull, plane, colour --------------------------------
    t2 = time.time()
    polys = []               # (depth, face, group, verts, xs, ys, zs, A, B, C)
    for f, g, vs in front:
        n = len(vs)
        xs = [SX[i] for i in vs]
        ys = [SY[i] for i in vs]
        zs = [SZ[i] for i in vs]
        A = B = C = 0.0
        xp, yp, zp = xs[-1], ys[-1], zs[-1]
        for x, y, z in zip(xs, ys, zs):
            A += (yp - y) * (zp + z)
            B += (zp - z) * (xp + x)
            C += (xp - x) * (yp + y)
            xp, yp, zp = x, y, z
        if C >= 0.0:                      # edge-on after rounding
            continue
        polys.append([sum(zs) / n, f, g, vs, xs, ys, zs, A, B, C, False])
    polys.sort(key=operator.itemgetter(0))          # front to back
    NF = len(polys)
    face_cols = []
    wtol = args.warp_tol / sc           # world length of the tolerance
    if persp:
        wtol *= dist
    for p in polys:
        f, g, vs = p[1], p[2], p[3]
        # 3D unit normal from world coordinates (Newell)
        nx_ = ny_ = nz_ = 0.0
        j = vs[-1]
        for i in vs:
            nx_ += (py[j] - py[i]) * (pz[j] + pz[i])
            ny_ += (pz[j] - pz[i]) * (px[j] + px[i])
            nz_ += (px[j] - px[i]) * (py[j] + py[i])
            j = i
        ln = math.sqrt(nx_ * nx_ + ny_ * ny_ + nz_ * nz_) or 1.0
        if len(vs) > 3:                   # planar within wtol?
            n = len(vs)
            qx = sum(px[i] for i in vs) / n
            qy = sum(py[i] for i in vs) / n
            qz = sum(pz[i] for i in vs) / n
            lim = wtol * ln
            for i in vs:
                if abs((px[i] - qx) * nx_ + (py[i] - qy) * ny_ +
                       (pz[i] - qz) * nz_) > lim:
                    p[10] = True
                    break
        d = (nx_ * light[0] + ny_ * light[1] + nz_ * light[2]) / ln
        inten = amb + dif * max(0.0, d)
        face_cols.append([min(255, int(c * inten + 0.5)) for c in base[g]])

    t2b = time.time()

    # ---- rasterize faces --------------------------------------------------
    zb = array('d', [math.inf]) * (Ws * Hs)
    ib = [-1] * (Ws * Hs)
    ceil = math.ceil
    nsamples = 0

    def fill(xs, ys, k0, kx, ky, fid):
        """Scan-line fill (even-odd rule, sample centres) of the polygon
        xs, ys with depth z = k0 + kx*x + ky*y; nearer (smaller) z wins."""
        r0 = max(0, ceil(min(ys) - 0.5))
        r1 = min(Hs, ceil(max(ys) - 0.5))       # rows r0 .. r1-1
        if r1 <= r0:
            return 0
        cr = [[] for _ in range(r1 - r0)]
        xp, yp = xs[-1], ys[-1]
        for x, y in zip(xs, ys):
            if y != yp:
                if yp < y:
                    xa, ya, xb_, yb_ = xp, yp, x, y
                else:
                    xa, ya, xb_, yb_ = x, y, xp, yp
                sl = (xb_ - xa) / (yb_ - ya)
                for r in range(max(r0, ceil(ya - 0.5)),
                               min(r1, ceil(yb_ - 0.5))):
                    cr[r - r0].append(xa + (r + 0.5 - ya) * sl)
            xp, yp = x, y
        cnt = 0
        for r in range(r0, r1):
            c = cr[r - r0]
            lc_ = len(c)
            if lc_ < 2:
                continue
            if lc_ == 2:
                a, b = c
                if a > b:
                    a, b = b, a
                spans = ((a, b),)
            else:
                c.sort()
                spans = zip(c[0::2], c[1::2])
            zrow = k0 + ky * (r + 0.5)
            base_i = r * Ws
            for a, b in spans:
                s = ceil(a - 0.5)
                e = ceil(b - 0.5)
                if s < 0:
                    s = 0
                if e > Ws:
                    e = Ws
                if e <= s:
                    continue
                z = zrow + kx * (s + 0.5)
                cnt += e - s
                for i in range(base_i + s, base_i + e):
                    if z < zb[i]:
                        zb[i] = z
                        ib[i] = fid
                    z += kx
        return cnt

    nwarped = 0
    for fid, (_, f, g, vs, xs, ys, zs, A, B, C, warped) in enumerate(polys):
        n = len(vs)
        xc = sum(xs) / n
        yc = sum(ys) / n
        zc = sum(zs) / n
        if not warped:                  # one depth plane for the polygon
            kx = -A / C
            ky = -B / C
            nsamples += fill(xs, ys, zc - kx * xc - ky * yc, kx, ky, fid)
            continue
        # warped face: fan of triangles around the centroid, each with its
        # own depth plane
        nwarped += 1
        xp, yp, zp = xs[-1], ys[-1], zs[-1]
        for x, y, z in zip(xs, ys, zs):
            ax, ay, az_ = xp - xc, yp - yc, zp - zc
            bx, by, bz = x - xc, y - yc, z - zc
            tc = ax * by - ay * bx
            if tc != 0.0:
                kx = -(ay * bz - az_ * by) / tc
                ky = -(az_ * bx - ax * bz) / tc
                nsamples += fill((xc, xp, x), (yc, yp, y),
                                 zc - kx * xc - ky * yc, kx, ky, fid)
            xp, yp, zp = x, y, z
    t3 = time.time()

    # ---- edges --------------------------------------------------------------
    nedges = 0
    edge_width = 1.0 if args.edge_width == 'auto' else float(args.edge_width)
    edge_alpha = 0.85 if args.edge_alpha == 'auto' else float(args.edge_alpha)
    if edge_width > 0:
        NP = len(px)
        edges = {}
        vfaces = {}                       # vertex -> drawn faces using it
        for fid, p in enumerate(polys):
            vs = p[3]
            j = vs[-1]
            for i in vs:
                key = i * NP + j if i < j else j * NP + i
                o = edges.get(key)
                if o is None:
                    edges[key] = (fid, -3)
                elif o[1] == -3:
                    edges[key] = (o[0], fid)
                lst = vfaces.get(i)
                if lst is None:
                    vfaces[i] = [fid]
                else:
                    lst.append(fid)
                j = i
        # A line sample is drawn without depth test over the (one or two)
        # drawn faces the edge bounds, over the background, and within one
        # line width of an end point over the faces sharing that vertex
        # (closes the corners); over any other face only if the line is
        # nearer than it (with the small depth offset).  So edges are never
        # hidden by the faces they bound, and do not bleed through the
        # faces just in front of them (grazing faces of the crinkle clip).
        eps = args.depth_offset * ((zmax - zmin) or diag)
        # dense meshes: thinner, lighter lines so the faces stay visible
        lens = sorted(math.hypot(SX[k // NP] - SX[k % NP],
                                 SY[k // NP] - SY[k % NP]) for k in edges)
        med = lens[len(lens) // 2] / ss if lens else 100.0   # pixels
        if args.edge_width == 'auto':
            edge_width = min(1.0, max(0.5, med / 10.0))
        if args.edge_alpha == 'auto':
            edge_alpha = 0.85 * min(1.0, max(0.5, med / 12.0))
        thick = edge_width * ss
        for key, (f1, f2) in edges.items():
            a, b = divmod(key, NP)
            x0, y0, z0 = SX[a], SY[a], SZ[a]
            x1, y1, z1 = SX[b], SY[b], SZ[b]
            dx, dy = x1 - x0, y1 - y0
            L = math.sqrt(dx * dx + dy * dy)
            if L < 1e-9:
                continue
            nedges += 1
            ext = 0.5 * thick                 # extend ends: closed corners
            if abs(dx) >= abs(dy):            # x-major
                if dx < 0:
                    x0, y0, z0, x1, y1, z1 = x1, y1, z1, x0, y0, z0
                    dx, dy = -dx, -dy
                    a, b = b, a
                sl = dy / dx
                zs_ = (z1 - z0) / dx
                half = 0.5 * thick * L / dx
                tn = thick * dx / L
                tb = dx - tn
                adj_a, adj_b = vfaces[a], vfaces[b]
                cs = max(0, ceil(x0 - ext - 0.5))
                ce = min(Ws, ceil(x1 + ext - 0.5))
                for x in range(cs, ce):
                    t = x + 0.5 - x0
                    yc = y0 + sl * t
                    zc = z0 + zs_ * t - eps
                    ya = ceil(yc - half - 0.5)
                    yb = ceil(yc + half - 0.5)
                    if ya < 0:
                        ya = 0
                    if yb > Hs:
                        yb = Hs
                    for y in range(ya, yb):
                        i = y * Ws + x
                        v = ib[i]
                        if v == f1 or v == f2:
                            ib[i] = v + NF
                        elif v == -1:
                            ib[i] = -2
                        elif 0 <= v < NF and (
                                zc <= zb[i] or
                                (t < tn and v in adj_a) or
                                (t > tb and v in adj_b)):
                            ib[i] = v + NF
            else:                             # y-major
                if dy < 0:
                    x0, y0, z0, x1, y1, z1 = x1, y1, z1, x0, y0, z0
                    dx, dy = -dx, -dy
                    a, b = b, a
                sl = dx / dy
                zs_ = (z1 - z0) / dy
                half = 0.5 * thick * L / dy
                tn = thick * dy / L
                tb = dy - tn
                adj_a, adj_b = vfaces[a], vfaces[b]
                rs = max(0, ceil(y0 - ext - 0.5))
                re_ = min(Hs, ceil(y1 + ext - 0.5))
                for y in range(rs, re_):
                    t = y + 0.5 - y0
                    xc = x0 + sl * t
                    zc = z0 + zs_ * t - eps
                    xa = ceil(xc - half - 0.5)
                    xb_ = ceil(xc + half - 0.5)
                    if xa < 0:
                        xa = 0
                    if xb_ > Ws:
                        xb_ = Ws
                    base_i = y * Ws
                    for i in range(base_i + xa, base_i + xb_):
                        v = ib[i]
                        if v == f1 or v == f2:
                            ib[i] = v + NF
                        elif v == -1:
                            ib[i] = -2
                        elif 0 <= v < NF and (
                                zc <= zb[i] or
                                (t < tn and v in adj_a) or
                                (t > tb and v in adj_b)):
                            ib[i] = v + NF
    t4 = time.time()

    # ---- resolve (box filter ss x ss) -----------------------------------
    # ib holds per sample: face f (0..NF-1), face f under an edge (NF+f),
    # -2 edge over background, -1 background; packed colours have 12-bit
    # fields so that up to 16 samples can be summed without carries
    ecol, ea, bg = args.edge_colour, edge_alpha, args.background

    def pack(c):
        return (c[0] << 24) | (c[1] << 12) | c[2]

    def blend(c):
        return [int(a * (1 - ea) + e * ea + 0.5) for a, e in zip(c, ecol)]
    packed = ([pack(c) for c in face_cols] +
              [pack(blend(c)) for c in face_cols] +
              [pack(blend(bg)), pack(bg)])
    img = bytearray(3 * W * H)
    nss = ss * ss
    get = packed.__getitem__
    add = operator.add
    M12 = 0xfff
    hn = nss // 2
    for oy in range(H):
        acc = None
        for k in range(ss):
            r = oy * ss + k
            vals = list(map(get, ib[r * Ws:(r + 1) * Ws]))
            acc = vals if acc is None else list(map(add, acc, vals))
        if ss > 1:
            s = acc[0::ss]
            for k in range(1, ss):
                s = list(map(add, s, acc[k::ss]))
        else:
            s = acc
        o = oy * W * 3
        img[o:o + 3 * W:3] = bytes([((v >> 24) + hn) // nss for v in s])
        img[o + 1:o + 3 * W:3] = bytes([(((v >> 12) & M12) + hn) // nss
                                        for v in s])
        img[o + 2:o + 3 * W:3] = bytes([((v & M12) + hn) // nss for v in s])
    del zb, ib
    t5 = time.time()

    # ---- annotations --------------------------------------------------------
    fg = (40, 40, 40)
    if args.title:
        tw = text_width(args.title, k_title)
        while tw > W - 2 * margin and k_title > 1:
            k_title -= 1
            tw = text_width(args.title, k_title)
        draw_text(img, W, H, (W - tw) // 2, margin, args.title, k_title, fg)
    y = H - bottom + margin // 2
    for row in legend_rows:
        roww = sum(w for _, _, w in row) + gap * (len(row) - 1)
        x = (W - roww) // 2
        for lab, col, w in row:
            fill_rect(img, W, H, x, y, sw, sw, fg)
            fill_rect(img, W, H, x + max(1, k_txt // 2), y + max(1, k_txt // 2),
                      sw - 2 * max(1, k_txt // 2), sw - 2 * max(1, k_txt // 2),
                      col)
            draw_text(img, W, H, x + sw + 4 * k_txt, y, lab, k_txt, fg)
            x += w + gap
        y += row_h
    if not args.no_axes:
        L = 9 * k_txt + 14
        cx0 = margin + L + 6 * k_txt
        cy0 = H - bottom - L - 6 * k_txt
        cy0 = max(top + L, cy0)
        axes = [('x', (1, 0, 0), (200, 40, 40)), ('y', (0, 1, 0), (40, 150, 40)),
                ('z', (0, 0, 1), (40, 70, 200))]
        # draw the axis pointing away from the viewer first
        axes.sort(key=lambda a: -dot(a[1], fwd))
        for lab, v, col in axes:
            vx = dot(v, right)
            vy = dot(v, camup)
            x1 = cx0 + L * vx
            y1 = cy0 - L * vy
            aa_line(img, W, H, cx0, cy0, x1, y1, 1.2 + 0.6 * k_txt, col)
            ln = math.hypot(vx, vy)
            if ln > 0.2:
                tx = x1 + (vx / ln) * (4 * k_txt) - 2.5 * k_txt
                ty = y1 - (vy / ln) * (5 * k_txt) - 3.5 * k_txt
                draw_text(img, W, H, int(tx), int(ty), lab, k_txt, col)
    write_png(args.output, W, H, img)
    t6 = time.time()
    log(args, 'drew %d faces (%d warped, as fans; %d back faces culled), '
        '%d edges (width %.2g px, alpha %.2g), %d face samples at %dx%d '
        '(ss=%d)' % (NF, nwarped, ncull, nedges, edge_width, edge_alpha,
                     nsamples, Ws, Hs, ss))
    log(args, 'times: read %.2fs, select %.2fs, setup %.2fs, faces %.2fs, '
        'edges %.2fs, resolve %.2fs, png %.2fs, total %.2fs -> %s' % (
            t_read, t2 - t1, t2b - t2, t3 - t2b, t4 - t3,
            t5 - t4, t6 - t5, t6 - t0, args.output))


def main(argv=None):
    ap = argparse.ArgumentParser(
        description=__doc__.split('\n\n')[0],
        formatter_class=argparse.RawDescriptionHelpFormatter,
        epilog='\n\n'.join(__doc__.split('\n\n')[3:]))
    ap.add_argument('case', help='OpenFOAM case directory or polyMesh dir')
    ap.add_argument('-o', '--output', default='mesh.png',
                    help='PNG file (default mesh.png)')
    ap.add_argument('--clip', metavar='NX,NY,NZ[,OFFSET]',
                    help='clip plane normal (and offset from the bbox centre)')
    ap.add_argument('--clip-origin', metavar='X,Y,Z',
                    help='point on the clip plane (default: bbox centre)')
    ap.add_argument('--no-clip', action='store_true',
                    help='draw the whole mesh boundary')
    ap.add_argument('--view', default='30,25', metavar='AZ,EL',
                    help='camera azimuth,elevation in degrees (default 30,25)')
    ap.add_argument('--up', default='z', choices=['x', 'y', 'z', '-x', '-y',
                                                  '-z'],
                    help='world axis pointing up in the picture (default z)')
    ap.add_argument('--perspective', type=float, default=0.0, metavar='DEG',
                    help='perspective view angle (default 0: orthographic)')
    ap.add_argument('--size', default='1000x750', metavar='WxH',
                    help='image size in pixels (default 1000x750)')
    ap.add_argument('--ss', type=int, default=3,
                    help='supersampling factor 1..4 (default 3)')
    ap.add_argument('--title', default='', help='title text (ASCII)')
    ap.add_argument('--zones', choices=['auto', 'on', 'off'], default='auto',
                    help='colour clip faces by cellZone (auto: if >= 2 zones)')
    ap.add_argument('--edge-width', default='auto',
                    help='edge line width in pixels, 0: no edges (default '
                    'auto: 1, thinner down to 0.5 for dense meshes)')
    ap.add_argument('--edge-colour', '--edge-color', type=parse_colour,
                    default=(20, 20, 20), help='R,G,B or hex (default 141414)')
    ap.add_argument('--edge-alpha', default='auto',
                    help='edge opacity 0..1 (default auto: 0.85, lighter '
                    'for dense meshes)')
    ap.add_argument('--cut-colour', '--cut-color', type=parse_colour,
                    default=NEUTRAL, help='colour of the clip section')
    ap.add_argument('--background', type=parse_colour, default=(255, 255, 255))
    ap.add_argument('--depth-offset', type=float, default=1e-4,
                    help='edge depth-test offset over faces not touching the '
                    'edge, fraction of the depth range (default 1e-4)')
    ap.add_argument('--warp-tol', type=float, default=0.25,
                    help='faces non-planar by more than this many samples '
                    'are drawn as a triangle fan (default 0.25)')
    ap.add_argument('--no-legend', action='store_true')
    ap.add_argument('--no-axes', action='store_true')
    ap.add_argument('-q', '--quiet', action='store_true')
    # let "--view -120,30" / "--clip -1,0,0" through (argparse would take a
    # leading '-' for an option)
    argv = list(sys.argv[1:] if argv is None else argv)
    fixed = []
    for a in argv:
        if fixed and fixed[-1] in ('--view', '--clip', '--clip-origin') and \
                re.match(r'^-[\d.]', a):
            fixed[-1] = fixed[-1] + '=' + a
        else:
            fixed.append(a)
    args = ap.parse_args(fixed)
    for name in ('edge_width', 'edge_alpha'):
        v = getattr(args, name)
        if v != 'auto':
            try:
                float(v)
            except ValueError:
                ap.error('--%s needs a number or auto' % name.replace('_', '-'))
    try:
        render(args)
    except FoamError as e:
        print('render_mesh: %s' % e, file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
