// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_FAN_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_FAN_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/layer_offset_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/layer_surface_map_3.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The triangles around each vertex of a surface, with the triangle's angle there.
typedef std::vector<std::vector<std::pair<std::size_t, double> > > Vertex_triangle_angles;

/// The model faces of planar walls: triangles of one patch joined across edges where they
/// bend less than the feature angle (cosine `cos_feature`); per face its mean unit normal,
/// a point of it, whether it gets layers, and whether it is a plane (every triangle within
/// 0.1 degree of the mean).
struct Wall_faces
{
  std::vector<std::size_t> of_triangle;
  std::vector<Vec3> normal, point;
  std::vector<char> layered, planar;
};

/// Per edge of `s` met twice: its points, its first triangle and its second.
struct Shared_edge
{
  std::size_t a, b, first, second;
};

inline std::vector<Shared_edge> shared_edges(const Triangle_surface_3& s)
{
  std::vector<Shared_edge> edges;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> first;    // an edge's first triangle
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = s.triangles[t][k], b = s.triangles[t][(k + 1) % 3];
      const auto it = first.emplace(std::make_pair(std::min(a, b), std::max(a, b)), t);
      if(!it.second) edges.push_back({a, b, it.first->second, t});
    }
  return edges;
}

inline Wall_faces wall_faces(const Triangle_surface_3& s, const std::vector<char>& layered, double cos_feature)
{
  const std::size_t nt = s.triangles.size();
  std::vector<std::size_t> parent(nt);
  for(std::size_t t = 0; t < nt; ++t) parent[t] = t;
  auto root = [&](std::size_t t) { while(parent[t] != t) t = parent[t] = parent[parent[t]]; return t; };
  for(const Shared_edge& e : shared_edges(s))
    if(s.triangle_patch[e.first] == s.triangle_patch[e.second]
       && dot(triangle_unit_normal(s, e.first), triangle_unit_normal(s, e.second)) >= cos_feature)
      parent[root(e.second)] = root(e.first);
  Wall_faces w;
  w.of_triangle.assign(nt, 0);
  std::vector<std::size_t> index(nt, std::size_t(-1));
  for(std::size_t t = 0; t < nt; ++t) {
    std::size_t& f = index[root(t)];
    if(f == std::size_t(-1)) {
      f = w.normal.size();
      w.normal.push_back({{0, 0, 0}});
      w.point.push_back(s.points[s.triangles[t][0]]);
      w.layered.push_back(layered[s.triangle_patch[t]]);
    }
    w.of_triangle[t] = f;
    const Vec3 &p = s.points[s.triangles[t][0]], &q = s.points[s.triangles[t][1]], &r = s.points[s.triangles[t][2]];
    w.normal[f] = w.normal[f] + cross(q - p, r - p);
  }
  for(Vec3& n : w.normal) n = (1.0 / norm(n)) * n;
  w.planar.assign(w.normal.size(), 1);
  const double cos_flat = std::cos(0.1 * 3.14159265358979323846 / 180.0);
  for(std::size_t t = 0; t < nt; ++t)
    if(dot(triangle_unit_normal(s, t), w.normal[w.of_triangle[t]]) < cos_flat) w.planar[w.of_triangle[t]] = 0;
  return w;
}

/// Where two model faces of the walls touch: per ordered pair (F, K) of faces that share
/// an edge or a point, the segments and points they share, in a tree for distance queries.
/// `near(v)` gives the faces touching the faces around point `v` (not those), with the
/// distance from `v` to where they touch.
class Wall_face_contacts
{
  typedef std::vector<Epick::Segment_3>::const_iterator Iterator;
  typedef AABB_tree<AABB_traits<Epick, AABB_segment_primitive<Epick, Iterator> > > Tree;
  struct Contact
  {
    std::size_t other = 0;
    std::vector<Epick::Segment_3> segments;
    std::vector<Epick::Point_3> points;
    std::unique_ptr<Tree> tree;
  };

public:
  Wall_face_contacts(const Triangle_surface_3& s, const Vertex_triangle_angles& around, const Wall_faces& w)
    : s_(s), around_(around), w_(w), of_face_(w.normal.size())
  {
    for(const Shared_edge& e : shared_edges(s)) {
      const std::size_t f = w.of_triangle[e.second], g = w.of_triangle[e.first];
      if(f == g) continue;
      const Epick::Segment_3 segment(point(e.a), point(e.b));
      contact(f, g).segments.push_back(segment);
      contact(g, f).segments.push_back(segment);
    }
    for(std::size_t v = 0; v < s.points.size(); ++v) {      // faces touching at a point only
      const std::vector<std::size_t> faces = faces_at(v);
      for(std::size_t f : faces)
        for(std::size_t g : faces)
          if(f != g && contact(f, g).segments.empty()) contact(f, g).points.push_back(point(v));
    }
    for(auto& list : of_face_)
      for(Contact& c : list)
        if(!c.segments.empty()) {
          c.tree.reset(new Tree(c.segments.begin(), c.segments.end()));
          c.tree->accelerate_distance_queries();
        }
  }

  std::vector<std::pair<double, std::size_t> > near(std::size_t v) const
  {
    const std::vector<std::size_t> own = faces_at(v);
    const Epick::Point_3 p = point(v);
    std::map<std::size_t, double> found;
    for(std::size_t f : own)
      for(const Contact& c : of_face_[f]) {
        if(std::find(own.begin(), own.end(), c.other) != own.end()) continue;
        double d2 = c.tree ? c.tree->squared_distance(p) : std::numeric_limits<double>::max();
        for(const Epick::Point_3& q : c.points) d2 = std::min(d2, CGAL::squared_distance(p, q));
        auto it = found.emplace(c.other, d2).first;
        it->second = std::min(it->second, d2);
      }
    std::vector<std::pair<double, std::size_t> > r;
    for(const auto& x : found) r.emplace_back(std::sqrt(x.second), x.first);
    std::sort(r.begin(), r.end());
    return r;
  }

private:
  const Triangle_surface_3& s_;
  const Vertex_triangle_angles& around_;
  const Wall_faces& w_;
  std::vector<std::vector<Contact> > of_face_;

  Epick::Point_3 point(std::size_t v) const { return Epick::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }

  std::vector<std::size_t> faces_at(std::size_t v) const
  {
    std::vector<std::size_t> faces;
    for(const auto& ta : around_[v]) faces.push_back(w_.of_triangle[ta.first]);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    return faces;
  }

  Contact& contact(std::size_t f, std::size_t g)
  {
    for(Contact& c : of_face_[f]) if(c.other == g) return c;
    of_face_[f].emplace_back();
    of_face_[f].back().other = g;
    return of_face_[f].back();
  }
};

/// Planar walls: where a point lies within a band of a model face it is not on (across a
/// convex sharp edge, or the third face at a convex corner), its move also takes it part
/// of the way to that face's moved plane: all the way where the faces touch, none at the
/// band's edge, which is three times that extra move wide. Its own planes still move by
/// exactly their target. Without it an edge's or a corner's points move along the mitre
/// and their neighbours only along their normals, so layers thicker than the walls'
/// triangles turn those over; with it the move fans out from the edge, and the layers'
/// columns lean only near it. Faces of opposite normals (the two sides of a narrow part)
/// pull against each other. Across a concave edge nothing changes: the mitre only
/// stretches the triangles there.
inline void fan_out_mitres(const Triangle_surface_3& s, const Vertex_triangle_angles& around, const Wall_faces& w,
                           const std::vector<std::vector<Layer_normal_cluster> >& groups, double thickness,
                           std::vector<Vec3>& displacement)
{
  const Wall_face_contacts contacts(s, around, w);
  std::vector<Vec3> fanned = displacement;
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    if(groups[v].empty() || groups[v].size() >= 3) continue;
    std::vector<Layer_normal_cluster> planes = groups[v];
    std::vector<std::array<double, 2> > pulls;   // per added plane: the largest pull along it, and against it
    const Vec3& d0 = displacement[v];
    for(const auto& near : contacts.near(v)) {
      const std::size_t f = near.second;
      const Vec3& n = w.normal[f];
      if(!w.planar[f] || !(dot(n, w.point[f] - s.points[v]) > 0)) continue;   // v not on the solid's side of its plane
      const double extra = (w.layered[f] ? thickness : 0.0) - dot(n, d0), band = 3 * std::abs(extra);
      if(!(near.first < band)) continue;
      const double pull = (1 - near.first / band) * extra;
      std::size_t k = 0;
      while(k < planes.size() && std::abs(dot(planes[k].unit, n)) < 0.985) ++k;
      if(k < groups[v].size()) continue;                 // along one of its own planes
      if(k == planes.size()) {
        if(planes.size() == 3) continue;
        planes.emplace_back();
        planes.back().unit = n;
        pulls.push_back({{0, 0}});
      }
      std::array<double, 2>& p = pulls[k - groups[v].size()];
      if(dot(planes[k].unit, n) > 0) p[0] = std::max(p[0], pull);   // two faces the same way: the stronger
      else p[1] = std::max(p[1], pull);                            // opposite faces (a narrow part): both
      planes[k].target = dot(planes[k].unit, d0) + p[0] - p[1];
    }
    if(planes.size() > groups[v].size()) fanned[v] = plane_offset(planes, 3 * thickness);
  }
  displacement.swap(fanned);
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_FAN_3_H
