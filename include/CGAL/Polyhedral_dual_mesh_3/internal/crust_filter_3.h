// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>

#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The sites whose removal mends the faces OpenFOAM would reject in a mesh of
/// whole Voronoi cells (skewness above `max_skewness`, non-orthogonality above
/// `max_non_orthogonality` degrees): of the two sites of such a face, a lattice
/// point if there is one, else the seed with the smaller cell, with its mate
/// across the surface (the seed on the same balls), so that the surface stays
/// between seeds of both sides. Any set of sites gives closed convex cells, so
/// removing sites never breaks the mesh; it only moves the boundary locally.
/// `site_of_cell[c]`: the site of mesh cell c. Returns how many sites it marks.
inline std::size_t mark_sites_of_rejected_faces(const Polyhedral_mesh_3& mesh, const std::vector<std::size_t>& site_of_cell,
                                                const std::vector<Site>& sites,
                                                const std::vector<std::vector<int> >& site_balls, double max_skewness,
                                                double max_non_orthogonality, std::vector<char>& remove)
{
  const Mesh_geometry g = compute_geometry(mesh);
  std::map<std::vector<int>, std::vector<std::size_t> > seeds_on;
  for(std::size_t i = 0; i < sites.size(); ++i) if(!site_balls[i].empty()) seeds_on[site_balls[i]].push_back(i);
  remove.assign(sites.size(), 0);
  std::size_t marked = 0;
  auto mark = [&](std::size_t s) {
    if(site_balls[s].empty()) { marked += !remove[s]; remove[s] = 1; return; }
    for(std::size_t t : seeds_on[site_balls[s]]) { marked += !remove[t]; remove[t] = 1; }
  };
  const double cos_max = std::cos(max_non_orthogonality * 3.14159265358979323846 / 180);
  const std::size_t ni = mesh.neighbour.size();
  for(std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const bool skewed = face_skewness(mesh, g, f) > max_skewness;
    const bool non_orthogonal = f < ni && face_orthogonality(g, f, mesh.owner[f], mesh.neighbour[f]) < cos_max;
    if(!skewed && !non_orthogonal) continue;
    const std::size_t a = site_of_cell[mesh.owner[f]];
    if(f >= ni) { mark(a); continue; }
    const std::size_t b = site_of_cell[mesh.neighbour[f]];
    if(site_balls[a].empty() != site_balls[b].empty()) mark(site_balls[a].empty() ? a : b);
    else mark(g.cell_volumes[mesh.owner[f]] < g.cell_volumes[mesh.neighbour[f]] ? a : b);
  }
  return marked;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H
