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
    for(int shift = 0; shift < 2; ++shift)
      for(int i = 0; i < n; ++i) for(int j = 0; j < n; ++j) for(int m = 0; m < n; ++m) {
        if(shift == 0 && i % 2 == j % 2 && j % 2 == m % 2) continue;   // on the coarser lattice
        const double d = 0.5 * shift;
        const std::array<double, 3> p{{origin[0] + (double(c[0] * n + i) + d) * step,
                                       origin[1] + (double(c[1] * n + j) + d) * step,
                                       origin[2] + (double(c[2] * n + m) + d) * step}};
        if(size(p) < wanted) out.push_back(p);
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
