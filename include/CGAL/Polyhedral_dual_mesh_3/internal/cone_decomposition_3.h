// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONE_DECOMPOSITION_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONE_DECOMPOSITION_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/*
  Conical cell decomposition (the paper's Algorithm III) of the cells cut at one
  concave site: every such cell, convex, is split into the cones (pyramids) from
  the concave vertex, its apex, over each of its faces that do not contain it.
  The cut cells are the concave cell bisected along its concave edges, so their
  faces away from the apex are the paper's base faces and bisected faces, and the
  cones are its bisected conical cells. Each side of a cone is the triangle
  (apex, edge of its base): between two cones of one cell it is a star face (a
  bisecting face where the edge lies on a cut), on a face through the apex (a
  boundary face, or the cut face between two cells of the site) it is a
  triangle of that face's fan from the apex. No point is made: the decomposition
  is combinatorial; the apex must be a point of every cell of its group and a
  convex cell stays convex cones. The cones form the cellZone `cones`.
*/
struct Cone_group
{
  std::size_t apex = 0;               ///< index into the mesh's points
  std::vector<std::size_t> cells;     ///< the cells decomposed around it
};

struct Cone_statistics
{
  std::size_t decomposed_cells = 0;   ///< cells split into cones
  std::size_t cone_cells = 0;         ///< the cones they became
  std::size_t kept_groups = 0;        ///< groups left whole: their apex is not inside every cell
};

/// A site whose cell was cut into pieces: the site, whether it lies on a model edge
/// (else at a model vertex), and its pieces' cells.
struct Split_site
{
  std::array<double, 3> point{{0, 0, 0}};
  bool on_edge = false;
  std::vector<std::size_t> cells;
};

class Cone_decomposer_3
{
public:
  Cone_decomposer_3(const Polyhedral_mesh_3& mesh, const std::vector<Cone_group>& groups)
    : m_(mesh), apex_(mesh.number_of_cells, no_index), patch_(face_patches(mesh)), zones_(mesh)
  {
    for(const Cone_group& g : groups)
      for(std::size_t c : g.cells) {
        if(c >= apex_.size()) throw std::invalid_argument("cone decomposition: a cell index is out of range");
        apex_[c] = g.apex;
      }
    collect_faces();
    for(const Cone_group& g : groups) {     // each cell must see all its bases from the apex
      bool ok = true;
      for(std::size_t c : g.cells) ok = ok && sees_its_bases(c);
      if(ok) continue;
      for(std::size_t c : g.cells) apex_[c] = no_index;
      ++kept_;
    }
  }

  Polyhedral_mesh_3 operator()(Cone_statistics* stats)
  {
    number_cones();
    std::vector<Mesh_face_record> records;
    records.reserve(m_.faces.size() + 4 * decomposed_);
    for(std::size_t f = 0; f < m_.faces.size(); ++f) add_mesh_face(f, records);
    for(std::size_t c = 0; c < apex_.size(); ++c)
      if(apex_[c] != no_index) add_star_faces(c, records);
    std::vector<int> region(next_id_, 0);
    for(std::size_t c = 0; c < apex_.size(); ++c)
      for(std::size_t k = first_[c]; k < first_[c + 1]; ++k) region[k] = c < m_.cell_region.size() ? m_.cell_region[c] : 0;
    Polyhedral_mesh_3 out = assemble_mesh(m_.points, std::move(records), m_.patches, zones_.names, next_id_, region,
                                          m_.region_names, false);
    std::vector<std::pair<std::size_t, std::size_t> > old_to_new;
    for(std::size_t c = 0; c < apex_.size(); ++c)
      for(std::size_t k = first_[c]; k < first_[c + 1]; ++k) old_to_new.emplace_back(c, k);
    out.cell_zones = renumbered_cell_zones(m_.cell_zones, apex_.size(), old_to_new);
    Polyhedral_mesh_3::Cell_zone cones;     // to see them (ParaView) and measure them
    cones.name = "cones";
    for(std::size_t c = 0; c < apex_.size(); ++c)
      if(decomposed(c))
        for(std::size_t k = first_[c]; k < first_[c + 1]; ++k) cones.cells.push_back(k);
    if(!cones.cells.empty()) out.cell_zones.push_back(cones);
    if(stats) {
      stats->decomposed_cells = decomposed_;
      stats->cone_cells = cones_;
      stats->kept_groups = kept_;
    }
    return out;
  }

private:
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef std::vector<std::size_t> Loop;

  const Polyhedral_mesh_3& m_;
  std::vector<std::size_t> apex_;            // per cell: its apex point, or no_index
  std::vector<std::size_t> patch_;
  Face_zones_of_faces zones_;
  std::vector<std::size_t> cell_face_begin_; // decomposed cells' faces (CSR, all cells)
  std::vector<std::size_t> cell_faces_;
  std::vector<std::size_t> first_;           // new id of each old cell's first cell
  std::vector<std::size_t> cone_of_face_;    // per entry of cell_faces_: its cone, no_index through the apex
  std::size_t next_id_ = 0, decomposed_ = 0, cones_ = 0, kept_ = 0;

  bool decomposed(std::size_t c) const { return c != no_index && apex_[c] != no_index; }

  static bool contains(const Loop& l, std::size_t p) { return std::find(l.begin(), l.end(), p) != l.end(); }

  void collect_faces()
  {
    cell_face_begin_.assign(apex_.size() + 1, 0);
    auto each_side = [&](auto&& fn) {
      for(std::size_t f = 0; f < m_.faces.size(); ++f) {
        if(decomposed(m_.owner[f])) fn(m_.owner[f], f);
        if(f < m_.neighbour.size() && decomposed(m_.neighbour[f])) fn(m_.neighbour[f], f);
      }
    };
    each_side([&](std::size_t c, std::size_t) { ++cell_face_begin_[c + 1]; });
    for(std::size_t c = 0; c < apex_.size(); ++c) cell_face_begin_[c + 1] += cell_face_begin_[c];
    cell_faces_.resize(cell_face_begin_.back());
    std::vector<std::size_t> at(cell_face_begin_.begin(), cell_face_begin_.end() - 1);
    each_side([&](std::size_t c, std::size_t f) { cell_faces_[at[c]++] = f; });
  }

  // The cone of decomposed cell c over its face f (no_index: f holds the apex).
  std::size_t cone(std::size_t c, std::size_t f) const
  {
    for(std::size_t k = cell_face_begin_[c]; k < cell_face_begin_[c + 1]; ++k)
      if(cell_faces_[k] == f) return cone_of_face_[k];
    CGAL_error_msg("cone decomposition: a face is not one of its cell's");
  }

  // The cell that takes face f on the side of cell c (c itself if it is not decomposed).
  std::size_t cell_on(std::size_t c, std::size_t f) const
  {
    if(c == no_index) return no_index;
    return decomposed(c) ? cone(c, f) : first_[c];
  }

  void number_cones()
  {
    first_.assign(apex_.size() + 1, 0);
    cone_of_face_.assign(cell_faces_.size(), no_index);
    for(std::size_t c = 0; c < apex_.size(); ++c) {
      first_[c] = next_id_;
      if(!decomposed(c)) { ++next_id_; continue; }
      std::size_t bases = 0;
      for(std::size_t k = cell_face_begin_[c]; k < cell_face_begin_[c + 1]; ++k) {
        const std::size_t f = cell_faces_[k];
        if(contains(m_.faces[f], apex_[c])) continue;
        cone_of_face_[k] = next_id_++;
        ++bases;
      }
      if(bases == 0) CGAL_error_msg("cone decomposition: every face of a cell holds its apex");
      ++decomposed_;
      cones_ += bases;
    }
    first_[apex_.size()] = next_id_;
  }

  // The face of c other than f through the edge (a, b), or no_index.
  std::size_t across(std::size_t c, std::size_t f, std::size_t a, std::size_t b) const
  {
    for(std::size_t k = cell_face_begin_[c]; k < cell_face_begin_[c + 1]; ++k) {
      const std::size_t g = cell_faces_[k];
      if(g == f) continue;
      const Loop& l = m_.faces[g];
      for(std::size_t i = 0; i < l.size(); ++i) {
        const std::size_t x = l[i], y = l[(i + 1) % l.size()];
        if((x == a && y == b) || (x == b && y == a)) return g;
      }
    }
    return no_index;
  }

  // Whether the apex of c lies strictly inside c as seen from each face without it (exact
  // tests on the points): a cone of positive volume on every triangle of the face's fan.
  bool sees_its_bases(std::size_t c) const
  {
    auto P = [&](std::size_t i) { const auto& p = m_.points[i]; return K::Point_3(p[0], p[1], p[2]); };
    const K::Point_3 v = P(apex_[c]);
    bool holds_apex = false;
    for(std::size_t k = cell_face_begin_[c]; k < cell_face_begin_[c + 1]; ++k) {
      const Loop& l = m_.faces[cell_faces_[k]];
      if(contains(l, apex_[c])) { holds_apex = true; continue; }
      const Orientation inside = m_.owner[cell_faces_[k]] == c ? NEGATIVE : POSITIVE;
      const K::Point_3 o = P(l[0]);
      for(std::size_t i = 1; i + 1 < l.size(); ++i) {
        const K::Point_3 q = P(l[i]), r = P(l[i + 1]);
        if(!CGAL::collinear(o, q, r) && CGAL::orientation(o, q, r, v) != inside) return false;
      }
    }
    return holds_apex;
  }

  Mesh_face_record record(Loop points, std::size_t owner, std::size_t neighbour, std::size_t f) const
  {
    Mesh_face_record r;
    r.points = std::move(points);
    r.owner = owner;
    r.neighbour = neighbour;
    if(f == no_index) return r;     // a star face, inside a cell
    r.patch = patch_[f];
    if(neighbour != no_index) { r.zone = zones_.zone[f]; r.flip = zones_.flip[f]; }
    return r;
  }

  // A face of the mesh: whole, or as its fan from the apex of a cell it holds it for.
  void add_mesh_face(std::size_t f, std::vector<Mesh_face_record>& out) const
  {
    const Loop& l = m_.faces[f];
    const std::size_t o = m_.owner[f], n = f < m_.neighbour.size() ? m_.neighbour[f] : no_index;
    const bool fan_o = decomposed(o) && contains(l, apex_[o]);
    const bool fan_n = decomposed(n) && contains(l, apex_[n]);
    if(!fan_o && !fan_n) { out.push_back(record(l, cell_on(o, f), cell_on(n, f), f)); return; }
    const std::size_t v = fan_o ? apex_[o] : apex_[n];
    if(fan_o && fan_n && apex_[n] != v)
      CGAL_error_msg("cone decomposition: a face holds the apexes of both its cells");
    auto side = [&](std::size_t c, bool fan, std::size_t a, std::size_t b) {
      if(!fan) return cell_on(c, f);
      const std::size_t g = across(c, f, a, b);
      if(g == no_index) CGAL_error_msg("cone decomposition: a cell is not closed");
      return contains(m_.faces[g], v) ? no_index : cone(c, g);   // no_index: (v, a, b) is flat
    };
    for(std::size_t i = 0; i < l.size(); ++i) {
      const std::size_t a = l[i], b = l[(i + 1) % l.size()];
      if(a == v || b == v) continue;
      const std::size_t co = side(o, fan_o, a, b);
      const std::size_t cn = n == no_index ? no_index : side(n, fan_n, a, b);
      if((fan_o && co == no_index) || (fan_n && cn == no_index)) continue;
      out.push_back(record({v, a, b}, co, cn, f));
    }
  }

  // The star faces between the cones of cell c: the triangle (apex, base edge) where
  // the base's neighbour across that edge is a base too.
  void add_star_faces(std::size_t c, std::vector<Mesh_face_record>& out) const
  {
    const std::size_t v = apex_[c];
    for(std::size_t k = cell_face_begin_[c]; k < cell_face_begin_[c + 1]; ++k) {
      const std::size_t f = cell_faces_[k], me = cone_of_face_[k];
      if(me == no_index) continue;
      Loop l = m_.faces[f];
      if(m_.owner[f] != c) std::reverse(l.begin(), l.end());     // outward from c
      for(std::size_t i = 0; i < l.size(); ++i) {
        const std::size_t a = l[i], b = l[(i + 1) % l.size()];
        const std::size_t g = across(c, f, a, b);
        if(g == no_index) CGAL_error_msg("cone decomposition: a cell is not closed");
        if(contains(m_.faces[g], v)) continue;     // a fan triangle of g
        const std::size_t other = cone(c, g);
        if(me < other) out.push_back(record({b, a, v}, me, other, no_index));
      }
    }
  }
};

/// The cone groups of the split sites of `mesh`, their apexes made points of it: a site at
/// a model vertex is its cells' point there; a site on a concave model edge lies inside the
/// edge its two cells share with their faces on the two model faces (the ridge, bounding
/// the cut face between them), and becomes a point of the three faces there. A site whose
/// ridge is not one edge is left out (`skipped`).
inline std::vector<Cone_group> cone_groups(Polyhedral_mesh_3& mesh, const std::vector<Split_site>& sites,
                                           std::size_t& skipped)
{
  std::vector<std::size_t> group_of(mesh.number_of_cells, no_index);
  for(std::size_t g = 0; g < sites.size(); ++g)
    for(std::size_t c : sites[g].cells) group_of[c] = g;
  std::vector<std::vector<std::size_t> > faces(sites.size());
  for(std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const std::size_t o = group_of[mesh.owner[f]], n = f < mesh.neighbour.size() ? group_of[mesh.neighbour[f]] : no_index;
    if(o != no_index) faces[o].push_back(f);
    if(n != no_index && n != o) faces[n].push_back(f);
  }
  auto undirected = [](std::size_t a, std::size_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
  auto edges = [&](std::size_t f, auto&& fn) {
    const std::vector<std::size_t>& l = mesh.faces[f];
    for(std::size_t i = 0; i < l.size(); ++i) fn(undirected(l[i], l[(i + 1) % l.size()]), i);
  };
  std::vector<Cone_group> out;
  skipped = 0;
  for(std::size_t g = 0; g < sites.size(); ++g) {
    const Split_site& s = sites[g];
    Cone_group group;
    group.cells = s.cells;
    if(!s.on_edge) {     // the cells' point nearest the site
      double best = std::numeric_limits<double>::infinity();
      for(std::size_t f : faces[g])
        for(std::size_t p : mesh.faces[f]) {
          const auto& x = mesh.points[p];
          const double d = std::abs(x[0] - s.point[0]) + std::abs(x[1] - s.point[1]) + std::abs(x[2] - s.point[2]);
          if(d < best) { best = d; group.apex = p; }
        }
      out.push_back(group);
      continue;
    }
    std::vector<std::pair<std::size_t, std::size_t> > boundary, ridge;
    for(std::size_t f : faces[g])
      if(f >= mesh.neighbour.size()) edges(f, [&](std::pair<std::size_t, std::size_t> e, std::size_t) { boundary.push_back(e); });
    std::sort(boundary.begin(), boundary.end());
    for(std::size_t f : faces[g])
      if(f < mesh.neighbour.size() && group_of[mesh.owner[f]] == g && group_of[mesh.neighbour[f]] == g)
        edges(f, [&](std::pair<std::size_t, std::size_t> e, std::size_t) {
          if(std::binary_search(boundary.begin(), boundary.end(), e)) ridge.push_back(e);
        });
    std::sort(ridge.begin(), ridge.end());
    ridge.erase(std::unique(ridge.begin(), ridge.end()), ridge.end());
    if(ridge.size() != 1) { ++skipped; continue; }
    const std::array<double, 3> a = mesh.points[ridge[0].first], b = mesh.points[ridge[0].second];
    double t = 0, ab2 = 0;
    for(int i = 0; i < 3; ++i) { t += (s.point[i] - a[i]) * (b[i] - a[i]); ab2 += (b[i] - a[i]) * (b[i] - a[i]); }
    t = ab2 > 0 ? t / ab2 : -1;
    if(!(t > 0.01 && t < 0.99)) { ++skipped; continue; }
    group.apex = mesh.points.size();
    mesh.points.push_back({{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}});
    for(std::size_t f : faces[g]) {
      std::vector<std::size_t>& l = mesh.faces[f];
      for(std::size_t i = 0; i < l.size(); ++i)
        if(undirected(l[i], l[(i + 1) % l.size()]) == ridge[0]) { l.insert(l.begin() + std::ptrdiff_t(i + 1), group.apex); break; }
    }
    out.push_back(group);
  }
  return out;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONE_DECOMPOSITION_3_H
