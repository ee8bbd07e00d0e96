// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LLOYD_RELAXATION_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LLOYD_RELAXATION_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

// The centroid of v's Voronoi cell (pyramids from the site over each face fanned
// from its first vertex); false if the cell is unbounded.
template <class DT, class Edges, class Ring>
bool voronoi_cell_centroid(const DT& dt, typename DT::Vertex_handle v, Edges& edges, Ring& ring, std::array<double, 3>& out)
{
  edges.clear();
  dt.incident_edges(v, std::back_inserter(edges));
  const auto& s = v->point();
  double vol = 0, c[3] = {0, 0, 0};
  for(const auto& e : edges) {
    ring.clear();
    auto cc = dt.incident_cells(e), done = cc;
    do {
      if(dt.is_infinite(cc)) return false;
      ring.push_back(dt.dual(cc));
    } while(++cc != done);
    for(std::size_t k = 1; k + 1 < ring.size(); ++k) {
      const double w = std::abs(CGAL::volume(s, ring[0], ring[k], ring[k + 1]));
      vol += w;
      c[0] += w * (s.x() + ring[0].x() + ring[k].x() + ring[k + 1].x()) / 4;
      c[1] += w * (s.y() + ring[0].y() + ring[k].y() + ring[k + 1].y()) / 4;
      c[2] += w * (s.z() + ring[0].z() + ring[k].z() + ring[k + 1].z()) / 4;
    }
  }
  if(!(vol > 0)) return false;
  out = {{c[0] / vol, c[1] / vol, c[2] / vol}};
  return std::isfinite(out[0]) && std::isfinite(out[1]) && std::isfinite(out[2]);
}

/// Lloyd's relaxation of some sites: each movable site moves to the centroid of
/// its Voronoi cell, `iterations` times, where `admit(i, p)` accepts the centroid
/// (else it stays). The others (the crust's seeds, far lattice points) stay.
/// The cells next to the fixed seeds become rounder: the centroids of neighbouring
/// cells then lie across their common face, as the skewness test asks.
template <class Admit>
std::size_t relax_sites(std::vector<Site>& sites, const std::vector<char>& movable, int iterations, const Admit& admit)
{
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef Delaunay_triangulation_cell_base_3<K> Cb;
  typedef Triangulation_data_structure_3<Vb, Cb> Tds;
  typedef Delaunay_triangulation_3<K, Tds> DT;
  std::vector<std::pair<K::Point_3, std::size_t> > pts;
  for(std::size_t i = 0; i < sites.size(); ++i)
    pts.emplace_back(K::Point_3(sites[i].point[0], sites[i].point[1], sites[i].point[2]), i);
  DT dt(pts.begin(), pts.end());
  std::vector<typename DT::Vertex_handle> handle(sites.size());
  for(auto v : dt.finite_vertex_handles()) handle[v->info()] = v;
  std::size_t moved = 0;
  std::vector<typename DT::Edge> edges;
  std::vector<K::Point_3> ring;
  for(int it = 0; it < iterations; ++it) {
    std::vector<std::array<double, 3> > target(sites.size());
    std::vector<char> go(sites.size(), 0);
    for(std::size_t i = 0; i < sites.size(); ++i) {
      if(!movable[i] || handle[i] == typename DT::Vertex_handle()) continue;
      const typename DT::Vertex_handle v = handle[i];
      if(dt.is_infinite(v) || !voronoi_cell_centroid(dt, v, edges, ring, target[i])) continue;
      go[i] = admit(i, target[i]);
    }
    for(std::size_t i = 0; i < sites.size(); ++i) {
      if(!go[i]) continue;
      const K::Point_3 p(target[i][0], target[i][1], target[i][2]);
      const typename DT::Vertex_handle w = dt.move_if_no_collision(handle[i], p);
      if(w != handle[i]) continue;      // another site is there: stay
      sites[i].point = target[i];
      ++moved;
    }
  }
  return moved;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LLOYD_RELAXATION_3_H
