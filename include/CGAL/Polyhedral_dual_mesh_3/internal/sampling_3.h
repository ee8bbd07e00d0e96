// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SAMPLING_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SAMPLING_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_mesh_of_3.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The squared distance between two points.
inline double squared_distance_between(const std::array<double, 3>& a, const std::array<double, 3>& b)
{ return (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]); }

/// A Delaunay site and where it lies on the model.
struct Site
{
  enum Kind : std::int8_t { INTERIOR, FACE, EDGE, CORNER };
  std::array<double, 3> point;
  Kind kind;
  int ref;        // model face, model edge or corner index; -1 inside
};

/// Spatial queries on the input surface: distance to it, distance to the model
/// edges, and inside/outside (exact predicates, ray shooting).
class Surface_queries
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef IK::Point_3 Point_3;
  typedef std::vector<IK::Triangle_3>::const_iterator Tri_it;
  typedef std::vector<IK::Segment_3>::const_iterator Seg_it;
  typedef AABB_tree<AABB_traits<IK, AABB_triangle_primitive<IK, Tri_it> > > Tri_tree;
  typedef AABB_tree<AABB_traits<IK, AABB_segment_primitive<IK, Seg_it> > > Seg_tree;
  typedef Surface_mesh<Point_3> Mesh;

  template <class EK>
  explicit Surface_queries(const Domain_3<EK>& d)
  {
    const auto& s = d.surface;
    auto P = [&](std::size_t i) { return Point_3(s.points[i][0], s.points[i][1], s.points[i][2]); };
    for(const auto& t : s.triangles) triangles_.emplace_back(P(t[0]), P(t[1]), P(t[2]));
    for(const auto& e : d.edges)
      for(std::size_t k = 0; k + 1 < e.chain.size(); ++k) segments_.emplace_back(P(e.chain[k]), P(e.chain[k + 1]));
    tri_tree_.insert(triangles_.begin(), triangles_.end());
    tri_tree_.accelerate_distance_queries();
    if(!segments_.empty()) {
      seg_tree_.insert(segments_.begin(), segments_.end());
      seg_tree_.accelerate_distance_queries();
    }
    add_triangle_surface(s, mesh_);
    side_.reset(new Side_of_triangle_mesh<Mesh, IK>(mesh_));
  }

  double distance_to_surface(const Point_3& p) const { return std::sqrt(tri_tree_.squared_distance(p)); }
  /// The input triangle nearest to p.
  std::size_t nearest_triangle(const Point_3& p) const
  { return std::size_t(tri_tree_.closest_point_and_primitive(p).second - triangles_.begin()); }
  double distance_to_edges(const Point_3& p) const
  { return segments_.empty() ? 1e300 : std::sqrt(seg_tree_.squared_distance(p)); }
  bool is_inside(const Point_3& p) const { return (*side_)(p) == ON_BOUNDED_SIDE; }

private:
  std::vector<IK::Triangle_3> triangles_;
  std::vector<IK::Segment_3> segments_;
  Tri_tree tri_tree_;
  Seg_tree seg_tree_;
  Mesh mesh_;
  std::unique_ptr<Side_of_triangle_mesh<Mesh, IK> > side_;
};

/// The indices of `pts` in the order of a Hilbert curve through them (median policy).
inline std::vector<std::size_t> hilbert_order(const std::vector<std::array<double, 3> >& pts)
{
  typedef Exact_predicates_inexact_constructions_kernel K;
  std::vector<K::Point_3> points;
  points.reserve(pts.size());
  for(const auto& p : pts) points.emplace_back(p[0], p[1], p[2]);
  std::vector<std::size_t> order(pts.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  typedef Spatial_sort_traits_adapter_3<K, Pointer_property_map<K::Point_3>::type> Traits;
  hilbert_sort(order.begin(), order.end(), Traits(make_property_map(points)), Hilbert_sort_median_policy());
  return order;
}

/// Walks through points near each other (a lattice column, points along a Hilbert
/// curve) and tells for each whether it is inside and at least `margin` from the
/// surface, with a lower bound of its distance to it. The distance changes by at most
/// the step between two points: it is queried only where its bound from the last
/// query falls below the margin, and the side is tested again only outside the last
/// queried point's ball, which holds no surface.
class Clearance_walk
{
public:
  typedef std::array<double, 3> Vec;
  Clearance_walk(const Surface_queries& q, double margin) : q_(q), margin_(margin) {}

  /// Whether p is inside and at least the margin from the surface; `clearance` is then
  /// at most its distance to the surface and at least the margin.
  bool inside(const Vec& p, double& clearance)
  {
    const double step = known_ ? std::sqrt((p[0] - last_[0]) * (p[0] - last_[0]) + (p[1] - last_[1]) * (p[1] - last_[1])
                                           + (p[2] - last_[2]) * (p[2] - last_[2]))
                               : 0.;
    clearance = known_ ? last_d_ - step : -1;
    if(clearance >= margin_) return inside_;
    const Surface_queries::Point_3 x(p[0], p[1], p[2]);
    const double dist = q_.distance_to_surface(x);
    if(dist < margin_) { known_ = false; return false; }
    if(!(known_ && step < last_d_)) inside_ = q_.is_inside(x);
    known_ = true;
    last_ = p;
    last_d_ = clearance = dist;
    return inside_;
  }

private:
  const Surface_queries& q_;
  double margin_;
  bool known_ = false, inside_ = false;
  Vec last_{{0, 0, 0}};
  double last_d_ = 0;
};

/// A vertical column of the interior lattice: points (x, y, z(k)), k < n.
/// The interior lattice's offsets along x, y and z, in units of its cube side:
/// generic fractions, so that its planes miss the model's axis-aligned planes.
const double bcc_offset[3] = {0.123, 0.377, 0.231};

struct Bcc_column
{
  double x, y, zmin, a, shift;
  int n;
  double z(int k) const { return zmin + (k + 0.5 * shift + bcc_offset[2]) * a; }
};

/// The first lattice point of for_each_bcc_column() over box `b` with cube side `a`.
inline std::array<double, 3> bcc_origin(const Bbox_3& b, double a)
{
  return {{b.xmin() + bcc_offset[0] * a, b.ymin() + bcc_offset[1] * a, b.zmin() + bcc_offset[2] * a}};
}

/// The interior lattice over box `b`: body-centred cubic with one point per h^3
/// (two cubic lattices of side a = cbrt(2) h, the second shifted by a/2 along
/// each axis), offset by generic fractions of a so that its planes miss the
/// model's axis-aligned planes. Calls `column(c)` for each column, in a fixed order.
template <class Column>
void for_each_bcc_column(const Bbox_3& b, double h, const Column& column)
{
  const double a = std::cbrt(2.0) * h;        // two lattice points per cube of side a: one per h^3
  const int nx = int(std::ceil((b.xmax() - b.xmin()) / a)) + 1;
  const int ny = int(std::ceil((b.ymax() - b.ymin()) / a)) + 1;
  const int nz = int(std::ceil((b.zmax() - b.zmin()) / a)) + 1;
  for(int shift = 0; shift < 2; ++shift)
    for(int i = 0; i < nx; ++i)
      for(int j = 0; j < ny; ++j)
        column(Bcc_column{b.xmin() + (i + 0.5 * shift + bcc_offset[0]) * a, b.ymin() + (j + 0.5 * shift + bcc_offset[1]) * a,
                          b.zmin(), a, double(shift), nz});
}

/// Samples model vertices, model edges (spacing H), model faces (hexagonal
/// lattice of spacing H, kept `face_margin` H away from the model edges) and
/// the interior (body-centred cubic lattice of the same density, kept
/// `interior_margin` H away from the surface).
template <class EK>
class Sampler_3
{
public:
  typedef std::array<double, 3> Vec;
  double face_margin = 0.5;
  double interior_margin = 0.25;
  /// Whether an interior site may be at p, at least `clearance` from the surface
  /// (the protecting balls).
  std::function<bool(const Vec& p, double clearance)> admit = [](const Vec&, double) { return true; };
  int threads = 1;     ///< for the interior lattice (the same sites for any number)

  Sampler_3(const Domain_3<EK>& d, const Surface_queries& q, double h) : d_(d), q_(q), h_(h) {}

  void sample_boundary(std::vector<Site>& out) const
  {
    for(std::size_t c = 0; c < d_.corners.size(); ++c)
      out.push_back({d_.surface.points[d_.corners[c]], Site::CORNER, int(c)});
    for(std::size_t e = 0; e < d_.edges.size(); ++e) sample_edge(int(e), out);
    for(std::size_t f = 0; f < d_.faces.size(); ++f) sample_face(int(f), out);
  }

  void sample_interior(std::vector<Site>& out) const
  {
    std::vector<Bcc_column> columns;
    for_each_bcc_column(bbox(), h_, [&](const Bcc_column& c) { columns.push_back(c); });
    collect_in_order(threads, columns.size(), 64, [&](std::size_t i, std::vector<Site>& sites) {
      sample_column(columns[i], sites);
    }, out);
  }

  /// User points on the boundary (exactly on a model face or edge; model vertices are
  /// sites anyway) become boundary sites; returns how many.
  /// (Walked along a Hilbert curve: the distance to the surface is queried only where
  /// its bound from the last query allows the point on it; `order`, if given, is
  /// `hilbert_order(pts)`.)
  std::size_t user_boundary_points(const std::vector<Vec>& pts, std::vector<Site>& out,
                                   const std::vector<std::size_t>* order = nullptr) const
  {
    const std::size_t before = out.size();
    std::vector<std::size_t> own;
    const std::vector<std::size_t>& along = along_curve(pts, order, own);
    const double tolerance = 1e-9 * h_;
    collect_in_order(threads, blocks(pts), 1, [&](std::size_t b, std::vector<Site>& sites) {
      Vec last{{0, 0, 0}};
      double last_d = -1;
      for(std::size_t i = b * block; i < std::min(pts.size(), (b + 1) * block); ++i) {
        const Vec& p = pts[along[i]];
        if(last_d >= 0 && last_d - norm(sub(p, last)) > tolerance) continue;
        const Surface_queries::Point_3 x(p[0], p[1], p[2]);
        last = p;
        last_d = q_.distance_to_surface(x);
        if(last_d > tolerance) continue;
        const typename EK::Point_3 P(p[0], p[1], p[2]);
        const int e = edge_containing(P);
        if(e >= 0) { sites.push_back({p, Site::EDGE, e}); continue; }
        bool corner = false;
        for(std::size_t c : d_.corners) corner = corner || d_.epoints[c] == P;
        if(corner) continue;
        const int f = d_.triangle_face[q_.nearest_triangle(x)];
        if(f >= 0 && d_.faces[std::size_t(f)].plane.has_on(P)) sites.push_back({p, Site::FACE, f});
      }
    }, out);
    return out.size() - before;
  }

  /// User points strictly inside (with user boundary points: no margin, the user
  /// answers for conformity).
  void user_interior_points(const std::vector<Vec>& pts, std::vector<Site>& out,
                            const std::vector<std::size_t>* order = nullptr) const
  {
    const double off_surface = std::nextafter(1e-9 * h_, 1.0);     // more than 1e-9 H from it
    walk_points(pts, off_surface, [](const Vec&, double) { return true; }, out, order);
  }

  /// User points: kept if inside, `interior_margin` H from the surface and admitted.
  void filter_user_points(const std::vector<Vec>& pts, std::vector<Site>& out,
                          const std::vector<std::size_t>* order = nullptr) const
  {
    walk_points(pts, interior_margin * h_, admit, out, order);
  }

private:
  const Domain_3<EK>& d_;
  const Surface_queries& q_;
  double h_;
  static constexpr std::size_t block = 4096;     // points walked in sequence, on one thread

  static std::size_t blocks(const std::vector<Vec>& pts) { return (pts.size() + block - 1) / block; }

  // `order` (the points' Hilbert order) if given, else that order found into `own`.
  static const std::vector<std::size_t>& along_curve(const std::vector<Vec>& pts, const std::vector<std::size_t>* order,
                                                     std::vector<std::size_t>& own)
  {
    if(order != nullptr) return *order;
    own = hilbert_order(pts);
    return own;
  }

  // The points inside, `margin` from the surface and admitted, walked along a Hilbert
  // curve (`order`, else found here) in blocks on the threads (the sites come in that order).
  template <class Admit>
  void walk_points(const std::vector<Vec>& pts, double margin, const Admit& admitted, std::vector<Site>& out,
                   const std::vector<std::size_t>* order) const
  {
    std::vector<std::size_t> own;
    const std::vector<std::size_t>& along = along_curve(pts, order, own);
    collect_in_order(threads, blocks(pts), 1, [&](std::size_t b, std::vector<Site>& sites) {
      Clearance_walk walk(q_, margin);
      double clearance;
      for(std::size_t i = b * block; i < std::min(pts.size(), (b + 1) * block); ++i) {
        const Vec& p = pts[along[i]];
        if(walk.inside(p, clearance) && admitted(p, clearance)) sites.push_back({p, Site::INTERIOR, -1});
      }
    }, out);
  }

  Bbox_3 bbox() const
  {
    Bbox_3 b;
    for(const auto& p : d_.surface.points) b += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    return b;
  }

  // The column's points inside, `interior_margin` H from the surface and admitted.
  void sample_column(const Bcc_column& c, std::vector<Site>& out) const
  {
    Clearance_walk walk(q_, interior_margin * h_);
    double clearance;
    for(int k = 0; k < c.n; ++k) {
      const Vec p{{c.x, c.y, c.z(k)}};
      if(walk.inside(p, clearance) && admit(p, clearance)) out.push_back({p, Site::INTERIOR, -1});
    }
  }

  int edge_containing(const typename EK::Point_3& P) const
  {
    for(std::size_t e = 0; e < d_.edges.size(); ++e) {
      const auto& chain = d_.edges[e].chain;
      for(std::size_t k = 0; k + 1 < chain.size(); ++k) {
        const auto &A = d_.epoints[chain[k]], &B = d_.epoints[chain[k + 1]];
        if(CGAL::collinear(A, P, B) && CGAL::collinear_are_strictly_ordered_along_line(A, P, B)) return int(e);
      }
    }
    return -1;
  }

  static Vec sub(const Vec& a, const Vec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
  static double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
  static double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

  void sample_edge(int e, std::vector<Site>& out) const
  {
    const auto& chain = d_.edges[e].chain;
    const auto& P = d_.surface.points;
    std::vector<double> arc(1, 0.0);
    for(std::size_t k = 0; k + 1 < chain.size(); ++k) arc.push_back(arc.back() + norm(sub(P[chain[k + 1]], P[chain[k]])));
    const double L = arc.back();
    const int n = std::max(1, int(std::lround(L / h_)));
    std::size_t seg = 0;
    for(int k = 1; k < n; ++k) {
      const double s = L * k / n;
      while(seg + 2 < arc.size() && arc[seg + 1] < s) ++seg;
      const double t = (s - arc[seg]) / (arc[seg + 1] - arc[seg]);
      const Vec &a = P[chain[seg]], &b = P[chain[seg + 1]];
      out.push_back({{{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}}, Site::EDGE, e});
    }
  }

  void face_frame(int f, Vec& o, Vec& u, Vec& w) const
  {
    const Vec& n = d_.faces[f].unit_normal;
    o = d_.surface.points[d_.triangle(d_.faces[f].triangles.front())[0]];
    Vec t = std::abs(n[0]) < 0.6 ? Vec{{1, 0, 0}} : Vec{{0, 1, 0}};
    u = {{n[1] * t[2] - n[2] * t[1], n[2] * t[0] - n[0] * t[2], n[0] * t[1] - n[1] * t[0]}};
    const double l = norm(u);
    for(double& x : u) x /= l;
    w = {{n[1] * u[2] - n[2] * u[1], n[2] * u[0] - n[0] * u[2], n[0] * u[1] - n[1] * u[0]}};
  }

  void sample_face(int f, std::vector<Site>& out) const
  {
    Vec o, u, w;
    face_frame(f, o, u, w);
    const double dy = h_ * std::sqrt(3.0) / 2;
    std::unordered_set<std::int64_t> seen;
    for(std::size_t t : d_.faces[f].triangles) {
      double X[3], Y[3];
      for(int k = 0; k < 3; ++k) {
        const Vec r = sub(d_.surface.points[d_.triangle(t)[k]], o);
        X[k] = dot(r, u); Y[k] = dot(r, w);
      }
      const int j0 = int(std::floor(std::min({Y[0], Y[1], Y[2]}) / dy)), j1 = int(std::ceil(std::max({Y[0], Y[1], Y[2]}) / dy));
      for(int j = j0; j <= j1; ++j) {
        const double sx = 0.5 * (j & 1) + 0.25;
        const int i0 = int(std::floor(std::min({X[0], X[1], X[2]}) / h_ - sx)) - 1;
        const int i1 = int(std::ceil(std::max({X[0], X[1], X[2]}) / h_ - sx)) + 1;
        for(int i = i0; i <= i1; ++i) {
          const double x = (i + sx) * h_, y = (j + 0.25) * dy;
          if(!in_triangle(X, Y, x, y)) continue;
          const std::int64_t key = std::int64_t((std::uint64_t(std::uint32_t(i)) << 32) ^ std::uint32_t(j));
          if(!seen.insert(key).second) continue;
          const Vec p{{o[0] + x * u[0] + y * w[0], o[1] + x * u[1] + y * w[1], o[2] + x * u[2] + y * w[2]}};
          if(q_.distance_to_edges(Surface_queries::Point_3(p[0], p[1], p[2])) >= face_margin * h_)
            out.push_back({p, Site::FACE, f});
        }
      }
    }
  }

  static bool in_triangle(const double* X, const double* Y, double x, double y)
  {
    const double d = (X[1] - X[0]) * (Y[2] - Y[0]) - (X[2] - X[0]) * (Y[1] - Y[0]);
    const double a = ((X[1] - x) * (Y[2] - y) - (X[2] - x) * (Y[1] - y)) / d;
    const double b = ((X[2] - x) * (Y[0] - y) - (X[0] - x) * (Y[2] - y)) / d;
    const double c = 1 - a - b;
    return a >= -1e-12 && b >= -1e-12 && c >= -1e-12;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_SAMPLING_3_H
