// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_MESH_OF_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_MESH_OF_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <CGAL/Surface_mesh.h>

#include <array>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Adds the points and triangles of `s` to the empty `CGAL::Surface_mesh` `sm`, vertex i
/// and face t numbered as point i and triangle t of `s`. Returns false at the first
/// triangle `sm` refuses (a non-manifold edge or vertex, an edge run twice the same way);
/// `sm` then holds the triangles before it.
template <class Point>
bool add_triangle_surface(const Triangle_surface_3& s, Surface_mesh<Point>& sm)
{
  typedef typename Surface_mesh<Point>::Vertex_index Vertex_index;
  typedef typename Surface_mesh<Point>::size_type Size;
  for(const std::array<double, 3>& p : s.points) sm.add_vertex(Point(p[0], p[1], p[2]));
  for(const std::array<std::size_t, 3>& t : s.triangles)
    if(sm.add_face(Vertex_index(Size(t[0])), Vertex_index(Size(t[1])), Vertex_index(Size(t[2])))
       == Surface_mesh<Point>::null_face())
      return false;
  return true;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_MESH_OF_3_H
