// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CORNER_DECOMPOSITION_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CORNER_DECOMPOSITION_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/*
  Convex decomposition of the domain's local cone C at a model vertex v
  (cut-along-concave-edge, Algorithm IV, in closed form).

  The cut planes Q_1..Q_m of the concave edges at v all pass through v. Each
  sign vector s gives a convex wedge W_s = {s_j Q_j <= 0}. Inside W_s every
  concave edge lies on the wedge's boundary and is split by its own bisecting
  plane, so C /\ W_s has no reflex edge and is convex: it is W_s cut by the
  planes of exactly those model faces whose sectors at v enter W_s. Wedges that
  differ in one cut plane and whose union is still convex are merged again
  (three concave edges at an octant corner give three pieces, as in the
  paper's meeting-line construction). At a vertex of exactly two concave
  edges the paper's own construction is made instead (two_edge_pieces: the
  cuts to the meeting line and a third cut through it along the edges'
  bisector). All tests are exact; they are made on the cones truncated by a
  small box around v, which changes nothing since every plane passes through v.
*/
template <class EK, class InsideFn>
class Corner_decomposition_3
{
  typedef typename EK::Point_3 EPoint;
  typedef typename EK::Plane_3 EPlane;
  typedef Convex_polytope_3<EK> Polytope;

  struct Piece { Cone<EK> cone; Polytope polytope; };

public:
  Corner_decomposition_3(const Domain_3<EK>& d, const InsideFn& inside) : d_(d), inside_(inside) {}

  std::vector<Cone<EK> > operator()(std::size_t v) const
  {
    const std::vector<int> fs = d_.faces_at(v);
    const Cone<EK> cuts = cut_constraints(v);
    if(cuts.empty()) {
      Cone<EK> c;
      for(int f : fs) c.push_back(d_.face_constraint(f));
      return {c};
    }
    if(cuts.size() > 12) throw std::runtime_error("more than 12 concave edges meet at one model vertex");
    std::vector<Piece> pieces;
    if(cuts.size() == 2 && two_edge_pieces(v, cuts, pieces)) {
      std::vector<Cone<EK> > out;
      for(const Piece& p : pieces) out.push_back(p.cone);
      return out;
    }
    pieces.clear();
    for(unsigned s = 0; s < (1u << cuts.size()); ++s) add_wedge_piece(v, cuts, s, pieces);
    merge_convex_unions(pieces, v);
    std::vector<Cone<EK> > out;
    for(const Piece& p : pieces) out.push_back(p.cone);
    return out;
  }

private:
  const Domain_3<EK>& d_;
  const InsideFn& inside_;

  Cone<EK> cut_constraints(std::size_t v) const
  {
    Cone<EK> c;
    for(int e : d_.edges_at_corner(v)) {
      const auto& me = d_.edges[e];
      if(!me.concave) continue;
      if(me.chain.front() == v && me.chain.back() == v) throw std::runtime_error("closed concave model edge");
      // the plane's negative side is face[0]'s side; a plane shared with an edge before is cut once
      const Plane_label l = d_.cut_label(e, false);
      bool shared = false;
      for(const auto& k : c) shared = shared || (k.label.id >> 1) == (l.id >> 1);
      if(!shared) c.push_back({me.cut, l});
    }
    return c;
  }

  static Constraint<EK> flipped(const Constraint<EK>& c)
  {
    Constraint<EK> r{c.plane.opposite(), c.label};
    r.label.id ^= 1;
    return r;
  }

  Polytope local_box(std::size_t v) const
  {
    const auto& p = d_.surface.points[v];
    double r = 1e300;
    for(std::size_t t : d_.vertex_triangles[v])
      for(std::size_t w : d_.triangle(t)) {
        if(w == v) continue;
        const auto& q = d_.surface.points[w];
        r = std::min(r, std::sqrt((p[0]-q[0])*(p[0]-q[0]) + (p[1]-q[1])*(p[1]-q[1]) + (p[2]-q[2])*(p[2]-q[2])));
      }
    r *= 0.25;
    return Polytope::box(Bbox_3(p[0] - r, p[1] - r, p[2] - r, p[0] + r, p[1] + r, p[2] + r));
  }

  bool clip_all(Polytope& P, const Cone<EK>& cone) const
  {
    for(const auto& c : cone)
      if(P.clip(c.plane, c.label) == Polytope::EMPTY) return false;
    return true;
  }

  // Does the sector of triangle t at v enter the open wedge?
  bool sector_enters(std::size_t t, const Cone<EK>& wedge) const
  {
    std::vector<EPoint> poly;
    for(std::size_t w : d_.triangle(t)) poly.push_back(d_.model_points[w]);
    for(const auto& c : wedge)
      if(!clip_polygon<EK>(poly, c.plane)) return false;
    return true;
  }

  void add_wedge_piece(std::size_t v, const Cone<EK>& cuts, unsigned s, std::vector<Piece>& pieces) const
  {
    Cone<EK> wedge;
    for(std::size_t j = 0; j < cuts.size(); ++j) wedge.push_back((s >> j) & 1 ? flipped(cuts[j]) : cuts[j]);
    add_piece(v, wedge, pieces);
  }

  // The direction of concave edge e away from its end v.
  typename EK::Vector_3 edge_direction(int e, std::size_t v) const
  {
    const auto& chain = d_.edges[e].chain;
    const std::size_t next = chain.front() == v ? chain[1] : chain[chain.size() - 2];
    return d_.model_points[next] - d_.model_points[v];
  }

  // The paper's Algorithm IV at a vertex of two concave edges a and b (its Fig. 8): their cut
  // planes Q_a, Q_b meet in the meeting line M; the cut along a runs from a to M and the cut
  // along b from b to M, which leaves the convex sector between them (cell 0) and the
  // concave rest; that is cut again by the plane T through M and the bisector of the two
  // edges' directions (cells 1 and 2). Exact: T is spanned by M and d_a/|d_a| + d_b/|d_b|
  // with rounded norms, a rational plane through M. Returns false (the sign-vector
  // decomposition is used instead) when the sectors are not each below 180 degrees.
  bool two_edge_pieces(std::size_t v, const Cone<EK>& cuts, std::vector<Piece>& pieces) const
  {
    std::vector<int> concave;
    for(int e : d_.edges_at_corner(v)) if(d_.edges[e].concave) concave.push_back(e);
    if(concave.size() != 2) return false;
    const EPoint& p = d_.model_points[v];
    const typename EK::Vector_3 da = edge_direction(concave[0], v), db = edge_direction(concave[1], v);
    // cut planes oriented so that cell 0 (the sector containing both edges) is their negative side
    auto towards = [&](const Constraint<EK>& c, const typename EK::Vector_3& d, bool& ok) {
      const Oriented_side side = c.plane.oriented_side(p + d);
      ok = ok && side != ON_ORIENTED_BOUNDARY;
      return side == ON_NEGATIVE_SIDE ? c : flipped(c);
    };
    bool ok = true;
    const Constraint<EK> ca = towards(cuts[0], db, ok), cb = towards(cuts[1], da, ok);
    const typename EK::Vector_3 m = CGAL::cross_product(ca.plane.orthogonal_vector(), cb.plane.orthogonal_vector());
    auto norm = [](const typename EK::Vector_3& x) { return std::sqrt(CGAL::to_double(x.squared_length())); };
    const typename EK::Vector_3 w = da / norm(da) + db / norm(db);
    if(!ok || m == CGAL::NULL_VECTOR || CGAL::cross_product(m, w) == CGAL::NULL_VECTOR) return false;
    // T's half-plane in the concave rest must lie beyond both cuts (strictly): then the
    // three sectors around M are each an intersection of two half-spaces
    bool beyond = false;
    for(const typename EK::Vector_3& t : {w, -w})
      beyond = beyond || (ca.plane.oriented_side(p + t) == ON_POSITIVE_SIDE && cb.plane.oriented_side(p + t) == ON_POSITIVE_SIDE);
    if(!beyond) return false;
    Plane_label l;
    l.kind = Plane_label::CUT;
    l.id = 2 * std::int64_t(d_.edges.size() + v);     // the third cut: named by the vertex
    Constraint<EK> ta{typename EK::Plane_3(p, p + m, p + w), l};
    if(ta.plane.oriented_side(p + da) == ON_POSITIVE_SIDE) ta = Constraint<EK>{ta.plane.opposite(), l};
    if(ta.plane.oriented_side(p + da) != ON_NEGATIVE_SIDE || ta.plane.oriented_side(p + db) != ON_POSITIVE_SIDE) return false;
    add_piece(v, {ca, cb}, pieces);
    add_piece(v, {flipped(ca), ta}, pieces);
    add_piece(v, {flipped(cb), flipped(ta)}, pieces);
    return !pieces.empty();
  }

  void add_piece(std::size_t v, const Cone<EK>& wedge, std::vector<Piece>& pieces) const
  {
    Polytope P = local_box(v);
    if(!clip_all(P, wedge)) return;
    std::vector<int> S;
    for(std::size_t t : d_.vertex_triangles[v])
      if(sector_enters(t, wedge)) S.push_back(d_.triangle_face[t]);
    std::sort(S.begin(), S.end());
    S.erase(std::unique(S.begin(), S.end()), S.end());
    Cone<EK> cone = wedge;
    for(int f : S) cone.push_back(d_.face_constraint(f));
    if(S.empty() && !inside_(centroid(P))) return;
    if(!clip_all(P, cone)) return;
    pieces.push_back({cone, P});
  }

  static std::array<double, 3> centroid(const Polytope& P)
  {
    std::array<double, 3> c{{0, 0, 0}};
    int n = 0;
    for(const auto& f : P.faces)
      for(int v : f.vertices) {
        const auto& p = P.vertices[v].point;
        c[0] += CGAL::to_double(p.x()); c[1] += CGAL::to_double(p.y()); c[2] += CGAL::to_double(p.z());
        ++n;
      }
    for(double& x : c) x /= n;
    return c;
  }

  static bool satisfies(const Polytope& P, const Cone<EK>& cone, const Plane_label& except)
  {
    for(const auto& c : cone) {
      if(c.label.kind == except.kind && (c.label.id >> 1) == (except.id >> 1)) continue;
      for(const auto& f : P.faces)
        for(int v : f.vertices)
          if(c.plane.oriented_side(P.vertices[v].point) == ON_POSITIVE_SIDE) return false;
    }
    return true;
  }

  static const Constraint<EK>* opposite_cut(const Cone<EK>& a, const Cone<EK>& b)
  {
    for(const auto& c : a)
      if(c.label.kind == Plane_label::CUT)
        for(const auto& d : b)
          if(d.label.kind == Plane_label::CUT && d.label.id == (c.label.id ^ 1)) return &c;
    return nullptr;
  }

  bool try_merge(Piece& a, const Piece& b, std::size_t v) const
  {
    const Constraint<EK>* q = opposite_cut(a.cone, b.cone);
    if(!q) return false;
    const Plane_label sep = q->label;
    if(!satisfies(a.polytope, b.cone, sep) || !satisfies(b.polytope, a.cone, sep)) return false;
    Cone<EK> merged;
    auto add = [&](const Constraint<EK>& c) {
      if(c.label.kind == Plane_label::CUT && (c.label.id >> 1) == (sep.id >> 1)) return;
      for(const auto& m : merged) if(m.label == c.label) return;
      merged.push_back(c);
    };
    for(const auto& c : a.cone) add(c);
    for(const auto& c : b.cone) add(c);
    Polytope P = local_box(v);
    if(!clip_all(P, merged)) return false;
    a.cone = merged;
    a.polytope = P;
    return true;
  }

  void merge_convex_unions(std::vector<Piece>& pieces, std::size_t v) const
  {
    for(bool changed = true; changed;) {
      changed = false;
      for(std::size_t i = 0; i < pieces.size() && !changed; ++i)
        for(std::size_t j = i + 1; j < pieces.size() && !changed; ++j)
          if(try_merge(pieces[i], pieces[j], v)) { pieces.erase(pieces.begin() + j); changed = true; }
    }
  }

};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CORNER_DECOMPOSITION_3_H
