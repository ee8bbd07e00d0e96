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
#include <CGAL/Polyhedral_dual_mesh_3/internal/ball_grid_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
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
/// vertex (the turn over the mean length of its two segments). With `h_thin` > 0:
/// where the solid, or the gap between two of its parts, is thin, the spacing is at most
/// `thickness_share` times the thickness (the distance from points of each triangle,
/// along its normal both ways, to the first other triangle), down to `h_thin`
/// (kept between H/16 and `h_min`): the balls and cells of the two sides must not meet.
class Sizing_field_3
{
public:
  typedef std::array<double, 3> Vec;

  Sizing_field_3(const Triangle_surface_3& s, const Surface_features_3& f, double h, double h_min,
                 double h_thin = 0, int threads = 1, double max_turn = 0.5, double grading = 0.5)
    : s_(s), f_(f), h_(h), h_min_(std::max(h / 16, std::min(h, h_min))),
      h_thin_(h_thin > 0 ? std::max(h / 16, std::min(h_min_, h_thin)) : h_min_),
      max_turn_(max_turn), grading_(grading)
  {
    vertex_sizes();
    if(h_thin > 0) thickness_sizes(threads);
    grade_on_surface();
    build_sources();
  }

  /// No point of the solid is finer than H.
  bool uniform() const { return sources_.empty(); }
  double size() const { return h_; }
  double finest() const { return finest_; }
  /// The field grows by at most this times the distance (its Lipschitz constant).
  double grading() const { return grading_; }

  /// The spacing at p: H, or less near a source (min over the sources q of
  /// spacing(q) + grading |pq|, by branch and bound in a kd-tree of the sources).
  double operator()(const Vec& p) const
  {
    if(uniform()) return h_;
    double best = h_;
    int stack[64];
    int top = 0;
    stack[top++] = 0;
    while(top > 0) {
      const Node& n = nodes_[std::size_t(stack[--top])];
      if(n.finest + grading_ * box_distance(n, p) >= best) continue;
      if(n.left < 0) {
        for(std::uint32_t k = n.begin; k < n.end; ++k) {
          const auto& q = sources_[k];
          const double dx = p[0] - q.first[0], dy = p[1] - q.first[1], dz = p[2] - q.first[2];
          best = std::min(best, q.second + grading_ * std::sqrt(dx * dx + dy * dy + dz * dz));
        }
        continue;
      }
      const bool left_first = box_distance(nodes_[std::size_t(n.left)], p) <= box_distance(nodes_[std::size_t(n.right)], p);
      stack[top++] = left_first ? n.right : n.left;     // the nearer child is looked at first
      stack[top++] = left_first ? n.left : n.right;
    }
    return best;
  }

  /// Calls `f(q, r)` for each source q finer than `threshold`, with the radius r
  /// beyond which q no longer brings the field below it.
  template <class F>
  void for_each_source_below(double threshold, const F& f) const
  {
    for(const auto& q : sources_)
      if(q.second < threshold) f(q.first, (threshold - q.second) / grading_);
  }

  /// The spacing at surface vertex v (graded along the surface).
  double at_vertex(std::size_t v) const { return vertex_h_[v]; }

private:
  const Triangle_surface_3& s_;
  const Surface_features_3& f_;
  double h_, h_min_, h_thin_, max_turn_, grading_;
  double thickness_share_ = 0.4;
  std::vector<std::pair<Vec, double> > thickness_sources_;
  std::vector<double> vertex_h_;
  double finest_ = 0;
  // The sources (point, spacing below H) in a kd-tree: each node holds a range of
  // them, their bounding box and their finest spacing, a lower bound of the field
  // they make anywhere in the box.
  struct Node
  {
    Vec lo, hi;
    double finest;
    std::uint32_t begin, end;
    int left = -1, right = -1;
  };
  std::vector<std::pair<Vec, double> > sources_;
  std::vector<Node> nodes_;

  static double box_distance(const Node& n, const Vec& p)
  {
    double d2 = 0;
    for(int k = 0; k < 3; ++k) {
      const double d = std::max({n.lo[k] - p[k], 0.0, p[k] - n.hi[k]});
      d2 += d * d;
    }
    return std::sqrt(d2);
  }

  int build_tree(std::uint32_t begin, std::uint32_t end, int depth)
  {
    Node n;
    n.begin = begin;
    n.end = end;
    n.lo = n.hi = sources_[begin].first;
    n.finest = sources_[begin].second;
    for(std::uint32_t k = begin; k < end; ++k) {
      for(int i = 0; i < 3; ++i) { n.lo[i] = std::min(n.lo[i], sources_[k].first[i]); n.hi[i] = std::max(n.hi[i], sources_[k].first[i]); }
      n.finest = std::min(n.finest, sources_[k].second);
    }
    const int id = int(nodes_.size());
    nodes_.push_back(n);
    if(end - begin <= 8 || depth >= 30) return id;     // the query's stack holds 2 per level
    int axis = 0;
    for(int i = 1; i < 3; ++i) if(n.hi[i] - n.lo[i] > n.hi[axis] - n.lo[axis]) axis = i;
    const std::uint32_t mid = begin + (end - begin) / 2;
    std::nth_element(sources_.begin() + begin, sources_.begin() + mid, sources_.begin() + end,
                     [axis](const auto& a, const auto& b) { return a.first[axis] < b.first[axis] || (a.first[axis] == b.first[axis] && a < b); });
    const int left = build_tree(begin, mid, depth + 1), right = build_tree(mid, end, depth + 1);
    nodes_[std::size_t(id)].left = left;
    nodes_[std::size_t(id)].right = right;
    return id;
  }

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

  // The first hit of `ray` (from a point of triangle `own`) on another triangle, where
  // it lies within the traversed segment of the ray: the traversal traits of an
  // AABB_tree visit only the boxes that the segment meets (the whole ray's path
  // through the tree is long), and keep the hit nearest by the same ray parameter
  // and from the same intersections as AABB_tree::first_intersection().
  template <class Tree, class K>
  struct First_hit_within
  {
    typedef typename Tree::Primitive Primitive;
    const typename K::Ray_3& ray;
    typename Primitive::Id own;
    typename K::Vector_3 v;
    int axis = 0;
    double best = std::numeric_limits<double>::infinity();
    boost::optional<typename K::Point_3> point;     // none where the nearest hit is a segment (coplanar)

    First_hit_within(const typename K::Ray_3& r, typename Primitive::Id own) : ray(r), own(own), v(r.to_vector())
    { for(int i = 1; i < 3; ++i) if(std::abs(v[i]) > std::abs(v[axis])) axis = i; }

    bool go_further() const { return true; }
    template <class Node>
    bool do_intersect(const typename K::Segment_3& s, const Node& node) const { return CGAL::do_intersect(s, node.bbox()); }
    void intersection(const typename K::Segment_3&, const Primitive& primitive)
    {
      if(primitive.id() == own) return;
      const auto hit = CGAL::intersection(ray, *primitive.id());
      if(!hit) return;
      const typename K::Point_3* q = boost::get<typename K::Point_3>(&*hit);
      const typename K::Segment_3* s = boost::get<typename K::Segment_3>(&*hit);
      const double t = q ? parameter(*q) : std::min(parameter(s->source()), parameter(s->target()));
      if(!(t < best)) return;
      best = t;
      point = q ? boost::make_optional(*q) : boost::none;
    }
    double parameter(const typename K::Point_3& x) const { return (x[axis] - ray.source()[axis]) / v[axis]; }
  };

  // Sources where the solid or a gap is thin: points inside each triangle, shot along
  // its normal both ways to the first other triangle at distance t, give the spacing
  // thickness_share * t (not below h_thin) where that is below H. The points are H/2
  // apart, then as far apart as the spacing found on the triangle asks.
  void thickness_sizes(int threads)
  {
    typedef Exact_predicates_inexact_constructions_kernel K;
    typedef std::vector<K::Triangle_3>::const_iterator Tri_it;
    typedef AABB_tree<AABB_traits<K, AABB_triangle_primitive<K, Tri_it> > > Tree;
    std::vector<K::Triangle_3> tris;
    for(const auto& T : s_.triangles) tris.emplace_back(point(T[0]), point(T[1]), point(T[2]));
    if(tris.empty()) return;
    Tree tree(tris.begin(), tris.end());
    tree.build();     // now: threads query it
    const double reach = 1.01 * h_ / thickness_share_;     // a hit farther away asks for no less than H
    // the triangles on threads, their sources joined in triangle order
    collect_in_order(threads, tris.size(), 16, [&](std::size_t t, std::vector<std::pair<Vec, double> >& out) {
      Vec n = normal(int(t));
      const double l = norm(n);
      if(!(l > 0)) return;
      for(double& x : n) x /= l;
      auto shoot = [&](const Vec& p) {     // the spacing the thickness asks at p, H if none
        double size = h_;
        for(double side : {1.0, -1.0}) {
          const K::Ray_3 ray(K::Point_3(p[0], p[1], p[2]), K::Vector_3(side * n[0], side * n[1], side * n[2]));
          First_hit_within<Tree, K> hit(ray, tris.cbegin() + std::ptrdiff_t(t));
          tree.traversal(K::Segment_3(ray.source(), ray.source() + reach * ray.to_vector()), hit);
          if(hit.point) size = std::min(size, std::max(h_thin_, thickness_share_ * std::sqrt(CGAL::squared_distance(*hit.point, ray.source()))));
        }
        if(size < h_) out.push_back({p, size});
        return size;
      };
      const double finest = sample_triangle(t, 0.5 * h_, shoot);
      if(finest < h_) sample_triangle(t, finest, shoot);
    }, thickness_sources_);
  }

  // Calls f at the centroids of the sub-triangles of a split of triangle t into
  // pieces at most `step` long; returns the smallest value f gives.
  template <class F>
  double sample_triangle(std::size_t t, double step, const F& f) const
  {
    const auto& T = s_.triangles[t];
    const Vec &a = s_.points[T[0]], &b = s_.points[T[1]], &c = s_.points[T[2]];
    const double longest = std::max({norm(b - a), norm(c - b), norm(a - c)});
    const int n = std::max(1, int(std::min(2048.0, std::ceil(longest / step))));
    double finest = h_;
    auto at = [&](double u, double v) {
      const double w = 1 - u - v;
      finest = std::min(finest, f(Vec{{w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1], w * a[2] + u * b[2] + v * c[2]}}));
    };
    for(int i = 0; i < n; ++i) for(int j = 0; i + j < n; ++j) {
      at((i + 1.0 / 3) / n, (j + 1.0 / 3) / n);                             // upright sub-triangle
      if(i + j + 1 < n) at((i + 2.0 / 3) / n, (j + 2.0 / 3) / n);           // and the inverted one
    }
    return finest;
  }

  Exact_predicates_inexact_constructions_kernel::Point_3 point(std::size_t v) const
  { return {s_.points[v][0], s_.points[v][1], s_.points[v][2]}; }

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
  // triangle of a cylinder is fine all along), and the thickness sources; thinned to
  // the finest one per cube of side h_thin / 2 (the field is then at most
  // grading * h_thin too large).
  void build_sources()
  {
    finest_ = h_;
    std::unordered_map<Cell_index, std::pair<Vec, double>, Cell_index_hash> thin;
    const double side = 0.5 * h_thin_;
    auto add = [&](const Vec& p, double size) {
      const Cell_index k = Grid_cells::cell_of(p, side);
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
    for(const auto& q : thickness_sources_) { add(q.first, q.second); finest_ = std::min(finest_, q.second); }
    thickness_sources_.clear();
    thickness_sources_.shrink_to_fit();
    for(const auto& t : thin) sources_.push_back(t.second);
    std::sort(sources_.begin(), sources_.end());   // a fixed order, whatever the hashing
    if(sources_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max())) throw std::length_error("too many spacing sources");
    if(!sources_.empty()) build_tree(0, std::uint32_t(sources_.size()), 0);
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SIZING_FIELD_3_H
