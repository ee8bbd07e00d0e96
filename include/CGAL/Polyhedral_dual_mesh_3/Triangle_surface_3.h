// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_TRIANGLE_SURFACE_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_TRIANGLE_SURFACE_3_H

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief An indexed triangle surface with one patch index per triangle: the solid
model the mesher takes.

After `IO::read_triangle_surface()` it is closed (but for its internal fins), free of
self-intersections and degenerate triangles, and its duplicate vertices are merged. A single solid is
2-manifold and outward oriented; several regions share triangles (an internal
surface, edges with more than two triangles), each region closed.
*/
struct Triangle_surface_3
{
  /// A named point inside a region (TetGen region attribute, `--region NAME=x,y,z`).
  struct Region_seed
  {
    std::string name;
    std::array<double, 3> point;
  };

  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::size_t> triangle_patch;   ///< index into `patch_names`, one per triangle
  std::vector<std::string> patch_names;
  std::vector<Region_seed> region_seeds;     ///< optional: names the regions containing the points
  /// A user's internal fins: open pieces (with free edges) inside the solid that share no
  /// point with the rest, indices into `points`. The tetrahedral pipeline (with
  /// `Concave_method::INSERT`) cuts the cells along them and heals them at their free
  /// edges; the other pipelines refuse them.
  std::vector<std::array<std::size_t, 3> > fin_triangles;
};

namespace internal {

/// How many of `triangles` use each edge (its two points, smaller first).
inline std::map<std::pair<std::size_t, std::size_t>, int> edge_uses(const std::vector<std::array<std::size_t, 3> >& triangles)
{
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for(const auto& t : triangles)
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t a = t[k], b = t[(k + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  return uses;
}

// The signed volume of the tetrahedron (o, triangle t of s). Summed over a closed
// surface with o near it (its first point), the products of coordinates stay of the
// model's size wherever the model lies: from the true origin, a unit model at 1e5
// would lose its volume to cancellation.
inline double tetrahedron_volume(const Triangle_surface_3& s, std::size_t t, const std::array<double, 3>& o)
{
  std::array<double, 3> a, b, c;
  for(int k = 0; k < 3; ++k) {
    a[k] = s.points[s.triangles[t][0]][k] - o[k];
    b[k] = s.points[s.triangles[t][1]][k] - o[k];
    c[k] = s.points[s.triangles[t][2]][k] - o[k];
  }
  return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
}

inline std::array<double, 3> reference_point(const Triangle_surface_3& s)
{
  return s.points.empty() ? std::array<double, 3>{{0, 0, 0}} : s.points.front();
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief The volume `s` encloses (divergence theorem over its triangles), leaving out the
triangles of the patches named in `internal` (internal surfaces bound no volume of the
whole).
*/
inline double enclosed_volume(const Triangle_surface_3& s, const std::vector<std::string>& internal = {})
{
  const std::array<double, 3> o = internal::reference_point(s);
  double v = 0;
  for(std::size_t i = 0; i < s.triangles.size(); ++i) {
    if(!internal.empty() && std::find(internal.begin(), internal.end(), s.patch_names[s.triangle_patch[i]]) != internal.end())
      continue;
    v += internal::tetrahedron_volume(s, i, o);
  }
  return v;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_TRIANGLE_SURFACE_3_H
