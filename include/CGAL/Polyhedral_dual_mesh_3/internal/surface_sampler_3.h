// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_SAMPLER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_SAMPLER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/graded_lattice_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sizing_field_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Sites for any triangle surface (curved faces, several regions): corners,
/// feature chains at the local spacing h (the sizing field: H, or less where the
/// surface bends faster), each smooth patch by greedy Poisson-disk sampling
/// (radius `face_radius` h, candidates on a fine grid of every triangle), and the
/// interior on nested body-centred cubic lattices (spacing H, H/2, ... where h
/// asks for it) kept `interior_margin` h away from the surface.
class Surface_sampler_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef std::array<double, 3> Vec;
  typedef std::vector<IK::Triangle_3>::const_iterator Tri_it;
  typedef AABB_tree<AABB_traits<IK, AABB_triangle_primitive<IK, Tri_it> > > Tri_tree;

  double face_radius = 0.85;
  double edge_clearance = 0.7;
  double interior_margin = 0.5;
  double protection_factor = 1.2;

  Surface_sampler_3(const Triangle_surface_3& s, const Surface_features_3& f, const Background_mesh_3& bg,
                    const Sizing_field_3& size)
    : s_(s), f_(f), bg_(bg), size_(size), h_(size.size())
  {
    for(const auto& t : s.triangles) triangles_.emplace_back(P(t[0]), P(t[1]), P(t[2]));
    tree_.insert(triangles_.begin(), triangles_.end());
    tree_.accelerate_distance_queries();
  }

  void sample_boundary(std::vector<Site>& out)
  {
    for(int c : f_.corners) add(out, {s_.points[std::size_t(c)], Site::CORNER, c}, -1);
    for(std::size_t c = 0; c < f_.chains.size(); ++c) sample_chain(int(c), out);
    for(int p = 0; p < f_.number_of_patches; ++p) sample_patch(p, out);
    build_protection();
  }

  void sample_interior(std::vector<Site>& out) const
  {
    Bbox_3 b;
    for(const auto& p : s_.points) b += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    for_each_graded_lattice_point(b, size_, [&](const Vec& p) { add_interior(p, out); });
  }

  void filter_user_points(const std::vector<Vec>& pts, std::vector<Site>& out) const
  { for(const Vec& p : pts) add_interior(p, out); }

  double distance_to_surface(const Vec& p) const { return std::sqrt(tree_.squared_distance(IK::Point_3(p[0], p[1], p[2]))); }

private:
  const Triangle_surface_3& s_;
  const Surface_features_3& f_;
  const Background_mesh_3& bg_;
  const Sizing_field_3& size_;
  double h_;
  std::vector<IK::Triangle_3> triangles_;
  Tri_tree tree_;
  // accepted boundary sites in a hash grid of cell h: (point, patch or -1 for corners and chains)
  std::unordered_map<Cell_index, std::vector<std::pair<Vec, int> >, Cell_index_hash> grid_;
  std::vector<Vec> probes_;
  std::unordered_map<Cell_index, std::vector<std::pair<Vec, double> >, Cell_index_hash> balls_;
  double max_ball_ = 0;

  IK::Point_3 P(std::size_t v) const { return IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }

  static Cell_index key(long x, long y, long z) { return {{x, y, z}}; }
  long cell(double x) const { return long(std::floor(x / h_)); }

  void add(std::vector<Site>& out, const Site& s, int patch)
  {
    out.push_back(s);
    grid_[key(cell(s.point[0]), cell(s.point[1]), cell(s.point[2]))].push_back({s.point, patch});
  }

  // Is p farther than `edge_clearance` H from corner and chain sites and than
  // `face_radius` H from the sites of its own patch?
  bool free(const Vec& p, int patch) const
  {
    const long cx = cell(p[0]), cy = cell(p[1]), cz = cell(p[2]);
    const double local = size_(p), re = edge_clearance * local, rf = face_radius * local;
    for(long x = cx - 1; x <= cx + 1; ++x) for(long y = cy - 1; y <= cy + 1; ++y) for(long z = cz - 1; z <= cz + 1; ++z) {
      auto it = grid_.find(key(x, y, z));
      if(it == grid_.end()) continue;
      for(const auto& q : it->second) {
        if(q.second >= 0 && q.second != patch) continue;
        const double r = q.second < 0 ? re : rf;
        const double dx = p[0] - q.first[0], dy = p[1] - q.first[1], dz = p[2] - q.first[2];
        if(dx * dx + dy * dy + dz * dz < r * r) return false;
      }
    }
    return true;
  }

  static double length(const Vec& a, const Vec& b)
  { return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])); }

  void sample_chain(int c, std::vector<Site>& out)
  {
    const auto& chain = f_.chains[std::size_t(c)];
    // arc length, in units of the local spacing times H (plain length where it is H)
    std::vector<double> arc(1, 0.0);
    for(std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const std::size_t a = std::size_t(chain[k]), b = std::size_t(chain[k + 1]);
      const double l = length(s_.points[a], s_.points[b]);
      arc.push_back(arc.back() + (size_.uniform() ? l : l * h_ / (0.5 * (size_.at_vertex(a) + size_.at_vertex(b)))));
    }
    const double L = arc.back();
    for(std::size_t k = 0; k + 1 < chain.size(); ++k) {     // protection probes along the chain
      const Vec &a = s_.points[std::size_t(chain[k])], &b = s_.points[std::size_t(chain[k + 1])];
      const int m = std::max(1, int(std::ceil((arc[k + 1] - arc[k]) / (0.25 * h_))));
      for(int i = 1; i < m; ++i) {
        const double t = double(i) / m;
        probes_.push_back({{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}});
      }
    }
    const bool closed = chain.front() == chain.back();
    const int n = std::max(closed ? 3 : 1, int(std::lround(L / h_)));
    std::size_t seg = 0;
    for(int k = closed ? 0 : 1; k < n; ++k) {
      const double t_arc = L * k / n;
      while(seg + 2 < arc.size() && arc[seg + 1] < t_arc) ++seg;
      const double t = (t_arc - arc[seg]) / (arc[seg + 1] - arc[seg]);
      const Vec &a = s_.points[std::size_t(chain[seg])], &b = s_.points[std::size_t(chain[seg + 1])];
      add(out, {{{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}}, Site::EDGE, c}, -1);
    }
  }

  // Candidates on a grid of spacing h/4 in every triangle of the patch, visited
  // in a fixed pseudo-random order; each kept when free.
  void sample_patch(int patch, std::vector<Site>& out)
  {
    std::vector<Vec> cand;
    for(std::size_t t = 0; t < s_.triangles.size(); ++t) {
      if(f_.triangle_patch[t] != patch) continue;
      const auto& T = s_.triangles[t];
      const Vec &a = s_.points[T[0]], &b = s_.points[T[1]], &c = s_.points[T[2]];
      const double step = 0.25 * std::min({size_.at_vertex(T[0]), size_.at_vertex(T[1]), size_.at_vertex(T[2])});
      const int n = std::max(1, int(std::ceil(std::max({length(a, b), length(b, c), length(c, a)}) / step)));
      for(int i = 0; i <= n; ++i) for(int j = 0; i + j <= n; ++j) {
        if((i == 0 && j == 0) || i == n || j == n) continue;      // not on the triangle's corners
        const double u = double(i) / n, v = double(j) / n, w = 1 - u - v;
        if(w < 0) continue;
        cand.push_back({{w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1], w * a[2] + u * b[2] + v * c[2]}});
      }
      if(n == 1) cand.push_back({{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}});
    }
    std::mt19937 rng(12345u + unsigned(patch));
    std::shuffle(cand.begin(), cand.end(), rng);
    for(const Vec& p : cand)
      if(free(p, patch)) add(out, {p, Site::FACE, patch}, patch);
    probes_.insert(probes_.end(), cand.begin(), cand.end());
  }

  // Kept inside, `interior_margin` H from the surface, and farther from the
  // nearest surface point than that point's nearest boundary site (so the surface
  // there stays in the boundary sites' cells: boundary conformity, as the
  // protecting balls of the planar pipeline).
  void add_interior(const Vec& p, std::vector<Site>& out) const
  {
    const IK::Point_3 x(p[0], p[1], p[2]);
    const IK::Point_3 q = tree_.closest_point(x);
    const double d = std::sqrt(CGAL::squared_distance(x, q));
    if(d < interior_margin * size_(p)) return;
    if(d < protection_factor * nearest_boundary_site({{q.x(), q.y(), q.z()}}) || protected_point(p)) return;
    if(bg_.region_of(p) < 0) return;
    out.push_back({p, Site::INTERIOR, -1});
  }

  // Protecting balls: around surface probes (the patch candidates and the surface
  // vertices), of radius the distance to the nearest boundary site.
  void build_protection()
  {
    for(const auto& p : s_.points) probes_.push_back(p);
    for(const Vec& q : probes_) {
      const double r = nearest_boundary_site(q);
      if(!(r < 1e299)) continue;
      balls_[key(cell(q[0]), cell(q[1]), cell(q[2]))].push_back({q, r});
      max_ball_ = std::max(max_ball_, r);
    }
    probes_.clear();
    probes_.shrink_to_fit();
  }

  bool protected_point(const Vec& p) const
  {
    const long cx = cell(p[0]), cy = cell(p[1]), cz = cell(p[2]);
    const long n = std::min(3L, long(std::ceil(max_ball_ / h_)));
    for(long x = cx - n; x <= cx + n; ++x) for(long y = cy - n; y <= cy + n; ++y) for(long z = cz - n; z <= cz + n; ++z) {
      auto it = balls_.find(key(x, y, z));
      if(it == balls_.end()) continue;
      for(const auto& b : it->second) {
        const double dx = p[0] - b.first[0], dy = p[1] - b.first[1], dz = p[2] - b.first[2];
        if(dx * dx + dy * dy + dz * dz < b.second * b.second) return true;
      }
    }
    return false;
  }

  double nearest_boundary_site(const Vec& p) const
  {
    const long cx = cell(p[0]), cy = cell(p[1]), cz = cell(p[2]);
    double best = 1e300;
    for(long r = 1; r <= 3 && best > double(r - 1) * h_; ++r)   // rings of cells until the nearest is certain
      for(long x = cx - r; x <= cx + r; ++x) for(long y = cy - r; y <= cy + r; ++y) for(long z = cz - r; z <= cz + r; ++z) {
        if(std::max({std::abs(x - cx), std::abs(y - cy), std::abs(z - cz)}) != r && r > 1) continue;
        auto it = grid_.find(key(x, y, z));
        if(it == grid_.end()) continue;
        for(const auto& s : it->second) {
          const double dx = p[0] - s.first[0], dy = p[1] - s.first[1], dz = p[2] - s.first[2];
          best = std::min(best, std::sqrt(dx * dx + dy * dy + dz * dz));
        }
      }
    return best;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SURFACE_SAMPLER_3_H
