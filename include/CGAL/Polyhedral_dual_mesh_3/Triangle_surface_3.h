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
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief An indexed triangle surface with one patch index per triangle: the solid
model the mesher takes.

After `IO::read_triangle_surface()` it is closed, free of self-intersections and
degenerate triangles, and its duplicate vertices are merged. A single solid is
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
};

namespace internal {

// The signed volume of the tetrahedron (origin, triangle t of s).
inline double origin_tetrahedron_volume(const Triangle_surface_3& s, std::size_t t)
{
  const auto &a = s.points[s.triangles[t][0]], &b = s.points[s.triangles[t][1]], &c = s.points[s.triangles[t][2]];
  return (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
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
  double v = 0;
  for(std::size_t i = 0; i < s.triangles.size(); ++i) {
    if(!internal.empty() && std::find(internal.begin(), internal.end(), s.patch_names[s.triangle_patch[i]]) != internal.end())
      continue;
    v += internal::origin_tetrahedron_volume(s, i);
  }
  return v;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_TRIANGLE_SURFACE_3_H
