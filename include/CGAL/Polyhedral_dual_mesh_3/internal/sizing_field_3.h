// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SIZING_FIELD_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SIZING_FIELD_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <queue>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The target spacing in a solid bounded by a triangle surface: the size H,
/// smaller where the surface or a feature edge bends faster (so that the spacing
/// spans at most `max_turn` radians of it), never below `h_min` (nor H/16: the
/// interior has four finer lattices at most), and graded: it
/// grows by at most `grading` times the distance from where it is smaller.
/// Curvature is estimated per surface edge inside a smooth patch (the angle
/// between its triangles over their mean width across it) and per feature-chain
/// vertex (the turn over the mean length of its two segments).
class Sizing_field_3
{
public:
  typedef std::array<double, 3> Vec;

  Sizing_field_3(const Triangle_surface_3& s, const Surface_features_3& f, double h, double h_min,
                 double max_turn = 0.5, double grading = 0.5)
    : s_(s), f_(f), h_(h), h_min_(std::max(h / 16, std::min(h, h_min))), max_turn_(max_turn), grading_(grading)
  {
    vertex_sizes();
    grade_on_surface();
    build_sources();
  }

  /// No point of the solid is finer than H.
  bool uniform() const { return sources_.empty(); }
  double size() const { return h_; }
  double finest() const { return finest_; }

  /// The spacing at p: H, or less near a source.
  double operator()(const Vec& p) const
  {
    if(uniform()) return h_;
    double best = h_;
    const long cx = cell(p[0]), cy = cell(p[1]), cz = cell(p[2]);
    for(long x = cx - 1; x <= cx + 1; ++x) for(long y = cy - 1; y <= cy + 1; ++y) for(long z = cz - 1; z <= cz + 1; ++z) {
      auto it = sources_.find(key(x, y, z));
      if(it == sources_.end()) continue;
      for(const auto& q : it->second) {
        const double dx = p[0] - q.first[0], dy = p[1] - q.first[1], dz = p[2] - q.first[2];
        best = std::min(best, q.second + grading_ * std::sqrt(dx * dx + dy * dy + dz * dz));
      }
    }
    return best;
  }

  /// Calls `f(q, r)` for each source q finer than `threshold`, with the radius r
  /// beyond which q no longer brings the field below it.
  template <class F>
  void for_each_source_below(double threshold, const F& f) const
  {
    for(const auto& c : sources_)
      for(const auto& q : c.second)
        if(q.second < threshold) f(q.first, (threshold - q.second) / grading_);
  }

  /// The spacing at surface vertex v (graded along the surface).
  double at_vertex(std::size_t v) const { return vertex_h_[v]; }

private:
  const Triangle_surface_3& s_;
  const Surface_features_3& f_;
  double h_, h_min_, max_turn_, grading_;
  std::vector<double> vertex_h_;
  double finest_ = 0;
  // sources (point, spacing) below H in cells of side reach_ = H / grading: every
  // source that can lower the field at p lies in p's cell or the next ones.
  std::unordered_map<std::uint64_t, std::vector<std::pair<Vec, double> > > sources_;

  double reach() const { return h_ / grading_; }
  long cell(double x) const { return long(std::floor(x / reach())); }
  static std::uint64_t key(long x, long y, long z)
  { return (std::uint64_t(x) * 0x9E3779B97F4A7C15ull) ^ (std::uint64_t(y) * 0xC2B2AE3D27D4EB4Full) ^ (std::uint64_t(z) * 0x165667B19E3779F9ull); }

  static double angle(const Vec& a, const Vec& b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }   // radians

  void lower(std::size_t v, double turn, double length)
  {
    if(!(turn > 0) || !(length > 0)) return;
    vertex_h_[v] = std::min(vertex_h_[v], std::max(h_min_, max_turn_ * length / turn));
  }

  void vertex_sizes()
  {
    vertex_h_.assign(s_.points.size(), h_);
    for(const auto& et : f_.edge_triangles()) {
      const int a = et.first.first, b = et.first.second;
      if(et.second.size() != 2 || f_.is_feature_edge(a, b)) continue;
      const int t1 = et.second[0], t2 = et.second[1];
      if(f_.triangle_patch[std::size_t(t1)] != f_.triangle_patch[std::size_t(t2)]) continue;
      const Vec& pa = s_.points[std::size_t(a)];
      const Vec e = s_.points[std::size_t(b)] - pa;
      const double len = norm(e);
      const Vec n1 = normal(t1), n2 = normal(t2);
      const double width = (norm(n1) + norm(n2)) / (2 * len);   // mean height over the edge
      lower(std::size_t(a), angle(n1, n2), width);
      lower(std::size_t(b), angle(n1, n2), width);
    }
    for(const auto& chain : f_.chains) {
      const bool closed = chain.front() == chain.back();
      const std::size_t n = chain.size();
      for(std::size_t k = closed ? 0 : 1; k + 1 < n; ++k) {
        const std::size_t prev = k > 0 ? k - 1 : n - 2;
        const Vec& p = s_.points[std::size_t(chain[prev])];
        const Vec& q = s_.points[std::size_t(chain[k])];
        const Vec& r = s_.points[std::size_t(chain[k + 1])];
        lower(std::size_t(chain[k]), angle(q - p, r - q), 0.5 * (norm(q - p) + norm(r - q)));
      }
    }
  }

  Vec normal(int t) const   // twice the area, outwards
  {
    const auto& T = s_.triangles[std::size_t(t)];
    return cross(s_.points[T[1]] - s_.points[T[0]], s_.points[T[2]] - s_.points[T[0]]);
  }

  // h(v) <= h(u) + grading |uv| along the surface's edges (Dijkstra from the finest).
  void grade_on_surface()
  {
    std::vector<std::vector<std::size_t> > adj(s_.points.size());
    for(const auto& et : f_.edge_triangles()) {
      adj[std::size_t(et.first.first)].push_back(std::size_t(et.first.second));
      adj[std::size_t(et.first.second)].push_back(std::size_t(et.first.first));
    }
    typedef std::pair<double, std::size_t> Item;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item> > queue;
    for(std::size_t v = 0; v < vertex_h_.size(); ++v) if(vertex_h_[v] < h_) queue.push({vertex_h_[v], v});
    while(!queue.empty()) {
      const Item top = queue.top();
      queue.pop();
      if(top.first > vertex_h_[top.second]) continue;
      for(std::size_t w : adj[top.second]) {
        const double g = top.first + grading_ * norm(s_.points[w] - s_.points[top.second]);
        if(g < vertex_h_[w]) { vertex_h_[w] = g; queue.push({g, w}); }
      }
    }
  }

  // Points of the triangles that have a vertex below H, at spacing half their
  // finest vertex's, with the spacing interpolated from the vertices (a long
  // triangle of a cylinder is fine all along); thinned to the finest one per cube
  // of side h_min / 2 (the field is then at most grading * h_min too large).
  void build_sources()
  {
    finest_ = h_;
    std::unordered_map<std::uint64_t, std::pair<Vec, double> > thin;
    const double side = 0.5 * h_min_;
    auto add = [&](const Vec& p, double size) {
      const std::uint64_t k = key(long(std::floor(p[0] / side)), long(std::floor(p[1] / side)), long(std::floor(p[2] / side)));
      auto it = thin.find(k);
      if(it == thin.end() || size < it->second.second) thin[k] = {p, size};
    };
    for(const auto& T : s_.triangles) {
      const double ha = vertex_h_[T[0]], hb = vertex_h_[T[1]], hc = vertex_h_[T[2]];
      const double finest = std::min({ha, hb, hc});
      if(!(finest < h_)) continue;
      finest_ = std::min(finest_, finest);
      const Vec &a = s_.points[T[0]], &b = s_.points[T[1]], &c = s_.points[T[2]];
      const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
      const int n = std::max(1, int(std::ceil(longest / (0.5 * finest))));
      for(int i = 0; i <= n; ++i) for(int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n, w = 1 - u - v;
        add({{w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1], w * a[2] + u * b[2] + v * c[2]}},
            w * ha + u * hb + v * hc);
      }
    }
    std::vector<std::pair<Vec, double> > sorted;   // a fixed order, whatever the hashing
    for(const auto& t : thin) sorted.push_back(t.second);
    std::sort(sorted.begin(), sorted.end());
    for(const auto& q : sorted) sources_[key(cell(q.first[0]), cell(q.first[1]), cell(q.first[2]))].push_back(q);
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SIZING_FIELD_3_H
