// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONCAVE_STRIPS_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONCAVE_STRIPS_3_H

// The strips of the paper's Algorithm II (non-manifold surface insertion): along every
// concave model edge of a closed, outward oriented triangle surface, a strip of
// triangles about one cell wide that bisects the fluid angle. Inserted as internal facets
// into the tetrahedralization, they cut the dual cells along the edge; the cells of their
// free edges are healed (tetrahedral_mesh_topology_3.h, cut_along_fins()).

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Strip triangles: indices below the surface's number of points are its points, the
/// others `tips[i - surface points]` (the points of the strips' free edges).
struct Concave_strips_3
{
  std::vector<std::array<double, 3> > tips;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::size_t concave_segments = 0;   ///< surface edges on concave model edges
  std::size_t narrowed = 0;           ///< halvings of a segment's strip so as not to cross or come near the surface or another strip
  std::size_t dropped = 0;            ///< segments whose strip was left out (still too near at 1/16 of the width)
  std::size_t short_segments = 0;     ///< concave segments on concave edges shorter than the width: no strip
};

class Concave_strip_builder_3
{
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point;
  typedef std::array<double, 3> Vec;

  struct Segment { std::size_t a, b; Vec direction; };   // unit, into the fluid, across the edge

public:
  /// `width`: the strips' width (about one cell); `feature_angle` in degrees.
  Concave_strip_builder_3(const Triangle_surface_3& s, double feature_angle, double width)
    : s_(s), cos_feature_(std::cos(feature_angle * CGAL_PI / 180)), width_(width) {}

  Concave_strips_3 operator()()
  {
    find_concave_segments();
    Concave_strips_3 out;
    out.concave_segments = segments_.size();
    if(segments_.empty()) return out;
    place_tips();
    std::vector<double> scale(segments_.size(), 1.0);
    std::vector<char> keep = long_edges(out);
    for(int round = 0;; ++round) {
      build(scale, keep, out);
      const std::vector<std::size_t> bad = crossing_segments(out, scale);
      if(bad.empty()) break;
      for(std::size_t g : bad) {
        if(round < 4) { scale[g] *= 0.5; ++out.narrowed; }
        else { keep[g] = 0; ++out.dropped; }
      }
    }
    return out;
  }

private:
  const Triangle_surface_3& s_;
  double cos_feature_, width_;
  std::vector<Segment> segments_;
  std::vector<std::vector<std::size_t> > at_;   // per surface point: its concave segments
  std::vector<std::size_t> seg_of_triangle_;   // strip triangle -> its segment

  Point P(std::size_t v) const { return Point(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }
  static Vec vec(const K::Vector_3& v) { return {{v.x(), v.y(), v.z()}}; }
  static Vec unit(const Vec& v)
  {
    const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return {{v[0] / l, v[1] / l, v[2] / l}};
  }
  K::Vector_3 normal(std::size_t t) const
  {
    const auto& T = s_.triangles[t];
    return CGAL::cross_product(P(T[1]) - P(T[0]), P(T[2]) - P(T[0]));
  }
  std::size_t apex(std::size_t t, std::size_t a, std::size_t b) const
  {
    for(std::size_t v : s_.triangles[t]) if(v != a && v != b) return v;
    return a;
  }

  // Edges of two triangles that bend by more than the feature angle, the fluid turning by
  // more than 180 degrees about them (exact orientation test).
  void find_concave_segments()
  {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edge_triangles;
    for(std::size_t t = 0; t < s_.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        std::size_t a = s_.triangles[t][std::size_t(k)], b = s_.triangles[t][std::size_t((k + 1) % 3)];
        edge_triangles[{std::min(a, b), std::max(a, b)}].push_back(t);
      }
    at_.assign(s_.points.size(), {});
    for(const auto& e : edge_triangles) {
      if(e.second.size() != 2) continue;
      const std::size_t t0 = e.second[0], t1 = e.second[1], a = e.first.first, b = e.first.second;
      const K::Vector_3 n0 = normal(t0), n1 = normal(t1);
      if(n0 * n1 > cos_feature_ * std::sqrt((n0 * n0) * (n1 * n1))) continue;
      const auto& T0 = s_.triangles[t0];
      if(CGAL::orientation(P(T0[0]), P(T0[1]), P(T0[2]), P(apex(t1, a, b))) != POSITIVE) continue;
      const Vec u0 = unit(vec(n0)), u1 = unit(vec(n1));
      Vec d = unit({{-(u0[0] + u1[0]), -(u0[1] + u1[1]), -(u0[2] + u1[2])}});
      // across the edge: d minus its part along the edge
      const Vec t = unit(vec(P(b) - P(a)));
      const double along = d[0] * t[0] + d[1] * t[1] + d[2] * t[2];
      d = unit({{d[0] - along * t[0], d[1] - along * t[1], d[2] - along * t[2]}});
      at_[a].push_back(segments_.size());
      at_[b].push_back(segments_.size());
      segments_.push_back({a, b, d});
    }
  }

  // At a point of exactly two concave segments the two strips share a tip: inside a
  // concave model edge (the segments turn by less than the feature angle) at `width` along
  // the mean of their directions; where two concave edges meet, at `width` along the
  // meeting line of their bisecting planes (the strips then meet along it and stay in
  // their planes, as the cuts of Algorithm IV do), if it enters both strips' sides.
  // Elsewhere (the end of a concave edge, a vertex of three or more) the strip ends in a
  // 45 degree taper, at `width` (at most half the segment) along the segment: the strips of
  // the edges that meet there do not reach each other, and Algorithm IV cuts its cells.
  std::vector<Vec> inner_direction_;   // per point of a shared tip, else unused
  std::vector<char> inside_edge_;      // the point has a shared tip
  static double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static Vec cross(const Vec& a, const Vec& b)
  {
    return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
  }
  void place_tips()
  {
    inner_direction_.assign(s_.points.size(), {{0, 0, 0}});
    inside_edge_.assign(s_.points.size(), 0);
    for(std::size_t v = 0; v < s_.points.size(); ++v) {
      if(at_[v].size() != 2) continue;
      const Segment& g0 = segments_[at_[v][0]], &g1 = segments_[at_[v][1]];
      const Vec t0 = unit(vec(P(g0.a == v ? g0.b : g0.a) - P(v))), t1 = unit(vec(P(g1.a == v ? g1.b : g1.a) - P(v)));
      const Vec& d0 = g0.direction, &d1 = g1.direction;
      if(dot(t0, t1) <= -cos_feature_) {
        inner_direction_[v] = unit({{d0[0] + d1[0], d0[1] + d1[1], d0[2] + d1[2]}});
        inside_edge_[v] = 1;
        continue;
      }
      Vec m = cross(cross(t0, d0), cross(t1, d1));   // the planes' meeting line
      const double l = std::sqrt(dot(m, m));
      if(!(l > 1e-3)) continue;
      m = {{m[0] / l, m[1] / l, m[2] / l}};
      if(dot(m, d0) + dot(m, d1) < 0) m = {{-m[0], -m[1], -m[2]}};
      if(dot(m, d0) < 0.1 || dot(m, d1) < 0.1) continue;   // outside a strip's side, or along its edge
      inner_direction_[v] = m;
      inside_edge_[v] = 1;
    }
  }

  // The segments on concave edges (runs joined at shared tips) at least `width` long: a
  // shorter one (a bump of a scanned surface) gets no strip, Algorithm IV cuts its cells.
  std::vector<char> long_edges(Concave_strips_3& out) const
  {
    std::vector<std::size_t> parent(segments_.size());
    for(std::size_t g = 0; g < parent.size(); ++g) parent[g] = g;
    auto find = [&](std::size_t x) {
      while(parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    for(std::size_t v = 0; v < s_.points.size(); ++v)
      if(inside_edge_[v]) {
        const std::size_t a = find(at_[v][0]), b = find(at_[v][1]);
        if(a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    std::vector<double> length(segments_.size(), 0);
    for(std::size_t g = 0; g < segments_.size(); ++g)
      length[find(g)] += std::sqrt(CGAL::to_double(CGAL::squared_distance(P(segments_[g].a), P(segments_[g].b))));
    std::vector<char> keep(segments_.size(), 1);
    for(std::size_t g = 0; g < segments_.size(); ++g)
      if(length[find(g)] < width_) { keep[g] = 0; ++out.short_segments; }
    return keep;
  }

  // The tip of segment g at its end v (one of a, b), for the strip's width w there.
  Vec tip(std::size_t g, std::size_t v, double w) const
  {
    const Segment& sg = segments_[g];
    const Vec& p = s_.points[v];
    if(inside_edge_[v]) {
      const Vec& d = inner_direction_[v];
      return {{p[0] + w * d[0], p[1] + w * d[1], p[2] + w * d[2]}};
    }
    const std::size_t other = v == sg.a ? sg.b : sg.a;
    const Vec& q = s_.points[other];
    const Vec e{{q[0] - p[0], q[1] - p[1], q[2] - p[2]}};
    const double l = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double inset = std::min(w, 0.5 * l) / l;
    const Vec& d = sg.direction;
    return {{p[0] + inset * e[0] + w * d[0], p[1] + inset * e[1] + w * d[1], p[2] + inset * e[2] + w * d[2]}};
  }

  // Two triangles per kept segment: (a, b, tip at b), (a, tip at b, tip at a). A tip
  // inside a concave edge is shared by its two segments when both have the same width.
  void build(const std::vector<double>& scale, const std::vector<char>& keep, Concave_strips_3& out)
  {
    out.tips.clear();
    out.triangles.clear();
    seg_of_triangle_.clear();
    // a shared tip at the narrower of its two segments' widths (no tip on the other
    // strip's edge), one tip per segment at a taper
    std::map<std::size_t, std::size_t> shared;   // point -> tip index
    auto tip_index = [&](std::size_t g, std::size_t v) {
      if(!inside_edge_[v]) {
        out.tips.push_back(tip(g, v, width_ * scale[g]));
        return s_.points.size() + out.tips.size() - 1;
      }
      auto it = shared.find(v);
      if(it != shared.end()) return it->second;
      const double w = width_ * std::min(scale[at_[v][0]], scale[at_[v][1]]);
      out.tips.push_back(tip(g, v, w));
      return shared[v] = s_.points.size() + out.tips.size() - 1;
    };
    for(std::size_t g = 0; g < segments_.size(); ++g) {
      if(!keep[g]) continue;
      const std::size_t a = segments_[g].a, b = segments_[g].b;
      const std::size_t tb = tip_index(g, b);
      const Vec& pa = s_.points[a], &pb = s_.points[b];
      const double l = std::sqrt(CGAL::square(pb[0] - pa[0]) + CGAL::square(pb[1] - pa[1]) + CGAL::square(pb[2] - pa[2]));
      const bool one = !inside_edge_[a] && !inside_edge_[b] && 2 * width_ * scale[g] >= l;
      out.triangles.push_back({{a, b, tb}});     // a short segment between two ends: one triangle
      seg_of_triangle_.push_back(g);
      if(one) continue;
      out.triangles.push_back({{a, tb, tip_index(g, a)}});
      seg_of_triangle_.push_back(g);
    }
  }

  Point point(const Concave_strips_3& st, std::size_t i) const
  {
    if(i < s_.points.size()) return P(i);
    const Vec& p = st.tips[i - s_.points.size()];
    return Point(p[0], p[1], p[2]);
  }

  // Whether triangles x and y (index triples) meet other than in the points they share
  // (exact predicates; triangles that share an edge are taken to meet only there), or,
  // sharing none, come closer than `clearance` (TetGen fails on a strip's tip a hair from
  // a wall it does not cross).
  // Two strips' triangles that meet at the end of a concave edge (a taper, no shared tip)
  // must also keep `clearance` between each one and the other's far edge.
  bool conflict(const Concave_strips_3& st, const std::array<std::size_t, 3>& x, const std::array<std::size_t, 3>& y,
                double clearance, bool both_strips) const
  {
    std::vector<std::size_t> common;
    for(std::size_t i : x) if(std::find(y.begin(), y.end(), i) != y.end()) common.push_back(i);
    const K::Triangle_3 X(point(st, x[0]), point(st, x[1]), point(st, x[2]));
    const K::Triangle_3 Y(point(st, y[0]), point(st, y[1]), point(st, y[2]));
    if(common.empty()) return CGAL::do_intersect(X, Y) || CGAL::squared_distance(X, Y) < clearance * clearance;
    if(common.size() > 1) return false;
    auto opposite = [&](const std::array<std::size_t, 3>& t) {
      std::vector<Point> o;
      for(std::size_t i : t) if(i != common[0]) o.push_back(point(st, i));
      return K::Segment_3(o[0], o[1]);
    };
    if(CGAL::do_intersect(X, opposite(y)) || CGAL::do_intersect(Y, opposite(x))) return true;
    if(!both_strips || common[0] >= s_.points.size() || inside_edge_[common[0]]) return false;
    return squared_distance(X, opposite(y)) < clearance * clearance
           || squared_distance(Y, opposite(x)) < clearance * clearance;
  }

  // of a segment that does not meet the triangle: from an end, or from an edge
  static double squared_distance(const K::Triangle_3& t, const K::Segment_3& e)
  {
    double d = std::min(CGAL::squared_distance(t, e.source()), CGAL::squared_distance(t, e.target()));
    for(int k = 0; k < 3; ++k) d = std::min(d, CGAL::squared_distance(K::Segment_3(t[k], t[(k + 1) % 3]), e));
    return d;
  }

  // The segments of strip triangles that cross the surface or another strip, or come
  // closer to them than a fifth of the strip's width.
  std::vector<std::size_t> crossing_segments(const Concave_strips_3& st, const std::vector<double>& scale) const
  {
    typedef Box_intersection_d::Box_with_info_d<double, 3, std::size_t> Box;
    const double margin = 0.2 * width_;
    auto box_of = [&](const std::array<std::size_t, 3>& t, std::size_t id, double grow) {
      Bbox_3 b = point(st, t[0]).bbox() + point(st, t[1]).bbox() + point(st, t[2]).bbox();
      return Box(Bbox_3(b.xmin() - grow, b.ymin() - grow, b.zmin() - grow, b.xmax() + grow, b.ymax() + grow, b.zmax() + grow), id);
    };
    const std::size_t S = s_.triangles.size();
    std::vector<Box> strips, all;
    for(std::size_t i = 0; i < st.triangles.size(); ++i) strips.push_back(box_of(st.triangles[i], S + i, margin));
    for(std::size_t i = 0; i < st.triangles.size(); ++i) all.push_back(box_of(st.triangles[i], S + i, 0));
    for(std::size_t t = 0; t < S; ++t) all.push_back(box_of(s_.triangles[t], t, 0));
    std::vector<char> bad(segments_.size(), 0);
    auto triangle = [&](std::size_t id) { return id < S ? s_.triangles[id] : st.triangles[id - S]; };
    CGAL::box_intersection_d(strips.begin(), strips.end(), all.begin(), all.end(), [&](const Box& x, const Box& y) {
      if(x.info() == y.info()) return;
      const std::size_t g = seg_of_triangle_[x.info() - S];
      if(!conflict(st, triangle(x.info()), triangle(y.info()), 0.2 * width_ * scale[g], y.info() >= S)) return;
      bad[g] = 1;
    });
    std::vector<std::size_t> out;
    for(std::size_t g = 0; g < bad.size(); ++g) if(bad[g]) out.push_back(g);
    return out;
  }
};

inline Concave_strips_3 concave_strips(const Triangle_surface_3& s, double feature_angle, double width)
{
  return Concave_strip_builder_3(s, feature_angle, width)();
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CONCAVE_STRIPS_3_H
