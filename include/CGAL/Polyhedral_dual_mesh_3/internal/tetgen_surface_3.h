// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETGEN_SURFACE_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETGEN_SURFACE_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/concave_strips_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/isolated_tetgen_3.h>

#ifndef TETLIBRARY
#define TETLIBRARY      // tetgen.h's library interface (Debian: libtet1.5-dev, link -ltet)
#endif
#include <tetgen.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Fills `in` with the points and triangles of `s` (a piecewise linear complex, numbered from 0).
inline void tetgen_input(const Triangle_surface_3& s, tetgenio& in)
{
  in.firstnumber = 0;
  in.numberofpoints = int(s.points.size());
  in.pointlist = new REAL[3 * s.points.size()];
  for(std::size_t i = 0; i < s.points.size(); ++i)
    for(std::size_t k = 0; k < 3; ++k) in.pointlist[3 * i + k] = s.points[i][k];
  in.numberoffacets = int(s.triangles.size());
  in.facetlist = new tetgenio::facet[s.triangles.size()];
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    tetgenio::facet& f = in.facetlist[t];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for(std::size_t k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = int(s.triangles[t][k]);
  }
}

/// A quality tetrahedral mesh of the closed single-region surface `s` (TetGen: radius-edge
/// ratio 1.4, tetrahedra of at most the volume of a regular one of edge `h`, the surface's
/// triangles kept as they are), classified by the surface's patches: Algorithm I's primal.
inline Tetrahedral_mesh_3 tetrahedralize_surface(const Triangle_surface_3& s, double h, const std::string& region)
{
  tetgenio in, out;
  tetgen_input(s, in);
  // Steiner points limited (S) to 20 times what the volume needs: where the surface's own
  // angles are too small for the quality bound, TetGen would refine without end
  const double volume = enclosed_volume(s);
  const double tetrahedron = h * h * h / 8.485281374238571;   // regular, of edge h
  const long steiner = long(std::min(1e8, 20 * (volume / tetrahedron) + 10 * double(s.points.size())));
  std::string switches = std::string("pYq1.4a") + std::to_string(tetrahedron) + "S" + std::to_string(steiner) + "Q";
  try {
    tetrahedralize(&switches[0], &in, &out);
  } catch(...) {
    throw std::runtime_error("TetGen could not tetrahedralize the surface (it may self-intersect or be too thin)");
  }
  Tetrahedral_mesh_3 m;
  for(int i = 0; i < out.numberofpoints; ++i)
    m.points.push_back({{out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]}});
  if(m.points.size() < s.points.size())
    throw std::runtime_error("TetGen dropped input points (duplicate or degenerate input)");
  for(int t = 0; t < out.numberoftetrahedra; ++t)
    m.tetrahedra.push_back({{std::size_t(out.tetrahedronlist[4 * t]), std::size_t(out.tetrahedronlist[4 * t + 1]),
                             std::size_t(out.tetrahedronlist[4 * t + 2]), std::size_t(out.tetrahedronlist[4 * t + 3])}});
  m.tetrahedron_region.assign(m.tetrahedra.size(), 0);
  m.region_names = {region};
  m.triangles = s.triangles;
  m.triangle_patch = s.triangle_patch;
  m.patch_names = s.patch_names;
  return m;
}

/// A quality tetrahedral mesh of the closed single-region surface `s` with the strips
/// `strips` inside it as internal facets (the primal of the paper's Algorithm II): TetGen,
/// radius-edge ratio 1.4, tetrahedra of at most the volume of a regular one of edge `h`;
/// the surface triangles and the strips are refined as the tetrahedra need (their pieces
/// are the mesh's triangles and fin triangles).
inline Tetrahedral_mesh_3 tetrahedralize_with_strips(const Triangle_surface_3& s, const Concave_strips_3& strips,
                                                     double h, const std::string& region)
{
  Triangle_surface_3 all = s;
  all.points.insert(all.points.end(), strips.tips.begin(), strips.tips.end());
  all.triangles.insert(all.triangles.end(), strips.triangles.begin(), strips.triangles.end());
  tetgenio in;
  tetgen_input(all, in);
  const int fin_marker = int(s.patch_names.size()) + 1;
  in.facetmarkerlist = new int[all.triangles.size()];
  for(std::size_t t = 0; t < all.triangles.size(); ++t)
    in.facetmarkerlist[t] = t < s.triangles.size() ? int(s.triangle_patch[t]) + 1 : fin_marker;
  const double volume = enclosed_volume(s);
  const double tetrahedron = h * h * h / 8.485281374238571;   // regular, of edge h
  const long steiner = long(std::min(1e8, 20 * (volume / tetrahedron) + 10 * double(all.points.size())));
  const std::string switches = std::string("pq1.4a") + std::to_string(tetrahedron) + "S" + std::to_string(steiner) + "Q";
  Tetgen_output out;
  std::string error;
  if(!tetrahedralize_isolated(in, switches, out, error))
    throw std::runtime_error(error + ": TetGen could not tetrahedralize the surface"
                             + (strips.triangles.empty() ? std::string() : " with the strips along its concave edges")
                             + " (the surface may self-intersect or be too thin)");
  Tetrahedral_mesh_3 m;
  for(std::size_t i = 0; i + 2 < out.points.size(); i += 3) m.points.push_back({{out.points[i], out.points[i + 1], out.points[i + 2]}});
  if(m.points.size() < all.points.size())
    throw std::runtime_error("TetGen dropped input points (duplicate or degenerate input)");
  for(std::size_t t = 0; t + 3 < out.tetrahedra.size(); t += 4)
    m.tetrahedra.push_back({{std::size_t(out.tetrahedra[t]), std::size_t(out.tetrahedra[t + 1]),
                             std::size_t(out.tetrahedra[t + 2]), std::size_t(out.tetrahedra[t + 3])}});
  m.tetrahedron_region.assign(m.tetrahedra.size(), 0);
  m.region_names = {region};
  m.patch_names = s.patch_names;
  for(std::size_t f = 0; f < out.face_markers.size(); ++f) {
    const std::array<std::size_t, 3> t = {{std::size_t(out.faces[3 * f]), std::size_t(out.faces[3 * f + 1]),
                                           std::size_t(out.faces[3 * f + 2])}};
    const int marker = out.face_markers[f];
    if(marker == fin_marker) m.fin_triangles.push_back(t);
    else if(marker >= 1 && marker < fin_marker) {
      m.triangles.push_back(t);
      m.triangle_patch.push_back(std::size_t(marker - 1));
    }
    else throw std::runtime_error("TetGen gave a boundary face of no input facet");
  }
  return m;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETGEN_SURFACE_3_H
