// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_MESH_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_MESH_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/merge_cut_cells_3.h>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief What `clip_mesh()` did.
*/
struct Clip_statistics
{
  std::size_t kept_cells = 0;      ///< cells with a point strictly on the kept side
  std::size_t cut_cells = 0;       ///< of these, cells that reached across the plane and were cut
  std::size_t removed_cells = 0;   ///< cells with no point strictly on the kept side
  std::size_t cap_faces = 0;       ///< faces of the new patch
  std::size_t split_faces = 0;     ///< faces crossed more than twice, split into triangles first
  std::size_t split_cells = 0;     ///< cells added where the plane cut a (non-convex) cell in separate pieces
  std::size_t merged_cells = 0;    ///< cut cells merged into a neighbour, where `checkMesh` would reject one of their faces
  /// `Polyhedral_dual_mesh_3::clip()` of a mesh with a tetrahedral primal: what the cut of the
  /// tetrahedra did (the counts of cells above are then the dual's: kept, and fewer than before)
  Tetrahedral_clip_statistics tetrahedra;
};

namespace internal {

/// The clipping of one mesh by one plane: sides by exact predicates of `K`, crossing
/// points by exact constructions, rounded once.
template <class K>
class Mesh_clipper
{
  typedef typename K::Point_3 Point;
  typedef typename K::Plane_3 Plane;
  typedef Exact_predicates_exact_constructions_kernel EK;

public:
  Mesh_clipper(const Polyhedral_mesh_3& mesh, const Plane& plane, double snap)
    : mesh_(mesh), plane_(plane), exact_plane_(Cartesian_converter<K, EK>()(plane)), points_(mesh.points)
  {
    const double a = to_double(plane.a()), b = to_double(plane.b()), c = to_double(plane.c());
    normal_ = {{a, b, c}};
    offset_ = to_double(plane.d());
    const double length = std::sqrt(a * a + b * b + c * c);
    if(!(length > 0)) throw std::invalid_argument("clip: the plane has no normal");
    snap_ = snap < 0 ? 1e-12 * bounding_box_diagonal() : snap;
    snap_ *= length;     // compared with a x + b y + c z + d
    for(const std::array<double, 3>& p : points_) side_.push_back(side_of(p));
    cell_kept_.assign(mesh.number_of_cells, 0);
    cell_cut_.assign(mesh.number_of_cells, 0);
    for(std::size_t f = 0; f < mesh.faces.size(); ++f)
      for(std::size_t id : mesh.faces[f]) {
        mark(mesh.owner[f], side_[id]);
        if(f < mesh.neighbour.size()) mark(mesh.neighbour[f], side_[id]);
      }
  }

  Polyhedral_mesh_3 run(const std::string& patch_name, const std::string& patch_type, Clip_statistics& stats)
  {
    std::vector<Polyhedral_mesh_3::Patch> patches = mesh_.patches;
    std::size_t cap_patch = patches.size();
    for(std::size_t p = 0; p < patches.size(); ++p)
      if(patches[p].name == patch_name) cap_patch = p;
    if(cap_patch == patches.size()) add_patch(patches, patch_name, patch_type);
    else if(patches[cap_patch].type == "symmetryPlane") patches[cap_patch].type = "symmetry";   // now two planes

    std::vector<std::size_t> new_cell(mesh_.number_of_cells, no_index);
    std::vector<int> region;
    origin_.clear();
    for(std::size_t c = 0; c < mesh_.number_of_cells; ++c)
      if(cell_kept_[c]) {
        new_cell[c] = region.size();
        region.push_back(c < mesh_.cell_region.size() ? mesh_.cell_region[c] : 0);
        origin_.emplace_back(c, new_cell[c]);
      }
    stats.kept_cells = region.size();
    stats.removed_cells = mesh_.number_of_cells - region.size();
    records_.clear();

    const std::vector<std::size_t> patch_of = face_patches(mesh_);
    const Face_zones_of_faces zones(mesh_);

    std::vector<Mesh_face_record>& records = records_;
    cell_faces_.assign(mesh_.number_of_cells, std::vector<Cell_face>());
    for(std::size_t f = 0; f < mesh_.faces.size(); ++f)
    {
      const std::size_t own = mesh_.owner[f];
      const std::size_t nei = f < mesh_.neighbour.size() ? mesh_.neighbour[f] : no_index;
      std::vector<std::vector<std::size_t> > pieces;
      if(clip_face(mesh_.faces[f], pieces) > 1) {
        ++stats.split_faces;
        pieces.clear();
        for(const std::vector<std::size_t>& t : fan_triangles(mesh_.faces[f])) clip_face(t, pieces);
      }
      if(pieces.empty() && in_plane(mesh_.faces[f])) {   // kept by the cells that reach the kept side
        const bool own_kept = cell_kept_[own] != 0, nei_kept = nei != no_index && cell_kept_[nei] != 0;
        if(own_kept && nei_kept) pieces.push_back(mesh_.faces[f]);
        else if(own_kept || nei_kept) {
          Mesh_face_record r;
          r.points = mesh_.faces[f];
          r.owner = own_kept ? own : nei;
          if(!own_kept) std::reverse(r.points.begin(), r.points.end());
          r.patch = nei == no_index ? patch_of[f] : cap_patch;
          note_cell_face(r.owner, r.points, true, records.size());
          r.owner = new_cell[r.owner];
          records.push_back(r);
          continue;
        }
      }
      for(const std::vector<std::size_t>& piece : pieces)
      {
        CGAL_assertion(cell_kept_[own] && (nei == no_index || cell_kept_[nei]));
        Mesh_face_record r;
        r.points = piece;
        note_cell_face(own, piece, true, records.size());
        r.owner = new_cell[own];
        if(nei != no_index) {
          note_cell_face(nei, piece, false, records.size());
          r.neighbour = new_cell[nei];
          r.zone = zones.zone[f];
          r.flip = zones.flip[f];
        }
        else r.patch = patch_of[f];
        records.push_back(r);
      }
    }
    for(std::size_t c = 0; c < mesh_.number_of_cells; ++c)
      if(cell_kept_[c] && cell_cut_[c]) {
        ++stats.cut_cells;
        for(std::vector<std::size_t>& cap : caps_of_cell(c)) {
          Mesh_face_record r;
          r.points = std::move(cap);
          r.owner = new_cell[c];
          r.patch = cap_patch;
          note_cell_face(c, r.points, true, records.size());
          records.push_back(r);
          ++stats.cap_faces;
        }
        stats.split_cells += split_cell(c, region);
      }
    Polyhedral_mesh_3 out = assemble_mesh(points_, records, patches, zones.names, region.size(), region, mesh_.region_names, true);
    out.cell_zones = renumbered_cell_zones(mesh_.cell_zones, mesh_.number_of_cells, origin_);
    return out;
  }

private:
  // -1: kept side, 0: on the plane (or within the snap distance of it), 1: removed side
  int side_of(const std::array<double, 3>& p) const
  {
    const int side = int(plane_.oriented_side(Point(p[0], p[1], p[2])));
    if(side != 0 && snap_ > 0 && std::abs(normal_[0] * p[0] + normal_[1] * p[1] + normal_[2] * p[2] + offset_) <= snap_)
      return 0;
    return side;
  }

  double bounding_box_diagonal() const
  {
    if(points_.empty()) return 0;
    std::array<double, 3> lo = points_[0], hi = points_[0];
    for(const std::array<double, 3>& p : points_)
      for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], p[i]); hi[i] = std::max(hi[i], p[i]); }
    return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  }

  void mark(std::size_t c, int side)
  {
    if(side < 0) cell_kept_[c] = 1;
    if(side > 0) cell_cut_[c] = 1;
  }

  bool in_plane(const std::vector<std::size_t>& face) const
  {
    return std::all_of(face.begin(), face.end(), [&](std::size_t id) { return side_[id] == 0; });
  }

  // The point where edge (a, b), with points strictly on either side, crosses the plane:
  // constructed exactly, rounded once, shared by every face of the edge.
  std::size_t crossing(std::size_t a, std::size_t b)
  {
    if(b < a) std::swap(a, b);
    const auto found = crossings_.find(std::make_pair(a, b));
    if(found != crossings_.end()) return found->second;
    const typename EK::Plane_3& h = exact_plane_;
    const typename EK::Point_3 p(points_[a][0], points_[a][1], points_[a][2]), q(points_[b][0], points_[b][1], points_[b][2]);
    const typename EK::FT sp = h.a() * p.x() + h.b() * p.y() + h.c() * p.z() + h.d();
    const typename EK::FT sq = h.a() * q.x() + h.b() * q.y() + h.c() * q.z() + h.d();
    const typename EK::FT t = sp / (sp - sq);
    std::array<double, 3> x;
    for(int i = 0; i < 3; ++i) {
      typename EK::FT xi = p[i] + t * (q[i] - p[i]);
      exact(xi);
      x[i] = to_double(xi);
    }
    points_.push_back(x);
    side_.push_back(0);     // on the plane, as constructed (its rounding is not a side)
    crossings_.emplace(std::make_pair(a, b), points_.size() - 1);
    return points_.size() - 1;
  }

  // The parts of `face` on the kept side (each with a point strictly there), appended to
  // `pieces`; returns their number. A face wholly on the kept side is one piece.
  std::size_t clip_face(const std::vector<std::size_t>& face, std::vector<std::vector<std::size_t> >& pieces)
  {
    const std::size_t n = face.size();
    std::size_t first_removed = n;
    bool any_kept = false;
    for(std::size_t i = 0; i < n; ++i) {
      if(side_[face[i]] > 0 && first_removed == n) first_removed = i;
      if(side_[face[i]] < 0) any_kept = true;
    }
    if(!any_kept) return 0;
    if(first_removed == n) { pieces.push_back(face); return 1; }
    std::size_t count = 0;
    std::vector<std::size_t> run;
    bool run_kept = false;
    auto close_run = [&] {
      if(run_kept) { pieces.push_back(run); ++count; }
      run.clear();
      run_kept = false;
    };
    for(std::size_t k = 1; k <= n; ++k) {     // from just after a removed point, round to it
      const std::size_t a = face[(first_removed + k - 1) % n], b = face[(first_removed + k) % n];
      if(side_[a] * side_[b] < 0) run.push_back(crossing(a, b));
      if(side_[b] > 0) close_run();
      else { run.push_back(b); if(side_[b] < 0) run_kept = true; }
    }
    CGAL_assertion(run.empty());
    return count;
  }

  // The triangles from the average point of `face` to its edges (OpenFOAM's own
  // decomposition of a face), for a face that the plane crosses more than twice.
  std::vector<std::vector<std::size_t> > fan_triangles(const std::vector<std::size_t>& face)
  {
    std::array<double, 3> centre{{0, 0, 0}};
    for(std::size_t id : face) for(int i = 0; i < 3; ++i) centre[i] += points_[id][i] / double(face.size());
    points_.push_back(centre);
    side_.push_back(side_of(centre));
    const std::size_t m = points_.size() - 1;
    std::vector<std::vector<std::size_t> > triangles;
    for(std::size_t i = 0; i < face.size(); ++i) triangles.push_back({face[i], face[(i + 1) % face.size()], m});
    return triangles;
  }

  // A face of a cut cell, oriented out of it, and the record that holds it (as owner or neighbour).
  struct Cell_face
  {
    std::vector<std::size_t> loop;
    std::size_t record;
    bool as_owner;
  };

  void note_cell_face(std::size_t c, const std::vector<std::size_t>& face, bool outward, std::size_t record)
  {
    if(!cell_cut_[c]) return;
    cell_faces_[c].push_back(Cell_face{face, record, outward});
    if(!outward) std::reverse(cell_faces_[c].back().loop.begin(), cell_faces_[c].back().loop.end());
  }

  // Gives each connected piece (through shared edges) of cut cell c but the first a cell
  // of its own, at the end, in c's region; returns the number of cells added.
  std::size_t split_cell(std::size_t c, std::vector<int>& region)
  {
    std::vector<std::size_t> piece;
    const std::size_t n = pieces_of_cell(c, piece);
    if(n < 2) return 0;
    const Cell_face& first = cell_faces_[c][0];     // piece 0 keeps the cell's number
    std::vector<std::size_t> cell_of_piece(n, first.as_owner ? records_[first.record].owner : records_[first.record].neighbour);
    for(std::size_t i = 0; i < n; ++i)
      if(i != 0) {
        cell_of_piece[i] = region.size();
        region.push_back(region[cell_of_piece[0]]);
        origin_.emplace_back(c, cell_of_piece[i]);
      }
    for(std::size_t k = 0; k < cell_faces_[c].size(); ++k) {
      const Cell_face& f = cell_faces_[c][k];
      (f.as_owner ? records_[f.record].owner : records_[f.record].neighbour) = cell_of_piece[piece[k]];
    }
    return n - 1;
  }

  // The new faces of a cut cell: the loops of the edges that its clipped faces use once,
  // which all lie in the plane, reversed (so they point out of the cell, to the removed side).
  std::vector<std::vector<std::size_t> > caps_of_cell(std::size_t c)
  {
    std::map<std::pair<std::size_t, std::size_t>, int> uses;
    for(const Cell_face& cf : cell_faces_[c]) {
      const std::vector<std::size_t>& f = cf.loop;
      for(std::size_t i = 0; i < f.size(); ++i) {
        const std::size_t a = f[i], b = f[(i + 1) % f.size()];
        auto reverse = uses.find(std::make_pair(b, a));
        if(reverse != uses.end() && reverse->second > 0) { if(--reverse->second == 0) uses.erase(reverse); }
        else ++uses[std::make_pair(a, b)];
      }
    }
    std::map<std::size_t, std::size_t> next;     // the cap runs against the open edges
    for(const auto& e : uses) {
      if(e.second != 1 || side_[e.first.first] != 0 || side_[e.first.second] != 0 || next.count(e.first.second))
        throw std::runtime_error("clip: the cut of cell " + std::to_string(c)
                                 + " is not closed by one section in the plane (a non-manifold cell?)");
      next[e.first.second] = e.first.first;
    }
    std::vector<std::vector<std::size_t> > caps;
    while(!next.empty()) {
      std::vector<std::size_t> loop;
      std::size_t at = next.begin()->first;
      while(next.count(at)) {
        loop.push_back(at);
        const std::size_t to = next[at];
        next.erase(at);
        at = to;
      }
      if(at != loop.front() || loop.size() < 3)
        throw std::runtime_error("clip: the section of cell " + std::to_string(c) + " by the plane is not a closed polygon");
      caps.push_back(loop);
    }
    for(const std::vector<std::size_t>& cap : caps)
      if(!(dot_normal(cap) > 0))
        throw std::runtime_error("clip: the section of cell " + std::to_string(c)
                                 + " by the plane has a hole (a non-convex cell); move the plane a little");
    return caps;
  }

  // The plane's normal dotted with the area vector of `loop` (in the plane).
  double dot_normal(const std::vector<std::size_t>& loop) const
  {
    std::array<double, 3> area{{0, 0, 0}};
    const std::array<double, 3>& o = points_[loop[0]];
    for(std::size_t i = 1; i + 1 < loop.size(); ++i) {
      const std::array<double, 3>& p = points_[loop[i]];
      const std::array<double, 3>& q = points_[loop[i + 1]];
      const double u[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]}, w[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
      area[0] += u[1] * w[2] - u[2] * w[1];
      area[1] += u[2] * w[0] - u[0] * w[2];
      area[2] += u[0] * w[1] - u[1] * w[0];
    }
    return to_double(plane_.a()) * area[0] + to_double(plane_.b()) * area[1] + to_double(plane_.c()) * area[2];
  }

  // The connected pieces (through shared edges) of the faces of cut cell c: `piece[k]` is
  // that of its face k; returns their number.
  std::size_t pieces_of_cell(std::size_t c, std::vector<std::size_t>& piece) const
  {
    const std::vector<Cell_face>& all = cell_faces_[c];
    std::vector<std::size_t> parent(all.size());
    for(std::size_t i = 0; i < parent.size(); ++i) parent[i] = i;
    auto root = [&](std::size_t i) { while(parent[i] != i) i = parent[i] = parent[parent[i]]; return i; };
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> first_face;
    for(std::size_t k = 0; k < all.size(); ++k)
      for(std::size_t i = 0; i < all[k].loop.size(); ++i) {
        std::size_t a = all[k].loop[i], b = all[k].loop[(i + 1) % all[k].loop.size()];
        if(b < a) std::swap(a, b);
        const auto e = first_face.emplace(std::make_pair(a, b), k);
        if(!e.second) parent[root(k)] = root(e.first->second);
      }
    std::vector<std::size_t> number(all.size(), no_index);
    std::size_t n = 0;
    piece.resize(all.size());
    for(std::size_t k = 0; k < all.size(); ++k) {
      const std::size_t r = root(k);
      if(number[r] == no_index) number[r] = n++;
      piece[k] = number[r];
    }
    return n;
  }

  const Polyhedral_mesh_3& mesh_;
  Plane plane_;
  typename EK::Plane_3 exact_plane_;     // the crossing points' constructions
  std::array<double, 3> normal_;
  double offset_ = 0, snap_ = 0;
  std::vector<std::array<double, 3> > points_;
  std::vector<int> side_;
  std::vector<char> cell_kept_, cell_cut_;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> crossings_;
  std::vector<std::vector<Cell_face> > cell_faces_;
  std::vector<Mesh_face_record> records_;
  std::vector<std::pair<std::size_t, std::size_t> > origin_;   // (old cell, new cell): what the zones follow
};

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The volume, on the negative side of the plane a x + b y + c z + d = 0, of the solids
bounded by the closed `triangles` (indices into `points`, oriented outward; e.g. the four
faces of every tetrahedron of a mesh): each triangle's part on that side, in double
precision, seen from a point of the plane near them (the cut adds nothing from there). What
`clip_mesh()` should keep of a mesh of those solids.
*/
inline double volume_on_negative_side(const std::vector<std::array<double, 3> >& points,
                                      const std::vector<std::array<std::size_t, 3> >& triangles,
                                      const std::array<double, 4>& plane)
{
  const double nn = plane[0] * plane[0] + plane[1] * plane[1] + plane[2] * plane[2];
  auto side = [&](const std::array<double, 3>& p) { return plane[0] * p[0] + plane[1] * p[1] + plane[2] * p[2] + plane[3]; };
  // a point of the plane near the solids (the first point projected): far from the
  // origin, products of coordinates stay of the model's size
  std::array<double, 3> o{{0, 0, 0}};
  if(!points.empty()) {
    const double s0 = side(points[0]) / nn;
    for(int i = 0; i < 3; ++i) o[std::size_t(i)] = points[0][std::size_t(i)] - s0 * plane[std::size_t(i)];
  }
  auto cone = [&](const std::array<double, 3>& p, const std::array<double, 3>& q, const std::array<double, 3>& r) {
    const double u[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]}, v[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]},
                 w[3] = {r[0] - o[0], r[1] - o[1], r[2] - o[2]};
    return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) + u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  };
  double volume = 0;
  for(const std::array<std::size_t, 3>& t : triangles) {
    std::vector<std::array<double, 3> > kept;     // the triangle clipped to the negative side
    for(int i = 0; i < 3; ++i) {
      const std::array<double, 3>& p = points[t[i]];
      const std::array<double, 3>& q = points[t[(i + 1) % 3]];
      const double sp = side(p), sq = side(q);
      if(sp <= 0) kept.push_back(p);
      if((sp < 0 && sq > 0) || (sp > 0 && sq < 0)) {
        const double x = sp / (sp - sq);
        kept.push_back({{p[0] + x * (q[0] - p[0]), p[1] + x * (q[1] - p[1]), p[2] + x * (q[2] - p[2])}});
      }
    }
    for(std::size_t i = 1; i + 1 < kept.size(); ++i) volume += cone(kept[0], kept[i], kept[i + 1]);
  }
  return volume;
}

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The volume of the tetrahedra of `tets` on the negative side of the plane: the
`volume_on_negative_side()` of their faces, each tetrahedron oriented by the exact
orientation predicate.
*/
inline double volume_on_negative_side(const Tetrahedral_mesh_3& tets, const std::array<double, 4>& plane)
{
  std::vector<std::array<std::size_t, 3> > faces;
  faces.reserve(4 * tets.tetrahedra.size());
  for(std::array<std::size_t, 4> c : tets.tetrahedra) {
    auto p = [&](int i) { return Epick::Point_3(tets.points[c[i]][0], tets.points[c[i]][1], tets.points[c[i]][2]); };
    if(orientation(p(0), p(1), p(2), p(3)) == NEGATIVE) std::swap(c[0], c[1]);
    faces.push_back({{c[0], c[2], c[1]}});
    faces.push_back({{c[0], c[1], c[3]}});
    faces.push_back({{c[1], c[2], c[3]}});
    faces.push_back({{c[0], c[3], c[2]}});
  }
  return volume_on_negative_side(tets.points, faces, plane);
}

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Returns the part of `mesh` on the negative side of `plane` (where
a x + b y + c z + d < 0, as `Polygon_mesh_processing::clip()` keeps it); the cut faces
form the patch `patch_name`.

Which side a point lies on is decided exactly (`Kernel::Plane_3::oriented_side()` on the
double coordinates), except that a point nearer the plane than `snap` counts as on it
(default, `snap < 0`: 1e-12 of the mesh's bounding-box diagonal; 0: exact sides only):
a mesh made symmetric carries the rounding of its generator on its symmetry plane
(y = -3.6e-15 for y = 0), and cutting there would leave faces of zero area. A cell with a point strictly on the kept side is kept; a cell with
points on both sides is cut: its faces are clipped, each edge that crosses the plane gets
the exact crossing point (constructed with exact rationals, rounded once, shared by all
faces of the edge), and the loop of its clipped faces' open edges, in the plane, becomes
its new face in `patch_name` (appended as a new patch of type `patch_type`, or to the
patch of that name; a `symmetryPlane` patch that gets a second plane's faces becomes a
`symmetry` patch). A face that lies in the plane between a kept and a removed cell joins
that patch too. A face (non-planar) that the plane crosses more than twice is first split
into the triangles from its average point to its edges, OpenFOAM's own decomposition.
Cells, regions, the other patches and the face zones keep their order; the cells' volumes
sum to the volume of the part of `mesh` on the kept side, and a convex cell stays convex.

If `merge_rejected_cells`, a cut cell with a face that OpenFOAM's `checkMesh` would reject
(a pyramid inside out, or skewness above 3.75; small pieces of non-convex cells next to
their whole neighbours) is then merged into a neighbour of its region: across that face,
or across its largest face where that face is on the boundary or in a face zone. The faces
between the two go, no point moves (the volume and the patches stay as they are), the cell
numbers after it shift down, and the merged cell need not be convex
(`Clip_statistics::merged_cells`). A cut of convex cells that leaves no such face merges
nothing.

\throws std::runtime_error if the plane cuts a (non-convex) cell in several separate
sections.
*/
template <class Kernel>
Polyhedral_mesh_3 clip_mesh(const Polyhedral_mesh_3& mesh, const typename Kernel::Plane_3& plane,
                            const std::string& patch_name = "symmetry", const std::string& patch_type = "symmetryPlane",
                            Clip_statistics* statistics = nullptr, double snap = -1, bool merge_rejected_cells = true)
{
  Clip_statistics stats;
  internal::Mesh_clipper<Kernel> clipper(mesh, plane, snap);
  Polyhedral_mesh_3 result = clipper.run(patch_name, patch_type, stats);
  if(merge_rejected_cells) {
    std::vector<char> cut(result.number_of_cells, 0);    // the cells with a face on the plane
    for(const Polyhedral_mesh_3::Patch& p : result.patches)
      if(p.name == patch_name)
        for(std::size_t f = p.start; f < p.start + p.size; ++f) cut[result.owner[f]] = 1;
    stats.merged_cells = internal::Cut_cell_merger(result, std::move(cut), 3.75).run();
  }
  if(statistics != nullptr) *statistics = stats;
  return result;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_CLIP_MESH_H
