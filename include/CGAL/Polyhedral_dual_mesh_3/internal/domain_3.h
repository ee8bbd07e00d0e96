// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DOMAIN_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DOMAIN_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/convex_polytope_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// One half-space of a local cone: the negative side of `plane`.
/// Thrown when a model is outside what the planar-face pipeline handles (curved
/// faces, several regions); the general pipeline takes it then.
struct Needs_general_pipeline : std::invalid_argument
{
  using std::invalid_argument::invalid_argument;
};

template <class EK>
struct Constraint
{
  typename EK::Plane_3 plane;
  Plane_label label;
};

/// A convex piece of the domain's local cone at a site: an intersection of half-spaces.
template <class EK>
using Cone = std::vector<Constraint<EK> >;

/// The solid model classified into model faces (planar patches), model edges
/// (chains of input edges between two model faces, convex or concave) and
/// model vertices (corners).
template <class EK>
class Domain_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef typename EK::Point_3 EPoint;
  typedef typename EK::Plane_3 EPlane;
  typedef typename EK::Vector_3 EVector;
  typedef std::array<double, 3> Vec;

  struct Model_face
  {
    std::size_t patch = 0;
    EPlane plane;
    Vec unit_normal{{0, 0, 0}};
    std::vector<std::size_t> triangles;
    bool exactly_planar = true;
  };
  struct Model_edge
  {
    std::array<int, 2> face{{-1, -1}};     // face[0] is the face on the left of the chain
    bool concave = false;
    std::vector<std::size_t> chain;         // input vertex indices
    EPlane cut;                             // concave only: face[0]'s side negative
  };

  const Triangle_surface_3& surface;
  std::vector<EPoint> epoints;             // the input points, exactly
  // the input points moved onto the planes of their model faces: equal to `epoints` where
  // every face at a point is exactly planar; else (faces flat to rounding, as a rotated or
  // float-rounded model's are) on the faces' fitted planes, their lines or their meeting
  // point, exactly, so that the model edges and corners the cells are cut along are where
  // the planes meet
  std::vector<EPoint> model_points;
  std::vector<int> triangle_face;
  std::vector<Model_face> faces;
  std::vector<Model_edge> edges;
  std::vector<int> corner_of_vertex;        // input vertex -> corner index, or -1
  std::vector<std::size_t> corners;         // input vertex of each corner
  std::vector<std::vector<std::size_t> > vertex_triangles;
  double coplanar_angle = 1e-6;             // radians: rounding tolerance for flat faces
  // the distance within which a point is on a flat face's plane when every coordinate is a
  // float (a binary STL's): four float roundings at the model's largest coordinate; 0 else
  // (set before classify() for a surface moved from floats: the move rounds them)
  double float_rounding = 0;
  double feature_angle = 30;                // degrees: model edges flatter than this mean a curved surface

  explicit Domain_3(const Triangle_surface_3& s) : surface(s) {}

  /// four float roundings at the largest coordinate if every coordinate of `s` is a float; 0 else
  static double float_rounding_of(const Triangle_surface_3& s)
  {
    double largest = 0;
    for(const auto& p : s.points)
      for(double x : p) {
        if(double(float(x)) != x) return 0;
        largest = std::max(largest, std::abs(x));
      }
    return 4 * largest * std::ldexp(1.0, -24);
  }

  void classify()
  {
    for(const auto& p : surface.points) epoints.emplace_back(p[0], p[1], p[2]);
    float_rounding = std::max(float_rounding, float_rounding_of(surface));
    build_vertex_triangles();
    build_edge_map();
    build_model_faces();
    refuse_curved_faces();
    place_model_points();
    build_model_edges();
    join_nearly_coplanar_cuts();
    share_coplanar_cuts();
  }

  Plane_label model_label(int f) const { Plane_label l; l.kind = Plane_label::MODEL; l.id = f; return l; }
  /// The two sides of the cut plane of concave edge `e` carry labels 2e (negative side kept) and
  /// 2e+1; where the cut planes of concave edges at a common corner are one plane (the
  /// opposite edges of a symmetric dent), those of the lowest of them, its sides matched.
  Plane_label cut_label(int e, bool flipped) const
  {
    Plane_label l;
    l.kind = Plane_label::CUT;
    l.id = 2 * std::int64_t(cut_owner_[std::size_t(e)]) + ((flipped != bool(cut_reversed_[std::size_t(e)])) ? 1 : 0);
    return l;
  }

  Constraint<EK> face_constraint(int f) const { return {faces[f].plane, model_label(f)}; }

  /// The convex pieces of the local cone at a site on model edge `e`.
  std::vector<Cone<EK> > edge_pieces(int e) const
  {
    const Model_edge& me = edges[e];
    if(!me.concave) return {{face_constraint(me.face[0]), face_constraint(me.face[1])}};
    return {{face_constraint(me.face[0]), {me.cut, cut_label(e, false)}},
            {face_constraint(me.face[1]), {me.cut.opposite(), cut_label(e, true)}}};
  }

  std::vector<Cone<EK> > face_pieces(int f) const { return {{face_constraint(f)}}; }

  const std::array<std::size_t, 3>& triangle(std::size_t t) const { return surface.triangles[t]; }

  int number_of_concave_edges() const
  { int n = 0; for(const auto& e : edges) n += e.concave; return n; }

  // Model faces around input vertex v, each once.
  std::vector<int> faces_at(std::size_t v) const
  {
    std::vector<int> r;
    for(std::size_t t : vertex_triangles[v]) r.push_back(triangle_face[t]);
    std::sort(r.begin(), r.end());
    r.erase(std::unique(r.begin(), r.end()), r.end());
    return r;
  }

  std::vector<int> edges_at_corner(std::size_t v) const
  {
    std::vector<int> r;
    for(std::size_t e = 0; e < edges.size(); ++e)
      if(edges[e].chain.front() == v || edges[e].chain.back() == v) r.push_back(int(e));
    return r;
  }

private:
  std::vector<int> cut_owner_;        // per model edge: the edge whose cut labels it carries (itself, or one of the same plane)
  std::vector<char> cut_reversed_;    // whether its cut plane is that edge's opposite

  // The concave edges at each corner (by corner index), in edge order.
  std::vector<std::vector<int> > concave_edges_at_corners() const
  {
    std::vector<std::vector<int> > at(corners.size());
    for(std::size_t e = 0; e < edges.size(); ++e) {
      if(!edges[e].concave) continue;
      const std::size_t a = edges[e].chain.front(), b = edges[e].chain.back();
      at[std::size_t(corner_of_vertex[a])].push_back(int(e));
      if(b != a) at[std::size_t(corner_of_vertex[b])].push_back(int(e));
    }
    return at;
  }

  // The root of edge e's set of edges with one cut plane (path halving).
  int cut_root(int e)
  {
    while(cut_owner_[std::size_t(e)] != e) e = cut_owner_[std::size_t(e)] = cut_owner_[std::size_t(cut_owner_[std::size_t(e)])];
    return e;
  }

  // The triangles on the left and on the right of model edge e's first segment.
  std::pair<std::size_t, std::size_t> side_triangles(const Model_edge& e) const
  {
    const std::size_t a = e.chain[0], b = e.chain[1];
    const auto& tt = edge_triangles_.at(std::make_pair(std::min(a, b), std::max(a, b)));
    return (a < b) ? std::make_pair(tt[0], tt[1]) : std::make_pair(tt[1], tt[0]);
  }

  // The third points of those triangles.
  std::pair<std::size_t, std::size_t> side_apices(const Model_edge& e) const
  {
    const std::pair<std::size_t, std::size_t> lr = side_triangles(e);
    return {apex(lr.first, e.chain[0], e.chain[1]), apex(lr.second, e.chain[0], e.chain[1])};
  }

  // `q` oriented as concave edge e's cut (its left face's side negative), if it separates
  // e's two faces (their triangles' third points strictly on either side).
  bool orient_as_cut(const Model_edge& e, EPlane& q) const
  {
    const auto ap = side_apices(e);
    if(q.oriented_side(model_points[ap.first]) == ON_POSITIVE_SIDE) q = q.opposite();
    return q.oriented_side(model_points[ap.first]) == ON_NEGATIVE_SIDE &&
           q.oriented_side(model_points[ap.second]) == ON_POSITIVE_SIDE;
  }

  // Concave edges at a common corner whose cut planes are within 1e-4 radians of each other
  // (the opposite edges of a symmetric dent, once turned or rounded: one plane, but for the
  // rounding of the bisectors) are cut along one exact plane, through the corner and both
  // edges' other ends (or, if the edges are collinear, the first edge's cut): any plane
  // through an edge that separates its faces cuts it into convex pieces, and two cuts
  // apart by rounding would leave slivers between them.
  void join_nearly_coplanar_cuts()
  {
    auto unit = [](const EPlane& q) {
      const EVector n = q.orthogonal_vector();
      Vec u{{CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())}};
      const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
      for(double& x : u) x /= l;
      return u;
    };
    auto far_end = [](const Model_edge& e, std::size_t v) { return e.chain.front() == v ? e.chain.back() : e.chain.front(); };
    const std::vector<std::vector<int> > at = concave_edges_at_corners();
    for(std::size_t c = 0; c < corners.size(); ++c) {
      const std::size_t v = corners[c];
      const std::vector<int>& concave = at[c];
      for(std::size_t i = 0; i < concave.size(); ++i)
        for(std::size_t j = i + 1; j < concave.size(); ++j) {
          Model_edge &a = edges[std::size_t(concave[i])], &b = edges[std::size_t(concave[j])];
          if(a.cut == b.cut || a.cut == b.cut.opposite()) continue;
          const Vec na = unit(a.cut), nb = unit(b.cut);
          const Vec x{{na[1] * nb[2] - na[2] * nb[1], na[2] * nb[0] - na[0] * nb[2], na[0] * nb[1] - na[1] * nb[0]}};
          if(!(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) < 1e-4)) continue;
          const EPoint &p = model_points[v], &pa = model_points[far_end(a, v)], &pb = model_points[far_end(b, v)];
          EPlane qa = CGAL::collinear(p, pa, pb) ? a.cut : EPlane(p, pa, pb), qb = qa;
          if(!orient_as_cut(a, qa) || !orient_as_cut(b, qb)) continue;
          a.cut = qa;
          b.cut = qb;
        }
    }
  }

  // Concave edges at a common corner whose cut planes are one plane (exactly, either way
  // round) carry one pair of labels: a piece's face on that plane then finds the piece
  // across it, and the plane is cut along once. Sets of such edges are joined through
  // their corners, and each labelled by its lowest edge.
  void share_coplanar_cuts()
  {
    cut_owner_.resize(edges.size());
    for(std::size_t e = 0; e < edges.size(); ++e) cut_owner_[e] = int(e);
    for(const std::vector<int>& concave : concave_edges_at_corners())
      for(std::size_t i = 0; i < concave.size(); ++i)
        for(std::size_t j = i + 1; j < concave.size(); ++j) {
          const EPlane &a = edges[std::size_t(concave[i])].cut, &b = edges[std::size_t(concave[j])].cut;
          if(!(a == b || a == b.opposite())) continue;
          const int ra = cut_root(concave[i]), rb = cut_root(concave[j]);
          cut_owner_[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
        }
    cut_reversed_.assign(edges.size(), 0);
    for(std::size_t e = 0; e < edges.size(); ++e) {
      const int r = cut_root(int(e));
      cut_reversed_[e] = edges[e].concave && !(edges[e].cut == edges[std::size_t(r)].cut);
    }
  }

  // undirected edge -> (triangle where it runs i->j with i<j, triangle where it runs j->i)
  std::map<std::pair<std::size_t, std::size_t>, std::array<std::size_t, 2> > edge_triangles_;

  // Model faces must be planar in this version: two model faces meeting at less than
  // the feature angle are facets of a curved surface. Asked of the edges between them
  // before the model edges are built (a curved model is refused at once).
  void refuse_curved_faces() const
  {
    std::vector<std::pair<int, int> > flat;
    for(const auto& e : edge_triangles_) {
      const int f = triangle_face[e.second[0]], g = triangle_face[e.second[1]];
      if(f == g) continue;
      const Vec &a = faces[f].unit_normal, &b = faces[g].unit_normal;
      const double c = std::max(-1.0, std::min(1.0, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
      if(std::acos(c) * 180 / 3.14159265358979323846 < feature_angle) flat.emplace_back(std::min(f, g), std::max(f, g));
    }
    std::sort(flat.begin(), flat.end());
    flat.erase(std::unique(flat.begin(), flat.end()), flat.end());
    if(!flat.empty())
      throw Needs_general_pipeline(std::to_string(flat.size()) + " pairs of model faces meet at less than the feature angle ("
                                  + std::to_string(feature_angle) + " deg): the surface is curved, and the planar "
                                  "pipeline takes planar model faces only (the crust pipeline, the default, takes it)");
  }

  void build_vertex_triangles()
  {
    vertex_triangles.assign(surface.points.size(), {});
    for(std::size_t t = 0; t < surface.triangles.size(); ++t)
      for(std::size_t v : surface.triangles[t]) vertex_triangles[v].push_back(t);
  }

  void build_edge_map()
  {
    for(std::size_t t = 0; t < surface.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        std::size_t a = surface.triangles[t][k], b = surface.triangles[t][(k + 1) % 3];
        auto key = std::make_pair(std::min(a, b), std::max(a, b));
        auto it = edge_triangles_.emplace(key, std::array<std::size_t, 2>{{std::size_t(-1), std::size_t(-1)}}).first;
        if(it->second[a < b ? 0 : 1] != std::size_t(-1))
          throw Needs_general_pipeline("the surface has internal surfaces (edges shared by more than two triangles): "
                                      "the planar pipeline takes one region only (the crust pipeline, the default, takes several)");
        it->second[a < b ? 0 : 1] = t;
      }
    for(const auto& e : edge_triangles_)
      if(e.second[0] == std::size_t(-1) || e.second[1] == std::size_t(-1))
        throw std::invalid_argument("surface is not closed and consistently oriented");
  }

  Vec triangle_normal(std::size_t t) const
  {
    const auto& T = surface.triangles[t];
    const auto &p = surface.points[T[0]], &q = surface.points[T[1]], &r = surface.points[T[2]];
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double w[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    return {{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
  }

  static Vec normalized(Vec n)
  {
    const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if(l > 0) for(double& x : n) x /= l;
    return n;
  }

  // Input point v for exact predicates (Epick's: the coordinates are doubles, and its filter
  // falls back on cheaper exact numbers than the lazy kernel's).
  IK::Point_3 input_point(std::size_t v) const
  { return IK::Point_3(surface.points[v][0], surface.points[v][1], surface.points[v][2]); }

  std::size_t apex(std::size_t t, std::size_t a, std::size_t b) const
  {
    for(std::size_t v : surface.triangles[t]) if(v != a && v != b) return v;
    return a;
  }

  bool same_model_face(std::size_t t, std::size_t u, std::size_t a, std::size_t b) const
  {
    if(surface.triangle_patch[t] != surface.triangle_patch[u]) return false;
    const auto& T = surface.triangles[t];
    if(CGAL::orientation(input_point(T[0]), input_point(T[1]), input_point(T[2]), input_point(apex(u, a, b))) == COPLANAR)
      return true;
    const Vec n = normalized(triangle_normal(t)), m = normalized(triangle_normal(u));
    const double c = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
    return c > std::cos(coplanar_angle);
  }

  void build_model_faces()
  {
    triangle_face.assign(surface.triangles.size(), -1);
    for(std::size_t seed = 0; seed < surface.triangles.size(); ++seed) {
      if(triangle_face[seed] >= 0) continue;
      const int f = int(faces.size());
      faces.emplace_back();
      std::vector<std::size_t> stack(1, seed);
      triangle_face[seed] = f;
      while(!stack.empty()) {
        const std::size_t t = stack.back(); stack.pop_back();
        faces[f].triangles.push_back(t);
        for(int k = 0; k < 3; ++k) {
          std::size_t a = surface.triangles[t][k], b = surface.triangles[t][(k + 1) % 3];
          const auto& tt = edge_triangles_.at(std::make_pair(std::min(a, b), std::max(a, b)));
          const std::size_t u = (tt[0] == t) ? tt[1] : tt[0];
          if(triangle_face[u] < 0 && same_model_face(t, u, a, b)) { triangle_face[u] = f; stack.push_back(u); }
        }
      }
    }
    if(float_rounding > 0) join_faces_flat_to_rounding();
    for(Model_face& F : faces) set_face_plane(F);
  }

  // Distance of p from the plane through c with unit normal n.
  static double plane_distance(const Vec& p, const Vec& n, const Vec& c)
  {
    return std::abs(n[0] * (p[0] - c[0]) + n[1] * (p[1] - c[1]) + n[2] * (p[2] - c[2]));
  }

  // Floats (a binary STL's) round a planar face's slivers and needles beyond the angle test:
  // the pieces it leaves are joined, the smaller into the larger of two neighbours, where
  // every point of the smaller lies within rounding of the larger's plane (area-weighted,
  // as the face's is fitted). The faces keep the order of their first triangles.
  void join_faces_flat_to_rounding()
  {
    struct Sums { Vec area{{0, 0, 0}}, moment{{0, 0, 0}}; double size = 0; };
    std::vector<Sums> sums(faces.size());
    for(std::size_t f = 0; f < faces.size(); ++f)
      for(std::size_t t : faces[f].triangles) {
        const Vec n = triangle_normal(t);
        const double a = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        for(int i = 0; i < 3; ++i) {
          sums[f].area[i] += n[i];
          for(std::size_t v : surface.triangles[t]) sums[f].moment[i] += a * surface.points[v][i] / 3;
        }
        sums[f].size += a;
      }
    auto flat_on = [&](std::size_t small, std::size_t big) {
      const Vec n = normalized(sums[big].area), m = normalized(sums[small].area);
      if(!(sums[big].size > 0) || n[0] * m[0] + n[1] * m[1] + n[2] * m[2] <= 0) return false;
      Vec c;
      for(int i = 0; i < 3; ++i) c[i] = sums[big].moment[i] / sums[big].size;
      for(std::size_t t : faces[small].triangles)
        for(std::size_t v : surface.triangles[t])
          if(plane_distance(surface.points[v], n, c) >= 2 * float_rounding) return false;
      return true;
    };
    bool any = false;
    for(bool joined = true; joined; any = any || joined) {
      joined = false;
      for(const auto& e : edge_triangles_) {
        std::size_t f = std::size_t(triangle_face[e.second[0]]), g = std::size_t(triangle_face[e.second[1]]);
        if(f == g || surface.triangle_patch[e.second[0]] != surface.triangle_patch[e.second[1]]) continue;
        if(sums[f].size < sums[g].size) std::swap(f, g);
        if(!flat_on(g, f)) continue;
        for(std::size_t t : faces[g].triangles) triangle_face[t] = int(f);
        faces[f].triangles.insert(faces[f].triangles.end(), faces[g].triangles.begin(), faces[g].triangles.end());
        faces[g].triangles.clear();
        for(int i = 0; i < 3; ++i) { sums[f].area[i] += sums[g].area[i]; sums[f].moment[i] += sums[g].moment[i]; }
        sums[f].size += sums[g].size;
        sums[g] = Sums();
        joined = true;
      }
    }
    if(!any) return;
    std::vector<Model_face> kept;
    std::vector<int> index(faces.size(), -1);
    for(std::size_t t = 0; t < surface.triangles.size(); ++t) {
      const std::size_t f = std::size_t(triangle_face[t]);
      if(index[f] < 0) { index[f] = int(kept.size()); kept.emplace_back(); }
      kept[std::size_t(index[f])].triangles.push_back(t);
      triangle_face[t] = index[f];
    }
    faces.swap(kept);
  }

  void set_face_plane(Model_face& F) const
  {
    const std::size_t first = F.triangles.front();
    const auto& T = surface.triangles[first];
    F.patch = surface.triangle_patch[first];
    const IK::Point_3 p = input_point(T[0]), q = input_point(T[1]), r = input_point(T[2]);
    Vec area{{0, 0, 0}}, centroid{{0, 0, 0}};
    double total = 0;
    F.exactly_planar = true;
    for(std::size_t t : F.triangles) {
      const Vec n = triangle_normal(t);
      const double a = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for(int i = 0; i < 3; ++i) area[i] += n[i];
      for(std::size_t v : surface.triangles[t]) {
        for(int i = 0; i < 3; ++i) centroid[i] += a * surface.points[v][i] / 3;
        if(F.exactly_planar && t != first && CGAL::orientation(p, q, r, input_point(v)) != COPLANAR) F.exactly_planar = false;
      }
      total += a;
    }
    F.unit_normal = normalized(area);
    if(F.exactly_planar) { F.plane = EPlane(epoints[T[0]], epoints[T[1]], epoints[T[2]]); return; }
    for(double& c : centroid) c /= total;
    F.plane = EPlane(EPoint(centroid[0], centroid[1], centroid[2]), EVector(area[0], area[1], area[2]));
    if(float_rounding > 0) refuse_unflat_face(F, centroid);
  }

  // Faces of floats joined by the rounding test must be flat to rounding as a whole: a
  // surface curved more gently than rounding from triangle to triangle is not a plane.
  void refuse_unflat_face(const Model_face& F, const Vec& centroid) const
  {
    double furthest = 0;
    for(std::size_t t : F.triangles)
      for(std::size_t v : surface.triangles[t])
        furthest = std::max(furthest, plane_distance(surface.points[v], F.unit_normal, centroid));
    if(furthest > 8 * float_rounding)
      throw Needs_general_pipeline("a model face of " + std::to_string(F.triangles.size()) + " triangles is flat only to "
                                   + std::to_string(furthest) + ", beyond the floats' rounding: the surface is curved "
                                   "(the crust pipeline, the default, takes it)");
  }

  void place_model_points()
  {
    model_points = epoints;
    for(std::size_t v = 0; v < epoints.size(); ++v) {
      const std::vector<int> fs = faces_at(v);
      bool exact = true;
      for(int f : fs) exact = exact && faces[f].exactly_planar;
      if(!exact) model_points[v] = on_planes(v, fs);
    }
  }

  // Point v moved onto the planes of its faces `fs`: projected onto the plane of one, onto the
  // line where two meet, at the point where the first three meeting in a point meet (more
  // fitted planes need not pass through it: then a corner of several concave edges may
  // come out unclosed, which the pipelines' topology check finds).
  EPoint on_planes(std::size_t v, const std::vector<int>& fs) const
  {
    const EPoint& p = epoints[v];
    if(fs.size() == 1) return faces[fs[0]].plane.projection(p);
    for(std::size_t i = 0; i < fs.size(); ++i)
      for(std::size_t j = i + 1; j < fs.size(); ++j) {
        const auto line_meet = CGAL::intersection(faces[fs[i]].plane, faces[fs[j]].plane);
        const typename EK::Line_3* line = line_meet ? boost::get<typename EK::Line_3>(&*line_meet) : nullptr;
        if(line == nullptr) continue;
        if(fs.size() == 2) return line->projection(p);
        for(std::size_t k = j + 1; k < fs.size(); ++k) {
          const auto point_meet = CGAL::intersection(*line, faces[fs[k]].plane);
          const EPoint* q = point_meet ? boost::get<EPoint>(&*point_meet) : nullptr;
          if(q != nullptr) return *q;
        }
      }
    return p;
  }

  typedef std::pair<std::size_t, std::size_t> Vertex_pair;

  bool is_feature(const std::array<std::size_t, 2>& tt) const
  { return triangle_face[tt[0]] != triangle_face[tt[1]]; }

  // Feature edges as directed pairs (a,b) with face[0] = face of the triangle running a->b.
  std::map<std::size_t, std::vector<std::size_t> > feature_graph() const
  {
    std::map<std::size_t, std::vector<std::size_t> > g;
    for(const auto& e : edge_triangles_)
      if(is_feature(e.second)) { g[e.first.first].push_back(e.first.second); g[e.first.second].push_back(e.first.first); }
    return g;
  }

  std::pair<int, int> face_pair(std::size_t a, std::size_t b) const
  {
    const auto& tt = edge_triangles_.at(std::make_pair(std::min(a, b), std::max(a, b)));
    int f = triangle_face[tt[0]], g = triangle_face[tt[1]];
    return std::make_pair(std::min(f, g), std::max(f, g));
  }

  bool is_corner(std::size_t v, const std::vector<std::size_t>& nb) const
  {
    if(faces_at(v).size() >= 3 || nb.size() != 2) return true;
    return face_pair(v, nb[0]) != face_pair(v, nb[1]);
  }

  void build_model_edges()
  {
    const auto graph = feature_graph();
    corner_of_vertex.assign(surface.points.size(), -1);
    for(const auto& g : graph)
      if(is_corner(g.first, g.second)) add_corner(g.first);
    std::set<Vertex_pair> used;
    for(std::size_t c = 0; c < corners.size(); ++c)
      for(std::size_t nb : graph.at(corners[c])) walk_chain(corners[c], nb, graph, used);
    for(const auto& g : graph)                      // closed loops without corner
      for(std::size_t nb : g.second)
        if(!used.count(Vertex_pair(std::min(g.first, nb), std::max(g.first, nb)))) {
          add_corner(g.first);
          for(std::size_t n2 : g.second) walk_chain(g.first, n2, graph, used);
        }
  }

  void add_corner(std::size_t v)
  {
    if(corner_of_vertex[v] >= 0) return;
    corner_of_vertex[v] = int(corners.size());
    corners.push_back(v);
  }

  void walk_chain(std::size_t start, std::size_t next, const std::map<std::size_t, std::vector<std::size_t> >& graph,
                  std::set<Vertex_pair>& used)
  {
    if(used.count(Vertex_pair(std::min(start, next), std::max(start, next)))) return;
    Model_edge e;
    e.chain.push_back(start);
    std::size_t prev = start, cur = next;
    used.insert(Vertex_pair(std::min(prev, cur), std::max(prev, cur)));
    while(true) {
      e.chain.push_back(cur);
      if(corner_of_vertex[cur] >= 0) break;
      const auto& nb = graph.at(cur);
      const std::size_t nx = (nb[0] == prev) ? nb[1] : nb[0];
      prev = cur; cur = nx;
      used.insert(Vertex_pair(std::min(prev, cur), std::max(prev, cur)));
    }
    set_edge_faces_and_convexity(e);
    edges.push_back(e);
  }

  void set_edge_faces_and_convexity(Model_edge& e) const
  {
    const std::size_t a = e.chain[0], b = e.chain[1];
    const std::pair<std::size_t, std::size_t> lr = side_triangles(e);
    const std::size_t left = lr.first, right = lr.second;
    e.face = {{triangle_face[left], triangle_face[right]}};
    // the right triangle's apex against the left face's plane (outward; through the left
    // triangle when it is exact; never degenerate, as a needle's own plane could be)
    const Oriented_side s = faces[e.face[0]].plane.oriented_side(model_points[apex(right, a, b)]);
    e.concave = (s == ON_POSITIVE_SIDE);
    if(e.concave) e.cut = bisecting_plane(e, left);
  }

  // Plane through the chain's end points and (approximately) the bisector of the fluid wedge.
  EPlane bisecting_plane(const Model_edge& e, std::size_t left) const
  {
    const Vec& m0 = faces[e.face[0]].unit_normal;
    const Vec& m1 = faces[e.face[1]].unit_normal;
    const EPoint& a = model_points[e.chain.front()];
    const EPoint& b = model_points[e.chain.back()];
    const EVector d(-(m0[0] + m1[0]), -(m0[1] + m1[1]), -(m0[2] + m1[2]));
    EPlane q(a, b, a + d);
    const std::size_t ap = apex(left, e.chain[0], e.chain[1]);
    if(q.oriented_side(model_points[ap]) == ON_POSITIVE_SIDE) q = q.opposite();
    return q;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DOMAIN_3_H
