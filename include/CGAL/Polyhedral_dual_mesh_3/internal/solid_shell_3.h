// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SOLID_SHELL_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SOLID_SHELL_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_mesh_of_3.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The solid that a closed, consistently oriented surface bounds, with no region seed and
/// no fin, where that solid is one region: one outward shell, and possibly inward shells
/// inside it (cavities: a body in a box for external flow). It is found with no
/// tetrahedralization. Whether a point lies in the closed solid is decided exactly:
/// - a grid of boxes, each marked by whether its closed box (widened by a margin far
///   above rounding) meets the surface, by exact triangle-box tests;
/// - the boxes that meet no triangle are inside or outside as a whole, one connected
///   set of them at a time (one exact test of one of its points);
/// - a point in a box that meets the surface gets CGAL's `Side_of_triangle_mesh`
///   (exact ray parity over all the shells: inside the outward one and in no cavity).
class Solid_shell_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef std::array<double, 3> Vec;

  Solid_shell_3(const Solid_shell_3&) = delete;
  Solid_shell_3& operator=(const Solid_shell_3&) = delete;

  /// The solid of `s` with boxes of about `spacing` (fewer than 2^24 of them), or null
  /// if `s` does not bound one solid so.
  static std::unique_ptr<Solid_shell_3> of(const Triangle_surface_3& s, double spacing)
  {
    if(!s.region_seeds.empty() || !s.fin_triangles.empty() || s.triangles.empty()) return nullptr;
    std::unique_ptr<Solid_shell_3> shell(new Solid_shell_3(s));
    if(!shell->one_solid()) return nullptr;
    shell->side_.reset(new Side(shell->mesh_));
    shell->build_grid(spacing);
    return shell;
  }

  /// Whether p lies in the closed solid (exact). Read only: threads may call it at once.
  bool contains(const Vec& p) const
  {
    for(int a = 0; a < 3; ++a)
      if(p[a] < box_.min(a) || p[a] > box_.max(a)) return false;   // the solid lies in its surface's box
    const std::size_t v = voxel_of(p);
    if(v < state_.size() && state_[v] != TOUCHED) return state_[v] == INSIDE;
    return exactly_inside(p);
  }

  /// How many boxes the grid has, and how many of them meet the surface.
  std::size_t boxes() const { return state_.size(); }
  std::size_t boxes_on_surface() const { return std::size_t(std::count(state_.begin(), state_.end(), TOUCHED)); }

private:
  typedef Surface_mesh<K::Point_3> Mesh;
  typedef CGAL::Side_of_triangle_mesh<Mesh, K> Side;
  enum State : std::uint8_t { UNKNOWN, TOUCHED, INSIDE, OUTSIDE };

  const Triangle_surface_3& s_;
  Mesh mesh_;
  std::unique_ptr<Side> side_;
  Bbox_3 box_;                    // of the surface's points
  double lo_[3] = {0, 0, 0}, d_ = 1, margin_ = 0;
  std::size_t n_[3] = {1, 1, 1};
  std::vector<std::uint8_t> state_;

  explicit Solid_shell_3(const Triangle_surface_3& s) : s_(s) {}

  bool exactly_inside(const Vec& p) const { return (*side_)(K::Point_3(p[0], p[1], p[2])) != ON_UNBOUNDED_SIDE; }

  // Every edge in two triangles run both ways; one shell of positive volume (outward),
  // the others (cavities, e.g. a body in a box) of negative volume. With the shells nested
  // as their orientations say (`does_bound_a_volume`), the outward shell is the only one at
  // depth 0, so every cavity lies in it and in no other cavity: one region.
  bool one_solid()
  {
    for(const Vec& p : s_.points) box_ += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    if(!add_triangle_surface(s_, mesh_) || !CGAL::is_closed(mesh_)) return false;
    auto component = mesh_.add_property_map<Mesh::Face_index, std::size_t>("f:component", 0).first;
    const std::size_t shells = Polygon_mesh_processing::connected_components(mesh_, component);
    std::vector<double> volume(shells, 0);
    const std::array<double, 3> o = reference_point(s_);
    for(Mesh::Face_index f : mesh_.faces()) volume[component[f]] += tetrahedron_volume(s_, std::size_t(f), o);
    mesh_.remove_property_map(component);
    if(std::count_if(volume.begin(), volume.end(), [](double v) { return v > 0; }) != 1
       || std::count_if(volume.begin(), volume.end(), [](double v) { return v < 0; }) != std::ptrdiff_t(shells) - 1)
      return false;
    return shells == 1 || Polygon_mesh_processing::does_bound_a_volume(mesh_);
  }

  double plane(int a, std::size_t i) const { return lo_[a] + double(i) * d_; }

  // The closed box of voxels [lo, hi) per axis, widened by the margin.
  Bbox_3 range_box(const std::array<std::size_t, 3>& lo, const std::array<std::size_t, 3>& hi) const
  {
    return Bbox_3(plane(0, lo[0]) - margin_, plane(1, lo[1]) - margin_, plane(2, lo[2]) - margin_,
                  plane(0, hi[0]) + margin_, plane(1, hi[1]) + margin_, plane(2, hi[2]) + margin_);
  }

  std::size_t index(std::size_t i, std::size_t j, std::size_t k) const { return (i * n_[1] + j) * n_[2] + k; }

  // The voxel whose widened box holds p, or past the end where rounding of the
  // division would make that unsure.
  std::size_t voxel_of(const Vec& p) const
  {
    std::array<std::size_t, 3> i;
    for(int a = 0; a < 3; ++a) {
      const double x = std::floor((p[a] - lo_[a]) / d_);
      i[a] = std::size_t(std::max(0.0, std::min(double(n_[a] - 1), x)));
    }
    const Bbox_3 b = range_box(i, {{i[0] + 1, i[1] + 1, i[2] + 1}});
    for(int a = 0; a < 3; ++a)
      if(p[a] < b.min(a) || p[a] > b.max(a)) return state_.size();
    return index(i[0], i[1], i[2]);
  }

  void build_grid(double spacing)
  {
    double ext[3], volume = 1;
    const double longest = std::max({box_.xmax() - box_.xmin(), box_.ymax() - box_.ymin(), box_.zmax() - box_.zmin()});
    for(int a = 0; a < 3; ++a) {
      ext[a] = box_.max(a) - box_.min(a);
      volume *= std::max(ext[a], 1e-3 * longest);
    }
    d_ = std::max(spacing, std::cbrt(volume / double(1 << 24)) * 1.01);
    if(!(d_ > 0) || !std::isfinite(d_)) d_ = std::max(longest, 1.0);
    margin_ = 1e-6 * d_;
    for(int a = 0; a < 3; ++a) {       // a layer of boxes outside the surface's box all round
      n_[a] = std::size_t(std::ceil(ext[a] / d_)) + 2;
      lo_[a] = box_.min(a) - 0.5 * (double(n_[a]) * d_ - ext[a]);
    }
    state_.assign(n_[0] * n_[1] * n_[2], UNKNOWN);
    std::vector<std::uint32_t> all(s_.triangles.size());
    for(std::size_t t = 0; t < all.size(); ++t) all[t] = std::uint32_t(t);
    mark_touched({{0, 0, 0}}, {{n_[0], n_[1], n_[2]}}, all);
    classify_untouched();
  }

  bool meets(std::uint32_t t, const Bbox_3& b) const
  {
    const auto& T = s_.triangles[t];
    const Vec &p = s_.points[T[0]], &q = s_.points[T[1]], &r = s_.points[T[2]];
    Bbox_3 tb(p[0], p[1], p[2], p[0], p[1], p[2]);
    tb += Bbox_3(q[0], q[1], q[2], q[0], q[1], q[2]);
    tb += Bbox_3(r[0], r[1], r[2], r[0], r[1], r[2]);
    if(!CGAL::do_overlap(tb, b)) return false;
    bool within = true;
    for(int a = 0; a < 3; ++a) within = within && b.min(a) <= tb.min(a) && tb.max(a) <= b.max(a);
    if(within) return true;
    return CGAL::do_intersect(K::Triangle_3(K::Point_3(p[0], p[1], p[2]), K::Point_3(q[0], q[1], q[2]),
                                            K::Point_3(r[0], r[1], r[2])), b);
  }

  // Marks the voxels of [lo, hi) that meet a triangle of `candidates`, halving the
  // range along its longest side.
  void mark_touched(const std::array<std::size_t, 3>& lo, const std::array<std::size_t, 3>& hi,
                    const std::vector<std::uint32_t>& candidates)
  {
    const Bbox_3 b = range_box(lo, hi);
    std::vector<std::uint32_t> in;
    for(std::uint32_t t : candidates) if(meets(t, b)) in.push_back(t);
    if(in.empty()) return;
    int a = 0;
    for(int k = 1; k < 3; ++k) if(hi[k] - lo[k] > hi[a] - lo[a]) a = k;
    if(hi[a] - lo[a] == 1) { state_[index(lo[0], lo[1], lo[2])] = TOUCHED; return; }
    std::array<std::size_t, 3> mid_hi = hi, mid_lo = lo;
    mid_hi[a] = mid_lo[a] = lo[a] + (hi[a] - lo[a]) / 2;
    mark_touched(lo, mid_hi, in);
    mark_touched(mid_lo, hi, in);
  }

  // Face-adjacent voxels that both meet no triangle lie on one side: their widened
  // boxes overlap and neither meets the surface. One exact test per connected set.
  void classify_untouched()
  {
    std::vector<std::size_t> stack;
    for(std::size_t v = 0; v < state_.size(); ++v) {
      if(state_[v] != UNKNOWN) continue;
      const std::size_t k = v % n_[2], j = (v / n_[2]) % n_[1], i = v / (n_[1] * n_[2]);
      const State side = exactly_inside({{plane(0, i), plane(1, j), plane(2, k)}}) ? INSIDE : OUTSIDE;
      state_[v] = side;
      stack.assign(1, v);
      while(!stack.empty()) {
        const std::size_t u = stack.back();
        stack.pop_back();
        const std::size_t uk = u % n_[2], uj = (u / n_[2]) % n_[1], ui = u / (n_[1] * n_[2]);
        auto visit = [&](std::size_t w) { if(state_[w] == UNKNOWN) { state_[w] = side; stack.push_back(w); } };
        if(ui > 0) visit(u - n_[1] * n_[2]);
        if(ui + 1 < n_[0]) visit(u + n_[1] * n_[2]);
        if(uj > 0) visit(u - n_[2]);
        if(uj + 1 < n_[1]) visit(u + n_[2]);
        if(uk > 0) visit(u - 1);
        if(uk + 1 < n_[2]) visit(u + 1);
      }
    }
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SOLID_SHELL_3_H
