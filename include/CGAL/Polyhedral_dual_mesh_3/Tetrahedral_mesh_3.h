// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_3_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief A tetrahedral mesh classified by its references: the primal mesh of the
paper's Algorithm I, as Medit `.mesh`, gmsh `.msh` and TetGen `.ele` files give it.

- `tetrahedra[t]` are indices into `points`, in either orientation;
  `tetrahedron_region[t]` indexes `region_names`;
- `triangles` are the classified boundary and interface triangles of the file, each
  a face of one or two tetrahedra; `triangle_patch[i]` indexes `patch_names`. Faces
  of the mesh's boundary and faces between two regions that the file does not list
  are classified too: in the patch `defaultFaces` (boundary) or `REGION1_REGION2`
  (interface).
- `fin_triangles`: faces of two tetrahedra of one region, the inserted strips of the
  paper's Algorithm II (or a user's own internal fins): the dual's cells are cut along
  them where they separate a vertex's tetrahedra, and stay whole (healed) at the
  vertices of their free edges. They are no patch and no faceZone.
- `point_weights`, empty or one per point: the weights (squared radii) of a regular
  (weighted Delaunay) triangulation, as Mesh_3 gives them. With them the dual is the
  power diagram wherever it fits in the mesh (see `polyhedral_dual_mesh_3()`); without
  them, Algorithm I's centroid dual.

`IO::read_tetrahedral_mesh()` fills it; `polyhedral_dual_mesh_3()` takes its dual.
*/
struct Tetrahedral_mesh_3
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 4> > tetrahedra;
  std::vector<std::size_t> tetrahedron_region;
  std::vector<std::string> region_names;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::vector<std::size_t> triangle_patch;
  std::vector<std::string> patch_names;
  std::vector<std::array<std::size_t, 3> > fin_triangles;
  std::vector<double> point_weights;
};

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_3_H
