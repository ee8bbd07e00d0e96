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
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_set>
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
    std::vector<signed char> side(vertices.size(), 0);
    bool any_pos = false, any_neg = false;
    classify(h, side, any_pos, any_neg);
    if(!any_pos) return UNCHANGED;
    if(!any_neg) { faces.clear(); return EMPTY; }
    const int hp = add_plane(h, label);
    if(mark_new)   // vertices on a marked plane may end inside a neighbour's edge too
      for(std::size_t v = 0; v < side.size(); ++v) if(side[v] == 0) vertices[v].marked = true;
    Edge_faces edge_face = edge_face_map();
    std::map<std::pair<int, int>, int> cut_vertex;
    std::vector<Face> kept;
    kept.reserve(faces.size() + 1);
    for(const Face& f : faces) {
      Face g{f.plane, {}};
      bool has_inside = false;
      const std::size_t n = f.vertices.size();
      for(std::size_t k = 0; k < n; ++k) {
        const int a = f.vertices[k], b = f.vertices[(k + 1) % n];
        if(side[a] <= 0) g.vertices.push_back(a);
        if(side[a] < 0) has_inside = true;
        if((side[a] < 0 && side[b] > 0) || (side[a] > 0 && side[b] < 0))
          g.vertices.push_back(cut_point(a, b, f.plane, edge_face, hp, cut_vertex, mark_new));
      }
      if(has_inside) kept.push_back(std::move(g));
    }
    faces.swap(kept);
    close_cap(hp);
    return CUT;
  }

  /// Number of faces carrying the label.
  const Face* face_with_label(const Plane_label& l) const
  {
    for(const Face& f : faces) if(labels[f.plane] == l) return &f;
    return nullptr;
  }

private:
  typedef std::map<std::pair<int, int>, int> Edge_faces;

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

  Edge_faces edge_face_map() const
  {
    Edge_faces m;
    for(std::size_t fi = 0; fi < faces.size(); ++fi) {
      const std::vector<int>& vs = faces[fi].vertices;
      for(std::size_t k = 0; k < vs.size(); ++k)
        m[std::make_pair(vs[k], vs[(k + 1) % vs.size()])] = faces[fi].plane;
    }
    return m;
  }

  int cut_point(int a, int b, int plane_f, const Edge_faces& edge_face, int hp,
                std::map<std::pair<int, int>, int>& cut_vertex, bool mark_new)
  {
    const std::pair<int, int> key(std::min(a, b), std::max(a, b));
    auto it = cut_vertex.find(key);
    if(it != cut_vertex.end()) return it->second;
    auto g = edge_face.find(std::make_pair(b, a));
    if(g == edge_face.end()) throw std::logic_error("Convex_polytope_3: open polytope");
    Vertex v;
    v.point = intersect_planes(planes[plane_f], planes[g->second], planes[hp], a, b, v.by_planes);
    v.planes = {{plane_f, g->second, hp}};
    v.marked = mark_new || labels[plane_f].kind == Plane_label::CUT || labels[g->second].kind == Plane_label::CUT;
    vertices.push_back(v);
    const int id = int(vertices.size()) - 1;
    cut_vertex.emplace(key, id);
    return id;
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
    throw std::logic_error("Convex_polytope_3: degenerate cut");
  }

  void close_cap(int hp)
  {
    std::set<std::pair<int, int> > edges;
    for(const Face& f : faces)
      for(std::size_t k = 0; k < f.vertices.size(); ++k)
        edges.emplace(f.vertices[k], f.vertices[(k + 1) % f.vertices.size()]);
    std::map<int, int> next;
    for(const auto& e : edges)
      if(!edges.count(std::make_pair(e.second, e.first))) next[e.second] = e.first;
    if(next.size() < 3) return;
    Face cap{hp, {}};
    int start = next.begin()->first, v = start;
    do {
      cap.vertices.push_back(v);
      auto it = next.find(v);
      if(it == next.end() || cap.vertices.size() > next.size())
        throw std::logic_error("Convex_polytope_3: cap is not a cycle");
      v = it->second;
    } while(v != start);
    if(cap.vertices.size() != next.size())
      throw std::logic_error("Convex_polytope_3: cap has several cycles");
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
      if(!p) throw std::logic_error("clip_polygon: degenerate crossing");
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
