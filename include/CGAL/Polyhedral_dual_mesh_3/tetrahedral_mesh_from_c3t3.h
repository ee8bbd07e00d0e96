// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_FROM_C3T3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_FROM_C3T3_H

#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>

#include <CGAL/Unique_hash_map.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cstddef>
#include <map>
#include <sstream>
#include <string>
#include <utility>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

namespace internal {

template <class Index>
std::string index_name(const Index& i)
{
  std::ostringstream os;
  os << i;
  return os.str();
}

// Mesh_3's labeled domains index a surface patch by the subdomains on its two sides
template <class A, class B>
std::string index_name(const std::pair<A, B>& i)
{
  return index_name(i.first) + "_" + index_name(i.second);
}

// the number of `key` in `numbers`, a new one (with its name) if it has none
template <class Key>
std::size_t number_of(const Key& key, std::map<Key, std::size_t>& numbers, std::vector<std::string>& names,
                      const std::string& prefix)
{
  const auto it = numbers.emplace(key, numbers.size());
  if(it.second) names.push_back(prefix + index_name(key));
  return it.first->second;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The classified tetrahedral mesh of a `Mesh_complex_3_in_triangulation_3` (the output
of `make_mesh_3()`), as the primal of the dual mesh (Algorithm I).

- `tetrahedra`: the cells in the complex; each subdomain index becomes a region, named
  `subdomain_I` (in the order the cells first show them);
- `triangles`: the facets in the complex that bound a cell of it; each surface patch index
  becomes a patch, named `patch_I` (`patch_I_J` for the pairs of subdomain indices of
  labeled domains). A facet in the complex with no cell of the complex on either side (a
  surface that bounds no subdomain) is left out and counted in `skipped_facets`. A facet with
  cells of one subdomain on both sides (Mesh_3 leaves some in its complex) is kept: the dual
  takes it as an internal wall (cells do not cross it; its faces are in the patch's faceZone).
  Left out, such facets can leave a subdomain touching itself along an edge, which the dual
  refuses.
- `points` and `point_weights`: the vertices of those cells, with their weights: Mesh_3's
  triangulation is a regular one, and the dual is its power diagram where it fits.

The complex's features (its edges and corners) are not read: the dual finds the model edges
where the patch changes or the surface bends more than `CGAL::parameters::feature_angle()`, which is
where Mesh_3 protects its features.

\tparam C3T3 a `Mesh_complex_3_in_triangulation_3`
*/
template <class C3T3>
Tetrahedral_mesh_3 tetrahedral_mesh_from_c3t3(const C3T3& c3t3, std::size_t* skipped_facets = nullptr)
{
  typedef typename C3T3::Triangulation::Vertex_handle Vertex_handle;
  typedef typename C3T3::Subdomain_index Subdomain_index;
  typedef typename C3T3::Surface_patch_index Surface_patch_index;
  Tetrahedral_mesh_3 t;
  const std::size_t none = std::size_t(-1);
  Unique_hash_map<Vertex_handle, std::size_t> number(none, c3t3.triangulation().number_of_vertices());
  auto point_number = [&](Vertex_handle v) {
    std::size_t& n = number[v];
    if(n == none) {
      n = t.points.size();
      const auto& p = v->point();
      t.points.push_back({{to_double(p.x()), to_double(p.y()), to_double(p.z())}});
      t.point_weights.push_back(to_double(p.weight()));
    }
    return n;
  };
  std::map<Subdomain_index, std::size_t> regions;
  for(auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
    t.tetrahedra.push_back({{point_number(c->vertex(0)), point_number(c->vertex(1)), point_number(c->vertex(2)),
                             point_number(c->vertex(3))}});
    t.tetrahedron_region.push_back(internal::number_of(c3t3.subdomain_index(c), regions, t.region_names, "subdomain_"));
  }
  std::map<Surface_patch_index, std::size_t> patches;
  std::size_t skipped = 0;
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto c = f->first, n = f->first->neighbor(f->second);
    const int i = f->second;
    if(!c3t3.is_in_complex(c) && !c3t3.is_in_complex(n)) { ++skipped; continue; }
    t.triangles.push_back({{point_number(c->vertex((i + 1) % 4)), point_number(c->vertex((i + 2) % 4)),
                            point_number(c->vertex((i + 3) % 4))}});
    t.triangle_patch.push_back(internal::number_of(c3t3.surface_patch_index(*f), patches, t.patch_names, "patch_"));
  }
  if(skipped_facets) *skipped_facets = skipped;
  return t;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_TETRAHEDRAL_MESH_FROM_C3T3_H
