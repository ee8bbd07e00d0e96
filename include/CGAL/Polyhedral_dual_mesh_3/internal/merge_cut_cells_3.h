// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_MERGE_CUT_CELLS_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_MERGE_CUT_CELLS_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Merges the cells a plane cut (`candidate`) that have a face OpenFOAM's `checkMesh`
/// would reject (a pyramid inside out, or skewness above `max_skewness`) into neighbours
/// of the same region: one of them, or all those across its failing faces, whichever
/// leaves the fewest of the cells' faces failing (and only if fewer than before). The faces between the two go; no point moves, so the mesh
/// stays conforming and its volume is unchanged; faces in a face zone are never removed.
/// The smaller cell of a failing face is merged (small cut pieces of non-convex cells are
/// what fail), else the larger; the merges of a round touch disjoint neighbourhoods, and rounds go on until
/// no merge helps.
/// The merged cells need not be convex.
class Cut_cell_merger
{
public:
  Cut_cell_merger(Polyhedral_mesh_3& mesh, std::vector<char> candidate, double max_skewness)
    : m_(mesh), candidate_(std::move(candidate)), max_skewness_(max_skewness)
  {}

  /// the number of cells merged into another
  std::size_t run(int rounds = 8)
  {
    std::size_t merged = 0;
    for(int round = 0; round < rounds; ++round) {
      measure();
      const std::size_t n = merge_round();
      if(n == 0) break;
      merged += n;
    }
    return merged;
  }

private:
  bool internal(std::size_t f) const { return f < m_.neighbour.size(); }

  void measure()
  {
    const Faces_of_cells cf(m_);
    start_.assign(cf.start.begin(), cf.start.end());
    face_.assign(cf.face.begin(), cf.face.end());
    geometry_.resize(m_.faces.size());
    for(std::size_t f = 0; f < m_.faces.size(); ++f) geometry_[f] = foam_face_geometry(m_.points, m_.faces[f]);
    centre_.resize(m_.number_of_cells);
    volume_.resize(m_.number_of_cells);
    for(std::size_t c = 0; c < m_.number_of_cells; ++c) {
      std::vector<Foam_face_geometry> g;
      std::vector<char> owned;
      for(std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
        g.push_back(geometry_[face_[k]]);
        owned.push_back(m_.owner[face_[k]] == c);
      }
      const std::pair<Foam_vec, double> cv = foam_cell_centre_and_volume(g, owned);
      centre_[c] = cv.first;
      volume_[c] = cv.second;
    }
    zoned_.assign(m_.faces.size(), 0);
    for(const Polyhedral_mesh_3::Face_zone& z : m_.face_zones) for(std::size_t f : z.faces) zoned_[f] = 1;
  }

  bool face_ok(std::size_t f) const { return foam_face_ok(m_, f, centre_, max_skewness_); }

  int region(std::size_t c) const { return c < m_.cell_region.size() ? m_.cell_region[c] : 0; }

  // Whether cell `c` may merge with the cell across internal face `f`.
  bool mergeable(std::size_t f, std::size_t c) const
  {
    const std::size_t other = m_.owner[f] == c ? m_.neighbour[f] : m_.owner[f];
    return !zoned_[f] && region(other) == region(c);
  }

  std::size_t other(std::size_t f, std::size_t c) const { return m_.owner[f] == c ? m_.neighbour[f] : m_.owner[f]; }

  typedef std::vector<std::size_t> Cells;

  bool in(const Cells& cells, std::size_t c) const { return std::find(cells.begin(), cells.end(), c) != cells.end(); }

  // The faces of `cells` but those between two of them, and which the cells own.
  void merged_faces(const Cells& cells, std::vector<std::size_t>& faces, std::vector<char>& owned) const
  {
    for(std::size_t c : cells)
      for(std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::size_t f = face_[k];
        const bool own = in(cells, m_.owner[f]);
        if(internal(f) && own && in(cells, m_.neighbour[f])) continue;
        if(std::find(faces.begin(), faces.end(), f) != faces.end()) continue;
        faces.push_back(f);
        owned.push_back(own);
      }
  }

  // How many faces of `cells` fail now, and how many of the merged cell's would.
  std::pair<std::size_t, std::size_t> failures(const Cells& cells) const
  {
    std::vector<std::size_t> before;
    for(std::size_t c : cells) before.insert(before.end(), face_.begin() + std::ptrdiff_t(start_[c]), face_.begin() + std::ptrdiff_t(start_[c + 1]));
    std::sort(before.begin(), before.end());
    before.erase(std::unique(before.begin(), before.end()), before.end());
    std::size_t failing_before = 0;
    for(std::size_t f : before) failing_before += face_ok(f) ? 0 : 1;

    std::vector<std::size_t> after;
    std::vector<char> owned;
    merged_faces(cells, after, owned);
    std::vector<Foam_face_geometry> g;
    for(std::size_t f : after) g.push_back(geometry_[f]);
    const Foam_vec centre = foam_cell_centre(g, owned);
    std::size_t failing_after = 0;
    for(std::size_t k = 0; k < after.size(); ++k) {
      const std::size_t f = after[k];
      bool ok;
      if(!internal(f)) ok = foam_boundary_face_ok(m_.points, m_.faces[f], centre, max_skewness_);
      else if(owned[k]) ok = foam_internal_face_ok(m_.points, m_.faces[f], centre, centre_[m_.neighbour[f]], max_skewness_);
      else ok = foam_internal_face_ok(m_.points, m_.faces[f], centre_[m_.owner[f]], centre, max_skewness_);
      failing_after += ok ? 0 : 1;
    }
    return {failing_before, failing_after};
  }

  // The cells `c` is best merged with: one neighbour, or all those across its failing
  // faces, whichever leaves the fewest failing faces, if fewer than now; empty if none.
  Cells best_merge(std::size_t c, const std::vector<char>& busy) const
  {
    Cells across_failing;
    std::vector<Cells> options;
    for(std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
      const std::size_t f = face_[k];
      if(!internal(f) || !mergeable(f, c) || busy[other(f, c)]) continue;
      const std::size_t o = other(f, c);
      if(!face_ok(f) && !in(across_failing, o)) across_failing.push_back(o);
      if(std::none_of(options.begin(), options.end(), [&](const Cells& x) { return x[1] == o; })) options.push_back({c, o});
    }
    if(across_failing.size() > 1) {
      options.push_back({c});
      options.back().insert(options.back().end(), across_failing.begin(), across_failing.end());
    }
    Cells best;
    std::size_t fewest = std::size_t(-1);
    for(const Cells& x : options) {
      const std::pair<std::size_t, std::size_t> n = failures(x);
      if(n.second < n.first && n.second < fewest) { fewest = n.second; best = x; }
    }
    return best;
  }

  // Marks `c` and the cells next to it: no other merge this round changes what `failures()` saw.
  void freeze_around(std::size_t c, std::vector<char>& busy) const
  {
    busy[c] = 1;
    for(std::size_t k = start_[c]; k < start_[c + 1]; ++k)
      if(internal(face_[k])) busy[other(face_[k], c)] = 1;
  }

  std::size_t merge_round()
  {
    std::vector<std::size_t> into(m_.number_of_cells, no_index);
    std::vector<char> busy(m_.number_of_cells, 0);     // merging or next to a merge in this round
    std::size_t merged = 0;
    for(std::size_t f = 0; f < m_.faces.size(); ++f) {
      if(face_ok(f)) continue;
      const std::size_t own = m_.owner[f], nei = internal(f) ? m_.neighbour[f] : no_index;
      std::size_t small = candidate_[own] ? own : no_index;
      std::size_t large = nei != no_index && candidate_[nei] ? nei : no_index;
      if(small == no_index || (large != no_index && volume_[large] < volume_[small])) std::swap(small, large);
      if(small == no_index) continue;
      Cells cells;
      for(std::size_t c : {small, large})     // the smaller cell's merges first, then the larger's
        if(cells.empty() && c != no_index && !busy[c]) cells = best_merge(c, busy);
      if(cells.empty()) continue;
      const std::size_t keep = *std::max_element(cells.begin(), cells.end(),
                                                 [&](std::size_t a, std::size_t b) { return volume_[a] < volume_[b]; });
      for(std::size_t c : cells) {
        if(c != keep) { into[c] = keep; ++merged; }
        freeze_around(c, busy);
      }
    }
    if(merged > 0) rebuild(into);
    return merged;
  }

  // The mesh with each cell `c` whose `into[c]` is set merged into that cell.
  void rebuild(const std::vector<std::size_t>& into)
  {
    std::vector<std::size_t> group(m_.number_of_cells, no_index);
    std::vector<int> regions;
    std::vector<char> candidate;
    for(std::size_t c = 0; c < m_.number_of_cells; ++c)
      if(into[c] == no_index) {
        group[c] = regions.size();
        regions.push_back(region(c));
        candidate.push_back(candidate_[c]);
      }
    for(std::size_t c = 0; c < m_.number_of_cells; ++c)
      if(into[c] != no_index) {
        group[c] = group[into[c]];
        candidate[group[c]] = 1;
      }
    const std::vector<std::size_t> patch_of = face_patches(m_);
    const Face_zones_of_faces zones(m_);
    std::vector<Mesh_face_record> records;
    records.reserve(m_.faces.size());
    for(std::size_t f = 0; f < m_.faces.size(); ++f) {
      Mesh_face_record r;
      r.owner = group[m_.owner[f]];
      if(internal(f)) {
        r.neighbour = group[m_.neighbour[f]];
        if(r.neighbour == r.owner) continue;
        r.zone = zones.zone[f];
        r.flip = zones.flip[f];
      }
      else r.patch = patch_of[f];
      r.points = m_.faces[f];
      records.push_back(std::move(r));
    }
    std::vector<std::pair<std::size_t, std::size_t> > old_to_new;
    for(std::size_t c = 0; c < m_.number_of_cells; ++c) old_to_new.emplace_back(c, group[c]);
    std::vector<Polyhedral_mesh_3::Cell_zone> cell_zones = renumbered_cell_zones(m_.cell_zones, m_.number_of_cells, old_to_new);
    m_ = assemble_mesh(m_.points, std::move(records), m_.patches, zones.names, regions.size(),
                       m_.cell_region.empty() ? std::vector<int>() : regions, m_.region_names, false);
    m_.cell_zones = std::move(cell_zones);
    candidate_ = std::move(candidate);
  }

  Polyhedral_mesh_3& m_;
  std::vector<char> candidate_;
  double max_skewness_;
  std::vector<std::size_t> start_, face_;
  std::vector<Foam_face_geometry> geometry_;
  std::vector<Foam_vec> centre_;
  std::vector<double> volume_;
  std::vector<char> zoned_;
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_MERGE_CUT_CELLS_3_H
