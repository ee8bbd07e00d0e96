// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_SURFACE_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_SURFACE_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/clip.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

typedef Surface_mesh<Epick::Point_3> Clip_surface_mesh;
typedef Clip_surface_mesh::Property_map<Clip_surface_mesh::Face_index, int> Clip_patch_map;

/// Gives the triangles that corefinement splits a face into the patch of that face.
struct Patch_keeping_visitor : public Polygon_mesh_processing::Corefinement::Default_visitor<Clip_surface_mesh>
{
  Clip_surface_mesh* mesh = nullptr;
  Clip_patch_map* patch = nullptr;
  int current = -1;

  void before_subface_creations(Clip_surface_mesh::Face_index f, Clip_surface_mesh& tm)
  {
    current = &tm == mesh ? (*patch)[f] : -1;
  }
  void after_subface_created(Clip_surface_mesh::Face_index f, Clip_surface_mesh& tm)
  {
    if(&tm == mesh) (*patch)[f] = current;
  }
};

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The part of the closed surface `surface` on the negative side of the plane
a x + b y + c z + d = 0, closed by its section in the patch `patch_name` (new, or the one of that name): the half model
to mesh when the plane is a symmetry plane (its cells then conform to the plane, as to any
model face).

`Polygon_mesh_processing::clip()` with `clip_volume(true)` does the cut (corefinement:
exact predicates, the new points rounded); the triangles split by the plane keep their
patch. Points nearer the plane than 1e-12 of the bounding-box diagonal are first moved onto
it (a symmetric model's rounding on its symmetry plane would otherwise leave needles). Region seeds on the kept side are kept. Returns false with `error` set if the
surface is not a closed 2-manifold (several regions, internal surfaces or fins) or the plane
leaves nothing of it.
*/
inline bool clip_surface(const Triangle_surface_3& surface, const std::array<double, 4>& plane,
                         const std::string& patch_name, Triangle_surface_3& half, std::string& error)
{
  using namespace internal;
  namespace PMP = Polygon_mesh_processing;
  Clip_surface_mesh sm;
  std::vector<Clip_surface_mesh::Vertex_index> v;
  // points nearer the plane than 1e-12 of the bounding-box diagonal go onto it: a symmetric
  // model carries its generator's rounding there (y = -3.6e-15 for y = 0), and cutting
  // beside them would leave needles of that width
  const double nn = plane[0] * plane[0] + plane[1] * plane[1] + plane[2] * plane[2];
  if(!(nn > 0)) { error = "the plane has no normal"; return false; }
  if(!surface.fin_triangles.empty()) { error = "a surface with internal fins is not clipped (clip the mesh instead)"; return false; }
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}};
  for(std::size_t i = 0; i < surface.points.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) {
      lo[k] = i == 0 ? surface.points[i][k] : std::min(lo[k], surface.points[i][k]);
      hi[k] = i == 0 ? surface.points[i][k] : std::max(hi[k], surface.points[i][k]);
    }
  const double snap = 1e-12 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1])
                                        + (hi[2] - lo[2]) * (hi[2] - lo[2])) * std::sqrt(nn);
  for(std::array<double, 3> p : surface.points) {
    const double side = plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3];
    if(side != 0 && std::abs(side) <= snap)
      for(std::size_t k = 0; k < 3; ++k) p[k] -= side / nn * plane[k];
    v.push_back(sm.add_vertex(Epick::Point_3(p[0], p[1], p[2])));
  }
  Clip_patch_map patch = sm.add_property_map<Clip_surface_mesh::Face_index, int>("f:patch", -1).first;
  for(std::size_t t = 0; t < surface.triangles.size(); ++t) {
    const std::array<std::size_t, 3>& x = surface.triangles[t];
    const Clip_surface_mesh::Face_index f = sm.add_face(v[x[0]], v[x[1]], v[x[2]]);
    if(f == Clip_surface_mesh::null_face()) {
      error = "the surface is not a 2-manifold (several regions or internal surfaces): it cannot be clipped";
      return false;
    }
    patch[f] = int(t < surface.triangle_patch.size() ? surface.triangle_patch[t] : 0);
  }
  if(!is_closed(sm)) { error = "the surface is not closed: it cannot be clipped"; return false; }
  Patch_keeping_visitor visitor;
  visitor.mesh = &sm;
  visitor.patch = &patch;
  const Epick::Plane_3 h(plane[0], plane[1], plane[2], plane[3]);
  if(!PMP::clip(sm, h, parameters::clip_volume(true).visitor(visitor)) || sm.number_of_faces() == 0) {
    error = sm.number_of_faces() == 0 ? "nothing of the surface is on the kept side of the plane"
                                      : "the clipped surface is not a 2-manifold";
    return false;
  }

  half = Triangle_surface_3();
  half.patch_names = surface.patch_names;
  std::size_t cut_patch = std::find(half.patch_names.begin(), half.patch_names.end(), patch_name) - half.patch_names.begin();
  if(cut_patch == half.patch_names.size()) half.patch_names.push_back(patch_name);
  std::vector<std::size_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), 0);
  for(Clip_surface_mesh::Vertex_index x : sm.vertices()) {
    index[x] = half.points.size();
    const Epick::Point_3& p = sm.point(x);
    half.points.push_back({{p.x(), p.y(), p.z()}});
  }
  for(Clip_surface_mesh::Face_index f : sm.faces()) {
    std::array<std::size_t, 3> t;
    int k = 0;
    for(Clip_surface_mesh::Vertex_index x : vertices_around_face(sm.halfedge(f), sm)) t[std::size_t(k++)] = index[x];
    half.triangles.push_back(t);
    half.triangle_patch.push_back(patch[f] < 0 ? cut_patch : std::size_t(patch[f]));
  }
  for(const Triangle_surface_3::Region_seed& seed : surface.region_seeds)
    if(plane[0] * seed.point[0] + plane[1] * seed.point[1] + plane[2] * seed.point[2] + plane[3] < 0)
      half.region_seeds.push_back(seed);
  return true;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_SURFACE_H
