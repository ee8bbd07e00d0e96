// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_FEATURES_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_FEATURES_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Feature edges of a triangle surface (curved or not, one or several regions):
/// edges where patches or regions meet, where more than two triangles meet, or
/// where the surface bends by more than the feature angle; their chains between
/// corners; the smooth patches between them; and, per region, the concave
/// feature segments with the plane that bisects their wedge.
class Surface_features_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef std::array<double, 3> Vec;

  struct Concave_segment
  {
    int a, b;          // surface vertices
    int region;
    Vec direction;     // bisecting direction into the region (not unit)
    int chain;
  };

  std::vector<std::vector<int> > chains;          // vertex lists (closed chains repeat their first vertex)
  std::vector<int> corners;                       // surface vertices
  std::vector<int> triangle_patch;                // smooth patch of each triangle
  int number_of_patches = 0;
  std::vector<Concave_segment> concave;

  Surface_features_3(const Triangle_surface_3& s, const Background_mesh_3& bg, double feature_angle)
    : s_(s), bg_(bg), cos_feature_(std::cos(feature_angle * 3.14159265358979323846 / 180)) {}

  /// The triangles at each edge (vertex pair, smaller first); after `build()`.
  const std::map<std::pair<int, int>, std::vector<int> >& edge_triangles() const { return edge_triangles_; }
  bool is_feature_edge(int a, int b) const { return feature_.count({std::min(a, b), std::max(a, b)}) != 0; }

  /// The unit normal of input triangle t (as oriented in the input).
  Vec unit_normal(int t) const
  {
    const auto& T = s_.triangles[std::size_t(t)];
    const Vec &a = s_.points[T[0]], &b = s_.points[T[1]], &c = s_.points[T[2]];
    const Vec u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, w{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    Vec n{{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& x : n) x /= l;
    return n;
  }

  void build()
  {
    build_edge_map();
    find_feature_edges();
    build_patches();
    build_chains();
    find_concave_segments();
  }

private:
  const Triangle_surface_3& s_;
  const Background_mesh_3& bg_;
  double cos_feature_;
  std::map<std::pair<int, int>, std::vector<int> > edge_triangles_;
  std::map<std::pair<int, int>, int> feature_;   // feature edge -> chain (-1 before chains)

  IK::Point_3 P(int v) const { return IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }


  int apex(int t, int a, int b) const
  {
    for(std::size_t v : s_.triangles[std::size_t(t)]) if(int(v) != a && int(v) != b) return int(v);
    return -1;
  }

  void build_edge_map()
  {
    for(std::size_t t = 0; t < s_.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        int a = int(s_.triangles[t][k]), b = int(s_.triangles[t][(k + 1) % 3]);
        if(a > b) std::swap(a, b);
        edge_triangles_[{a, b}].push_back(int(t));
      }
  }

  bool is_feature(const std::pair<int, int>& e, const std::vector<int>& tris) const
  {
    if(tris.size() != 2) return true;
    const int t0 = tris[0], t1 = tris[1];
    if(s_.triangle_patch[std::size_t(t0)] != s_.triangle_patch[std::size_t(t1)]) return true;
    const auto &r0 = bg_.triangle_regions[std::size_t(t0)], &r1 = bg_.triangle_regions[std::size_t(t1)];
    if(std::min(r0[0], r0[1]) != std::min(r1[0], r1[1]) || std::max(r0[0], r0[1]) != std::max(r1[0], r1[1])) return true;
    (void)e;
    // normals towards the lower region index (outward on the boundary): internal
    // triangles may come in either orientation
    auto towards_lower = [&](int t) {
      const auto& r = bg_.triangle_regions[std::size_t(t)];
      return r[1] < r[0] ? 1.0 : -1.0;
    };
    const Vec n0 = unit_normal(t0), n1 = unit_normal(t1);
    const double c = towards_lower(t0) * towards_lower(t1) * (n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2]);
    return c < cos_feature_;
  }

  void find_feature_edges()
  {
    for(const auto& et : edge_triangles_)
      if(is_feature(et.first, et.second)) feature_[et.first] = -1;
  }

  void build_patches()
  {
    triangle_patch.assign(s_.triangles.size(), -1);
    for(std::size_t seed = 0; seed < s_.triangles.size(); ++seed) {
      if(triangle_patch[seed] >= 0) continue;
      std::vector<int> stack(1, int(seed));
      triangle_patch[seed] = number_of_patches;
      while(!stack.empty()) {
        const int t = stack.back(); stack.pop_back();
        for(int k = 0; k < 3; ++k) {
          int a = int(s_.triangles[std::size_t(t)][k]), b = int(s_.triangles[std::size_t(t)][(k + 1) % 3]);
          if(a > b) std::swap(a, b);
          if(feature_.count({a, b})) continue;
          for(int n : edge_triangles_.at({a, b}))
            if(triangle_patch[std::size_t(n)] < 0) { triangle_patch[std::size_t(n)] = number_of_patches; stack.push_back(n); }
        }
      }
      ++number_of_patches;
    }
  }

  // Corners: vertices where other than two feature edges meet, or where a chain turns by more than the feature angle.
  void build_chains()
  {
    std::map<int, std::vector<int> > adj;
    for(const auto& f : feature_) { adj[f.first.first].push_back(f.first.second); adj[f.first.second].push_back(f.first.first); }
    std::vector<char> is_corner(s_.points.size(), 0);
    for(const auto& a : adj) {
      if(a.second.size() != 2) { is_corner[std::size_t(a.first)] = 1; continue; }
      const Vec &p = s_.points[std::size_t(a.first)], &q0 = s_.points[std::size_t(a.second[0])], &q1 = s_.points[std::size_t(a.second[1])];
      const Vec u{{p[0] - q0[0], p[1] - q0[1], p[2] - q0[2]}}, w{{q1[0] - p[0], q1[1] - p[1], q1[2] - p[2]}};
      const double c = (u[0] * w[0] + u[1] * w[1] + u[2] * w[2]) /
                       std::sqrt((u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]));
      if(c < cos_feature_) is_corner[std::size_t(a.first)] = 1;
    }
    for(std::size_t v = 0; v < is_corner.size(); ++v) if(is_corner[v]) corners.push_back(int(v));
    auto walk = [&](int start, int next) {
      std::vector<int> chain{start};
      int prev = start, cur = next;
      const int id = int(chains.size());
      for(;;) {
        feature_[{std::min(prev, cur), std::max(prev, cur)}] = id;
        chain.push_back(cur);
        if(is_corner[std::size_t(cur)] || cur == start) break;
        const auto& n = adj[cur];
        const int nxt = n[0] == prev ? n[1] : n[0];
        prev = cur; cur = nxt;
      }
      chains.push_back(chain);
    };
    for(int c : corners)
      for(int n : adj[c]) if(feature_[{std::min(c, n), std::max(c, n)}] < 0) walk(c, n);
    for(const auto& a : adj)   // closed chains without corners
      for(int n : a.second) if(feature_[{std::min(a.first, n), std::max(a.first, n)}] < 0) walk(a.first, n);
  }

  // Side of triangle t (0: its negative side, 1: positive) where region r lies, -1 if none.
  int side_of_region(int t, int r) const
  {
    const auto& tr = bg_.triangle_regions[std::size_t(t)];
    return tr[0] == r ? 0 : tr[1] == r ? 1 : -1;
  }

  void find_concave_segments()
  {
    for(const auto& f : feature_) {
      const int a = f.first.first, b = f.first.second;
      const auto& tris = edge_triangles_.at(f.first);
      for(int r = 0; r < bg_.number_of_regions; ++r) {
        std::vector<int> bounding;
        for(int t : tris) if(side_of_region(t, r) >= 0) bounding.push_back(t);
        if(bounding.size() != 2) continue;
        const int t0 = bounding[0], t1 = bounding[1];
        const auto& T0 = s_.triangles[std::size_t(t0)];
        const Orientation o = CGAL::orientation(P(int(T0[0])), P(int(T0[1])), P(int(T0[2])), P(apex(t1, a, b)));
        const bool r_positive = side_of_region(t0, r) == 1;
        const bool reflex = (o == NEGATIVE && r_positive) || (o == POSITIVE && !r_positive);
        if(!reflex) continue;
        Vec d{{0, 0, 0}};
        for(int t : {t0, t1}) {   // normals pointing out of r, summed; the bisector points the other way
          const Vec n = unit_normal(t);
          const double sgn = side_of_region(t, r) == 1 ? 1.0 : -1.0;   // r on the positive side: n points into r
          for(int k = 0; k < 3; ++k) d[k] += sgn * n[k];
        }
        concave.push_back({a, b, r, d, f.second});
      }
    }
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_FEATURES_3_H
