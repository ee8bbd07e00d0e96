// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LOCAL_FRAME_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LOCAL_FRAME_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/*
  A model far from the origin (a building in site coordinates, a part in
  millimetres far from its datum) is meshed in a local frame. Its sample, its
  volumes, areas and centres are then computed from coordinates of the model's
  size: from the true origin, the products of large coordinates cancel (a unit
  cube at 1e5 loses half its volume).

  The origin o of the local frame is, on each axis where the model's extent
  [lo, hi] satisfies hi <= 2 lo (or the mirror for negative coordinates), a
  multiple of the largest power of two not above the extent, nearest the
  centre. Then o lies in [lo, hi], so p - o is exact for every p in [lo, hi]
  (Sterbenz's lemma) and (p - o) + o = p: the local model is the given one,
  moved exactly, and its vertices come back bit for bit. Elsewhere o = 0.
*/
inline double local_origin(double lo, double hi)
{
  if(!(lo <= hi) || !std::isfinite(lo) || !std::isfinite(hi)) return 0;
  if(hi < 0) return -local_origin(-hi, -lo);
  if(!(lo > 0 && hi <= 2 * lo)) return 0;            // the model reaches within its size of 0
  if(hi == lo) return lo;
  const double unit = std::ldexp(1., std::ilogb(hi - lo));   // 2^k <= extent < 2^(k+1)
  const double o = std::nearbyint(((lo + hi) / 2) / unit) * unit;
  return std::min(std::max(o, lo), hi);
}

inline std::array<double, 3> local_origin(const Triangle_surface_3& s)
{
  std::array<double, 3> lo{{0, 0, 0}}, hi{{0, 0, 0}}, o{{0, 0, 0}};
  if(s.points.empty()) return o;
  lo = hi = s.points.front();
  for(const auto& p : s.points)
    for(int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
    }
  for(int k = 0; k < 3; ++k) o[k] = local_origin(lo[k], hi[k]);
  return o;
}

inline bool is_origin(const std::array<double, 3>& o) { return o[0] == 0 && o[1] == 0 && o[2] == 0; }

// p += sign * o for every point
inline void move_points(std::vector<std::array<double, 3> >& points, const std::array<double, 3>& o, double sign)
{
  for(auto& p : points)
    for(int k = 0; k < 3; ++k) p[k] += sign * o[k];
}

inline Triangle_surface_3 moved_to_local_frame(const Triangle_surface_3& s, const std::array<double, 3>& o)
{
  Triangle_surface_3 local = s;
  move_points(local.points, o, -1);
  for(auto& seed : local.region_seeds)
    for(int k = 0; k < 3; ++k) seed.point[k] -= o[k];
  return local;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LOCAL_FRAME_3_H
