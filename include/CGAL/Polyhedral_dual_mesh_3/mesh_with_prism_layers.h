// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_WITH_PRISM_LAYERS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_WITH_PRISM_LAYERS_H

#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/prism_layers.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/collapse_skewed_faces_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/merge_cut_cells_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/remesh_walls_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetgen_surface_3.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

inline void check_layer_parameters(const Prism_layer_parameters& p)
{
  if(p.layers == 0 || p.layers > 100) throw std::invalid_argument("prism layers: the number of layers must be 1 to 100");
  if(!(p.first_thickness > 0) || !std::isfinite(p.first_thickness))
    throw std::invalid_argument("prism layers: the first layer's thickness must be a positive number");
  if(!(p.growth >= 1 && p.growth <= 3)) throw std::invalid_argument("prism layers: the growth ratio must be 1 to 3");
}

// The faces of the TetGen core that checkMesh would reject and flattening left: one of
// their cells (the smaller first) merged into a neighbour, or into all those across its
// rejected faces, where that makes fewer faces fail; flattened and merged again while that
// changes them. No point moves: the boundary the layers grow from and the volume stay. (Not
// done to every tetrahedral dual, whose cells are its vertices' by Algorithm I.)
inline std::size_t merge_rejected_core_cells(Polyhedral_mesh_3& core)
{
  std::size_t merged = 0;
  for(int round = 0; round < 3; ++round) {
    const std::size_t n = Cut_cell_merger(core, std::vector<char>(core.number_of_cells, 1), 3.75).run();
    merged += n;
    if(n == 0 || Skewed_face_collapser(core, 3.75, true).run() == 0) break;
  }
  return merged;
}

// The core on the walls' inner surface, then the layers (Procedure I). The core's boundary
// must lie on the inner surface, the layers are drawn from it to the walls: the planar
// pipeline's where the model is planar; else the walls are remeshed at half the cell size
// (step 1), moved along their smoothed normals (no mitre at sharp edges: on a curved,
// noisy surface it folds the moved triangles), and the core is the dual of a TetGen mesh of
// the moved surface (steps 5, 6), whose boundary polygons lie on its triangles.
template <class EK>
Polyhedral_mesh_3 mesh_with_layers(const Triangle_surface_3& surface, Prism_layer_parameters p, const Options& options,
                                   Report* report, Prism_layer_statistics* stats)
{
  const double h = options.size > 0 ? options.size : default_size(surface);
  if(!(p.first_thickness > 0)) p.first_thickness = default_first_thickness(p, h);
  check_layer_parameters(p);
  if(options.concave == Concave_method::INSERT)
    throw std::invalid_argument("prism layers: the core is cut along its concave edges (Concave_method::CUT) or not "
                                "(NONE); the strips of INSERT are not made under layers");
  check_single_region(surface);
  layered_patches(surface, p);   // a patch name the model lacks is refused here, not taken for a non-planar model
  Prism_layer_statistics s;
  Report r;
  Real_timer layer_timer;      // the layers' own steps, not the core's meshing
  Triangle_surface_3 walls = surface, inner;
  Polyhedral_mesh_3 core;
  bool planar = options.pipeline == Pipeline::AUTOMATIC || options.pipeline == Pipeline::PLANAR;
  if(planar) {
    Options forced = options;
    forced.pipeline = Pipeline::PLANAR;
    forced.size = h;     // the model's cell size, not the smaller inner surface's default
    try {
      layer_timer.start();
      inner = prism_layer_core_surface(walls, p, &s);   // moved planes: planar where the walls are
      layer_timer.stop();
      core = mesh_in_local_frame<EK>(inner, forced, &r, nullptr);
    } catch(const std::invalid_argument&) {   // not planar, or the mitred move does not fit
      if(layer_timer.is_running()) layer_timer.stop();
      if(options.pipeline == Pipeline::PLANAR) throw;
      planar = false;
    }
  }
  if(!planar) {
    layer_timer.start();
    walls = remesh_walls(surface, h / 2, p.feature_angle);
    Prism_layer_parameters smooth = p;
    smooth.feature_angle = 180;
    inner = prism_layer_core_surface(walls, smooth, &s, true);
    layer_timer.stop();
    core = tetrahedral_dual_mesh(tetrahedralize_surface(inner, h, "region0"), options, &r);
    r.merged_cells = merge_rejected_core_cells(core);
  }
  std::string problem;
  if(!check_mesh_topology(core, problem, options.threads)) throw std::runtime_error("the core mesh is not valid: " + problem);
  layer_timer.start();
  Polyhedral_mesh_3 mesh = add_prism_layers(core, walls, inner, p, &s);
  layer_timer.stop();
  r.time_layers = layer_timer.time();
  s.planar_core = planar;
  s.wall_triangles = walls.triangles.size();
  r.domain_volume = enclosed_volume(surface);
  r.cells = mesh.number_of_cells;
  if(report) *report = r;
  if(stats) *stats = s;
  return mesh;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The polyhedral mesh of the solid bounded by `surface` (one region) with `p.layers`
polygonal prism layers on its walls: the paper's Procedure I.

The walls are moved inward by the layers' thickness (`prism_layer_core_surface()`); the
core is meshed on the moved surface; `add_prism_layers()` fills the space between the core's
boundary and the walls with prisms. The core's boundary must lie on the moved surface:
- a planar model's core is the planar pipeline's (exact convex cells), the walls as given;
- any other model's walls are first remeshed with triangles of half the cell size
  (`Polygon_mesh_processing::isotropic_remeshing()`, sharp edges and patch borders kept),
  moved along their smoothed normals, and the core is the dual of a TetGen tetrahedral
  mesh of the moved surface (Algorithm I, as `polyhedral_dual_mesh_3()` takes the dual of
  a `Tetrahedral_mesh_3`).

`np` are those of `polyhedral_dual_mesh_3()` (the cell size, the threads, the report, the
visitor); `p.first_thickness` 0: the layers together are a quarter of the cell size. The report's volume is that of
`surface`; `stats` receives the layers' measures.

\throws std::invalid_argument for impossible parameters, a model of several regions, or
layers too thick for the model; std::runtime_error when a layer cell would be inverted.
*/
template <class EK = Exact_predicates_exact_constructions_kernel, class T, class Tag, class Base>
Polyhedral_mesh_3 polyhedral_dual_mesh_with_prism_layers_3(const Triangle_surface_3& surface, const Prism_layer_parameters& p,
                                                           const Named_function_parameters<T, Tag, Base>& np,
                                                           Prism_layer_statistics* stats = nullptr)
{
  return internal::mesh_with_layers<EK>(surface, p, internal::options_from(np), internal::report_of(np), stats);
}

/// \ingroup PkgPolyhedralDualMesh3Functions
/// `polyhedral_dual_mesh_with_prism_layers_3()` with the default meshing parameters
template <class EK = Exact_predicates_exact_constructions_kernel>
Polyhedral_mesh_3 polyhedral_dual_mesh_with_prism_layers_3(const Triangle_surface_3& surface, const Prism_layer_parameters& p,
                                                           Prism_layer_statistics* stats = nullptr)
{
  return polyhedral_dual_mesh_with_prism_layers_3<EK>(surface, p, parameters::default_values(), stats);
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_WITH_PRISM_LAYERS_H
