// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_RESTRICTED_DUAL_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_RESTRICTED_DUAL_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/voronoi_dual_base_3.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Union_find.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The restricted Voronoi cells of the sites in any solid given by a triangle
/// surface (curved faces, several regions): a cell is the union of the exact
/// convex pieces (Voronoi cell ∩ background tetrahedron), one cell per site,
/// region and connected component; cells at concave feature edges are further
/// cut by the edge's bisecting plane (cut-along-concave-edge). Interior sites
/// whose Voronoi cell stays clear of the surface are read off the triangulation.
template <class EK>
class Restricted_dual_3 : public Voronoi_dual_base_3<EK>
{
  typedef Voronoi_dual_base_3<EK> Base;
public:
  typedef typename Base::IK IK;
  typedef typename Base::Vertex_handle Vertex_handle;
  typedef typename Base::Cell_handle Cell_handle;
  typedef typename Base::EPoint EPoint;
  typedef typename Base::EPlane EPlane;
  typedef typename Base::Polytope Polytope;
  using Base::progress;

  bool cut_concave = true;

  Restricted_dual_3(const Triangle_surface_3& s, const Background_mesh_3& bg, const Surface_features_3& f,
                    const std::vector<Site>& sites, const std::vector<int>& triangle_patch_out,
                    const std::vector<int>& triangle_zone)
    : Base(sites), s_(s), bg_(bg), f_(f), patch_out_(triangle_patch_out), zone_(triangle_zone) {}

  template <class DistanceFn>
  void build(const DistanceFn& distance_to_surface)
  {
    classify_sites(distance_to_surface);
    build_pieces();
    group_cells();
    emit_piece_faces();
    emit_fast_cells();
    absorb_small_cells();
    merge_coplanar_faces();
  }

  /// A cell smaller than this fraction of the median of its neighbours (a sliver cut
  /// off by a cut plane or a background facet; not a small cell where the spacing
  /// grades) joins the neighbour it shares most area with, in the same region; 0
  /// keeps every cell.
  double small_cell_ratio = 0.05;
  /// Boundary pieces of one cell on one smooth patch become one face if no piece
  /// turns more than this from the face's mean normal.
  double max_warp_degrees = 20;
  /// Pieces below this fraction of a face's area do not count in its warp.
  double small_piece_fraction = 0.05;

  /// Removes the vertices that lie exactly between their only two neighbours in
  /// the mesh (where a background facet crossed a Voronoi edge or a glued face's
  /// side): every face through such a vertex goes straight on there, so nothing
  /// moves. Call after `insert_t_vertices()`. Returns how many went.
  std::size_t remove_straight_vertices()
  {
    const std::size_t n = registry_.size();
    std::vector<std::array<int, 2> > nb(n, {{-1, -1}});
    std::vector<char> branching(n, 0);
    auto link = [&](int v, int w) {
      std::array<int, 2>& a = nb[std::size_t(v)];
      if(branching[std::size_t(v)] || a[0] == w || a[1] == w) return;
      if(a[0] < 0) a[0] = w; else if(a[1] < 0) a[1] = w; else branching[std::size_t(v)] = 1;
    };
    for(const Raw_face& f : faces_)
      for(std::size_t k = 0; k < f.vertices.size(); ++k) {
        const int u = f.vertices[k], w = f.vertices[(k + 1) % f.vertices.size()];
        link(u, w); link(w, u);
      }
    std::vector<char> drop(n, 0);
    for(std::size_t v = 0; v < n; ++v) {
      if(branching[v] || nb[v][1] < 0) continue;
      const EPoint a = this->exact_point(nb[v][0]), p = this->exact_point(int(v)), b = this->exact_point(nb[v][1]);
      drop[v] = CGAL::collinear(a, p, b) && CGAL::collinear_are_strictly_ordered_along_line(a, p, b);
    }
    for(const Raw_face& f : faces_) {   // a face keeps three points (degenerate faces are left alone)
      std::size_t kept = 0;
      for(int v : f.vertices) kept += !drop[std::size_t(v)];
      if(kept < 3) for(int v : f.vertices) drop[std::size_t(v)] = 0;
    }
    std::size_t removed = std::size_t(std::count(drop.begin(), drop.end(), char(1)));
    for(Raw_face& f : faces_)
      f.vertices.erase(std::remove_if(f.vertices.begin(), f.vertices.end(),
                                      [&](int v) { return drop[std::size_t(v)] != 0; }), f.vertices.end());
    return removed;
  }

  /// Joins the faces that OpenFOAM would see inverted or skewed to a neighbouring
  /// face of their cell towards the same neighbour or patch (on the final points:
  /// the face and cell centres depend on them). Call after `remove_straight_vertices()`.
  void join_rejected_faces()
  {
    count_cell_edges();
    join_bad_faces(faces_);
    cell_edge_faces_.clear();
  }

  /// Region of each cell id.
  const std::vector<int>& cell_regions() const { return cell_region_; }
  std::size_t number_of_cut_cells() const { return cut_sites_; }

private:
  using Base::sites_;
  using Base::dt_;
  using Base::handle_;
  using Base::registry_;
  using Base::faces_;

  struct Cut { EPlane plane; int region; std::array<double, 3> a, b; };
  struct Piece
  {
    std::size_t site;
    int tet;
    std::uint32_t sign;          // bit k: on the positive side of the site's cut k
    Polytope poly;
    std::size_t cell = 0;
  };

  const Triangle_surface_3& s_;
  const Background_mesh_3& bg_;
  const Surface_features_3& f_;
  const std::vector<int>& patch_out_;   // per triangle: output boundary patch (-1 if internal)
  const std::vector<int>& zone_;        // per triangle: face zone (-1 if boundary)
  std::vector<char> fast_;
  std::vector<std::vector<Cut> > cuts_;
  std::vector<Piece> pieces_;
  std::vector<std::size_t> first_piece_;     // per site, into pieces_ (sorted by site)
  std::vector<std::size_t> fast_cell_;       // per site, the cell id of a fast site
  std::vector<int> cell_region_;
  std::vector<std::int64_t> face_key_;       // plane of each raw face, for merging
  std::vector<int> triangle_plane_;          // coplanar class of each triangle
  std::size_t cut_sites_ = 0;

  enum Key_kind : std::int64_t { K_NEIGHBOR = 0, K_TRIANGLE = 1, K_CUT = 2, K_PATCH = 3 };
  static std::int64_t make_key(Key_kind k, std::int64_t id) { return id * 4 + std::int64_t(k); }

  // ---- sites -----------------------------------------------------------------
  template <class DistanceFn>
  void classify_sites(const DistanceFn& distance_to_surface)
  {
    const std::size_t n = sites_.size();
    std::vector<char> far(n, 0);
    std::vector<double> radius(n, 0);
    for(std::size_t s = 0; s < n; ++s) {
      std::vector<Cell_handle> cells;
      dt_.incident_cells(handle_[s], std::back_inserter(cells));
      double r2 = 0;
      bool bounded = true;
      for(Cell_handle c : cells) {
        if(dt_.is_infinite(c)) { bounded = false; break; }
        r2 = std::max(r2, CGAL::squared_distance(this->circumcenter(c), handle_[s]->point()));
      }
      radius[s] = bounded ? std::sqrt(r2) : 1e300;
      if(bounded && sites_[s].kind == Site::INTERIOR)
        far[s] = distance_to_surface(sites_[s].point) > radius[s] * (1 + 1e-6) + 1e-9 * this->spacing_;
    }
    find_cuts(far, radius);
    fast_.assign(n, 0);
    for(std::size_t s = 0; s < n; ++s) {
      if(!far[s]) continue;
      bool ok = true;
      std::vector<Vertex_handle> nbs;
      dt_.adjacent_vertices(handle_[s], std::back_inserter(nbs));
      for(Vertex_handle w : nbs) ok = ok && !dt_.is_infinite(w) && cuts_[w->info()].empty();
      fast_[s] = ok;
    }
  }

  // Cut planes of the sites near concave feature segments: through the segment
  // nearest the site, along the bisecting direction of its wedge.
  void find_cuts(const std::vector<char>& far, const std::vector<double>& radius)
  {
    cuts_.assign(sites_.size(), {});
    if(!cut_concave || f_.concave.empty()) return;
    typedef typename std::vector<typename IK::Segment_3>::const_iterator Seg_it;
    typedef AABB_tree<AABB_traits<IK, AABB_segment_primitive<IK, Seg_it> > > Tree;
    std::vector<typename IK::Segment_3> segs;
    auto P = [&](int v) { return typename IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); };
    for(const auto& c : f_.concave) segs.emplace_back(P(c.a), P(c.b));
    Tree tree(segs.cbegin(), segs.cend());
    for(std::size_t s = 0; s < sites_.size(); ++s) {
      if(far[s]) continue;
      const auto& p = sites_[s].point;
      const double r = std::min(radius[s], 4 * this->spacing_);
      std::vector<Seg_it> hits;
      tree.all_intersected_primitives(Bbox_3(p[0] - r, p[1] - r, p[2] - r, p[0] + r, p[1] + r, p[2] + r), std::back_inserter(hits));
      std::map<std::pair<int, int>, std::pair<double, std::size_t> > best;   // (chain, region) -> nearest segment
      for(Seg_it it : hits) {
        const std::size_t i = std::size_t(it - segs.begin());
        const double d = CGAL::squared_distance(handle_[s]->point(), segs[i]);
        if(d > r * r) continue;
        const auto k = std::make_pair(f_.concave[i].chain, f_.concave[i].region);
        auto b = best.find(k);
        if(b == best.end() || d < b->second.first) best[k] = {d, i};
      }
      for(const auto& b : best) {
        const auto& c = f_.concave[b.second.second];
        const EPoint a(s_.points[c.a][0], s_.points[c.a][1], s_.points[c.a][2]);
        const EPoint e(s_.points[c.b][0], s_.points[c.b][1], s_.points[c.b][2]);
        const EPoint d(s_.points[c.a][0] + c.direction[0], s_.points[c.a][1] + c.direction[1], s_.points[c.a][2] + c.direction[2]);
        if(CGAL::collinear(a, e, d)) continue;
        bool repeated = false;     // two chains on one line can give the same plane (either orientation)
        for(const Cut& o : cuts_[s])
          repeated = repeated || (o.region == c.region && o.plane.has_on(a) && o.plane.has_on(e) && o.plane.has_on(d));
        if(repeated) continue;
        cuts_[s].push_back({EPlane(a, e, d), c.region, s_.points[c.a], s_.points[c.b]});
        if(cuts_[s].size() == 31) break;
      }
    }
  }

  // ---- pieces ----------------------------------------------------------------
  Polytope tet_polytope(int t) const
  {
    std::array<EPoint, 4> p;
    std::array<Plane_label, 4> l;
    for(int k = 0; k < 4; ++k) {
      const auto& q = bg_.points[std::size_t(bg_.tets[t][k])];
      p[k] = EPoint(q[0], q[1], q[2]);
      l[k].kind = Plane_label::MODEL;
      l[k].id = 4 * std::int64_t(t) + k;
    }
    return Polytope::tetrahedron(p, l);
  }

  Bbox_3 voronoi_bbox(std::size_t s) const
  {
    std::vector<Cell_handle> cells;
    dt_.incident_cells(handle_[s], std::back_inserter(cells));
    Bbox_3 b = handle_[s]->point().bbox();
    for(Cell_handle c : cells) {
      if(dt_.is_infinite(c)) return bg_.bbox();
      b += this->circumcenter(c).bbox();
    }
    const double m = 1e-6 * this->spacing_;
    return Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m, b.zmax() + m);
  }

  void build_pieces()
  {
    const std::size_t n = sites_.size();
    first_piece_.assign(n + 1, 0);
    for(std::size_t s = 0; s < n; ++s) {
      if(s % 500 == 0) progress("restricted cells", double(s) / n);
      first_piece_[s] = pieces_.size();
      if(fast_[s]) continue;
      const std::vector<std::size_t> nbs = this->neighbours_nearest_first(s);
      std::vector<std::pair<int, Polytope> > uncut;
      bg_.for_each_tet_in(voronoi_bbox(s), [&](int t) {
        if(separated(s, t, nbs)) return;
        Polytope P = tet_polytope(t);
        if(this->clip_to_voronoi_cell(P, s, nbs)) uncut.emplace_back(t, std::move(P));
      });
      keep_cuts_through_cell(s, uncut);
      for(auto& tp : uncut) split_by_cuts(s, tp.first, std::move(tp.second));
      if(!cuts_[s].empty()) ++cut_sites_;
    }
    first_piece_[n] = pieces_.size();
    progress("restricted cells", 1.0);
  }

  // A cut is made only where its concave segment passes through the cell (a
  // choice of cut, decided in floating point; the cut itself is exact).
  void keep_cuts_through_cell(std::size_t s, const std::vector<std::pair<int, Polytope> >& pieces)
  {
    std::vector<Cut> kept;
    for(const Cut& c : cuts_[s]) {
      bool through = false;
      for(const auto& tp : pieces)
        through = through || (bg_.region[std::size_t(tp.first)] == c.region && segment_meets(tp.second, c.a, c.b));
      if(through) kept.push_back(c);
    }
    cuts_[s].swap(kept);
  }

  bool segment_meets(const Polytope& P, const std::array<double, 3>& a, const std::array<double, 3>& b) const
  {
    double t0 = 0, t1 = 1;
    const double tol = 1e-9 * this->spacing_;
    for(const auto& f : P.faces) {
      const EPlane& h = P.planes[std::size_t(f.plane)];
      const double n[3] = {CGAL::to_double(h.a()), CGAL::to_double(h.b()), CGAL::to_double(h.c())}, d = CGAL::to_double(h.d());
      const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double fa = (n[0] * a[0] + n[1] * a[1] + n[2] * a[2] + d) / len - tol;
      const double fb = (n[0] * b[0] + n[1] * b[1] + n[2] * b[2] + d) / len - tol;
      if(fa > 0 && fb > 0) return false;
      if(fa > 0) t0 = std::max(t0, fa / (fa - fb));
      else if(fb > 0) t1 = std::min(t1, fa / (fa - fb));
      if(t0 > t1) return false;
    }
    return true;
  }

  // Is tet t on the far side of one bisector of s (all its corners strictly nearer
  // the neighbour)? Exact filtered predicates; a cheap test before exact clipping.
  bool separated(std::size_t s, int t, const std::vector<std::size_t>& nbs) const
  {
    typename IK::Point_3 c[4];
    for(int k = 0; k < 4; ++k) c[k] = bg_.P(bg_.tets[std::size_t(t)][k]);
    const typename IK::Point_3& p = handle_[s]->point();
    for(std::size_t w : nbs) {
      const typename IK::Point_3& q = handle_[w]->point();
      bool all = true;
      for(int k = 0; k < 4 && all; ++k) all = CGAL::compare_distance_to_point(c[k], q, p) == SMALLER;
      if(all) return true;
    }
    return false;
  }

  void split_by_cuts(std::size_t s, int t, Polytope P)
  {
    std::vector<std::pair<std::uint32_t, Polytope> > parts{{0u, std::move(P)}};
    for(std::size_t k = 0; k < cuts_[s].size(); ++k) {
      if(cuts_[s][k].region != bg_.region[std::size_t(t)]) continue;
      Plane_label l; l.kind = Plane_label::CUT; l.id = std::int64_t(k);
      std::vector<std::pair<std::uint32_t, Polytope> > next;
      for(auto& part : parts) {
        Polytope neg = part.second;
        Polytope pos = std::move(part.second);
        const bool has_neg = neg.clip(cuts_[s][k].plane, l, true) != Polytope::EMPTY;
        const bool has_pos = pos.clip(cuts_[s][k].plane.opposite(), l, true) != Polytope::EMPTY;
        if(has_neg) next.push_back({part.first, std::move(neg)});
        if(has_pos) next.push_back({part.first | (1u << k), std::move(pos)});
      }
      parts.swap(next);
    }
    for(auto& part : parts) pieces_.push_back({s, t, part.first, std::move(part.second), 0});
  }

  // The piece of site s in tet t with the given sign, or -1.
  std::ptrdiff_t find_piece(std::size_t s, int t, std::uint32_t sign) const
  {
    for(std::size_t i = first_piece_[s]; i < first_piece_[s + 1]; ++i)
      if(pieces_[i].tet == t && pieces_[i].sign == sign) return std::ptrdiff_t(i);
    return -1;
  }

  // Pieces of one site, region and sign that share an internal facet are one cell.
  void group_cells()
  {
    Union_find<std::size_t> uf;
    std::vector<typename Union_find<std::size_t>::handle> h;
    h.reserve(pieces_.size());
    for(std::size_t i = 0; i < pieces_.size(); ++i) h.push_back(uf.make_set(i));
    for(std::size_t i = 0; i < pieces_.size(); ++i)
      for(const auto& f : pieces_[i].poly.faces) {
        const Plane_label& l = pieces_[i].poly.labels[f.plane];
        if(l.kind != Plane_label::MODEL) continue;
        const int t = int(l.id / 4), k = int(l.id % 4);
        if(bg_.facet_triangle[t][k] >= 0) continue;
        const std::ptrdiff_t j = find_piece(pieces_[i].site, bg_.neighbour[t][k], pieces_[i].sign);
        if(j >= 0) uf.unify_sets(h[i], h[std::size_t(j)]);
      }
    std::unordered_map<std::size_t, std::size_t> id;
    std::size_t next = 0;
    for(std::size_t i = 0; i < pieces_.size(); ++i) {
      auto it = id.emplace(*uf.find(h[i]), next);
      if(it.second) { ++next; cell_region_.push_back(bg_.region[std::size_t(pieces_[i].tet)]); }
      pieces_[i].cell = it.first->second;
    }
    fast_cell_.assign(sites_.size(), 0);
    for(std::size_t s = 0; s < sites_.size(); ++s) {
      if(!fast_[s]) continue;
      fast_cell_[s] = next++;
      cell_region_.push_back(bg_.region[std::size_t(std::max(0, bg_.locate(sites_[s].point)))]);
    }
    this->n_cells_ = next;
  }

  // ---- faces -----------------------------------------------------------------
  // A vertex is named by its three planes when it can be (no exact construction
  // then, see Vertex_key), else by its exact point; both agree since a new name
  // is also looked up exactly (degenerate vertices on more than three planes).
  int resolve(const Polytope& P, int v, std::size_t site)
  {
    int id = this->voronoi_vertex_id(P, v, site);
    const auto& vx = P.vertices[v];
    bool mark = vx.marked;
    int bisectors = 0, facets = 0;
    Vertex_key key;
    for(int k = 0; k < 3; ++k) {
      const Plane_label& l = P.labels[vx.planes[k]];
      add_plane_name(key, l, site);
      if(l.kind == Plane_label::NEIGHBOR) ++bisectors;
      if(l.kind == Plane_label::MODEL) ++facets;
    }
    // where a background facet crosses a Voronoi edge, a face around that edge
    // computed elsewhere (a fast cell's, another tet's) may lack the vertex: a
    // T-vertex candidate
    if(facets > 0 && bisectors >= 2) mark = true;
    if(id < 0)
      id = vx.by_planes ? registry_.plane_vertex(key.key(), vx.point, mark) : registry_.exact_vertex(vx.point, mark);
    if(mark) registry_.marked[std::size_t(id)] = 1;
    return id;
  }

  // The global name of a plane: bisector of the site and another, background
  // facet (the same from both tets), or cut k of a site.
  void add_plane_name(Vertex_key& key, const Plane_label& l, std::size_t site) const
  {
    switch(l.kind) {
      case Plane_label::NEIGHBOR: key.add_site(site); key.add_site(std::size_t(l.id)); break;
      case Plane_label::MODEL: key.add_plane(std::uint64_t(bg_.canonical_facet(int(l.id / 4), int(l.id % 4))), 1); break;
      case Plane_label::CUT: key.add_plane(std::uint64_t(site) * 32 + std::uint64_t(l.id), 2); break;
      default: key.add_plane(0, 3); break;
    }
  }

  void emit_piece_faces()
  {
    triangle_planes();
    for(std::size_t i = 0; i < pieces_.size(); ++i) {
      if(i % 2000 == 0) progress("faces", double(i) / pieces_.size());
      emit_faces_of(i);
    }
    progress("faces", 1.0);
  }

  void emit_faces_of(std::size_t i)
  {
    const Piece& A = pieces_[i];
    const Polytope& P = A.poly;
    std::vector<int> ids(P.vertices.size(), -1);
    auto id_of = [&](int v) { if(ids[v] < 0) ids[v] = resolve(P, v, A.site); return ids[v]; };
    for(const auto& f : P.faces) {
      const Plane_label& l = P.labels[f.plane];
      if(l.kind == Plane_label::NEIGHBOR) {
        const std::size_t w = std::size_t(l.id);
        if(fast_[w]) add_face(f, id_of, A.cell, std::ptrdiff_t(fast_cell_[w]), 0, make_key(K_NEIGHBOR, key_pair(A.site, w)));
        else if(A.site < w) emit_shared(A, f, id_of, w, A.tet, Plane_label(), make_key(K_NEIGHBOR, key_pair(A.site, w)));
      } else if(l.kind == Plane_label::CUT) {
        if(A.sign & (1u << l.id)) continue;     // emitted from the negative side
        emit_shared(A, f, id_of, A.site, A.tet, l, make_key(K_CUT, std::int64_t(A.site) * 32 + l.id));
      } else if(l.kind == Plane_label::MODEL) {
        const int t = int(l.id / 4), k = int(l.id % 4);
        const int tri = bg_.facet_triangle[t][k];
        if(tri < 0) { emit_on_internal_facet(A, f, id_of, t, k); continue; }
        const std::int64_t key = make_key(K_TRIANGLE, triangle_plane_[std::size_t(tri)]);
        const int nt = bg_.neighbour[t][k];
        if(nt < 0) add_face(f, id_of, A.cell, -1, std::size_t(patch_out_[std::size_t(tri)]), key);
        else if(t < nt) emit_shared(A, f, id_of, A.site, nt, Plane_label(), key, tri);
      } else {
        CGAL_error_msg("Restricted_dual_3: unexpected plane");
      }
    }
  }

  // A face on a background facet inside the region is inside its cell, unless the
  // site has no piece beyond it on the same side of its cuts. Then the facet lies on
  // one of the site's cuts, with a piece beyond on the cut's other side (the cut goes
  // on there, emitted from its negative side), or on the bisector of the site and a
  // mirror neighbour (sites placed symmetrically about it), whose pieces lie beyond.
  template <class IdOf>
  void emit_on_internal_facet(const Piece& A, const typename Polytope::Face& f, IdOf& id_of, int t, int k)
  {
    const int nt = bg_.neighbour[t][k];
    if(nt < 0 || find_piece(A.site, nt, A.sign) >= 0) return;
    const int cut = cut_on_facet(A.site, t, k);
    if(cut >= 0 && find_piece(A.site, nt, A.sign ^ (1u << cut)) >= 0) {
      if(A.sign & (1u << cut)) return;
      Plane_label l; l.kind = Plane_label::CUT; l.id = cut;
      emit_shared(A, f, id_of, A.site, nt, l, make_key(K_CUT, std::int64_t(A.site) * 32 + cut));
      return;
    }
    const std::ptrdiff_t w = mirror_neighbour(A.site, t, k);
    if(w < 0) CGAL_error_msg("Restricted_dual_3: a cell ends on a background facet that is no bisector");
    const std::int64_t key = make_key(K_NEIGHBOR, key_pair(A.site, std::size_t(w)));
    if(fast_[std::size_t(w)]) add_face(f, id_of, A.cell, std::ptrdiff_t(fast_cell_[std::size_t(w)]), 0, key);
    else if(A.site < std::size_t(w)) emit_shared(A, f, id_of, std::size_t(w), nt, Plane_label(), key);
  }

  // The cut of site s whose plane holds facet k of tet t (exact), or -1.
  int cut_on_facet(std::size_t s, int t, int k) const
  {
    const auto facet = bg_.facet(t, k);
    for(std::size_t c = 0; c < cuts_[s].size(); ++c) {
      if(cuts_[s][c].region != bg_.region[std::size_t(t)]) continue;
      bool on = true;
      for(int i = 0; i < 3 && on; ++i) {
        const auto& q = bg_.points[std::size_t(facet[i])];
        on = cuts_[s][c].plane.has_on(EPoint(q[0], q[1], q[2]));
      }
      if(on) return int(c);
    }
    return -1;
  }

  // The Delaunay neighbour of s whose bisector with s holds facet k of tet t (exact), or -1.
  std::ptrdiff_t mirror_neighbour(std::size_t s, int t, int k) const
  {
    const auto facet = bg_.facet(t, k);
    const typename IK::Point_3& p = handle_[s]->point();
    for(std::size_t w : this->neighbours_nearest_first(s)) {
      const typename IK::Point_3& q = handle_[w]->point();
      bool on = true;
      for(int i = 0; i < 3 && on; ++i) on = CGAL::compare_distance_to_point(bg_.P(facet[i]), p, q) == EQUAL;
      if(on) return std::ptrdiff_t(w);
    }
    return -1;
  }

  static std::int64_t key_pair(std::size_t a, std::size_t b)
  { return std::int64_t(std::min(a, b)) * std::int64_t(1 << 30) * 4 + std::int64_t(std::max(a, b)); }

  template <class IdOf>
  void add_face(const typename Polytope::Face& f, IdOf& id_of, std::size_t c1, std::ptrdiff_t c2, std::size_t patch,
                std::int64_t key, int zone = -1, bool flip = false)
  {
    Raw_face rf{{}, c1, c2, patch, zone, flip};
    for(int v : f.vertices) rf.vertices.push_back(id_of(v));
    faces_.push_back(std::move(rf));
    face_key_.push_back(key);
  }

  // Face f of piece A, shared with the pieces of site w in tet t: clipped to each
  // of them (they differ by their cuts), emitted once. `skip`: the cut f lies on.
  template <class IdOf>
  void emit_shared(const Piece& A, const typename Polytope::Face& f, IdOf& id_of, std::size_t w, int t,
                   const Plane_label& skip, std::int64_t key, int tri = -1)
  {
    int zone = -1;
    bool flip = false;
    if(tri >= 0) {
      zone = zone_[std::size_t(tri)];
      flip = bg_.triangle_regions[std::size_t(tri)][0] != bg_.region[std::size_t(A.tet)];
    }
    for(std::size_t j = first_piece_[w]; j < first_piece_[w + 1]; ++j) {
      const Piece& B = pieces_[j];
      if(B.tet != t || &B == &A) continue;
      if(skip.kind == Plane_label::CUT && B.sign != (A.sign | (1u << skip.id))) continue;
      std::vector<EPoint> poly;
      for(int v : f.vertices) poly.push_back(A.poly.vertices[v].point);
      std::vector<int> tags(f.vertices.begin(), f.vertices.end());
      bool ok = true;
      for(std::size_t k = 0; k < cuts_[w].size() && ok; ++k) {
        if(cuts_[w][k].region != bg_.region[std::size_t(t)]) continue;
        if(skip.kind == Plane_label::CUT && std::int64_t(k) == skip.id) continue;
        if(lies_on(poly, cuts_[w][k].plane)) continue;   // on B's side of the cut: B ends there
        const bool pos = B.sign & (1u << k);
        ok = clip_polygon<EK>(poly, pos ? cuts_[w][k].plane.opposite() : cuts_[w][k].plane, &tags);
      }
      if(!ok || poly.size() < 3) continue;
      Raw_face rf{{}, A.cell, std::ptrdiff_t(B.cell), 0, zone, flip};
      for(std::size_t k = 0; k < poly.size(); ++k)
        rf.vertices.push_back(tags[k] >= 0 ? id_of(tags[k]) : registry_.exact_vertex(poly[k], true));
      faces_.push_back(std::move(rf));
      face_key_.push_back(key);
    }
  }

  static bool lies_on(const std::vector<EPoint>& poly, const EPlane& h)
  {
    for(const EPoint& p : poly) if(!h.has_on(p)) return false;
    return true;
  }

  void emit_fast_cells()
  {
    for(std::size_t s = 0; s < sites_.size(); ++s) {
      if(!fast_[s]) continue;
      this->emit_voronoi_cell(s, fast_cell_[s], [&](std::size_t w) {
        if(!fast_[w] || w < s) return std::ptrdiff_t(-1);
        return std::ptrdiff_t(fast_cell_[w]);
      });
      face_key_.resize(faces_.size(), -1);
    }
  }

  // Triangles of one output patch that are exactly coplanar and adjacent share a key.
  void triangle_planes()
  {
    const std::size_t n = s_.triangles.size();
    Union_find<std::size_t> uf;
    std::vector<typename Union_find<std::size_t>::handle> h;
    for(std::size_t t = 0; t < n; ++t) h.push_back(uf.make_set(t));
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edges;
    for(std::size_t t = 0; t < n; ++t)
      for(int k = 0; k < 3; ++k) {
        std::size_t a = s_.triangles[t][k], b = s_.triangles[t][(k + 1) % 3];
        edges[{std::min(a, b), std::max(a, b)}].push_back(t);
      }
    auto P = [&](std::size_t v) { return typename IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); };
    for(const auto& e : edges) {
      if(e.second.size() != 2) continue;
      const std::size_t t0 = e.second[0], t1 = e.second[1];
      auto regions = [&](std::size_t t) {
        const auto& r = bg_.triangle_regions[t];
        return std::make_pair(std::min(r[0], r[1]), std::max(r[0], r[1]));   // internal triangles face either way
      };
      if(s_.triangle_patch[t0] != s_.triangle_patch[t1] || regions(t0) != regions(t1)) continue;
      const auto& T0 = s_.triangles[t0];
      bool coplanar = true;
      for(std::size_t v : s_.triangles[t1]) coplanar = coplanar && CGAL::coplanar(P(T0[0]), P(T0[1]), P(T0[2]), P(v));
      if(coplanar) uf.unify_sets(h[t0], h[t1]);
    }
    triangle_plane_.assign(n, 0);
    for(std::size_t t = 0; t < n; ++t) triangle_plane_[t] = int(*uf.find(h[t]));
  }

  // ---- small cells -------------------------------------------------------------
  typedef std::array<double, 3> Vec;

  Vec area_vector(const Raw_face& f, const Vec& o) const
  {
    Vec a{{0, 0, 0}};
    const auto& c = registry_.coordinates;
    const Vec p0{{c[f.vertices[0]][0] - o[0], c[f.vertices[0]][1] - o[1], c[f.vertices[0]][2] - o[2]}};
    for(std::size_t k = 1; k + 1 < f.vertices.size(); ++k) {
      const auto &p = c[f.vertices[k]], &q = c[f.vertices[k + 1]];
      const Vec u{{p[0] - o[0] - p0[0], p[1] - o[1] - p0[1], p[2] - o[2] - p0[2]}};
      const Vec w{{q[0] - o[0] - p0[0], q[1] - o[1] - p0[1], q[2] - o[2] - p0[2]}};
      a[0] += 0.5 * (u[1] * w[2] - u[2] * w[1]); a[1] += 0.5 * (u[2] * w[0] - u[0] * w[2]); a[2] += 0.5 * (u[0] * w[1] - u[1] * w[0]);
    }
    return a;
  }

  void absorb_small_cells()
  {
    if(!(small_cell_ratio > 0) || faces_.empty()) return;
    const Vec o = registry_.coordinates[faces_[0].vertices[0]];
    std::vector<double> volume(this->n_cells_, 0);
    std::vector<std::map<std::size_t, double> > shared(this->n_cells_);
    for(const Raw_face& f : faces_) {
      const Vec a = area_vector(f, o);
      const auto& p = registry_.coordinates[f.vertices[0]];
      const double v = ((p[0] - o[0]) * a[0] + (p[1] - o[1]) * a[1] + (p[2] - o[2]) * a[2]) / 3;
      volume[f.owner] += v;
      if(f.neighbour < 0) continue;
      volume[std::size_t(f.neighbour)] -= v;
      const double area = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
      if(cell_region_[f.owner] != cell_region_[std::size_t(f.neighbour)]) continue;
      shared[f.owner][std::size_t(f.neighbour)] += area;
      shared[std::size_t(f.neighbour)][f.owner] += area;
    }
    std::vector<std::size_t> root(this->n_cells_);
    for(std::size_t c = 0; c < root.size(); ++c) root[c] = c;
    auto find = [&](std::size_t c) { while(root[c] != c) c = root[c] = root[root[c]]; return c; };
    std::vector<std::size_t> order(root.size());
    for(std::size_t c = 0; c < order.size(); ++c) order[c] = c;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return volume[a] < volume[b]; });
    for(std::size_t c : order) {
      if(shared[c].empty() || find(c) != c) continue;
      double best_area = -1;
      std::size_t target = c;
      std::vector<double> around;
      for(const auto& n : shared[c]) {
        const std::size_t r = find(n.first);
        if(r == c) continue;
        around.push_back(volume[r]);
        if(n.second > best_area) { best_area = n.second; target = r; }
      }
      if(target == c) continue;
      std::nth_element(around.begin(), around.begin() + std::ptrdiff_t(around.size() / 2), around.end());
      if(volume[c] >= small_cell_ratio * around[around.size() / 2]) continue;
      root[c] = target;
      volume[target] += volume[c];
    }
    std::vector<Raw_face> kept;
    std::vector<std::int64_t> keys;
    for(std::size_t i = 0; i < faces_.size(); ++i) {
      Raw_face f = faces_[i];
      f.owner = find(f.owner);
      if(f.neighbour >= 0) {
        f.neighbour = std::ptrdiff_t(find(std::size_t(f.neighbour)));
        if(std::size_t(f.neighbour) == f.owner) continue;
      }
      kept.push_back(std::move(f));
      keys.push_back(face_key_[i]);
    }
    faces_.swap(kept);
    face_key_.swap(keys);
  }

  // ---- merging -----------------------------------------------------------------
  // Faces of one cell towards one neighbour (or patch) on one plane came from
  // several tets: glue them along their common edges into one polygon. Boundary
  // and internal-surface pieces of one smooth patch are glued across the surface
  // triangles too, as long as the face stays within `max_warp_degrees` of flat;
  // otherwise they are glued per plane.
  void merge_coplanar_faces()
  {
    auto coarse = [&](std::size_t i) {
      const std::int64_t k = face_key_[i];
      if(k < 0 || k % 4 != K_TRIANGLE) return k;
      return make_key(K_PATCH, f_.triangle_patch[std::size_t(k / 4)]);
    };
    auto group_key = [&](std::size_t i, bool fine) {
      const Raw_face& f = faces_[i];
      return std::make_tuple(f.owner, f.neighbour, f.neighbour < 0 ? f.patch : 0, fine ? face_key_[i] : coarse(i));
    };
    for(std::size_t i = 0; i < faces_.size(); ++i)
      if(face_key_[i] >= 0 && face_key_[i] % 4 == K_TRIANGLE)
        faces_[i].surface = f_.triangle_patch[std::size_t(face_key_[i] / 4)];
    for(Raw_face& f : faces_)   // one orientation per pair of cells
      if(f.neighbour >= 0 && f.owner > std::size_t(f.neighbour)) {
        const std::size_t o = f.owner;
        f.owner = std::size_t(f.neighbour);
        f.neighbour = std::ptrdiff_t(o);
        std::reverse(f.vertices.begin(), f.vertices.end());
        f.flip = !f.flip;
      }
    count_cell_edges();
    std::vector<std::size_t> order(faces_.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(group_key(a, false), face_key_[a]) < std::make_pair(group_key(b, false), face_key_[b]);
    });
    std::vector<Raw_face> out;
    for(std::size_t g = 0; g < order.size();) {
      std::size_t e = g + 1;
      while(e < order.size() && face_key_[order[g]] >= 0 && group_key(order[e], false) == group_key(order[g], false)) ++e;
      std::vector<const Raw_face*> group;
      for(std::size_t k = g; k < e; ++k) group.push_back(&faces_[order[k]]);
      if(!glue(group, out, true)) {
        std::vector<Raw_face> planar;
        for(std::size_t k = g; k < e;) {     // per plane, then pairwise where flat enough
          std::size_t l = k + 1;
          while(l < e && face_key_[order[l]] == face_key_[order[k]]) ++l;
          std::vector<const Raw_face*> plane(group.begin() + std::ptrdiff_t(k - g), group.begin() + std::ptrdiff_t(l - g));
          glue(plane, planar, false);
          k = l;
        }
        merge_while_flat(planar, out);
      }
      g = e;
    }
    this->drop_folds(out);
    join_slivers(out);
    faces_.swap(out);
    face_key_.clear();
    cell_edge_faces_.clear();
  }

  // Two cells may meet in a large face and a sliver on another plane (left by an
  // absorbed cell, a cut or a nearly flat tet), and a cell's boundary may end in a
  // needle beyond a feature edge: OpenFOAM sees such slivers as badly skewed faces,
  // or pyramids of the wrong sign. A sliver (below `small_piece_fraction` of the
  // union) joins an adjacent face of the same cell towards the same neighbour or
  // patch; it barely bends it.
  void join_slivers(std::vector<Raw_face>& faces)
  {
    auto side = [](const Raw_face& f) {   // on the surface: within one smooth patch (flat models stay exact)
      return std::make_tuple(f.owner, f.neighbour < 0, f.neighbour < 0 ? std::ptrdiff_t(f.patch) : f.neighbour, f.surface);
    };
    std::stable_sort(faces.begin(), faces.end(), [&](const Raw_face& a, const Raw_face& b) { return side(a) < side(b); });
    std::vector<Raw_face> out;
    for(std::size_t g = 0; g < faces.size();) {
      std::size_t e = g + 1;
      while(e < faces.size() && side(faces[e]) == side(faces[g])) ++e;
      if(e - g == 1) out.push_back(std::move(faces[g]));
      else {
        std::vector<Raw_face> same_side(std::make_move_iterator(faces.begin() + std::ptrdiff_t(g)),
                                        std::make_move_iterator(faces.begin() + std::ptrdiff_t(e)));
        merge_while_flat(same_side, out, true);
      }
      g = e;
    }
    faces.swap(out);
  }

  // A boundary piece on a fluid-concave bend (the saddle of a fillet) may face
  // away from its cell's centre, or so far off it that OpenFOAM calls it skewed
  // (likewise a small internal face next to a larger one between the same cells):
  // it joins the largest adjacent face of its cell towards the same side, whatever
  // the warp.
  static constexpr double max_skewness = 3;

  // Faces of a cell towards one neighbour (or one patch) that OpenFOAM would reject
  // join the largest adjacent face towards the same side.
  void join_bad_faces(std::vector<Raw_face>& faces)
  {
    const auto& points = registry_.coordinates;
    const std::vector<Vec> centre = foam_cell_centres(points, faces, this->n_cells_);
    auto good = [&](const Raw_face& f) {
      return f.neighbour < 0 ? foam_boundary_face_ok(points, f.vertices, centre[f.owner], max_skewness)
                             : foam_internal_face_ok(points, f.vertices, centre[f.owner], centre[std::size_t(f.neighbour)],
                                                     max_skewness);
    };
    std::map<std::pair<std::size_t, std::ptrdiff_t>, std::vector<std::size_t> > groups;   // (cell, neighbour or -1 - patch)
    for(std::size_t i = 0; i < faces.size(); ++i)
      groups[{faces[i].owner, faces[i].neighbour >= 0 ? faces[i].neighbour : -1 - std::ptrdiff_t(faces[i].patch)}].push_back(i);
    std::vector<char> alive(faces.size(), 1);
    for(const auto& group : groups) {
      if(group.second.size() < 2) continue;
      for(bool merged = true; merged;) {
        merged = false;
        for(std::size_t i : group.second) {
          if(!alive[i] || good(faces[i])) continue;
          std::ptrdiff_t best = -1;
          double best_area = -1;
          for(std::size_t j : group.second) {
            if(j == i || !alive[j] || !share_edge(faces[i], faces[j])) continue;
            const Vec a = foam_face_geometry(points, faces[j].vertices).area;
            const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
            if(l > best_area) { best_area = l; best = std::ptrdiff_t(j); }
          }
          if(best < 0) continue;
          std::vector<int> loop;
          std::vector<std::pair<int, int> > cancelled;
          const Raw_face& f = faces[i];
          const std::vector<const Raw_face*> pair{&f, &faces[std::size_t(best)]};
          if(!single_loop(pair, loop, &cancelled) || !only_these_faces(f.owner, cancelled)
             || (f.neighbour >= 0 && !only_these_faces(std::size_t(f.neighbour), cancelled)))
            continue;
          forget(f.owner, cancelled);
          if(f.neighbour >= 0) forget(std::size_t(f.neighbour), cancelled);
          faces[std::size_t(best)].vertices = loop;
          alive[i] = 0;
          merged = true;
        }
      }
    }
    std::size_t kept = 0;
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(alive[i]) { if(kept != i) faces[kept] = std::move(faces[i]); ++kept; }
    faces.resize(kept);
  }

  /// Glues the faces into one polygon if they form a single loop (within the warp
  /// limit when `check_warp`); false if not (nothing is output then, unless
  /// `check_warp` is false: the faces are output as they are).
  bool glue(const std::vector<const Raw_face*>& group, std::vector<Raw_face>& out, bool check_warp)
  {
    if(group.size() == 1) { out.push_back(*group[0]); return true; }
    std::vector<int> loop;
    std::vector<std::pair<int, int> > cancelled;
    const bool ok = single_loop(group, loop, &cancelled) && only_these_faces(group[0]->owner, cancelled)
                    && (group[0]->neighbour < 0 || only_these_faces(std::size_t(group[0]->neighbour), cancelled))
                    && (!check_warp || flat_enough(group));
    if(!ok) {
      if(!check_warp) for(const Raw_face* f : group) out.push_back(*f);
      return false;
    }
    forget(group[0]->owner, cancelled);
    if(group[0]->neighbour >= 0) forget(std::size_t(group[0]->neighbour), cancelled);
    Raw_face m = *group[0];
    m.vertices = loop;
    out.push_back(std::move(m));
    return true;
  }

  // Greedy: the smallest face joins an adjacent one while the union stays one
  // loop within the warp limit (no small curved-boundary pieces left: they skew).
  // With `slivers_only`, only a piece below `small_piece_fraction` of the union joins
  // (across planes and smooth patches).
  void merge_while_flat(std::vector<Raw_face>& faces, std::vector<Raw_face>& out, bool slivers_only = false)
  {
    const Vec o = registry_.coordinates[faces[0].vertices[0]];
    std::vector<std::vector<Vec> > normals(faces.size());
    std::vector<double> area(faces.size());
    for(std::size_t i = 0; i < faces.size(); ++i) {
      const Vec a = area_vector(faces[i], o);
      normals[i].push_back(a);
      area[i] = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }
    std::vector<char> alive(faces.size(), 1);
    for(bool merged = true; merged;) {
      merged = false;
      std::vector<std::size_t> order;
      for(std::size_t i = 0; i < faces.size(); ++i) if(alive[i]) order.push_back(i);
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return area[a] < area[b]; });
      for(std::size_t i : order) {
        for(std::size_t j : order) {
          if(j == i || !alive[j] || !share_edge(faces[i], faces[j])) continue;
          if(slivers_only && area[i] > small_piece_fraction * (area[i] + area[j])) continue;
          std::vector<Vec> n = normals[i];
          n.insert(n.end(), normals[j].begin(), normals[j].end());
          if(!within_warp(n, small_piece_fraction)) continue;
          std::vector<int> loop;
          const std::vector<const Raw_face*> pair{&faces[i], &faces[j]};
          std::vector<std::pair<int, int> > cancelled;
          if(!single_loop(pair, loop, &cancelled) || !only_these_faces(faces[j].owner, cancelled)
             || (faces[j].neighbour >= 0 && !only_these_faces(std::size_t(faces[j].neighbour), cancelled)))
            continue;
          forget(faces[j].owner, cancelled);
          faces[j].vertices = loop;
          normals[j] = n;
          area[j] += area[i];
          alive[i] = 0;
          merged = true;
          break;
        }
        if(merged) break;
      }
    }
    for(std::size_t i = 0; i < faces.size(); ++i) if(alive[i]) out.push_back(std::move(faces[i]));
  }

  // Gluing drops the vertices inside the union, T-vertex candidates included: the
  // cells on both sides have no other face at the edges glued away (checked
  // below), so no other face can have those vertices on an edge.
  // Edges glued away must belong to the two faces being glued only: a cell may
  // touch itself along an edge (its pieces meet there), and that edge stays.
  typedef std::tuple<std::size_t, int, int> Cell_edge;
  struct Cell_edge_hash
  {
    std::size_t operator()(const Cell_edge& k) const
    { return std::get<0>(k) * 0x9E3779B97F4A7C15ull ^ std::size_t(std::get<1>(k)) * 0xC2B2AE3D27D4EB4Full ^ std::size_t(std::get<2>(k)); }
  };
  std::unordered_map<Cell_edge, int, Cell_edge_hash> cell_edge_faces_;

  void count_cell_edges()
  {
    cell_edge_faces_.clear();
    for(const Raw_face& f : faces_)
      for(std::size_t k = 0; k < f.vertices.size(); ++k) {
        const int u = f.vertices[k], v = f.vertices[(k + 1) % f.vertices.size()];
        ++cell_edge_faces_[Cell_edge(f.owner, std::min(u, v), std::max(u, v))];
        if(f.neighbour >= 0) ++cell_edge_faces_[Cell_edge(std::size_t(f.neighbour), std::min(u, v), std::max(u, v))];
      }
  }

  bool only_these_faces(std::size_t cell, const std::vector<std::pair<int, int> >& edges) const
  {
    for(const auto& e : edges) {
      auto it = cell_edge_faces_.find(Cell_edge(cell, e.first, e.second));
      if(it == cell_edge_faces_.end() || it->second != 2) return false;
    }
    return true;
  }

  void forget(std::size_t cell, const std::vector<std::pair<int, int> >& edges)
  { for(const auto& e : edges) cell_edge_faces_.erase(Cell_edge(cell, e.first, e.second)); }

  static bool share_edge(const Raw_face& a, const Raw_face& b)
  {
    for(std::size_t k = 0; k < a.vertices.size(); ++k) {
      const int u = a.vertices[k], v = a.vertices[(k + 1) % a.vertices.size()];
      for(std::size_t l = 0; l < b.vertices.size(); ++l)
        if(b.vertices[l] == v && b.vertices[(l + 1) % b.vertices.size()] == u) return true;
    }
    return false;
  }

  /// Does every piece of area above `exempt` times the total turn less than the warp
  /// limit from the mean normal?
  bool within_warp(const std::vector<Vec>& a, double exempt) const
  {
    Vec total{{0, 0, 0}};
    for(const Vec& v : a) for(int k = 0; k < 3; ++k) total[k] += v[k];
    const double lt = std::sqrt(total[0] * total[0] + total[1] * total[1] + total[2] * total[2]);
    const double c = std::cos(max_warp_degrees * 3.14159265358979323846 / 180);
    double sum = 0;
    for(const Vec& v : a) sum += std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    for(const Vec& v : a) {   // a sliver barely bends the face it joins: only pieces of weight count
      const double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
      if(l > exempt * sum && (v[0] * total[0] + v[1] * total[1] + v[2] * total[2]) < c * l * lt) return false;
    }
    return true;
  }

  // All pieces count here (glued all at once); the pairwise merge exempts slivers.
  bool flat_enough(const std::vector<const Raw_face*>& group) const
  {
    const Vec o = registry_.coordinates[group[0]->vertices[0]];
    std::vector<Vec> a;
    for(const Raw_face* f : group) a.push_back(area_vector(*f, o));
    return within_warp(a, 0);
  }

  static bool single_loop(const std::vector<const Raw_face*>& group, std::vector<int>& loop,
                          std::vector<std::pair<int, int> >* cancelled = nullptr)
  {
    std::map<std::pair<int, int>, int> count;
    for(const Raw_face* f : group)
      for(std::size_t k = 0; k < f->vertices.size(); ++k) ++count[{f->vertices[k], f->vertices[(k + 1) % f->vertices.size()]}];
    std::map<int, int> next;
    for(const auto& c : count) {
      auto r = count.find({c.first.second, c.first.first});
      const int left = c.second - (r == count.end() ? 0 : r->second);
      if(left <= 0) {
        if(cancelled && c.first.first < c.first.second) cancelled->push_back(c.first);
        continue;
      }
      if(left > 1 || next.count(c.first.first)) return false;
      next[c.first.first] = c.first.second;
    }
    if(next.size() < 3) return false;
    int v = next.begin()->first;
    do {
      loop.push_back(v);
      auto it = next.find(v);
      if(it == next.end()) return false;
      v = it->second;
    } while(v != loop.front() && loop.size() <= next.size());
    return loop.size() == next.size();
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_RESTRICTED_DUAL_3_H
