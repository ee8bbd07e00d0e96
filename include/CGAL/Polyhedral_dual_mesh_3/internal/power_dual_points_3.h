// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_POWER_DUAL_POINTS_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_POWER_DUAL_POINTS_3_H

// The power diagram's points of a weighted (regular) tetrahedral mesh, as dual vertices:
// a tetrahedron's orthocentre (the point of equal power distance to its four weighted
// vertices), a surface triangle's orthocentre in its plane, an edge's radical point on
// it. All those of the tetrahedra around an edge (a, b), of its surface triangles and of
// the edge itself lie on the power bisector plane of a and b, so the dual face of the
// edge is planar, and a cell whose points are all of them is its vertex's power cell cut
// by the surface: convex inside, planar faces.
//
// A point is taken only where it fits: a triangle's orthocentre strictly inside the
// triangle, an edge's radical point strictly inside the edge (else centroid, midpoint);
// a tetrahedron's orthocentre where a straight walk from the tetrahedron reaches it in a
// few steps without crossing the surface (or a cut), and strictly on the inner side of
// the tetrahedron's own surface and cut faces. The sectors' turns are checked after
// (Tetrahedral_dual_3::unfold_power_sectors()).

#include <CGAL/Polyhedral_dual_mesh_3/internal/tetrahedral_mesh_topology_3.h>

#include <array>
#include <cmath>
#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

class Power_dual_points_3
{
  typedef Tetrahedral_mesh_topology_3 Topology;
  typedef Topology::K K;
  typedef K::Point_3 Point;
  typedef K::Vector_3 Vector;
  typedef K::Weighted_point_3 Weighted_point;
  static constexpr std::size_t none = Topology::none;

public:
  /// barycentric coordinates below this (of a triangle, an edge) are too near its border
  static constexpr double margin = 0.02;
  /// the longest walk from a tetrahedron to its orthocentre
  static constexpr int max_walk = 32;

  explicit Power_dual_points_3(const Topology& topology) : m_(topology) {}

  Point tetrahedron_point(std::size_t t) const
  {
    const std::array<std::size_t, 4>& v = m_.tets[t];
    return K().construct_weighted_circumcenter_3_object()(weighted(v[0]), weighted(v[1]), weighted(v[2]), weighted(v[3]));
  }

  /// the orthocentre of triangle f in its plane where strictly inside it (`power` true),
  /// else its centroid
  Point face_point(const std::array<std::size_t, 3>& f, bool& power) const
  {
    const Point &a = m_.points[f[0]], &b = m_.points[f[1]], &c = m_.points[f[2]];
    const Point x = K().construct_weighted_circumcenter_3_object()(weighted(f[0]), weighted(f[1]), weighted(f[2]));
    const Vector n = CGAL::cross_product(b - a, c - a);
    const double nn = n * n, least = margin * nn;
    const bool inside = CGAL::cross_product(c - b, x - b) * n > least && CGAL::cross_product(a - c, x - c) * n > least
                        && CGAL::cross_product(b - a, x - a) * n > least;
    power = inside && std::isfinite(x.x() + x.y() + x.z());
    return power ? x : CGAL::centroid(a, b, c);
  }

  /// the radical point of edge (a, b) where strictly inside it (`power` true), else its midpoint
  Point edge_point(std::size_t a, std::size_t b, bool& power) const
  {
    const Point &p = m_.points[a], &q = m_.points[b];
    const Vector d = q - p;
    // the power bisector: |x - p|^2 - w_a = |x - q|^2 - w_b, at x = p + s d
    const double s = 0.5 + (m_.weights[a] - m_.weights[b]) / (2 * (d * d));
    power = s > margin && s < 1 - margin;
    return power ? p + s * d : CGAL::midpoint(p, q);
  }

  /// Whether the orthocentre o of tet t fits (see the file's comment).
  bool fits(std::size_t t, const Point& o) const
  {
    if(!std::isfinite(o.x() + o.y() + o.z())) return false;
    for(std::size_t i = 0; i < 4; ++i) {
      const std::size_t tf = 4 * t + i;
      if((m_.surface_of[tf] != none || m_.cut_mask[tf] != 0) && side(tf, o) != NEGATIVE) return false;
    }
    return reaches(t, o);
  }

  /// A frame about an edge, to add up the angles a dual face turns about it.
  struct Axis
  {
    Point a;
    Vector u, v;
    Axis(const Point& p, const Point& q) : a(p)
    {
      const Vector w = q - p;
      const Vector x = std::abs(w.x()) <= std::abs(w.y()) && std::abs(w.x()) <= std::abs(w.z()) ? Vector(1, 0, 0)
                       : std::abs(w.y()) <= std::abs(w.z()) ? Vector(0, 1, 0) : Vector(0, 0, 1);
      u = CGAL::cross_product(w, x);
      v = CGAL::cross_product(w, u);
      u = u / std::sqrt(u * u);
      v = v / std::sqrt(v * v);
    }
    /// the counterclockwise angle about the edge from x to y, in [0, 2 pi)
    double turn(const Point& x, const Point& y) const
    {
      const double d = angle(y) - angle(x);
      return d < 0 ? d + 2 * CGAL_PI : d;
    }
    double angle(const Point& x) const { return std::atan2((x - a) * v, (x - a) * u); }

    /// Whether the closed polygon `loop`, projected along the edge, is convex and turns
    /// counterclockwise once (repeated points allowed: orthocentres may coincide).
    template <class Points>
    bool is_convex_loop(const Points& loop) const
    {
      thread_local std::vector<std::array<double, 2> > q, e;   // reused: called for every dual face
      q.clear();
      e.clear();
      for(const Point& x : loop) q.push_back({{(x - a) * u, (x - a) * v}});
      double scale = 0;
      for(const auto& p : q) scale = (std::max)(scale, (std::max)(std::abs(p[0]), std::abs(p[1])));
      const double tiny = 1e-9 * scale;
      for(std::size_t i = 0; i < q.size(); ++i) {   // e: the edges that have a length
        const std::array<double, 2>& p = q[i], &r = q[(i + 1) % q.size()];
        if(std::abs(r[0] - p[0]) > tiny || std::abs(r[1] - p[1]) > tiny) e.push_back({{r[0] - p[0], r[1] - p[1]}});
      }
      if(e.size() < 3) return false;
      double total = 0;
      for(std::size_t i = 0; i < e.size(); ++i) {
        const std::array<double, 2>& x = e[i], &y = e[(i + 1) % e.size()];
        const double turn = std::atan2(x[0] * y[1] - x[1] * y[0], x[0] * y[0] + x[1] * y[1]);
        if(turn < -1e-9) return false;
        total += turn;
      }
      return std::abs(total - 2 * CGAL_PI) < 1e-6;
    }
  };

private:
  const Topology& m_;

  Weighted_point weighted(std::size_t v) const { return Weighted_point(m_.points[v], m_.weights[v]); }

  // The side of tet face tf's plane that o is on: NEGATIVE is the tet's side.
  Orientation side(std::size_t tf, const Point& o) const
  {
    const std::array<std::size_t, 3> f = m_.outward_face(tf);
    return CGAL::orientation(m_.points[f[0]], m_.points[f[1]], m_.points[f[2]], o);
  }

  // Whether a walk from t, always across the first face that o is beyond, reaches a
  // tet that holds o (closed) within max_walk steps, crossing no surface or cut face.
  bool reaches(std::size_t t, const Point& o) const
  {
    for(int step = 0; step <= max_walk; ++step) {
      std::size_t exit = none;
      for(std::size_t i = 0; i < 4 && exit == none; ++i)
        if(side(4 * t + i, o) == POSITIVE) exit = 4 * t + i;
      if(exit == none) return true;
      if(m_.surface_of[exit] != none || m_.cut_mask[exit] != 0 || m_.neighbour[exit] == none) return false;
      t = m_.neighbour[exit] / 4;
    }
    return false;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_POWER_DUAL_POINTS_3_H
