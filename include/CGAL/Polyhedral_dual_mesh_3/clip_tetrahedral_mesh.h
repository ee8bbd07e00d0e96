// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_TETRAHEDRAL_MESH_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_TETRAHEDRAL_MESH_H

#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief What `clip_tetrahedral_mesh()` did.
*/
struct Tetrahedral_clip_statistics
{
  std::size_t kept_tetrahedra = 0;     ///< tetrahedra of the result
  std::size_t cut_tetrahedra = 0;      ///< input tetrahedra with points on both sides, cut
  std::size_t removed_tetrahedra = 0;  ///< input tetrahedra with no point on the kept side
  std::size_t snapped_points = 0;      ///< points moved onto the plane
  std::size_t slid_points = 0;         ///< of these, points of a curved part of the surface, slid along a surface edge
  std::size_t cap_triangles = 0;       ///< triangles of the new patch
};

namespace internal {

/// Clips a tetrahedral mesh by a plane: see `clip_tetrahedral_mesh()`.
template <class K>
class Tetrahedral_mesh_clipper
{
  typedef typename K::Plane_3 Plane;
  typedef typename K::Point_3 Point;
  typedef std::array<std::size_t, 4> Tet;

public:
  Tetrahedral_mesh_clipper(const Tetrahedral_mesh_3& in, const Plane& plane, double snap_fraction, bool slide)
    : in_(in), plane_(plane), points_(in.points), snap_fraction_(snap_fraction), slide_(slide)
  {}

  Tetrahedral_mesh_3 run(const std::string& patch_name, Tetrahedral_clip_statistics& stats)
  {
    snap(stats);
    sides();
    Tetrahedral_mesh_3 out;
    out.region_names = in_.region_names;
    out.patch_names = in_.patch_names;
    std::size_t cap_patch = std::find(out.patch_names.begin(), out.patch_names.end(), patch_name) - out.patch_names.begin();
    if(cap_patch == out.patch_names.size()) out.patch_names.push_back(patch_name);
    for(std::size_t t = 0; t < in_.tetrahedra.size(); ++t) clip_tetrahedron(t, out, stats);
    for(std::size_t k = 0; k < in_.triangles.size(); ++k) clip_triangle(k, out);
    add_caps(out, cap_patch, stats);
    compact(out);
    stats.kept_tetrahedra = out.tetrahedra.size();
    return out;
  }

private:
  double distance(const std::array<double, 3>& p) const
  {
    const double a = CGAL::to_double(plane_.a()), b = CGAL::to_double(plane_.b()), c = CGAL::to_double(plane_.c()),
                 d = CGAL::to_double(plane_.d());
    return (a * p[0] + b * p[1] + c * p[2] + d) / std::sqrt(a * a + b * b + c * c);
  }

  Point point(std::size_t i) const { return Point(points_[i][0], points_[i][1], points_[i][2]); }

  // The point moved onto the plane (rounded): for an axis plane, exactly on it.
  std::array<double, 3> projection(const std::array<double, 3>& p) const
  {
    const double a = CGAL::to_double(plane_.a()), b = CGAL::to_double(plane_.b()), c = CGAL::to_double(plane_.c());
    const double s = distance(p) / std::sqrt(a * a + b * b + c * c);
    std::array<double, 3> q = {{p[0] - s * a, p[1] - s * b, p[2] - s * c}};
    if(b == 0 && c == 0) q[0] = -CGAL::to_double(plane_.d()) / a;
    if(a == 0 && c == 0) q[1] = -CGAL::to_double(plane_.d()) / b;
    if(a == 0 && b == 0) q[2] = -CGAL::to_double(plane_.d()) / c;
    return q;
  }

  // Points that an edge across the plane reaches within `snap_fraction` of its length move
  // onto the plane where no tetrahedron around them turns flat or inside out: along the
  // plane's normal where every surface triangle through them stays in its plane (the
  // domain does not change), else, on a smooth curved part of the surface, along a surface
  // edge. The cut then makes no sliver there.
  void snap(Tetrahedral_clip_statistics& stats)
  {
    if(!(snap_fraction_ > 0)) return;
    const std::vector<char> near = near_points();
    around_.assign(points_.size(), std::vector<std::size_t>());
    for(std::size_t t = 0; t < in_.tetrahedra.size(); ++t)
      for(std::size_t v : in_.tetrahedra[t]) if(near[v]) around_[v].push_back(t);
    surface_ = surface_triangles(surface_patch_);
    on_surface_.assign(points_.size(), std::vector<std::size_t>());
    for(std::size_t k = 0; k < surface_.size(); ++k)
      for(std::size_t v : surface_[k]) if(near[v]) on_surface_[v].push_back(k);
    for(std::size_t v = 0; v < points_.size(); ++v) {
      if(!near[v]) continue;
      std::vector<Orientation> before;
      for(std::size_t t : around_[v]) before.push_back(orientation(in_.tetrahedra[t]));
      const std::array<double, 3> old = points_[v];
      if(try_move(v, projection(old), before) && surface_kept(v, old)) { ++stats.snapped_points; continue; }
      points_[v] = old;
      if(slide_ && smooth(v) && try_move(v, slide_target(v), before)) { ++stats.snapped_points; ++stats.slid_points; continue; }
      points_[v] = old;
    }
  }

  // The points an edge across the plane reaches within `snap_fraction` of its length.
  std::vector<char> near_points() const
  {
    std::vector<char> near(points_.size(), 0);
    for(const Tet& t : in_.tetrahedra)
      for(int i = 0; i < 4; ++i)
        for(int j = i + 1; j < 4; ++j) {
          const double di = distance(points_[t[i]]), dj = distance(points_[t[j]]);
          if(!((di < 0 && dj > 0) || (di > 0 && dj < 0))) continue;
          const double f = di / (di - dj);
          if(f < snap_fraction_) near[t[i]] = 1;
          if(f > 1 - snap_fraction_) near[t[j]] = 1;
        }
    return near;
  }

  Orientation orientation(const Tet& t) const
  {
    return K().orientation_3_object()(point(t[0]), point(t[1]), point(t[2]), point(t[3]));
  }

  // Moves point v to `to` if every tetrahedron around it keeps its orientation `before`.
  bool try_move(std::size_t v, const std::array<double, 3>& to, const std::vector<Orientation>& before)
  {
    if(to[0] != to[0]) return false;     // no target
    points_[v] = to;
    for(std::size_t k = 0; k < around_[v].size(); ++k)
      if(orientation(in_.tetrahedra[around_[v][k]]) != before[k]) return false;
    return true;
  }

  // Whether every surface triangle through v, moved from `old`, is still in its plane.
  bool surface_kept(std::size_t v, const std::array<double, 3>& old) const
  {
    const Point was(old[0], old[1], old[2]);
    for(std::size_t k : on_surface_[v]) {
      const std::array<std::size_t, 3>& f = surface_[k];
      if(K().orientation_3_object()(f[0] == v ? was : point(f[0]), f[1] == v ? was : point(f[1]),
                                    f[2] == v ? was : point(f[2]), point(v)) != COPLANAR)
        return false;
    }
    return true;
  }

  // A smooth part of one patch around v: not on a model edge (the surface bends by less
  // than 30 degrees between any two of its triangles), an interface or a patch's border.
  bool smooth(std::size_t v) const
  {
    if(on_surface_[v].empty()) return false;
    std::vector<std::array<double, 3> > normals;
    for(std::size_t k : on_surface_[v]) {
      if(surface_patch_[k] != surface_patch_[on_surface_[v].front()]) return false;
      const std::array<std::size_t, 3>& f = surface_[k];
      normals.push_back(unit_normal(points_[f[0]], points_[f[1]], points_[f[2]]));
    }
    for(const std::array<double, 3>& n : normals)
      for(const std::array<double, 3>& m : normals)
        if(std::abs(n[0] * m[0] + n[1] * m[1] + n[2] * m[2]) < std::cos(30 * CGAL_PI / 180)) return false;
    return true;
  }

  // The crossing with the plane of the surface edge from v that reaches it nearest to v,
  // within `snap_fraction`; NaN if none.
  std::array<double, 3> slide_target(std::size_t v) const
  {
    const std::array<double, 3>& old = points_[v];
    double best = snap_fraction_;
    std::size_t to = std::size_t(-1);
    for(std::size_t k : on_surface_[v])
      for(std::size_t w : surface_[k]) {
        const double dv = distance(old), dw = distance(points_[w]);
        if(w == v || !((dv < 0 && dw > 0) || (dv > 0 && dw < 0))) continue;
        if(dv / (dv - dw) < best) { best = dv / (dv - dw); to = w; }
      }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return to == std::size_t(-1) ? std::array<double, 3>{{nan, nan, nan}} : exact_crossing(v, to);
  }

  static std::array<double, 3> unit_normal(const std::array<double, 3>& a, const std::array<double, 3>& b,
                                           const std::array<double, 3>& c)
  {
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, w[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    std::array<double, 3> n = {{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(l > 0) for(double& x : n) x /= l;
    return n;
  }

  // The crossing of edge (a, b) with the plane: constructed exactly, rounded once.
  std::array<double, 3> exact_crossing(std::size_t a, std::size_t b) const
  {
    typedef Exact_predicates_exact_constructions_kernel EK;
    const Cartesian_converter<K, EK> to_exact;
    const typename EK::Point_3 p = to_exact(point(a)), q = to_exact(point(b));
    const typename EK::Plane_3 h = to_exact(plane_);
    const typename EK::FT dp = h.a() * p.x() + h.b() * p.y() + h.c() * p.z() + h.d();
    const typename EK::FT dq = h.a() * q.x() + h.b() * q.y() + h.c() * q.z() + h.d();
    const typename EK::Point_3 x = p + (dp / (dp - dq)) * (q - p);
    return {{CGAL::to_double(x.x()), CGAL::to_double(x.y()), CGAL::to_double(x.z())}};
  }

  // The classified triangles and the other faces of one tetrahedron (in `patch`: the
  // triangles' patches, then `no_patch`).
  std::vector<std::array<std::size_t, 3> > surface_triangles(std::vector<std::size_t>& patch) const
  {
    std::vector<std::array<std::size_t, 3> > faces, listed;
    faces.reserve(4 * in_.tetrahedra.size());
    for(const Tet& t : in_.tetrahedra)
      for(int skip = 0; skip < 4; ++skip) faces.push_back(sorted(face_of(t, skip)));
    std::sort(faces.begin(), faces.end());
    for(const std::array<std::size_t, 3>& f : in_.triangles) listed.push_back(sorted(f));
    std::sort(listed.begin(), listed.end());
    std::vector<std::array<std::size_t, 3> > surface = in_.triangles;
    patch = in_.triangle_patch;
    for(std::size_t i = 0; i < faces.size();) {
      std::size_t j = i + 1;
      while(j < faces.size() && faces[j] == faces[i]) ++j;
      if(j == i + 1 && !std::binary_search(listed.begin(), listed.end(), faces[i])) {
        surface.push_back(faces[i]);
        patch.push_back(no_patch);
      }
      i = j;
    }
    return surface;
  }

  static constexpr std::size_t no_patch = std::size_t(-1);

  static std::array<std::size_t, 3> face_of(const Tet& t, int skip)
  {
    std::array<std::size_t, 3> f;
    int k = 0;
    for(int i = 0; i < 4; ++i) if(i != skip) f[k++] = t[i];
    return f;
  }

  // -1 kept side, 0 on the plane (to 1e-12 of the mesh's size), 1 removed side
  void sides()
  {
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for(const std::array<double, 3>& p : points_)
      for(int k = 0; k < 3; ++k) { lo[k] = std::min(lo[k], p[k]); hi[k] = std::max(hi[k], p[k]); }
    double diagonal = 0;
    for(int k = 0; k < 3 && !points_.empty(); ++k) diagonal += (hi[k] - lo[k]) * (hi[k] - lo[k]);
    const double tolerance = 1e-12 * std::sqrt(diagonal);
    side_.resize(points_.size());
    for(std::size_t i = 0; i < points_.size(); ++i) {
      const Oriented_side s = plane_.oriented_side(point(i));
      side_[i] = s == ON_ORIENTED_BOUNDARY || std::abs(distance(points_[i])) <= tolerance ? 0
               : s == ON_NEGATIVE_SIDE ? -1 : 1;
    }
  }

  // The point where edge (a, b) crosses the plane: constructed exactly, rounded once,
  // shared by every tetrahedron and triangle of the edge.
  std::size_t crossing(std::size_t a, std::size_t b)
  {
    const std::pair<std::size_t, std::size_t> key = std::minmax(a, b);
    const auto found = crossings_.find(key);
    if(found != crossings_.end()) return found->second;
    points_.push_back(exact_crossing(key.first, key.second));
    crossings_.emplace(key, points_.size() - 1);
    return points_.size() - 1;
  }

  void add_tet(Tetrahedral_mesh_3& out, std::size_t t, std::size_t a, std::size_t b, std::size_t c, std::size_t d) const
  {
    out.tetrahedra.push_back({{a, b, c, d}});
    out.tetrahedron_region.push_back(t < in_.tetrahedron_region.size() ? in_.tetrahedron_region[t] : 0);
  }

  // A prism with triangles (v0, v1, v2), (v3, v4, v5) and edges vi-vi+3, in three
  // tetrahedra whose quadrilaterals' diagonals start at their smallest point index
  // (Dompierre et al.), so neighbours split their common faces alike.
  void add_prism(Tetrahedral_mesh_3& out, std::size_t t, std::array<std::size_t, 6> v) const
  {
    const std::size_t m = std::min_element(v.begin(), v.end()) - v.begin();
    if(m >= 3) v = {{v[3], v[4], v[5], v[0], v[1], v[2]}};
    const std::size_t r = m % 3;
    const std::array<std::size_t, 6> w = {{v[r], v[(r + 1) % 3], v[(r + 2) % 3], v[3 + r], v[3 + (r + 1) % 3], v[3 + (r + 2) % 3]}};
    if(std::min(w[1], w[5]) < std::min(w[2], w[4])) {
      add_tet(out, t, w[0], w[1], w[2], w[5]);
      add_tet(out, t, w[0], w[1], w[5], w[4]);
    } else {
      add_tet(out, t, w[0], w[1], w[2], w[4]);
      add_tet(out, t, w[0], w[4], w[2], w[5]);
    }
    add_tet(out, t, w[0], w[4], w[5], w[3]);
  }

  // A pyramid with base (q0, q1, q2, q3) and apex z, split along the base's diagonal
  // from its smallest point index.
  void add_pyramid(Tetrahedral_mesh_3& out, std::size_t t, const std::array<std::size_t, 4>& q, std::size_t z) const
  {
    if(std::min(q[0], q[2]) < std::min(q[1], q[3])) {
      add_tet(out, t, q[0], q[1], q[2], z);
      add_tet(out, t, q[0], q[2], q[3], z);
    } else {
      add_tet(out, t, q[0], q[1], q[3], z);
      add_tet(out, t, q[1], q[2], q[3], z);
    }
  }

  void clip_tetrahedron(std::size_t t, Tetrahedral_mesh_3& out, Tetrahedral_clip_statistics& stats)
  {
    const Tet& v = in_.tetrahedra[t];
    std::vector<std::size_t> n, z, p;
    for(std::size_t i : v) (side_[i] < 0 ? n : side_[i] == 0 ? z : p).push_back(i);
    if(n.empty()) { ++stats.removed_tetrahedra; return; }
    if(p.empty()) { add_tet(out, t, v[0], v[1], v[2], v[3]); return; }
    ++stats.cut_tetrahedra;
    if(n.size() == 1) {
      std::vector<std::size_t> rest = z;
      for(std::size_t q : p) rest.push_back(crossing(n[0], q));
      add_tet(out, t, n[0], rest[0], rest[1], rest[2]);
    } else if(n.size() == 2 && p.size() == 2) {
      add_prism(out, t, {{n[0], crossing(n[0], p[0]), crossing(n[0], p[1]), n[1], crossing(n[1], p[0]), crossing(n[1], p[1])}});
    } else if(n.size() == 2) {   // one point on the plane, one beyond
      add_pyramid(out, t, {{n[0], n[1], crossing(n[1], p[0]), crossing(n[0], p[0])}}, z[0]);
    } else {                     // three on the kept side
      add_prism(out, t, {{n[0], n[1], n[2], crossing(n[0], p[0]), crossing(n[1], p[0]), crossing(n[2], p[0])}});
    }
  }

  void add_triangle(Tetrahedral_mesh_3& out, std::size_t k, std::size_t a, std::size_t b, std::size_t c) const
  {
    out.triangles.push_back({{a, b, c}});
    out.triangle_patch.push_back(in_.triangle_patch[k]);
  }

  // The kept part of classified triangle k, split as the tetrahedra split their faces.
  void clip_triangle(std::size_t k, Tetrahedral_mesh_3& out)
  {
    const std::array<std::size_t, 3>& v = in_.triangles[k];
    int negative = 0, positive = 0;
    for(std::size_t i : v) { negative += side_[i] < 0; positive += side_[i] > 0; }
    if(negative == 0) {          // on the removed side, or in the plane (kept where a cap)
      if(positive == 0) in_plane_.emplace(sorted(v), in_.triangle_patch[k]);
      return;
    }
    if(positive == 0) { add_triangle(out, k, v[0], v[1], v[2]); return; }
    std::vector<std::size_t> loop;       // the kept polygon, in the triangle's order
    for(int i = 0; i < 3; ++i) {
      const std::size_t a = v[i], b = v[(i + 1) % 3];
      if(side_[a] <= 0) loop.push_back(a);
      if((side_[a] < 0 && side_[b] > 0) || (side_[a] > 0 && side_[b] < 0)) loop.push_back(crossing(a, b));
    }
    if(loop.size() == 3) { add_triangle(out, k, loop[0], loop[1], loop[2]); return; }
    const std::size_t m = std::min_element(loop.begin(), loop.end()) - loop.begin();   // as add_prism/add_pyramid split it
    add_triangle(out, k, loop[m], loop[(m + 1) % 4], loop[(m + 2) % 4]);
    add_triangle(out, k, loop[m], loop[(m + 2) % 4], loop[(m + 3) % 4]);
  }

  static std::array<std::size_t, 3> sorted(std::array<std::size_t, 3> f)
  {
    std::sort(f.begin(), f.end());
    return f;
  }

  // The faces in the plane of one kept tetrahedron only: the new patch (or, for a
  // classified triangle in the plane, its own patch).
  void add_caps(Tetrahedral_mesh_3& out, std::size_t cap_patch, Tetrahedral_clip_statistics& stats) const
  {
    std::map<std::array<std::size_t, 3>, int> count;
    for(const Tet& t : out.tetrahedra)
      for(int skip = 0; skip < 4; ++skip) {
        const std::array<std::size_t, 3> f = face_of(t, skip);
        if(side_of(f[0]) == 0 && side_of(f[1]) == 0 && side_of(f[2]) == 0) ++count[sorted(f)];
      }
    for(const auto& c : count) {
      if(c.second != 1) continue;
      const auto listed = in_plane_.find(c.first);
      out.triangles.push_back(c.first);
      out.triangle_patch.push_back(listed != in_plane_.end() ? listed->second : cap_patch);
      if(listed == in_plane_.end()) ++stats.cap_triangles;
    }
  }

  int side_of(std::size_t i) const { return i < side_.size() ? side_[i] : 0; }   // crossing points are on the plane

  // The points the tetrahedra use, renumbered in their order; weights are dropped (the
  // crossing points have none).
  void compact(Tetrahedral_mesh_3& out) const
  {
    std::vector<std::size_t> index(points_.size(), std::size_t(-1));
    for(const Tet& t : out.tetrahedra) for(std::size_t v : t) index[v] = 0;
    for(std::size_t i = 0; i < points_.size(); ++i)
      if(index[i] == 0) { index[i] = out.points.size(); out.points.push_back(points_[i]); }
    for(Tet& t : out.tetrahedra) for(std::size_t& v : t) v = index[v];
    std::vector<std::array<std::size_t, 3> > triangles;
    std::vector<std::size_t> patches;
    for(std::size_t k = 0; k < out.triangles.size(); ++k) {
      std::array<std::size_t, 3> f = out.triangles[k];
      if(index[f[0]] == std::size_t(-1) || index[f[1]] == std::size_t(-1) || index[f[2]] == std::size_t(-1)) continue;
      for(std::size_t& v : f) v = index[v];
      triangles.push_back(f);
      patches.push_back(out.triangle_patch[k]);
    }
    out.triangles = std::move(triangles);
    out.triangle_patch = std::move(patches);
  }

  const Tetrahedral_mesh_3& in_;
  const Plane& plane_;
  std::vector<std::array<double, 3> > points_;
  double snap_fraction_;
  bool slide_;
  std::vector<std::vector<std::size_t> > around_, on_surface_;   // near points' tetrahedra, surface triangles
  std::vector<std::array<std::size_t, 3> > surface_;
  std::vector<std::size_t> surface_patch_;
  std::vector<int> side_;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> crossings_;
  std::map<std::array<std::size_t, 3>, std::size_t> in_plane_;
};

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Returns the part of the tetrahedral mesh `tets` on the negative side of `plane`
(a x + b y + c z + d < 0), as tetrahedra: its dual (`polyhedral_dual_mesh_3()`) then
conforms to the plane, with whole cells and a flat boundary there.

Points whose side is decided by `Kernel`'s exact predicates (within 1e-12 of the mesh's
size: on the plane). Before that, a point that an edge across the plane reaches within
`snap_fraction` of the edge's length is moved onto the plane, so that the cut makes no
sliver there (`Tetrahedral_clip_statistics::snapped_points`), where no tetrahedron around
it then turns flat or inside out (exact tests) and
- no classified or boundary triangle through it leaves its plane (exact tests): a point
  inside the domain, on a planar part of its boundary or on a straight model edge along the
  move, moved along the plane's normal; the domain stays as it is;
- or else, if `slide_on_curved_surface`, a point of a smooth curved part of the surface
  (its triangles in one patch, bending by less than 30 degrees between any two: not on a
  patch's border, a model edge or an interface) slides along a surface edge to the edge's
  crossing with the plane
  (`Tetrahedral_clip_statistics::slid_points`): the surface's triangles around it turn
  about it, and the domain changes by a little (`octantCutSphere.mesh` at x = 0.3: 1e-4 of
  the clipped volume; `mergedPipes.mesh` at y = 0: 5e-5), in exchange for cells at the wall
  that `checkMesh` accepts where it meets the plane.

Each edge across the plane gets its exact crossing point (rounded
once); a cut tetrahedron becomes one tetrahedron, a pyramid (two tetrahedra) or a prism
(three), their quadrilaterals split along the diagonal from their smallest point index so
that neighbours split their common faces alike (Dompierre et al.). Classified triangles are
clipped the same way and keep their patch; the faces in the plane of one kept tetrahedron
form the patch `patch_name` (added, or the patch of that name). Regions are kept; weights
are dropped (the dual is then Algorithm I's, not the power diagram). The volume of the
result is the part of the input's on the kept side, but for the rounding of the crossing
points and for the slid points.
*/
template <class Kernel>
Tetrahedral_mesh_3 clip_tetrahedral_mesh(const Tetrahedral_mesh_3& tets, const typename Kernel::Plane_3& plane,
                                         const std::string& patch_name = "symmetry",
                                         Tetrahedral_clip_statistics* statistics = nullptr, double snap_fraction = 0.3,
                                         bool slide_on_curved_surface = true)
{
  Tetrahedral_clip_statistics stats;
  Tetrahedral_mesh_3 result =
      internal::Tetrahedral_mesh_clipper<Kernel>(tets, plane, snap_fraction, slide_on_curved_surface).run(patch_name, stats);
  if(statistics != nullptr) *statistics = stats;
  return result;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_TETRAHEDRAL_MESH_H
