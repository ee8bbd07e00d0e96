// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_REMESH_WALLS_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_REMESH_WALLS_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_mesh_of_3.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <cstddef>
#include <stdexcept>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// `walls` remeshed with triangles of edge about `target` (the paper's Procedure I, step 1:
/// a fine surface mesh to grow the layers from): `Polygon_mesh_processing::isotropic_remeshing()`,
/// the sharp edges (bending more than `feature_angle` degrees) and the patches' borders kept
/// as polylines of the surface, each new triangle in the patch of the one it comes from.
inline Triangle_surface_3 remesh_walls(const Triangle_surface_3& walls, double target, double feature_angle)
{
  namespace PMP = Polygon_mesh_processing;
  typedef IO::internal::Epick_surface_mesh Mesh;
  Mesh sm;
  if(!add_triangle_surface(walls, sm))
    throw std::invalid_argument("prism layers: the walls are not a 2-manifold surface");
  auto patch = sm.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  for(Mesh::Face_index f : sm.faces()) patch[f] = walls.triangle_patch[std::size_t(f)];
  auto sharp = sm.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  PMP::detect_sharp_edges(sm, feature_angle, sharp);
  for(Mesh::Edge_index e : sm.edges()) {
    const Mesh::Halfedge_index h = sm.halfedge(e);
    if(sm.is_border(e) || patch[sm.face(h)] != patch[sm.face(sm.opposite(h))]) sharp[e] = true;
  }
  PMP::isotropic_remeshing(faces(sm), target, sm,
                           parameters::number_of_iterations(3).edge_is_constrained_map(sharp).face_patch_map(patch)
                             .protect_constraints(false));
  sm.collect_garbage();
  Triangle_surface_3 out;
  out.patch_names = walls.patch_names;
  out.region_seeds = walls.region_seeds;
  for(Mesh::Vertex_index v : sm.vertices()) {
    const Epick::Point_3& p = sm.point(v);
    out.points.push_back({{p.x(), p.y(), p.z()}});
  }
  for(Mesh::Face_index f : sm.faces()) {
    std::array<std::size_t, 3> t;
    std::size_t k = 0;
    for(Mesh::Vertex_index v : vertices_around_face(sm.halfedge(f), sm)) t[k++] = std::size_t(v);
    out.triangles.push_back(t);
    out.triangle_patch.push_back(patch[f]);
  }
  return out;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_REMESH_WALLS_3_H
