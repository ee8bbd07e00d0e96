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

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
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
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;
  typedef Traits::Point_d Point;
  struct Ball { std::array<double, 3> c; double r; int face; std::array<double, 3> nearest; };

public:
  Protection_3(const Domain_3<EK>& d, double h) : d_(d), step_(0.25 * h), cell_(h) {}

  int threads = 1;     ///< the same balls for any number

  /// Builds the balls from the sites on each face's closure.
  void build(const std::vector<Site>& boundary_sites)
  {
    std::vector<std::vector<Point> > closure(d_.faces.size());
    for(const Site& s : boundary_sites)
      for(int f : faces_of(s)) closure[std::size_t(f)].emplace_back(s.point[0], s.point[1], s.point[2]);
    std::vector<std::unique_ptr<typename Search::Tree> > trees(d_.faces.size());
    std::vector<Sampled_triangle> triangles;      // face by face, each face's triangles in order
    std::size_t total = 0;
    for(std::size_t f = 0; f < d_.faces.size(); ++f) {
      if(closure[f].empty()) continue;
      trees[f].reset(new typename Search::Tree(closure[f].begin(), closure[f].end()));
      trees[f]->build();      // before the parallel queries
      for(std::size_t t : d_.faces[f].triangles) {
        const Sampled_triangle s{t, int(f), divisions(t), total};
        total += std::size_t(s.n + 1) * std::size_t(s.n + 2) / 2;
        triangles.push_back(s);
      }
    }
    // the balls in place, a band of `block` rows of a triangle's samples per task
    std::vector<std::pair<std::size_t, int> > bands;
    for(std::size_t k = 0; k < triangles.size(); ++k)
      for(int i = 0; i <= triangles[k].n; i += block) bands.emplace_back(k, i);
    balls_.assign(total, Ball());
    grid_.clear();
    for_each_index(threads, bands.size(), [&](std::size_t b) {
      const Sampled_triangle& s = triangles[bands[b].first];
      sample_band(s, bands[b].second, *trees[std::size_t(s.face)]);
    });
    update_reach();
    sort_into_grid();
  }

  /// The balls once `removed` sites are gone and `kept` are left: those whose nearest
  /// site was removed grow to the nearest kept one (the same balls as `build(kept)`).
  void remove_sites(const std::vector<Site>& removed, const std::vector<Site>& kept)
  {
    std::vector<std::set<std::array<double, 3> > > gone(d_.faces.size());
    for(const Site& s : removed)
      for(int f : faces_of(s)) gone[std::size_t(f)].insert(s.point);
    std::vector<std::vector<Point> > closure(d_.faces.size());
    for(const Site& s : kept)
      for(int f : faces_of(s))
        if(!gone[std::size_t(f)].empty()) closure[std::size_t(f)].emplace_back(s.point[0], s.point[1], s.point[2]);
    std::vector<std::unique_ptr<typename Search::Tree> > trees(d_.faces.size());
    for(std::size_t f = 0; f < d_.faces.size(); ++f)
      if(!gone[f].empty() && !closure[f].empty()) {
        trees[f].reset(new typename Search::Tree(closure[f].begin(), closure[f].end()));
        trees[f]->build();
      }
    for_each_index(threads, balls_.size(), [&](std::size_t b) {
      Ball& B = balls_[b];
      const std::size_t f = std::size_t(B.face);
      if(gone[f].count(B.nearest) == 0) return;
      if(!trees[f]) CGAL_error_msg("a model face lost every site of its closure");
      Search search(*trees[f], Point(B.c[0], B.c[1], B.c[2]), 1);
      set_radius(B, search);
    }, 1024);
    update_reach();
  }

  /// Is a site that lies on the closures of `faces` (none for an interior site) admissible at p?
  bool admits(const std::array<double, 3>& p, const std::vector<int>& faces) const
  {
    const long k[3] = {key(p[0]), key(p[1]), key(p[2])};
    // how far p is from grid cell j along axis i (0 inside its slab), less a slack for
    // the rounding of the cells' bounds: only cells surely out of reach are skipped
    auto gap = [&](int i, long j) {
      const double lo = double(j) * cell_, hi = lo + cell_, x = p[std::size_t(i)];
      return std::max(0., (x < lo ? lo - x : (x > hi ? x - hi : 0.)) - 1e-9 * cell_);
    };
    const double reach2 = max_radius_ * max_radius_;
    for(long x = k[0] - reach_; x <= k[0] + reach_; ++x)
      for(long y = k[1] - reach_; y <= k[1] + reach_; ++y)
        for(long z = k[2] - reach_; z <= k[2] + reach_; ++z) {
          const double gx = gap(0, x), gy = gap(1, y), gz = gap(2, z);
          if(gx * gx + gy * gy + gz * gz >= reach2) continue;     // no ball of that cell reaches p
          auto it = grid_.find(pack(x, y, z));
          if(it == grid_.end()) continue;
          for(std::size_t b = it->second.first; b < it->second.second; ++b) {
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
  std::unordered_map<std::uint64_t, std::pair<std::size_t, std::size_t> > grid_;   // grid cell -> its balls' range

  long key(double x) const { return long(std::floor(x / cell_)); }
  static std::uint64_t pack(long x, long y, long z)
  { return (std::uint64_t(x & 0x1fffff) << 42) | (std::uint64_t(y & 0x1fffff) << 21) | std::uint64_t(z & 0x1fffff); }

  // A model triangle's samples: a grid of n + 1 rows, its balls from balls_[first] on.
  struct Sampled_triangle { std::size_t triangle; int face; int n; std::size_t first; };
  static constexpr int block = 8;     // samples' blocks of block x block, one range search each

  static double distance(const std::array<double, 3>& p, const std::array<double, 3>& q)
  { return std::sqrt(squared_distance_between(p, q)); }

  int divisions(std::size_t t) const
  {
    const auto& T = d_.triangle(t);
    const auto &a = d_.surface.points[T[0]], &b = d_.surface.points[T[1]], &c = d_.surface.points[T[2]];
    return std::max(1, int(std::ceil(std::max({distance(a, b), distance(b, c), distance(c, a)}) / step_)));
  }

  // The balls of rows [bi, bi + block) of triangle s's samples. The nearest sites of a
  // block of samples are among those within 2 R + D of the block's centre (R: the
  // block's radius, D: the centre's nearest site): one range search per block, then
  // each sample's nearest among them, as a nearest-neighbour query would find it.
  void sample_band(const Sampled_triangle& s, int bi, const typename Search::Tree& tree)
  {
    const auto& T = d_.triangle(s.triangle);
    const auto &a = d_.surface.points[T[0]], &b = d_.surface.points[T[1]], &c = d_.surface.points[T[2]];
    const int n = s.n;
    auto index = [&](int i, int j) { return s.first + std::size_t(i * (n + 1) - i * (i - 1) / 2 + j); };   // row i starts after rows 0..i-1
    for(int i = bi; i < bi + block && i <= n; ++i)
      for(int j = 0; i + j <= n; ++j) {
        const double u = double(i) / n, v = double(j) / n, w = 1 - u - v;
        balls_[index(i, j)] = {{{w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1],
                                 w * a[2] + u * b[2] + v * c[2]}}, 0, s.face, {{0, 0, 0}}};
      }
    std::vector<Point> candidates;
    for(int bj = 0; bi + bj <= n; bj += block) {
      std::array<double, 3> centre{{0, 0, 0}};
      int count = 0;
      for(int i = bi; i < bi + block && i <= n; ++i)
        for(int j = bj; j < bj + block && i + j <= n; ++j, ++count)
          for(int k = 0; k < 3; ++k) centre[std::size_t(k)] += balls_[index(i, j)].c[std::size_t(k)];
      for(double& x : centre) x /= count;
      double radius = 0;
      for(int i = bi; i < bi + block && i <= n; ++i)
        for(int j = bj; j < bj + block && i + j <= n; ++j) radius = std::max(radius, distance(balls_[index(i, j)].c, centre));
      Search nearest(tree, Point(centre[0], centre[1], centre[2]), 1);
      const double reach = (2 * radius + std::sqrt((*nearest.begin()).second)) * (1 + 1e-9) + 1e-300;
      candidates.clear();
      tree.search(std::back_inserter(candidates), Sphere(Point(centre[0], centre[1], centre[2]), reach, 0.));
      for(int i = bi; i < bi + block && i <= n; ++i)
        for(int j = bj; j < bj + block && i + j <= n; ++j) set_radius(balls_[index(i, j)], candidates);
    }
  }

  // r(x), the distance from the ball's centre to the nearest of `sites` (which holds its
  // nearest site), + 2 step; squared distances summed as the neighbour search sums them.
  void set_radius(Ball& b, const std::vector<Point>& sites) const
  {
    double best = std::numeric_limits<double>::infinity();
    for(const Point& p : sites) {
      const double h0 = b.c[0] - p.x(), h1 = b.c[1] - p.y(), h2 = b.c[2] - p.z();
      double d = h0 * h0;
      d += h1 * h1;
      d += h2 * h2;
      if(d < best) { best = d; b.nearest = {{p.x(), p.y(), p.z()}}; }
    }
    if(!(best < std::numeric_limits<double>::infinity())) CGAL_error_msg("no site near a protecting ball");
    b.r = std::sqrt(best) + 2 * step_;
  }

  // r(x), the distance from the ball's centre to its nearest site, + 2 step.
  void set_radius(Ball& b, const Search& search) const
  {
    const auto nearest = *search.begin();     // (a copy: the iterator makes the pair on the fly)
    b.nearest = {{nearest.first.x(), nearest.first.y(), nearest.first.z()}};
    b.r = std::sqrt(nearest.second) + 2 * step_;
  }

  void update_reach()
  {
    reach_ = 1;
    max_radius_ = 0;
    for(const Ball& b : balls_) {
      reach_ = std::max(reach_, long(std::ceil(b.r / cell_)));
      max_radius_ = std::max(max_radius_, b.r);
    }
  }

  // The balls sorted by grid cell (then by index), each cell's range in the grid.
  void sort_into_grid()
  {
    std::vector<std::pair<std::uint64_t, std::size_t> > keyed(balls_.size());
    for_each_index(threads, balls_.size(), [&](std::size_t b) {
      keyed[b] = std::make_pair(pack(key(balls_[b].c[0]), key(balls_[b].c[1]), key(balls_[b].c[2])), b);
    }, 4096);
    parallel_sort(threads, keyed);
    std::vector<Ball> sorted(balls_.size());
    for_each_index(threads, balls_.size(), [&](std::size_t i) { sorted[i] = balls_[keyed[i].second]; }, 4096);
    balls_.swap(sorted);
    grid_.clear();
    for(std::size_t i = 0; i < keyed.size();) {
      std::size_t j = i + 1;
      while(j < keyed.size() && keyed[j].first == keyed[i].first) ++j;
      grid_.emplace(keyed[i].first, std::make_pair(i, j));
      i = j;
    }
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_PROTECTION_3_H
