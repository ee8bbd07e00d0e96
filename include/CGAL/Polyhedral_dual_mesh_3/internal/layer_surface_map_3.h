// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_SURFACE_MAP_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_SURFACE_MAP_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The unit outward normal of triangle `t` of `s`.
inline Vec3 triangle_unit_normal(const Triangle_surface_3& s, std::size_t t)
{
  const Vec3& a = s.points[s.triangles[t][0]];
  const Vec3 n = cross(s.points[s.triangles[t][1]] - a, s.points[s.triangles[t][2]] - a);
  const double l = norm(n);
  return l > 0 ? (1.0 / l) * n : n;
}

/// The barycentric coordinates of the point of triangle (a, b, c) nearest to `q` (inside
/// or on its border), summing to 1.
inline std::array<double, 3> barycentric_coordinates(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& q)
{
  const Vec3 n = cross(b - a, c - a);
  const double nn = dot(n, n);
  if(!(nn > 0)) return {{1.0 / 3, 1.0 / 3, 1.0 / 3}};
  std::array<double, 3> w = {{dot(cross(c - b, q - b), n) / nn, dot(cross(a - c, q - c), n) / nn, 0}};
  w[2] = 1 - w[0] - w[1];
  for(double& x : w) x = std::max(0.0, x);
  const double sum = w[0] + w[1] + w[2];
  for(double& x : w) x /= sum;
  return w;
}

/// The map from the layers' inner surface to the walls (the paper's Procedure I, steps 8
/// and 9): a point goes to its nearest point on the inner surface, and from there, by its
/// barycentric coordinates in that triangle, to the same triangle of the walls.
class Layer_surface_map_3
{
  typedef std::vector<Epick::Triangle_3>::const_iterator Triangle_iterator;
  typedef AABB_tree<AABB_traits<Epick, AABB_triangle_primitive<Epick, Triangle_iterator> > > Tree;

public:
  Layer_surface_map_3(const Triangle_surface_3& inner, const Triangle_surface_3& walls)
    : inner_(inner), walls_(walls), triangles_(walls.patch_names.size()), indices_(walls.patch_names.size())
  {
    if(inner.triangles != walls.triangles || inner.points.size() != walls.points.size()
       || inner.triangle_patch != walls.triangle_patch)
      throw std::invalid_argument("prism layers: the inner surface is not the walls' (its triangles differ)");
    for(std::size_t t = 0; t < inner.triangles.size(); ++t) {
      const std::array<std::size_t, 3>& v = inner.triangles[t];
      triangles_[inner.triangle_patch[t]].push_back(Epick::Triangle_3(point(inner, v[0]), point(inner, v[1]), point(inner, v[2])));
      indices_[inner.triangle_patch[t]].push_back(t);
    }
    for(std::size_t p = 0; p < triangles_.size(); ++p) {
      trees_.emplace_back(new Tree(triangles_[p].begin(), triangles_[p].end()));
      if(!triangles_[p].empty()) trees_.back()->accelerate_distance_queries();
    }
  }

  /// The nearest point to `v` on the inner surface's triangles of the patches `patches`, and
  /// where it lands on the walls. False if those patches have no triangle.
  bool map(const Vec3& v, const std::vector<std::size_t>& patches, Vec3& on_inner, Vec3& on_walls) const
  {
    const Epick::Point_3 query(v[0], v[1], v[2]);
    double best = -1;
    std::size_t triangle = 0;
    for(std::size_t p : patches) {
      if(p >= trees_.size() || triangles_[p].empty()) continue;
      const auto hit = trees_[p]->closest_point_and_primitive(query);
      const double d = CGAL::to_double(CGAL::squared_distance(hit.first, query));
      if(best >= 0 && d >= best) continue;
      best = d;
      triangle = indices_[p][std::size_t(hit.second - triangles_[p].begin())];
      on_inner = {{hit.first.x(), hit.first.y(), hit.first.z()}};
    }
    if(best < 0) return false;
    const std::array<std::size_t, 3>& t = inner_.triangles[triangle];
    const std::array<double, 3> w =
      barycentric_coordinates(inner_.points[t[0]], inner_.points[t[1]], inner_.points[t[2]], on_inner);
    on_walls = w[0] * walls_.points[t[0]] + w[1] * walls_.points[t[1]] + w[2] * walls_.points[t[2]];
    return true;
  }

private:
  static Epick::Point_3 point(const Triangle_surface_3& s, std::size_t v)
  {
    return Epick::Point_3(s.points[v][0], s.points[v][1], s.points[v][2]);
  }

  const Triangle_surface_3& inner_;
  const Triangle_surface_3& walls_;
  std::vector<std::vector<Epick::Triangle_3> > triangles_;   // per patch
  std::vector<std::vector<std::size_t> > indices_;           // per patch: the triangles' indices in the surfaces
  std::vector<std::unique_ptr<Tree> > trees_;
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_SURFACE_MAP_3_H
