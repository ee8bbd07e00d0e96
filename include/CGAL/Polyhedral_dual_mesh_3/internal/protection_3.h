// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PROTECTION_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PROTECTION_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/*
  Protecting balls: the restricted Voronoi cells are boundary-conforming when
  every point x of a model face G is closer to a site on G's closure than to
  any other site. The surface is sampled densely (spacing `step`); each sample
  x on G gets r(x), its distance to the nearest site of G's closure, and the
  ball B(x, r(x) + 2 step) is forbidden to every site not on G's closure
  (interior sites and face sites of other faces). A boundary point within
  `step` of x is then closer to G's sites than to any admitted site.
*/
template <class EK>
class Protection_3
{
  typedef Search_traits_3<Exact_predicates_inexact_constructions_kernel> Traits;
  typedef Orthogonal_k_neighbor_search<Traits> Search;
  typedef Traits::Point_d Point;
  struct Ball { std::array<double, 3> c; double r; int face; };

public:
  Protection_3(const Domain_3<EK>& d, double h) : d_(d), step_(0.25 * h), cell_(h) {}

  int threads = 1;     ///< the same balls for any number

  /// Builds the balls from the sites on each face's closure.
  void build(const std::vector<Site>& boundary_sites)
  {
    std::vector<std::vector<Point> > closure(d_.faces.size());
    for(const Site& s : boundary_sites)
      for(int f : faces_of(s)) closure[std::size_t(f)].emplace_back(s.point[0], s.point[1], s.point[2]);
    balls_.clear();
    grid_.clear();
    for(std::size_t f = 0; f < d_.faces.size(); ++f) {
      if(closure[f].empty()) continue;
      typename Search::Tree tree(closure[f].begin(), closure[f].end());
      tree.build();      // before the parallel queries
      const std::vector<std::size_t>& triangles = d_.faces[f].triangles;
      collect_in_order(threads, triangles.size(), 8, [&](std::size_t i, std::vector<Ball>& balls) {
        sample_triangle(triangles[i], int(f), tree, balls);
      }, balls_);
    }
    reach_ = 1;
    max_radius_ = 0;
    for(std::size_t b = 0; b < balls_.size(); ++b) {
      reach_ = std::max(reach_, long(std::ceil(balls_[b].r / cell_)));
      max_radius_ = std::max(max_radius_, balls_[b].r);
      insert_in_grid(b);
    }
  }

  /// Is a site that lies on the closures of `faces` (none for an interior site) admissible at p?
  bool admits(const std::array<double, 3>& p, const std::vector<int>& faces) const
  {
    const long k[3] = {key(p[0]), key(p[1]), key(p[2])};
    for(long x = k[0] - reach_; x <= k[0] + reach_; ++x)
      for(long y = k[1] - reach_; y <= k[1] + reach_; ++y)
        for(long z = k[2] - reach_; z <= k[2] + reach_; ++z) {
          auto it = grid_.find(pack(x, y, z));
          if(it == grid_.end()) continue;
          for(std::size_t b : it->second) {
            const Ball& B = balls_[b];
            if(std::find(faces.begin(), faces.end(), B.face) != faces.end()) continue;
            const double dx = p[0] - B.c[0], dy = p[1] - B.c[1], dz = p[2] - B.c[2];
            if(dx * dx + dy * dy + dz * dz < B.r * B.r) return false;
          }
        }
    return true;
  }

  /// The largest ball's radius: a point farther than it from the surface is in no ball.
  double max_radius() const { return max_radius_; }

  std::vector<int> faces_of(const Site& s) const
  {
    switch(s.kind) {
      case Site::FACE: return {s.ref};
      case Site::EDGE: return {d_.edges[s.ref].face[0], d_.edges[s.ref].face[1]};
      case Site::CORNER: return d_.faces_at(d_.corners[s.ref]);
      default: return {};
    }
  }

private:
  const Domain_3<EK>& d_;
  double step_, cell_;
  long reach_ = 1;
  double max_radius_ = 0;
  std::vector<Ball> balls_;
  std::unordered_map<std::uint64_t, std::vector<std::size_t> > grid_;

  long key(double x) const { return long(std::floor(x / cell_)); }
  static std::uint64_t pack(long x, long y, long z)
  { return (std::uint64_t(x & 0x1fffff) << 42) | (std::uint64_t(y & 0x1fffff) << 21) | std::uint64_t(z & 0x1fffff); }

  void sample_triangle(std::size_t t, int f, const typename Search::Tree& tree, std::vector<Ball>& balls) const
  {
    const auto& T = d_.triangle(t);
    const auto &a = d_.surface.points[T[0]], &b = d_.surface.points[T[1]], &c = d_.surface.points[T[2]];
    auto len = [](const std::array<double, 3>& p, const std::array<double, 3>& q) {
      return std::sqrt((p[0]-q[0])*(p[0]-q[0]) + (p[1]-q[1])*(p[1]-q[1]) + (p[2]-q[2])*(p[2]-q[2]));
    };
    const int n = std::max(1, int(std::ceil(std::max({len(a, b), len(b, c), len(c, a)}) / step_)));
    for(int i = 0; i <= n; ++i)
      for(int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n, w = 1 - u - v;
        const std::array<double, 3> x{{w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1],
                                       w * a[2] + u * b[2] + v * c[2]}};
        Search search(tree, Point(x[0], x[1], x[2]), 1);
        const double r = std::sqrt(search.begin()->second) + 2 * step_;
        balls.push_back({x, r, f});
      }
  }

  void insert_in_grid(std::size_t b) { grid_[pack(key(balls_[b].c[0]), key(balls_[b].c[1]), key(balls_[b].c[2]))].push_back(b); }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PROTECTION_3_H
