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

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_TRIANGLE_SURFACE_3_H
