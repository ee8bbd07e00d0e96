// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/convex_polytope_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/voronoi_dual_base_3.h>


#include <algorithm>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Builds the restricted Voronoi cells of the sites on a model with planar
/// faces: each site's Voronoi cell (from CGAL's Delaunay triangulation, exact
/// predicates) cut by exact planes to the convex pieces of the domain's local
/// cone at the site.
template <class EK>
class Dual_builder_3 : public Voronoi_dual_base_3<EK>
{
  typedef Voronoi_dual_base_3<EK> Base;
public:
  typedef typename Base::DT DT;
  typedef typename Base::Vertex_handle Vertex_handle;
  typedef typename Base::Cell_handle Cell_handle;
  typedef typename Base::EPoint EPoint;
  typedef typename Base::Polytope Polytope;
  using Base::progress;

  Dual_builder_3(const Domain_3<EK>& d, const std::vector<Site>& sites,
                 const std::vector<std::vector<Cone<EK> > >& pieces)
    : Base(sites), d_(d), pieces_(pieces) {}

  bool merge_pieces = false;     // one cell per site: concave cells are kept (--concave none)

  void triangulate()
  {
    this->triangulate_sites();
    cell_begin_.assign(sites_.size() + 1, 0);
    for(std::size_t i = 0; i < sites_.size(); ++i) cell_begin_[i + 1] = cell_begin_[i] + (merge_pieces ? 1 : pieces_[i].size());
    this->n_cells_ = cell_begin_.back();
  }

  void build_cells(const Bbox_3& box)
  {
    faces_.clear();
    const std::size_t n = sites_.size();
    for(std::size_t s = 0; s < n; ++s) {
      if(s % 2000 == 0) progress("cells", double(s) / n);
      if(is_fast(s)) build_voronoi_cell(s);
      else for(std::size_t p = 0; p < pieces_[s].size(); ++p) build_cell(s, p, box);
    }
    progress("cells", 1.0);
  }

  std::size_t number_of_empty_cells() const { return empty_cells_; }

private:
  using Base::sites_;
  using Base::dt_;
  using Base::handle_;
  using Base::registry_;
  using Base::faces_;
  const Domain_3<EK>& d_;
  const std::vector<std::vector<Cone<EK> > >& pieces_;
  std::vector<std::size_t> cell_begin_;
  std::size_t empty_cells_ = 0;

  std::size_t cell_id(std::size_t site, std::size_t piece) const { return cell_begin_[site] + (merge_pieces ? 0 : piece); }

  Polytope voronoi_piece(std::size_t s, std::size_t p, const Bbox_3& box) const
  {
    Polytope P = Polytope::box(box);
    if(!this->clip_to_voronoi_cell(P, s, this->neighbours_nearest_first(s))) return P;
    for(const auto& c : pieces_[s][p])
      if(P.clip(c.plane, c.label, c.label.kind == Plane_label::CUT) == Polytope::EMPTY) return P;
    return P;
  }

  // ---- vertex naming -------------------------------------------------------
  int resolve(const Polytope& P, int v, std::size_t site)
  {
    for(int k = 0; k < 3; ++k)
      if(P.labels[P.vertices[v].planes[k]].kind == Plane_label::BOX) throw_unbounded(site);
    int id = this->voronoi_vertex_id(P, v, site);
    if(id < 0) id = registry_.exact_vertex(P.vertices[v].point, P.vertices[v].marked);
    if(P.vertices[v].marked) registry_.marked[std::size_t(id)] = 1;
    return id;
  }

  // An interior site none of whose neighbours is split: its cell is its
  // Voronoi cell, read off the triangulation without any construction.
  bool is_fast(std::size_t s) const
  {
    if(sites_[s].kind != Site::INTERIOR || pieces_[s].size() != 1 || !pieces_[s][0].empty()) return false;
    std::vector<Vertex_handle> nbs;
    dt_.adjacent_vertices(handle_[s], std::back_inserter(nbs));
    for(Vertex_handle w : nbs)
      if(dt_.is_infinite(w) || pieces_[w->info()].size() != 1) return false;
    return true;
  }

  void build_voronoi_cell(std::size_t s)
  {
    const std::size_t c1 = cell_id(s, 0);
    this->emit_voronoi_cell(s, c1, [&](std::size_t w) {
      const std::size_t c2 = cell_id(w, 0);
      return c2 < c1 ? std::ptrdiff_t(-1) : std::ptrdiff_t(c2);
    });
  }

  [[noreturn]] void throw_unbounded(std::size_t s) const
  {
    std::ostringstream os;
    const auto& p = sites_[s].point;
    os << "the cell of the site at (" << p[0] << ", " << p[1] << ", " << p[2]
       << ") reaches outside the domain: the sampling is not boundary-conforming there";
    throw std::runtime_error(os.str());
  }

  // ---- faces ---------------------------------------------------------------
  void build_cell(std::size_t s, std::size_t p, const Bbox_3& box)
  {
    const Polytope P = voronoi_piece(s, p, box);
    if(P.is_empty()) { ++empty_cells_; return; }
    std::vector<int> ids(P.vertices.size(), -1);
    auto id_of = [&](int v) { if(ids[v] < 0) ids[v] = resolve(P, v, s); return ids[v]; };
    const std::size_t c1 = cell_id(s, p);
    for(const auto& f : P.faces) {
      const Plane_label& l = P.labels[f.plane];
      if(l.kind == Plane_label::BOX) throw_unbounded(s);
      if(l.kind == Plane_label::MODEL) {
        Raw_face rf{{}, c1, -1, d_.faces[std::size_t(l.id)].patch};
        for(int v : f.vertices) rf.vertices.push_back(id_of(v));
        faces_.push_back(std::move(rf));
      } else if(l.kind == Plane_label::NEIGHBOR) {
        emit_neighbor_faces(P, f, std::size_t(l.id), c1, id_of);
      } else {
        emit_cut_faces(P, f, s, p, l, c1, id_of);
      }
    }
  }

  template <class IdOf>
  void emit_neighbor_faces(const Polytope& P, const typename Polytope::Face& f, std::size_t w,
                           std::size_t c1, IdOf& id_of)
  {
    const auto& wp = pieces_[w];
    for(std::size_t q = 0; q < wp.size(); ++q) {
      const std::size_t c2 = cell_id(w, q);
      if(c2 < c1) continue;
      if(wp.size() == 1) { emit_face(f, c1, c2, id_of); continue; }
      emit_clipped(P, f, wp[q], Plane_label(), c1, c2, id_of);
    }
  }

  template <class IdOf>
  void emit_cut_faces(const Polytope& P, const typename Polytope::Face& f, std::size_t s, std::size_t p,
                      const Plane_label& l, std::size_t c1, IdOf& id_of)
  {
    Plane_label other = l;
    other.id ^= 1;
    for(std::size_t q = 0; q < pieces_[s].size(); ++q) {
      if(q == p || cell_id(s, q) <= c1) continue;
      bool has = false;
      for(const auto& c : pieces_[s][q]) has |= (c.label == other);
      if(has) emit_clipped(P, f, pieces_[s][q], other, c1, cell_id(s, q), id_of);
    }
  }

  template <class IdOf>
  void emit_face(const typename Polytope::Face& f, std::size_t c1, std::size_t c2, IdOf& id_of)
  {
    Raw_face rf{{}, c1, std::ptrdiff_t(c2), 0};
    for(int v : f.vertices) rf.vertices.push_back(id_of(v));
    faces_.push_back(std::move(rf));
  }

  // The part of face f inside the cone of the neighbouring piece.
  template <class IdOf>
  void emit_clipped(const Polytope& P, const typename Polytope::Face& f, const Cone<EK>& cone,
                    const Plane_label& skip, std::size_t c1, std::size_t c2, IdOf& id_of)
  {
    std::vector<EPoint> poly;
    for(int v : f.vertices) poly.push_back(P.vertices[v].point);
    std::vector<int> tags(f.vertices.begin(), f.vertices.end());
    for(const auto& c : cone) {
      if(c.label == skip) continue;
      if(!clip_polygon<EK>(poly, c.plane, &tags)) return;
    }
    Raw_face rf{{}, c1, std::ptrdiff_t(c2), 0};
    for(std::size_t k = 0; k < poly.size(); ++k)
      rf.vertices.push_back(tags[k] >= 0 ? id_of(tags[k]) : registry_.exact_vertex(poly[k], true));
    faces_.push_back(std::move(rf));
  }

public:
  std::string summary() const
  {
    std::ostringstream os;
    os << sites_.size() << " sites, " << dt_.number_of_finite_cells() << " Delaunay tetrahedra";
    return os.str();
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H
