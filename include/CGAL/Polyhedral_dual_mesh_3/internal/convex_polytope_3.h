// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONVEX_POLYTOPE_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONVEX_POLYTOPE_3_H

#include <CGAL/Bbox_3.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// What a cutting plane is: the bisector with a neighbouring site, the plane of
/// a model face, a cut plane through a concave model edge, or the initial box.
struct Plane_label
{
  enum Kind : std::int8_t { NEIGHBOR, MODEL, CUT, BOX };
  Kind kind = BOX;
  std::int64_t id = -1;
  bool operator==(const Plane_label& o) const { return kind == o.kind && id == o.id; }
  bool operator<(const Plane_label& o) const
  { return kind != o.kind ? kind < o.kind : id < o.id; }
};

/// A bounded convex polytope with exact (`EK`) vertices, each face labelled by the
/// plane it lies on. Faces are listed counterclockwise seen from outside; the
/// inside is the negative side of every face plane. Vertices remember the three
/// planes whose intersection created them, which identifies Voronoi vertices
/// combinatorially.
template <class EK>
class Convex_polytope_3
{
public:
  typedef typename EK::Point_3 Point_3;
  typedef typename EK::Plane_3 Plane_3;

  struct Vertex
  {
    Point_3 point;
    std::array<int, 3> planes;   // indices into `planes`
    bool marked = false;         // created by a marked (cut) plane
    bool by_planes = true;       // the only common point of its three planes
  };
  struct Face
  {
    int plane;                   // index into `planes`
    std::vector<int> vertices;
  };

  std::vector<Plane_3> planes;
  std::vector<Plane_label> labels;
  std::vector<Vertex> vertices;
  std::vector<Face> faces;

  bool is_empty() const { return faces.empty(); }

  static Convex_polytope_3 box(const Bbox_3& b)
  {
    Convex_polytope_3 p;
    const double lo[3] = {b.xmin(), b.ymin(), b.zmin()};
    const double hi[3] = {b.xmax(), b.ymax(), b.zmax()};
    for(int a = 0; a < 3; ++a) {
      double n[3] = {0, 0, 0};
      n[a] = -1; p.add_plane(Plane_3(n[0], n[1], n[2], lo[a]), box_label(2 * a));
      n[a] = 1;  p.add_plane(Plane_3(n[0], n[1], n[2], -hi[a]), box_label(2 * a + 1));
    }
    // vertex (i,j,k) with bit 1 = hi; planes: x-plane 0/1, y-plane 2/3, z-plane 4/5
    for(int i = 0; i < 8; ++i) {
      const int bx = i & 1, by = (i >> 1) & 1, bz = (i >> 2) & 1;
      Vertex v;
      v.point = Point_3(bx ? hi[0] : lo[0], by ? hi[1] : lo[1], bz ? hi[2] : lo[2]);
      v.planes = {{bx, 2 + by, 4 + bz}};
      p.vertices.push_back(v);
    }
    auto id = [](int x, int y, int z) { return x + 2 * y + 4 * z; };
    p.faces = {
      {0, {id(0,0,0), id(0,0,1), id(0,1,1), id(0,1,0)}},
      {1, {id(1,0,0), id(1,1,0), id(1,1,1), id(1,0,1)}},
      {2, {id(0,0,0), id(1,0,0), id(1,0,1), id(0,0,1)}},
      {3, {id(0,1,0), id(0,1,1), id(1,1,1), id(1,1,0)}},
      {4, {id(0,0,0), id(0,1,0), id(1,1,0), id(1,0,0)}},
      {5, {id(0,0,1), id(1,0,1), id(1,1,1), id(0,1,1)}}};
    return p;
  }

  /// The tetrahedron (p0,p1,p2,p3), positively oriented; face k is opposite
  /// vertex k and carries `labels[k]`.
  static Convex_polytope_3 tetrahedron(const std::array<Point_3, 4>& p, const std::array<Plane_label, 4>& l)
  {
    static const int F[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    Convex_polytope_3 t;
    for(int k = 0; k < 4; ++k) t.add_plane(Plane_3(p[F[k][0]], p[F[k][1]], p[F[k][2]]), l[k]);
    for(int v = 0; v < 4; ++v) {
      Vertex x;
      x.point = p[v];
      int n = 0;
      for(int k = 0; k < 4; ++k) if(k != v) x.planes[n++] = k;
      t.vertices.push_back(x);
    }
    for(int k = 0; k < 4; ++k) t.faces.push_back({k, {F[k][0], F[k][1], F[k][2]}});
    return t;
  }

  enum Clip_result { UNCHANGED, CUT, EMPTY };

  /// Keeps the part of the polytope on the negative side of `h` (boundary included).
  Clip_result clip(const Plane_3& h, const Plane_label& label, bool mark_new = false)
  {
    std::vector<signed char>& side = side_;
    side.assign(vertices.size(), 0);
    bool any_pos = false, any_neg = false;
    classify(h, side, any_pos, any_neg);
    if(!any_pos) return UNCHANGED;
    if(!any_neg) { faces.clear(); return EMPTY; }
    const int hp = add_plane(h, label);
    if(mark_new)   // vertices on a marked plane may end inside a neighbour's edge too
      for(std::size_t v = 0; v < side.size(); ++v) if(side[v] == 0) vertices[v].marked = true;
    const int first_new = int(vertices.size());
    cut_crossing_edges(side, hp, mark_new);
    std::size_t crossing = 0, kept = 0;
    for(Face& f : faces) {
      buffer_.clear();
      bool has_inside = false;
      const std::size_t n = f.vertices.size();
      for(std::size_t k = 0; k < n; ++k) {
        const int a = f.vertices[k], b = f.vertices[(k + 1) % n];
        if(side[a] <= 0) buffer_.push_back(a);
        if(side[a] < 0) has_inside = true;
        if((side[a] < 0 && side[b] > 0) || (side[a] > 0 && side[b] < 0)) buffer_.push_back(crossings_[crossing++].cut);
      }
      if(!has_inside) continue;
      Face& g = faces[kept++];
      g.plane = f.plane;
      g.vertices.assign(buffer_.begin(), buffer_.end());
    }
    faces.resize(kept);
    close_cap(hp, side, first_new);
    return CUT;
  }

  /// Number of faces carrying the label.
  const Face* face_with_label(const Plane_label& l) const
  {
    for(const Face& f : faces) if(labels[f.plane] == l) return &f;
    return nullptr;
  }

private:
  // An edge of a face crossing the clip plane, as the face lists it, and its cut point.
  struct Crossing { int a, b, plane, cut; };
  std::vector<signed char> side_;        // scratch space of `clip`
  std::vector<Crossing> crossings_;
  std::vector<int> buffer_;
  std::vector<std::pair<int, int> > cap_edges_;

  static Plane_label box_label(int i) { Plane_label l; l.kind = Plane_label::BOX; l.id = i; return l; }

  int add_plane(const Plane_3& h, const Plane_label& l)
  {
    planes.push_back(h);
    labels.push_back(l);
    return int(planes.size()) - 1;
  }

  void classify(const Plane_3& h, std::vector<signed char>& side, bool& any_pos, bool& any_neg) const
  {
    std::vector<char> seen(vertices.size(), 0);
    for(const Face& f : faces)
      for(int v : f.vertices) {
        if(seen[v]) continue;
        seen[v] = 1;
        const Oriented_side s = h.oriented_side(vertices[v].point);
        side[v] = (s == ON_POSITIVE_SIDE) ? 1 : (s == ON_NEGATIVE_SIDE ? -1 : 0);
        any_pos |= side[v] > 0;
        any_neg |= side[v] < 0;
      }
  }

  // One new vertex per edge crossing plane hp, in the order the faces meet
  // the edges; its planes are those of the face that meets it first, of the
  // face across the edge, and hp.
  void cut_crossing_edges(const std::vector<signed char>& side, int hp, bool mark_new)
  {
    crossings_.clear();
    for(const Face& f : faces) {
      const std::size_t n = f.vertices.size();
      for(std::size_t k = 0; k < n; ++k) {
        const int a = f.vertices[k], b = f.vertices[(k + 1) % n];
        if((side[a] < 0 && side[b] > 0) || (side[a] > 0 && side[b] < 0)) crossings_.push_back({a, b, f.plane, -1});
      }
    }
    for(std::size_t i = 0; i < crossings_.size(); ++i) {
      Crossing& c = crossings_[i];
      if(c.cut >= 0) continue;
      std::size_t j = i + 1;
      while(j < crossings_.size() && !(crossings_[j].a == c.b && crossings_[j].b == c.a)) ++j;
      if(j == crossings_.size()) CGAL_error_msg("Convex_polytope_3: open polytope");
      const int other = crossings_[j].plane;
      Vertex v;
      v.point = intersect_planes(planes[c.plane], planes[other], planes[hp], c.a, c.b, v.by_planes);
      v.planes = {{c.plane, other, hp}};
      v.marked = mark_new || labels[c.plane].kind == Plane_label::CUT || labels[other].kind == Plane_label::CUT;
      vertices.push_back(v);
      c.cut = crossings_[j].cut = int(vertices.size()) - 1;
    }
  }

  Point_3 intersect_planes(const Plane_3& p, const Plane_3& q, const Plane_3& r, int a, int b, bool& by_planes) const
  {
    auto res = CGAL::intersection(p, q, r);
    if(res) {
      if(const Point_3* pt = boost::get<Point_3>(&*res)) return *pt;
    }
    by_planes = false;
    // Not a single point (cannot happen for a proper crossing edge): use the segment.
    typedef typename EK::Segment_3 Segment_3;
    auto s = CGAL::intersection(Segment_3(vertices[a].point, vertices[b].point), r);
    if(s) if(const Point_3* pt = boost::get<Point_3>(&*s)) return *pt;
    CGAL_error_msg("Convex_polytope_3: degenerate cut");
  }

  // The new face on hp: the edges of the clipped faces that lie on hp (both
  // ends on it: on the plane before, or cut points), reversed, form one cycle
  // (the polytope is convex), started at its smallest vertex.
  void close_cap(int hp, const std::vector<signed char>& side, int first_new)
  {
    auto on_plane = [&](int v) { return v >= first_new || side[std::size_t(v)] == 0; };
    cap_edges_.clear();                     // (from, to) along the cap
    for(const Face& f : faces)
      for(std::size_t k = 0; k < f.vertices.size(); ++k) {
        const int a = f.vertices[k], b = f.vertices[(k + 1) % f.vertices.size()];
        if(on_plane(a) && on_plane(b)) cap_edges_.emplace_back(b, a);
      }
    if(cap_edges_.size() < 3) return;
    std::sort(cap_edges_.begin(), cap_edges_.end());
    for(std::size_t k = 1; k < cap_edges_.size(); ++k)
      if(cap_edges_[k].first == cap_edges_[k - 1].first) CGAL_error_msg("Convex_polytope_3: cap is not a cycle");
    Face cap{hp, {}};
    const int start = cap_edges_.front().first;
    int v = start;
    do {
      cap.vertices.push_back(v);
      auto it = std::lower_bound(cap_edges_.begin(), cap_edges_.end(), std::make_pair(v, std::numeric_limits<int>::min()));
      if(it == cap_edges_.end() || it->first != v || cap.vertices.size() > cap_edges_.size())
        CGAL_error_msg("Convex_polytope_3: cap is not a cycle");
      v = it->second;
    } while(v != start);
    if(cap.vertices.size() != cap_edges_.size())
      CGAL_error_msg("Convex_polytope_3: cap has several cycles");
    faces.push_back(std::move(cap));
  }
};

/// Clips a convex polygon (in some plane) by the half-space `h` (negative side kept).
/// `tags`, if given, travel with the points; new points get the tag -1.
/// Returns false when no part of positive area is left.
template <class EK>
bool clip_polygon(std::vector<typename EK::Point_3>& poly, const typename EK::Plane_3& h,
                  std::vector<int>* tags = nullptr)
{
  typedef typename EK::Point_3 Point_3;
  typedef typename EK::Segment_3 Segment_3;
  const std::size_t n = poly.size();
  std::vector<signed char> side(n);
  bool any_pos = false, any_neg = false;
  for(std::size_t i = 0; i < n; ++i) {
    const Oriented_side s = h.oriented_side(poly[i]);
    side[i] = (s == ON_POSITIVE_SIDE) ? 1 : (s == ON_NEGATIVE_SIDE ? -1 : 0);
    any_pos |= side[i] > 0;
    any_neg |= side[i] < 0;
  }
  if(!any_neg) { poly.clear(); if(tags) tags->clear(); return false; }
  if(!any_pos) return true;
  std::vector<Point_3> out;
  std::vector<int> out_tags;
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if(side[i] <= 0) { out.push_back(poly[i]); out_tags.push_back(tags ? (*tags)[i] : -1); }
    if((side[i] < 0 && side[j] > 0) || (side[i] > 0 && side[j] < 0)) {
      auto r = CGAL::intersection(Segment_3(poly[i], poly[j]), h);
      const Point_3* p = r ? boost::get<Point_3>(&*r) : nullptr;
      if(!p) CGAL_error_msg("clip_polygon: degenerate crossing");
      out.push_back(*p);
      out_tags.push_back(-1);
    }
  }
  poly.swap(out);
  if(tags) tags->swap(out_tags);
  return true;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONVEX_POLYTOPE_3_H
