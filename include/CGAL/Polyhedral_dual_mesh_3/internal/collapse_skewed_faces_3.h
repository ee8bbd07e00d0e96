// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_COLLAPSE_SKEWED_FACES_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_COLLAPSE_SKEWED_FACES_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Flattens the internal faces that OpenFOAM would reject (skewed, or with an
/// inverted pyramid) and that nothing else removed: where a surface bends faster
/// than the spacing, two cells may touch in one small or needle-like face only,
/// far off the line through their centres. The face's points move onto the line
/// through its two farthest points (each by at most the face's width), the faces
/// along its sides take the points of the other side, and the face goes: its
/// cells then meet in a line. A flattening is kept only if the cells around it
/// stay closed and fewer of their faces fail OpenFOAM's checks than before; else
/// it is undone. Works on the final rounded points; faces through moved points
/// bend slightly.
class Skewed_face_collapser
{
public:
  typedef Foam_vec Vec;
  typedef std::vector<std::size_t> Loop;

  /// With `keep_boundary`, no point of a boundary face moves: the boundary stays where it
  /// is (a flattening that would move one is not tried).
  Skewed_face_collapser(Polyhedral_mesh_3& mesh, double max_skewness, bool keep_boundary = false)
    : m_(mesh), max_skewness_(max_skewness), keep_boundary_(keep_boundary) {}

  /// Flattens what it can; returns how many faces went.
  std::size_t run()
  {
    build_adjacency();
    std::size_t removed = 0;
    for(int pass = 0; pass < 3; ++pass) {
      std::size_t now = 0;
      for(std::size_t f = 0; f < m_.neighbour.size(); ++f)
        if(!dead_[f] && !face_ok(f) && try_flatten(f)) ++now;
      removed += now;
      if(now == 0) break;
    }
    if(removed > 0) compact();
    return removed;
  }

private:
  Polyhedral_mesh_3& m_;
  double max_skewness_;
  bool keep_boundary_;
  std::vector<char> fixed_;   ///< per point: on the boundary, with keep_boundary_
  std::vector<Loop> cell_faces_, point_faces_;
  std::vector<Vec> centre_;
  std::vector<char> dead_;

  bool internal(std::size_t f) const { return f < m_.neighbour.size(); }

  void build_adjacency()
  {
    cell_faces_.assign(m_.number_of_cells, {});
    point_faces_.assign(m_.points.size(), {});
    dead_.assign(m_.faces.size(), 0);
    for(std::size_t f = 0; f < m_.faces.size(); ++f) {
      cell_faces_[m_.owner[f]].push_back(f);
      if(internal(f)) cell_faces_[m_.neighbour[f]].push_back(f);
      for(std::size_t v : m_.faces[f]) point_faces_[v].push_back(f);
    }
    fixed_.assign(m_.points.size(), 0);
    if(keep_boundary_)
      for(std::size_t f = m_.neighbour.size(); f < m_.faces.size(); ++f)
        for(std::size_t v : m_.faces[f]) fixed_[v] = 1;
    centre_.resize(m_.number_of_cells);
    for(std::size_t c = 0; c < m_.number_of_cells; ++c) centre_[c] = cell_centre(c);
  }

  Vec cell_centre(std::size_t c) const
  {
    std::vector<Foam_face_geometry> g;
    std::vector<char> owned;
    for(std::size_t f : cell_faces_[c]) {
      g.push_back(foam_face_geometry(m_.points, m_.faces[f]));
      owned.push_back(m_.owner[f] == c);
    }
    return foam_cell_centre(g, owned);
  }

  bool face_ok(std::size_t f) const { return foam_face_ok(m_, f, centre_, max_skewness_); }

  // The faces of the cells that fail, in increasing order.
  Loop failures(const Loop& cells) const
  {
    Loop faces, failing;
    for(std::size_t c : cells) faces.insert(faces.end(), cell_faces_[c].begin(), cell_faces_[c].end());
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    for(std::size_t f : faces) if(!face_ok(f)) failing.push_back(f);
    return failing;
  }

  // Every edge of the cell's faces (turned outwards) is met once each way.
  bool closed(std::size_t c) const
  {
    std::vector<std::pair<std::size_t, std::size_t> > edges;
    for(std::size_t f : cell_faces_[c]) {
      const Loop& l = m_.faces[f];
      const bool out = m_.owner[f] == c;
      for(std::size_t k = 0; k < l.size(); ++k) {
        const std::size_t a = l[k], b = l[(k + 1) % l.size()];
        edges.push_back(out ? std::make_pair(a, b) : std::make_pair(b, a));
      }
    }
    std::sort(edges.begin(), edges.end());
    for(std::size_t i = 0; i < edges.size(); ++i) {
      if(i + 1 < edges.size() && edges[i] == edges[i + 1]) return false;
      if(!std::binary_search(edges.begin(), edges.end(), std::make_pair(edges[i].second, edges[i].first))) return false;
    }
    return true;
  }

  // The points of face f placed on the line through its farthest two, in order
  // along it (parameter, point); empty if the face does not fold onto the line
  // without overlapping itself (both sides monotone, no two points at one place).
  std::vector<std::pair<double, std::size_t> > line_order(const Loop& l, std::vector<Vec>& placed) const
  {
    const std::size_t n = l.size();
    std::size_t i1 = 0, i2 = 1;
    double best = -1;
    for(std::size_t i = 0; i < n; ++i) for(std::size_t j = i + 1; j < n; ++j) {
      const Vec& p = m_.points[l[i]];
      const Vec& q = m_.points[l[j]];
      const double d = (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]);
      if(d > best) { best = d; i1 = i; i2 = j; }
    }
    const Vec a = m_.points[l[i1]];
    const double len = std::sqrt(best);
    if(!(len > 0)) return {};
    const Vec u{{(m_.points[l[i2]][0] - a[0]) / len, (m_.points[l[i2]][1] - a[1]) / len, (m_.points[l[i2]][2] - a[2]) / len}};
    std::vector<double> t(n);
    for(std::size_t k = 0; k < n; ++k) {
      const Vec& p = m_.points[l[k]];
      t[k] = (k == i1) ? 0.0 : (k == i2) ? len : foam_dot(Vec{{p[0] - a[0], p[1] - a[1], p[2] - a[2]}}, u);
    }
    for(std::size_t k = i1; k != i2; k = (k + 1) % n) if(!(t[(k + 1) % n] > t[k])) return {};
    for(std::size_t k = i2; k != i1; k = (k + 1) % n) if(!(t[(k + 1) % n] < t[k])) return {};
    std::vector<std::pair<double, std::size_t> > order;
    placed.resize(n);
    for(std::size_t k = 0; k < n; ++k) {
      order.push_back({t[k], l[k]});
      placed[k] = (k == i1 || k == i2) ? m_.points[l[k]] : Vec{{a[0] + t[k] * u[0], a[1] + t[k] * u[1], a[2] + t[k] * u[2]}};
      if(fixed_[l[k]] && placed[k] != m_.points[l[k]]) return {};
    }
    std::sort(order.begin(), order.end());
    for(std::size_t k = 0; k + 1 < n; ++k) if(!(order[k].first < order[k + 1].first)) return {};
    for(std::size_t k = 0; k < n; ++k) for(std::size_t j = k + 1; j < n; ++j) if(placed[k] == placed[j]) return {};
    return order;
  }

  // Face g with the line's points inserted along each edge it shares with the
  // flattened face `l`; empty if g would then pass one point twice.
  static Loop with_line_points(const Loop& g, const Loop& l, const std::vector<std::pair<double, std::size_t> >& order)
  {
    auto param = [&](std::size_t v) {
      for(const auto& o : order) if(o.second == v) return o.first;
      return -1.0;
    };
    auto is_side = [&](std::size_t a, std::size_t b) {
      for(std::size_t k = 0; k < l.size(); ++k) {
        const std::size_t next = l[(k + 1) % l.size()];
        if((l[k] == a && next == b) || (l[k] == b && next == a)) return true;
      }
      return false;
    };
    Loop out;
    for(std::size_t k = 0; k < g.size(); ++k) {
      const std::size_t a = g[k], b = g[(k + 1) % g.size()];
      out.push_back(a);
      if(!is_side(a, b)) continue;
      const double ta = param(a), tb = param(b);
      if(ta < tb) { for(const auto& o : order) if(o.first > ta && o.first < tb) out.push_back(o.second); }
      else for(auto it = order.rbegin(); it != order.rend(); ++it) if(it->first < ta && it->first > tb) out.push_back(it->second);
    }
    Loop sorted = out;
    std::sort(sorted.begin(), sorted.end());
    if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return {};
    return out;
  }

  // A change to try: points moved, faces given new loops (empty: the face goes).
  struct Edit
  {
    std::vector<std::pair<std::size_t, Vec> > moves;
    std::vector<std::pair<std::size_t, Loop> > loops;
  };

  bool try_flatten(std::size_t f)
  {
    Edit e;
    if(line_edit(f, e) && accept(e)) return true;
    e = Edit();
    return point_edit(f, e) && accept(e);
  }

  // Face f folded onto the line through its farthest points.
  bool line_edit(std::size_t f, Edit& e) const
  {
    const Loop& l = m_.faces[f];
    std::vector<Vec> placed;
    const auto order = line_order(l, placed);
    if(order.empty()) return false;
    for(std::size_t k = 0; k < l.size(); ++k) e.moves.push_back({l[k], placed[k]});
    e.loops.push_back({f, Loop()});
    for(std::size_t g : faces_through(l, f)) {
      Loop n = with_line_points(m_.faces[g], l, order);
      if(n.empty()) return false;
      e.loops.push_back({g, std::move(n)});
    }
    return true;
  }

  // Face f shrunk to its first point, placed at the face's centre; faces left
  // with fewer than three points go.
  bool point_edit(std::size_t f, Edit& e) const
  {
    const Loop& l = m_.faces[f];
    const std::size_t keep = l[0];
    e.moves.push_back({keep, foam_face_geometry(m_.points, l).centre});
    e.loops.push_back({f, Loop()});
    for(std::size_t g : faces_through(l, f)) {
      Loop n;
      for(std::size_t v : m_.faces[g]) {
        const std::size_t w = std::find(l.begin(), l.end(), v) != l.end() ? keep : v;
        if(n.empty() || n.back() != w) n.push_back(w);
      }
      while(n.size() > 1 && n.front() == n.back()) n.pop_back();
      Loop sorted = n;
      std::sort(sorted.begin(), sorted.end());
      if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return false;
      if(n.size() < 3) n.clear();
      e.loops.push_back({g, std::move(n)});
    }
    return true;
  }

  Loop faces_through(const Loop& l, std::size_t f) const
  {
    Loop faces;
    for(std::size_t v : l) for(std::size_t g : point_faces_[v]) if(g != f && !dead_[g]) faces.push_back(g);
    std::sort(faces.begin(), faces.end());
    faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
    return faces;
  }

  // Applies the edit if the cells it touches stay closed (four faces at least) and
  // fewer of their faces fail than before, none of them newly; else leaves the mesh
  // as it was.
  bool accept(const Edit& e)
  {
    Loop cells;
    for(const auto& fl : e.loops) {
      cells.push_back(m_.owner[fl.first]);
      if(internal(fl.first)) cells.push_back(m_.neighbour[fl.first]);
    }
    std::sort(cells.begin(), cells.end());
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    const Loop before = failures(cells);
    std::vector<Vec> old_points;
    for(const auto& mv : e.moves) { old_points.push_back(m_.points[mv.first]); m_.points[mv.first] = mv.second; }
    std::vector<Loop> old_loops;
    for(const auto& fl : e.loops) {
      old_loops.push_back(m_.faces[fl.first]);
      m_.faces[fl.first] = fl.second;
      if(fl.second.empty()) set_dead(fl.first, true);
    }
    std::vector<Vec> old_centres;
    for(std::size_t c : cells) { old_centres.push_back(centre_[c]); centre_[c] = cell_centre(c); }
    bool ok = true;
    for(std::size_t c : cells) ok = ok && cell_faces_[c].size() >= 4 && closed(c);
    if(ok) {
      const Loop after = failures(cells);
      ok = after.size() < before.size() && std::includes(before.begin(), before.end(), after.begin(), after.end());
    }
    if(ok) {
      for(const auto& fl : e.loops)
        for(std::size_t v : fl.second) {
          Loop& pf = point_faces_[v];
          if(std::find(pf.begin(), pf.end(), fl.first) == pf.end()) pf.push_back(fl.first);
        }
      return true;
    }
    for(std::size_t i = 0; i < e.moves.size(); ++i) m_.points[e.moves[i].first] = old_points[i];
    for(std::size_t i = 0; i < e.loops.size(); ++i) {
      if(e.loops[i].second.empty()) set_dead(e.loops[i].first, false);
      m_.faces[e.loops[i].first] = std::move(old_loops[i]);
    }
    for(std::size_t i = 0; i < cells.size(); ++i) centre_[cells[i]] = old_centres[i];
    return false;
  }

  void set_dead(std::size_t f, bool dead)
  {
    dead_[f] = dead;
    for(std::size_t c : {m_.owner[f], internal(f) ? m_.neighbour[f] : m_.owner[f]}) {
      Loop& cf = cell_faces_[c];
      cf.erase(std::remove(cf.begin(), cf.end(), f), cf.end());
      if(!dead) cf.push_back(f);
      if(!internal(f)) break;
    }
  }

  // Drops the faces that went and the points no face uses; the order of the
  // others is kept.
  void compact()
  {
    std::vector<std::size_t> index(m_.faces.size());
    std::size_t kept = 0, kept_internal = 0;
    const std::size_t n_internal = m_.neighbour.size();
    for(auto& p : m_.patches) {
      std::size_t size = 0;
      for(std::size_t f = p.start; f < p.start + p.size; ++f) size += !dead_[f];
      p.size = size;
    }
    for(std::size_t f = 0; f < m_.faces.size(); ++f) {
      index[f] = kept;
      if(dead_[f]) continue;
      if(kept != f) { m_.faces[kept] = std::move(m_.faces[f]); m_.owner[kept] = m_.owner[f]; }
      if(f < n_internal) m_.neighbour[kept_internal++] = m_.neighbour[f];
      ++kept;
    }
    m_.faces.resize(kept);
    m_.owner.resize(kept);
    m_.neighbour.resize(kept_internal);
    std::size_t start = kept_internal;
    for(auto& p : m_.patches) { p.start = start; start += p.size; }
    for(auto& z : m_.face_zones) {
      std::size_t j = 0;
      for(std::size_t i = 0; i < z.faces.size(); ++i) {
        if(dead_[z.faces[i]]) continue;
        z.faces[j] = index[z.faces[i]];
        if(!z.flip.empty()) z.flip[j] = z.flip[i];
        ++j;
      }
      z.faces.resize(j);
      if(!z.flip.empty()) z.flip.resize(j);
    }
    drop_unused_points();
  }

  void drop_unused_points()
  {
    std::vector<std::size_t> index(m_.points.size(), 0);
    for(const Loop& l : m_.faces) for(std::size_t v : l) index[v] = 1;
    std::size_t kept = 0;
    for(std::size_t v = 0; v < m_.points.size(); ++v) {
      if(!index[v]) continue;
      m_.points[kept] = m_.points[v];
      index[v] = kept++;
    }
    m_.points.resize(kept);
    for(Loop& l : m_.faces) for(std::size_t& v : l) v = index[v];
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_COLLAPSE_SKEWED_FACES_3_H
