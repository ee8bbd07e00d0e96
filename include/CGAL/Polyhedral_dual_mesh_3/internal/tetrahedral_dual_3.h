// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_DUAL_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_DUAL_3_H

// The paper's Algorithm I: the dual of a classified tetrahedral mesh.
//
// Dual vertices: the centroid of every tetrahedron and surface triangle, the midpoint of
// every surface edge, and the surface vertices where model edges meet or bend; where a
// dual face would turn backwards about its edge between two tetrahedra's centroids, the
// centroid of the face between them (the dual edge is then bent through it, in the dual
// faces of all three edges of that face). Circumcentres where they lie in their
// tetrahedron's neighbourhood, centroids elsewhere (as the paper's Algorithm I allows)
// were tried on unweighted meshes: mixed, they gave max non-orthogonality 55-75 degrees
// against 45-47 with centroids alone on the shared gmsh meshes, and 80 against 76 on a
// TetGen Delaunay mesh. A mesh with weights (a regular triangulation: Mesh_3's) gets its
// power diagram instead: orthocentres, the surface triangles' orthocentres and the edges'
// radical points, wherever they fit (power_dual_points_3.h, unfold_power_sectors()).
// Dual faces: one per sector of the tetrahedra around
// an edge (between two surface faces, or all of them), and on the surface, per cell
// and vertex, one per fan of surface triangles between model edges (one per triangle
// where the fan is not planar, so that the boundary faces lie on the input triangles
// and the cells' volume is the tetrahedra's).

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/power_dual_points_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetrahedral_mesh_topology_3.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

class Tetrahedral_dual_3
{
  typedef Tetrahedral_mesh_topology_3 Topology;
  typedef Topology::K K;
  typedef Topology::Point Point;
  static constexpr std::size_t none = Topology::none;

public:
  explicit Tetrahedral_dual_3(const Topology& topology) : m_(topology) {}

  std::size_t face_centroids = 0;   ///< centroids of faces between tetrahedra put in to unfold a dual face
  std::size_t orthocentres = 0;     ///< tetrahedra whose dual vertex is their orthocentre (a power diagram vertex)

  Polyhedral_mesh_3 build()
  {
    place_dual_points();
    std::vector<Mesh_face_record> records;
    add_edge_faces(records);
    std::vector<Point>().swap(tet_point_);
    std::vector<std::size_t>().swap(interior_face_point_);
    add_surface_faces(records);
    std::vector<Polyhedral_mesh_3::Patch> patches;
    for(const std::string& name : m_.patch_names) add_patch(patches, name, "");
    return assemble_mesh(points_, std::move(records), patches, m_.patch_names, m_.cell_region.size(), m_.cell_region,
                         m_.region_names, true);
  }

private:
  const Topology& m_;
  std::vector<std::array<double, 3> > points_;
  std::size_t face_point0_ = 0, edge_point0_ = 0, vertex_point0_ = 0;

  static std::array<double, 3> coordinates(const Point& p) { return {{p.x(), p.y(), p.z()}}; }

  // --- dual vertices ------------------------------------------------------

  std::vector<Point> tet_point_;
  std::vector<char> is_orthocentre_, face_is_power_, edge_is_power_;
  mutable std::vector<Point> loop_;   // is_power_face()'s buffer

  const Point& tet_point(std::size_t t) const { return tet_point_[t]; }
  bool with_weights() const { return !m_.weights.empty(); }   // the power diagram where it fits
  const Point& point(std::size_t v) const { return m_.points[v]; }
  Point face_point(std::size_t i) const
  {
    const std::array<double, 3>& p = points_[face_point0_ + i];
    return Point(p[0], p[1], p[2]);
  }

  Point tet_centroid(std::size_t t) const
  {
    const std::array<std::size_t, 4>& v = m_.tets[t];
    return CGAL::centroid(point(v[0]), point(v[1]), point(v[2]), point(v[3]));
  }

  // points_: tetrahedra, surface faces, cut faces, surface edges, then every vertex
  // (unused ones are dropped by the assembly). With weights, the power diagram's points
  // where they fit (see power_dual_points_3.h), else centroids and midpoints.
  void place_dual_points()
  {
    const std::size_t T = m_.tets.size();
    const bool power = with_weights();
    const Power_dual_points_3 powers(m_);
    tet_point_.resize(T);
    is_orthocentre_.assign(T, 0);
    for(std::size_t t = 0; t < T; ++t) {
      tet_point_[t] = tet_centroid(t);
      if(!power) continue;
      const Point o = powers.tetrahedron_point(t);
      if(powers.fits(t, o)) { tet_point_[t] = o; is_orthocentre_[t] = 1; }
    }
    points_.reserve(T + m_.surface.size() + m_.cut_faces.size() + m_.surface_edges + m_.points.size());
    for(std::size_t t = 0; t < T; ++t) points_.push_back(coordinates(tet_point_[t]));
    face_point0_ = points_.size();
    auto add_face_point = [&](std::size_t tf, bool use_power) {
      const std::array<std::size_t, 3> f = m_.outward_face(tf);
      bool is_power = false;
      points_.push_back(coordinates(use_power ? powers.face_point(f, is_power)
                                              : CGAL::centroid(point(f[0]), point(f[1]), point(f[2]))));
      face_is_power_.push_back(char(is_power));
    };
    for(const Tet_surface_face& s : m_.surface) add_face_point(s.side[0], power);
    for(std::size_t tf : m_.cut_faces) add_face_point(tf, false);
    edge_point0_ = points_.size();
    points_.resize(points_.size() + m_.surface_edges);
    edge_is_power_.assign(m_.surface_edges, 0);
    for(std::size_t e = 0; e < m_.edges.size(); ++e)
      if(m_.surface_edge_index[e] != none) {
        const std::size_t a = m_.edges[e][0], b = m_.edges[e][1];
        bool is_power = false;
        points_[edge_point0_ + m_.surface_edge_index[e]] =
          coordinates(power ? powers.edge_point(a, b, is_power) : CGAL::midpoint(point(a), point(b)));
        edge_is_power_[m_.surface_edge_index[e]] = char(is_power);
      }
    vertex_point0_ = points_.size();
    for(const Point& p : m_.points) points_.push_back(coordinates(p));
    if(power) unfold_power_sectors();
    for(std::size_t t = 0; t < T; ++t) orthocentres += std::size_t(is_orthocentre_[t]);
  }

  std::size_t edge_point(std::size_t a, std::size_t b) const
  {
    return edge_point0_ + m_.surface_edge_index[m_.edge_id(a, b)];
  }

  // --- faces of the edges ------------------------------------------------

  // Around edge (a, b) in tet t: the local faces to the next tet (counterclockwise about
  // b - a) and to the previous one.
  std::pair<std::size_t, std::size_t> turn_faces(std::size_t t, std::size_t a, std::size_t b) const
  {
    const std::size_t la = m_.local_index(t, a), lb = m_.local_index(t, b);
    std::size_t k = 0;
    while(k == la || k == lb) ++k;
    std::size_t l = 6 - la - lb - k;
    // parity of the permutation (la, lb, k, l)
    const std::array<std::size_t, 4> p = {{la, lb, k, l}};
    int inversions = 0;
    for(int i = 0; i < 4; ++i) for(int j = i + 1; j < 4; ++j) if(p[std::size_t(i)] > p[std::size_t(j)]) ++inversions;
    if(inversions % 2 == 1) std::swap(k, l);
    // (a, b, v[k], v[l]) is positive: turning from v[k] to v[l] is counterclockwise, so
    // the next tet is across the face a b v[l], opposite k
    return {4 * t + k, 4 * t + l};
  }

  // The point of face tf if it separates the cells of a or of b (a surface face, then a
  // cut face), or none.
  std::size_t separating_face(std::size_t tf, std::size_t a, std::size_t b) const
  {
    if(m_.surface_of[tf] != none) return m_.surface_of[tf];
    if(m_.cut_mask[tf] != 0 && (m_.blocks(tf, a) || m_.blocks(tf, b))) return m_.surface.size() + m_.cut_of[tf];
    return none;
  }

  std::size_t across(std::size_t tf, std::size_t a, std::size_t b) const
  {
    return separating_face(tf, a, b) == none ? m_.neighbour[tf] / 4 : none;
  }

  // A sector of the tetrahedra around an edge (a, b): `ring` counterclockwise about
  // b - a, `between[i]` the tet face from ring[i] to the next one; between the surface
  // faces `before` and `after`, or none for a whole ring.
  struct Sector
  {
    std::size_t a = 0, b = 0, before = none, after = none;
    std::vector<std::size_t> ring, between;
  };

  // Calls f(sector) for each sector around edge e.
  template <class F>
  void for_each_sector(std::size_t e, Sector& sector, std::vector<std::size_t>& visited, F f) const
  {
    const std::size_t a = m_.edges[e][0], b = m_.edges[e][1];
    sector.a = a;
    sector.b = b;
    visited.clear();
    for(std::size_t k = m_.edge_tet_begin[e]; k < m_.edge_tet_begin[e + 1]; ++k) {
      const std::size_t t0 = m_.edge_tets[k];
      if(std::find(visited.begin(), visited.end(), t0) != visited.end()) continue;
      // walk back to the sector's first tet (in a valid mesh, at most once around)
      const std::size_t around = m_.edge_tet_begin[e + 1] - m_.edge_tet_begin[e];
      std::size_t start = t0;
      for(std::size_t steps = 0;; ++steps) {
        const std::size_t prev = across(turn_faces(start, a, b).second, a, b);
        if(prev == none || prev == t0) break;
        if(steps > around) not_a_fan(a, b);
        start = prev;
      }
      sector.before = separating_face(turn_faces(start, a, b).second, a, b);
      sector.ring.clear();
      sector.between.clear();
      for(std::size_t t = start;;) {
        visited.push_back(t);
        sector.ring.push_back(t);
        const std::size_t next_face = turn_faces(t, a, b).first;
        sector.after = separating_face(next_face, a, b);
        if(sector.after != none) break;
        sector.between.push_back(next_face);
        t = m_.neighbour[next_face] / 4;
        if(t == start) break;
        if(sector.ring.size() > around) not_a_fan(a, b);
      }
      f(sector);
    }
  }

  [[noreturn]] static void not_a_fan(std::size_t a, std::size_t b)
  {
    throw std::invalid_argument("the tetrahedra around the edge between points " + std::to_string(a + 1) + " and "
                                + std::to_string(b + 1) + " do not turn around it once");
  }

  // Whether the turn about edge (a, b) from x to y is not counterclockwise.
  bool folds(const Sector& s, const Point& x, const Point& y) const
  {
    return CGAL::orientation(m_.points[s.a], m_.points[s.b], x, y) != POSITIVE;
  }

  // Orthocentres may lie outside their tetrahedra: around an edge, the turn from one dual
  // vertex to the next must still be counterclockwise, and the sector's face must wind
  // less than once around the edge (exactly once for a whole ring). Where not, the
  // orthocentres there give way to centroids (for which add_edge_faces() mends the folds
  // left), until every turn that involves an orthocentre is one.
  // The first sweep is over every edge, each next one over the edges of the tetrahedra
  // whose points changed.
  void unfold_power_sectors()
  {
    Sector sector;
    std::vector<std::size_t> visited, edges(m_.edges.size()), changed;
    for(std::size_t e = 0; e < edges.size(); ++e) edges[e] = e;
    std::vector<char> queued(m_.edges.size(), 0);
    while(!edges.empty()) {
      changed.clear();
      for(std::size_t e : edges)
        for_each_sector(e, sector, visited, [&](const Sector& s) { unfold_sector(s, changed); });
      edges.clear();
      for(std::size_t t : changed)
        for(std::size_t i = 0; i < 4; ++i)
          for(std::size_t j = i + 1; j < 4; ++j) {
            const std::size_t e = m_.edge_id(m_.tets[t][i], m_.tets[t][j]);
            if(!queued[e]) { queued[e] = 1; edges.push_back(e); }
          }
      std::sort(edges.begin(), edges.end());
      for(std::size_t e : edges) queued[e] = 0;
    }
  }

  // Whether the dual face of sector s is a power face: of power points only (the
  // orthocentres of its tetrahedra, of its surface triangles, its edge's radical point),
  // and a convex loop, as in a power diagram, whether or not it goes around the edge.
  bool is_power_face(const Sector& s) const
  {
    std::vector<Point>& loop = loop_;
    loop.clear();
    const std::size_t e = s.before == none ? none : m_.surface_edge_index[m_.edge_id(s.a, s.b)];
    if(s.before != none) {
      if(!face_is_power_[s.before] || !face_is_power_[s.after] || !edge_is_power_[e]) return false;
      loop.push_back(face_point(s.before));
    }
    for(std::size_t t : s.ring) {
      if(!is_orthocentre_[t]) return false;
      loop.push_back(tet_point(t));
    }
    if(s.before != none) {
      loop.push_back(face_point(s.after));
      const std::array<double, 3>& p = points_[edge_point0_ + e];
      loop.push_back(Point(p[0], p[1], p[2]));
    }
    return Power_dual_points_3::Axis(point(s.a), point(s.b)).is_convex_loop(loop);
  }

  // Where sector s, not a power face, has a bad turn at an orthocentre, that orthocentre
  // gives way to a centroid (its tetrahedron goes into changed_tets): a face with centroids must be star-shaped about its edge, every turn about
  // the edge counterclockwise, once around at most.
  void unfold_sector(const Sector& s, std::vector<std::size_t>& changed_tets)
  {
    if(is_power_face(s)) return;
    struct Item { Point p; std::size_t tet; };
    std::vector<Item> items;
    if(s.before != none) items.push_back({face_point(s.before), none});
    for(std::size_t t : s.ring) items.push_back({tet_point(t), t});
    if(s.before != none) items.push_back({face_point(s.after), none});
    const bool ring = s.before == none;
    const Power_dual_points_3::Axis axis(point(s.a), point(s.b));
    bool changed = false;
    auto give_way = [&](const Item& x) {
      if(x.tet == none || !is_orthocentre_[x.tet]) return false;
      is_orthocentre_[x.tet] = 0;
      tet_point_[x.tet] = tet_centroid(x.tet);
      points_[x.tet] = coordinates(tet_point_[x.tet]);
      changed_tets.push_back(x.tet);
      return true;
    };
    double winding = 0;
    const std::size_t turns = ring ? items.size() : items.size() - 1;
    for(std::size_t i = 0; i < turns; ++i) {
      const Item& x = items[i];
      const Item& y = items[(i + 1) % items.size()];
      winding += axis.turn(x.p, y.p);
      if(!folds(s, x.p, y.p)) continue;
      changed |= give_way(x);
      changed |= give_way(y);
    }
    // a closed ring of counterclockwise turns winds a whole number of times (2 pi each)
    if(!changed && (ring ? winding > 3 * CGAL_PI : winding > 1.9 * CGAL_PI))
      for(const Item& x : items) give_way(x);
  }

  // The faces between two tetrahedra (by their lower tet face) at which the turn from
  // one centroid to the other folds about one of the face's edges get their centroid as
  // a dual vertex, in the dual faces of all three edges (they share the dual edge).
  void split_folded_faces()
  {
    interior_face_point_.assign(m_.neighbour.size(), none);
    Sector sector;
    std::vector<std::size_t> visited;
    for(std::size_t e = 0; e < m_.edges.size(); ++e)
      for_each_sector(e, sector, visited, [&](const Sector& s) {
        if(with_weights() && is_power_face(s)) return;
        for(std::size_t i = 0; i < s.between.size(); ++i) {
          const std::size_t tf = s.between[i], key = std::min(tf, m_.neighbour[tf]);
          if(m_.cut_mask[tf] != 0) continue;   // has its point (the same centroid) anyway
          if(interior_face_point_[key] != none || !folds(s, tet_point(s.ring[i]), tet_point(s.ring[(i + 1) % s.ring.size()])))
            continue;
          const std::array<std::size_t, 3> f = m_.outward_face(tf);
          interior_face_point_[key] = points_.size();
          points_.push_back(coordinates(CGAL::centroid(m_.points[f[0]], m_.points[f[1]], m_.points[f[2]])));
          ++face_centroids;
        }
      });
  }
  std::vector<std::size_t> interior_face_point_;

  // The dual faces of the edges. Where a turn from one tet's centroid to the next one's
  // is not counterclockwise, the centroid of the face between them goes in between: it
  // lies between the two tets' wedges about the edge, so the turn through it is.
  void add_edge_faces(std::vector<Mesh_face_record>& records)
  {
    split_folded_faces();
    Sector sector;
    std::vector<std::size_t> visited;
    for(std::size_t e = 0; e < m_.edges.size(); ++e)
      for_each_sector(e, sector, visited, [&](const Sector& s) {
        Mesh_face_record r;
        if(s.before != none) r.points.push_back(face_point0_ + s.before);
        for(std::size_t i = 0; i < s.ring.size(); ++i) {
          r.points.push_back(s.ring[i]);
          if(i < s.between.size()) {
            // a face cut for another vertex: its point is on the dual edge through it
            const std::size_t tf = s.between[i];
            const std::size_t split = m_.cut_mask[tf] != 0 ? face_point0_ + m_.surface.size() + m_.cut_of[tf]
                                                           : interior_face_point_[std::min(tf, m_.neighbour[tf])];
            if(split != none) r.points.push_back(split);
          }
        }
        if(s.before != none) {
          r.points.push_back(face_point0_ + s.after);
          r.points.push_back(edge_point(s.a, s.b));
        }
        r.owner = m_.cell_of_corner[4 * s.ring[0] + m_.local_index(s.ring[0], s.a)];
        r.neighbour = m_.cell_of_corner[4 * s.ring[0] + m_.local_index(s.ring[0], s.b)];
        records.push_back(std::move(r));
      });
  }

  // --- faces on the surface -----------------------------------------------

  // A surface triangle at vertex v seen from one cell: (v, p, q), oriented out of the cell.
  // A surface or cut triangle at vertex v seen from one of v's cells: (v, p, q), oriented
  // out of the cell; `point` its face point, `other` the tet face on its other side.
  struct Incidence
  {
    std::size_t cell, point, tf, other, p, q;
  };

  struct Fan
  {
    std::vector<std::size_t> items;   // incidences in counterclockwise order about the outward normal
    bool open = false, planar = true;
  };

  void add_incidences(std::size_t tf, std::size_t other, std::size_t point, std::size_t only_vertex,
                      std::vector<Incidence>& all) const
  {
    const std::array<std::size_t, 3> f = m_.outward_face(tf);
    for(std::size_t i = 0; i < 3; ++i) {
      const std::size_t v = f[i];
      if(only_vertex != none && v != only_vertex) continue;
      all.push_back({m_.cell_of_corner[4 * (tf / 4) + m_.local_index(tf / 4, v)], point, tf, other, f[(i + 1) % 3], f[(i + 2) % 3]});
    }
  }

  std::vector<Incidence> incidences() const
  {
    std::vector<Incidence> all;
    for(std::size_t s = 0; s < m_.surface.size(); ++s)
      for(std::size_t side = 0; side < 2; ++side)
        if(m_.surface[s].side[side] != none) add_incidences(m_.surface[s].side[side], m_.surface[s].side[1 - side], s, none, all);
    for(std::size_t c = 0; c < m_.cut_faces.size(); ++c) {
      const std::size_t tf = m_.cut_faces[c], other = m_.neighbour[tf];
      for(std::size_t j = 0; j < 4; ++j)
        if((m_.cut_mask[tf] >> j) & 1) {
          const std::size_t v = m_.tets[tf / 4][j], point = m_.surface.size() + c;
          add_incidences(tf, other, point, v, all);
          add_incidences(other, tf, point, v, all);
        }
    }
    std::stable_sort(all.begin(), all.end(), [](const Incidence& x, const Incidence& y) { return x.cell < y.cell; });
    return all;
  }

  bool model(std::size_t v, std::size_t w) const { return m_.model_edge[m_.edge_id(v, w)] != 0; }

  // What is on the other side of an incidence: the patch of a boundary face, or the cell.
  std::pair<bool, std::size_t> other_side(const Incidence& x, std::size_t v) const
  {
    if(x.other == none) return {false, m_.surface[x.point].patch};
    return {true, m_.cell_of_corner[4 * (x.other / 4) + m_.local_index(x.other / 4, v)]};
  }

  // The fans of one cell's surface and cut triangles [first, last) at its vertex v: runs
  // of triangles through edges that are no model edges, with the same other side (cut
  // faces between three cells of v meet along a meeting line, no model edge).
  void cell_fans(const std::vector<Incidence>& in, std::size_t first, std::size_t last, std::size_t v,
                 std::vector<Fan>& fans) const
  {
    std::vector<char> used(last - first, 0);
    // the triangle after i about v through the edge (v, q), or none where the fan ends
    auto successor = [&](std::size_t i) {
      if(model(v, in[i].q)) return none;
      for(std::size_t j = first; j < last; ++j)
        if(in[j].p == in[i].q && other_side(in[j], v) == other_side(in[i], v)) return j;
      return none;
    };
    auto predecessor_exists = [&](std::size_t i) {
      if(model(v, in[i].p)) return false;
      for(std::size_t j = first; j < last; ++j)
        if(in[j].q == in[i].p && other_side(in[j], v) == other_side(in[i], v)) return true;
      return false;
    };
    auto walk = [&](std::size_t i, bool open) {
      Fan fan;
      fan.open = open;
      for(;;) {
        used[i - first] = 1;
        fan.items.push_back(i);
        const std::size_t j = successor(i);
        if(j == none && !open)
          throw std::invalid_argument("the surface is not a 2-manifold at point " + std::to_string(v + 1)
                                      + " (a triangle fan around it does not close)");
        if(j == none || j == fan.items.front()) break;
        if(used[j - first])
          throw std::invalid_argument("the surface is not a 2-manifold at point " + std::to_string(v + 1));
        i = j;
      }
      if(open && in[fan.items.back()].q == in[fan.items.front()].p) fan.open = false;   // one model edge at v
      // a fan on the surface that is not planar goes by triangle, so that the boundary
      // stays on the input; a cut (inside the fluid) stays one face
      const Point& o = m_.points[v], &p0 = m_.points[in[fan.items[0]].p], &q0 = m_.points[in[fan.items[0]].q];
      if(in[fan.items[0]].point < m_.surface.size())
        for(std::size_t k : fan.items)
          if(CGAL::orientation(o, p0, q0, m_.points[in[k].p]) != COPLANAR
             || CGAL::orientation(o, p0, q0, m_.points[in[k].q]) != COPLANAR) { fan.planar = false; break; }
      fans.push_back(std::move(fan));
    };
    for(std::size_t i = first; i < last; ++i) if(!predecessor_exists(i)) walk(i, true);
    for(std::size_t i = first; i < last; ++i) if(!used[i - first]) walk(i, false);
  }

  void add_surface_faces(std::vector<Mesh_face_record>& records) const
  {
    const std::vector<Incidence> in = incidences();
    std::vector<Fan> fans;
    std::vector<char> with_vertex(m_.vertex_on_model_edge_bend.begin(), m_.vertex_on_model_edge_bend.end());
    for(std::size_t i = 0; i < in.size();) {
      std::size_t j = i;
      while(j < in.size() && in[j].cell == in[i].cell) ++j;
      const std::size_t v = m_.cell_vertex[in[i].cell], before = fans.size();
      cell_fans(in, i, j, v, fans);
      for(std::size_t f = before; f < fans.size(); ++f)
        if(fans[f].open && (!fans[f].planar || !model(v, in[fans[f].items.front()].p))) with_vertex[v] = 1;
      i = j;
    }
    for(const Fan& fan : fans) add_fan_faces(in, fan, with_vertex, records);
  }

  void add_fan_faces(const std::vector<Incidence>& in, const Fan& fan, const std::vector<char>& with_vertex,
                     std::vector<Mesh_face_record>& records) const
  {
    const Incidence& first = in[fan.items.front()];
    const std::size_t v = m_.cell_vertex[first.cell];
    Mesh_face_record r;
    r.owner = first.cell;
    if(first.point < m_.surface.size() && first.other == none) r.patch = m_.surface[first.point].patch;
    else {
      r.neighbour = m_.cell_of_corner[4 * (first.other / 4) + m_.local_index(first.other / 4, v)];
      if(r.neighbour < r.owner) return;   // the neighbour's fan gives this face
      if(first.point < m_.surface.size()) {   // an interface: in the face zone of its patch
        const Tet_surface_face& s = m_.surface[first.point];
        r.zone = s.patch;
        const std::array<std::size_t, 3> f = m_.outward_face(first.tf), g = s.input;
        const bool same = (f[0] == g[0] && f[1] == g[1]) || (f[0] == g[1] && f[1] == g[2]) || (f[0] == g[2] && f[1] == g[0]);
        r.flip = char(same ? 0 : 1);
      }
    }
    if(!fan.planar) {
      for(std::size_t k : fan.items) {
        Mesh_face_record quad = r;
        quad.points = {vertex_point0_ + v, edge_point(v, in[k].p), face_point0_ + in[k].point, edge_point(v, in[k].q)};
        records.push_back(std::move(quad));
      }
      return;
    }
    for(std::size_t k : fan.items) {
      r.points.push_back(edge_point(v, in[k].p));
      r.points.push_back(face_point0_ + in[k].point);
    }
    if(fan.open) {
      r.points.push_back(edge_point(v, in[fan.items.back()].q));
      if(with_vertex[v]) r.points.push_back(vertex_point0_ + v);
    }
    records.push_back(std::move(r));
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_DUAL_3_H
