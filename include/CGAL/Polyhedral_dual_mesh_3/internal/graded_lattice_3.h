// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_GRADED_LATTICE_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_GRADED_LATTICE_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sizing_field_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

// Which points of an n x n x n block of lattice points (`at(i, j, m)`, evenly spaced)
// have a spacing below `wanted`: keep[(i n + j) n + m], in the index box [lo, hi).
// The field grows by at most its grading times the distance, so the spacing at the
// centre of a box of points decides for all of them unless it is within the grading
// times the box's half diagonal of `wanted` (with margins far above the field's and
// the points' rounding); then the box is halved, down to single points, whose
// spacing is the test.
template <class At>
void mark_finer_points(const Sizing_field_3& size, double wanted, const At& at, int n, std::array<int, 3> lo,
                       std::array<int, 3> hi, std::vector<char>& keep)
{
  const std::array<double, 3> a = at(lo[0], lo[1], lo[2]), b = at(hi[0] - 1, hi[1] - 1, hi[2] - 1);
  auto fill = [&](char value) {
    for(int i = lo[0]; i < hi[0]; ++i) for(int j = lo[1]; j < hi[1]; ++j) for(int m = lo[2]; m < hi[2]; ++m)
      keep[std::size_t((i * n + j) * n + m)] = value;
  };
  if(hi[0] - lo[0] == 1 && hi[1] - lo[1] == 1 && hi[2] - lo[2] == 1) { fill(size(a) < wanted); return; }
  std::array<double, 3> c;
  double d2 = 0, far = 0;
  for(int k = 0; k < 3; ++k) {
    c[k] = 0.5 * (a[k] + b[k]);
    d2 += 0.25 * (b[k] - a[k]) * (b[k] - a[k]);
    far = std::max({far, std::abs(a[k]), std::abs(b[k])});
  }
  const double at_c = size(c), slack = size.grading() * (std::sqrt(d2) + 1e-12 * far) * (1 + 1e-9);
  if(at_c * (1 - 1e-9) - slack >= wanted * (1 + 1e-9)) { fill(0); return; }
  if(at_c * (1 + 1e-9) + slack < wanted * (1 - 1e-9)) { fill(1); return; }
  int axis = 0;
  for(int k = 1; k < 3; ++k) if(hi[k] - lo[k] > hi[axis] - lo[axis]) axis = k;
  std::array<int, 3> mid_hi = hi, mid_lo = lo;
  mid_hi[axis] = mid_lo[axis] = (lo[axis] + hi[axis]) / 2;
  mark_finer_points(size, wanted, at, n, lo, mid_hi, keep);
  mark_finer_points(size, wanted, at, n, mid_lo, hi, keep);
}

// The points of the lattice 2^level times finer that the coarser ones lack, where
// the local spacing is below 0.75 of the next coarser lattice's spacing: in the
// lattice cubes (side a, from `origin`) around the finer parts of the field. The
// cubes are looked at on `threads` threads, the points given in the cubes' order.
template <class Fn>
void for_each_finer_lattice_point(const Sizing_field_3& size, int level, const std::array<double, 3>& origin, double a,
                                  const Fn& fn, int threads)
{
  const int n = 1 << level;
  const double wanted = 0.75 * size.size() / double(n / 2);
  std::vector<std::array<long, 3> > cubes;
  size.for_each_source_below(wanted, [&](const std::array<double, 3>& q, double radius) {
    std::array<long, 3> lo, hi;
    for(int k = 0; k < 3; ++k) {
      lo[k] = long(std::floor((q[k] - radius - origin[k]) / a));
      hi[k] = long(std::floor((q[k] + radius - origin[k]) / a));
    }
    for(long x = lo[0]; x <= hi[0]; ++x) for(long y = lo[1]; y <= hi[1]; ++y) for(long z = lo[2]; z <= hi[2]; ++z)
      cubes.push_back({{x, y, z}});
  });
  std::sort(cubes.begin(), cubes.end());
  cubes.erase(std::unique(cubes.begin(), cubes.end()), cubes.end());
  const double step = a / double(n);
  std::vector<std::array<double, 3> > points;
  collect_in_order(threads, cubes.size(), 4, [&](std::size_t k, std::vector<std::array<double, 3> >& out) {
    const std::array<long, 3>& c = cubes[k];
    thread_local std::vector<char> keep;
    keep.resize(std::size_t(n) * std::size_t(n) * std::size_t(n));
    for(int shift = 0; shift < 2; ++shift) {
      const double d = 0.5 * shift;
      auto at = [&](int i, int j, int m) {
        return std::array<double, 3>{{origin[0] + (double(c[0] * n + i) + d) * step,
                                      origin[1] + (double(c[1] * n + j) + d) * step,
                                      origin[2] + (double(c[2] * n + m) + d) * step}};
      };
      mark_finer_points(size, wanted, at, n, {{0, 0, 0}}, {{n, n, n}}, keep);
      for(int i = 0; i < n; ++i) for(int j = 0; j < n; ++j) for(int m = 0; m < n; ++m) {
        if(shift == 0 && i % 2 == j % 2 && j % 2 == m % 2) continue;   // on the coarser lattice
        if(keep[std::size_t((i * n + j) * n + m)]) out.push_back(at(i, j, m));
      }
    }
  }, points);
  for(const auto& p : points) fn(p);
}

/// The graded interior lattice over box `b`: the body-centred cubic lattice of
/// spacing H (`size.size()`), and nested lattices of spacing H/2, H/4, ... (four
/// at most) where the sizing field asks for less than 0.75 of the coarser one.
/// Calls `fn(p)` for every point, in a fixed order.
template <class Fn>
void for_each_graded_lattice_point(const Bbox_3& b, const Sizing_field_3& size, const Fn& fn, int threads = 1)
{
  const double h = size.size();
  for_each_bcc_column(b, h, [&](const Bcc_column& c) {
    for(int k = 0; k < c.n; ++k) fn(std::array<double, 3>{{c.x, c.y, c.z(k)}});
  });
  const double a = std::cbrt(2.0) * h;   // the lattice's cube side, as for_each_bcc_column's
  const std::array<double, 3> origin = bcc_origin(b, a);
  for(int level = 1; level <= 4 && 0.75 * h / double(1 << (level - 1)) > size.finest(); ++level)
    for_each_finer_lattice_point(size, level, origin, a, fn, threads);
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_GRADED_LATTICE_3_H
