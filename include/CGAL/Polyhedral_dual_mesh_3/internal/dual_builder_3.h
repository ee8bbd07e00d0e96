// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/cone_decomposition_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/convex_polytope_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/voronoi_dual_base_3.h>

#include <CGAL/Interval_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/constructions/kernel_ftC3.h>


#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <array>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Builds the restricted Voronoi cells of the sites on a model with planar
/// faces: each site's Voronoi cell (from CGAL's Delaunay triangulation, exact
/// predicates) cut by exact planes to the convex pieces of the domain's local
/// cone at the site.

template <class EK>
class Dual_builder_3 : public Voronoi_dual_base_3<EK, Site_concurrency_tag>
{
  typedef Voronoi_dual_base_3<EK, Site_concurrency_tag> Base;
public:
  typedef typename Base::DT DT;
  typedef typename Base::Vertex_handle Vertex_handle;
  typedef typename Base::Cell_handle Cell_handle;
  typedef typename Base::EPoint EPoint;
  typedef typename Base::Polytope Polytope;
  using Base::progress;
  using Base::threads;
  typedef typename Base::IK IK;

  Dual_builder_3(const Domain_3<EK>& d, const std::vector<Site>& sites,
                 const std::vector<std::vector<Cone<EK> > >& pieces)
    : Base(sites), d_(d), pieces_(pieces)
  {
    // the storage order of a parallel insertion varies from run to run
    this->canonical_cell_order = this->canonical_stars = Base::parallel_insertion;
  }

  bool merge_pieces = false;     // one cell per site: concave cells are kept (--concave none)

  /// The sites whose cells were cut into pieces, with their cells as `assemble()` will
  /// number them (call before it).
  std::vector<Split_site> split_sites() const
  {
    const std::vector<char> used = this->used_cells();
    const std::vector<std::size_t> map = Base::dense_cells(used);
    std::vector<Split_site> out;
    for(std::size_t s = 0; s < sites_.size() && !merge_pieces; ++s) {
      if(pieces_[s].size() < 2) continue;
      Split_site x;
      x.point = sites_[s].point;
      x.on_edge = sites_[s].kind == Site::EDGE;
      for(std::size_t c = cell_begin_[s]; c < cell_begin_[s + 1]; ++c)
        if(used[c]) x.cells.push_back(map[c]);
      if(x.cells.size() > 1) out.push_back(std::move(x));
    }
    return out;
  }

  void triangulate()
  {
    this->triangulate_sites();
    number_cells();
  }

  /// The sites' triangulation adopted from a copy of the user's (see `adopt_triangulation()`).
  typename Base::Adoption triangulate_from(const typename Base::Triangulation_copy& copy, const std::array<double, 3>& offset)
  {
    const typename Base::Adoption a = this->adopt_triangulation(copy, offset);
    number_cells();
    return a;
  }

  void number_cells()
  {
    cell_begin_.assign(sites_.size() + 1, 0);
    for(std::size_t i = 0; i < sites_.size(); ++i) cell_begin_[i + 1] = cell_begin_[i] + (merge_pieces ? 1 : pieces_[i].size());
    this->n_cells_ = cell_begin_.back();
  }

  void build_cells(const Bbox_3& box)
  {
    faces_.clear();
    this->flat_.clear();
    const std::size_t n = sites_.size();
    this->flat_.end.reserve(8 * n);     // a Voronoi cell has about 14 faces, each listed once,
    this->flat_.vertices.reserve(40 * n);     // of about 5 vertices
    registry_.reserve(dt_.number_of_cells());     // about one vertex per Delaunay cell
    if(dt_.number_of_cells() >= std::size_t(std::numeric_limits<int>::max()))
      throw std::length_error("too many Delaunay cells for this build (the faces hold cell indices as int)");
    if(this->n_cells_ >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw std::length_error("too many cells for this build (faces hold cell indices in 32 bits)");
    this->number_class_vertices();
    const std::size_t chunk = 8192;
    // The planes the cells share, exact before any cell: the intervals of the
    // points cut from them (hence their rounded coordinates) do not depend on
    // which thread evaluated a plane first.
    for(const auto& site_pieces : pieces_)
      for(const auto& cone : site_pieces)
        for(const auto& c : cone) make_exact(c.plane);
    auto build_chunk = [&](std::size_t b, std::vector<Site_out>& out) {
      const std::size_t e = std::min(n, b + chunk);
      out.resize(e - b);     // committed outputs are empty, their vectors keep their room
      auto work = [&](std::size_t lo, std::size_t hi) {
        for(std::size_t s = lo; s < hi; ++s) build_site(s, box, out[s - b]);
      };
#ifdef CGAL_LINKED_WITH_TBB
      if(threads != 1)
        tbb::parallel_for(tbb::blocked_range<std::size_t>(b, e, 32),
                          [&](const tbb::blocked_range<std::size_t>& r) { work(r.begin(), r.end()); });
      else
#endif
        work(b, e);
    };
    std::vector<Site_out> outs[2];
#ifdef CGAL_LINKED_WITH_TBB
    if(threads != 1) {
      // Chunk k is committed (in site order) while chunk k+1 is being built: the
      // commit touches only the registry and the face list, which no cell reads.
      tbb::task_arena arena(threads > 0 ? threads : tbb::task_arena::automatic);
      arena.execute([&] {
        tbb::task_group next;
        build_chunk(0, outs[0]);
        for(std::size_t b = 0, k = 0; b < n; b += chunk, k ^= 1) {
          progress("cells", double(b) / n);
          if(b + chunk < n) next.run([&, b, k] { build_chunk(b + chunk, outs[k ^ 1]); });
          try {
            for(Site_out& o : outs[k]) commit(o);
          } catch(...) {
            next.wait();
            throw;
          }
          next.wait();
        }
      });
    } else
#endif
    for(std::size_t b = 0; b < n; b += chunk) {
      progress("cells", double(b) / n);
      build_chunk(b, outs[0]);
      for(Site_out& o : outs[0]) commit(o);
    }
    progress("cells", 1.0);
  }

  std::size_t number_of_empty_cells() const { return empty_cells_; }

private:
  using Base::sites_;
  using Base::dt_;
  using Base::handle_;
  using Base::registry_;
  using Base::faces_;
  using Base::cell_class_;
  typedef typename Base::Star Star;
  using Base::star;
  const Domain_3<EK>& d_;
  const std::vector<std::vector<Cone<EK> > >& pieces_;
  std::vector<std::size_t> cell_begin_;
  std::size_t empty_cells_ = 0;
  std::vector<int> commit_ids_;      // scratch space of `commit`

  std::size_t cell_id(std::size_t site, std::size_t piece) const { return cell_begin_[site] + (merge_pieces ? 0 : piece); }

  // ---- per-site output, numbered afterwards ----------------------------------
  // A vertex of a cell before it has a registry id. A Voronoi vertex is written
  // into its face as -(c + 1), c the index of the Delaunay cell it was met in; any
  // other vertex as an index into `verts`: a vertex of three named planes or an
  // exact point. `commit` asks the registry for them in the order the faces list
  // them, as the sequential code did.
  struct Vref
  {
    enum Kind : std::int8_t { PLANES, EXACT };
    Kind kind;
    bool mark;
    std::array<std::uint64_t, 4> key;   // PLANES: its name (Vertex_key)
    std::size_t index;                  // index into `points`
  };
  struct Site_out
  {
    std::vector<Vref> verts;
    std::vector<EPoint> points;
    std::vector<Raw_face> faces;
    Flat_faces flat;                         // the faces of a whole Voronoi cell (final ids)
    std::vector<std::size_t> marked_cells;   // Voronoi vertices that may lie inside another face's edge
    std::size_t empty = 0;
    std::exception_ptr error;
  };
  void build_site(std::size_t s, const Bbox_3& box, Site_out& out) const
  {
    try {
      thread_local Star st;     // reused: its vectors keep their room
      star(handle_[s], st);
      if(is_fast(s, st)) build_voronoi_cell(s, st, out);
      else if(!(is_face_site(s, st) && build_face_site_cell(s, st, out)))
        for(std::size_t p = 0; p < pieces_[s].size(); ++p) build_cell(s, p, box, st, out);
    } catch(...) {
      out.error = std::current_exception();
    }
  }

  void commit(Site_out& o)
  {
    if(o.error) std::rethrow_exception(o.error);
    std::vector<int>& id = commit_ids_;
    id.assign(o.verts.size(), -1);
    for(Raw_face& f : o.faces) {
      for(int& v : f.vertices) {
        if(v < 0) { v = this->class_vertex_of_cell(std::size_t(-(v + 1))); continue; }
        int& r = id[std::size_t(v)];
        if(r < 0) {
          const Vref& x = o.verts[std::size_t(v)];
          r = x.kind == Vref::PLANES ? registry_.plane_vertex(x.key, o.points[x.index], x.mark)
                                     : registry_.exact_vertex(o.points[x.index], x.mark);
        }
        v = r;
      }
      faces_.push_back(std::move(f));
    }
    for(std::size_t c : o.marked_cells) registry_.marked[std::size_t(this->class_vertex_of_cell(c))] = 1;
    this->flat_.append(o.flat);
    empty_cells_ += o.empty;
    o.verts.clear();
    o.points.clear();
    o.faces.clear();
    o.flat.clear();
    o.marked_cells.clear();
    o.empty = 0;
  }

  static int add_class_vref(Site_out& out, Cell_handle c, bool mark)
  {
    if(mark) out.marked_cells.push_back(c->info());
    return -int(c->info()) - 1;
  }
  static int add_point_vref(Site_out& out, typename Vref::Kind kind, const EPoint& p, bool mark,
                            const std::array<std::uint64_t, 4>& key = {{0, 0, 0, 0}})
  {
    out.points.push_back(p);
    out.verts.push_back(Vref{kind, mark, key, out.points.size() - 1});
    return int(out.verts.size()) - 1;
  }

  Polytope voronoi_piece(std::size_t s, std::size_t p, const Bbox_3& box, const Star& st) const
  {
    Polytope P = Polytope::box(box);
    std::vector<Vertex_handle> nbs;
    for(const auto& a : st.adj) if(!dt_.is_infinite(a.first)) nbs.push_back(a.first);
    const auto& sp = handle_[s]->point();
    std::sort(nbs.begin(), nbs.end(), [&](Vertex_handle a, Vertex_handle b) {     // nearest first: they cut most
      return CGAL::compare_distance_to_point(sp, a->point(), b->point()) == SMALLER;
    });
    std::vector<std::size_t> ids;
    for(Vertex_handle w : nbs) ids.push_back(w->info());
    if(!this->clip_to_voronoi_cell(P, s, ids)) return P;
    for(const auto& c : pieces_[s][p])
      if(P.clip(c.plane, c.label, c.label.kind == Plane_label::CUT) == Polytope::EMPTY) return P;
    return P;
  }

  // ---- vertex naming -------------------------------------------------------
  // The Delaunay cell whose circumcentre vertex v of P (made by three bisector
  // planes of `site`) is, if any.
  Cell_handle voronoi_cell_of(const Polytope& P, int v, std::size_t site, const Star& st) const
  {
    const auto& vx = P.vertices[v];
    Vertex_handle nb[3];
    for(int k = 0; k < 3; ++k) {
      const Plane_label& l = P.labels[vx.planes[k]];
      if(l.kind != Plane_label::NEIGHBOR) return Cell_handle();
      nb[k] = handle_[std::size_t(l.id)];
    }
    for(Cell_handle c : st.cells)
      if(c->has_vertex(nb[0]) && c->has_vertex(nb[1]) && c->has_vertex(nb[2])) return c;
    // Cospherical sites: v is a vertex of the Voronoi face of edge (site, nb[0]), so
    // the circumcentre of a cell around that edge; it is the cell whose sphere passes
    // through nb[1] and nb[2] too (four affinely independent sites: one sphere).
    for(Cell_handle c : st.cells) {
      if(!vx.by_planes || dt_.is_infinite(c) || !c->has_vertex(nb[0])) continue;
      bool through = true;
      for(int k = 1; k < 3 && through; ++k)
        through = c->has_vertex(nb[k]) || dt_.side_of_sphere(c, nb[k]->point()) == ON_BOUNDARY;
      if(through) return c;
    }
    for(Cell_handle c : st.cells) {     // not reached (kept as the exact definition)
      if(dt_.is_infinite(c)) continue;
      const EPoint cc = EK().construct_circumcenter_3_object()(this->epoint(c->vertex(0)->info()), this->epoint(c->vertex(1)->info()),
                                                              this->epoint(c->vertex(2)->info()), this->epoint(c->vertex(3)->info()));
      if(cc == vx.point) return c;
    }
    return Cell_handle();
  }

  int resolve(const Polytope& P, int v, std::size_t site, const Star& st, Site_out& out) const
  {
    const auto& vx = P.vertices[v];
    for(int k = 0; k < 3; ++k)
      if(P.labels[vx.planes[k]].kind == Plane_label::BOX) throw_unbounded(site);
    const Cell_handle cell = voronoi_cell_of(P, v, site, st);
    if(cell != Cell_handle()) return add_class_vref(out, cell, vx.marked);
    Vertex_key key;
    bool named = vx.by_planes;
    for(int k = 0; k < 3; ++k) {
      const Plane_label& l = P.labels[vx.planes[k]];
      if(l.kind == Plane_label::NEIGHBOR) {
        key.add_site(site);
        key.add_site(std::size_t(l.id));
      } else if(l.kind == Plane_label::MODEL) {
        key.add_plane(std::uint64_t(l.id), 1);
      } else {
        named = false;          // cut planes: named by the exact point
      }
    }
    if(named)      // made exact by the registry if new
      return add_point_vref(out, Vref::PLANES, vx.point, vx.marked, key.key());
    make_exact(vx.point);     // here, in parallel: the registry compares it exactly
    return add_point_vref(out, Vref::EXACT, vx.point, vx.marked);
  }

  // An interior site none of whose neighbours is split: its cell is its
  // Voronoi cell, read off the triangulation without any construction.
  bool is_fast(std::size_t s, const Star& st) const
  {
    if(sites_[s].kind != Site::INTERIOR || pieces_[s].size() != 1 || !pieces_[s][0].empty()) return false;
    for(const auto& a : st.adj)
      if(dt_.is_infinite(a.first) || pieces_[a.first->info()].size() != 1) return false;
    return true;
  }

  // The faces of the Voronoi cell of s towards higher cells (as emit_voronoi_cell),
  // in the order of those cells, on the numbered Voronoi vertices.
  void build_voronoi_cell(std::size_t s, const Star& st, Site_out& out) const
  {
    const Vertex_handle v = handle_[s];
    const std::size_t c1 = cell_id(s, 0);
    thread_local std::vector<std::pair<std::size_t, std::size_t> > up;   // (cell beyond, index into st.adj)
    thread_local std::vector<Cell_handle> cells;     // scratch space, kept between sites
    thread_local std::vector<int> ids;
    auto number = [this](Cell_handle c) {     // numbered up front: read only
      const int id = registry_.class_id(cell_class_[c->info()]);
      if(id < 0) CGAL_error_msg("a Voronoi vertex has no number");
      return id;
    };
    up.clear();
    for(std::size_t i = 0; i < st.adj.size(); ++i) {
      const Vertex_handle w = st.adj[i].first;
      if(dt_.is_infinite(w)) continue;
      const std::size_t c2 = cell_id(w->info(), 0);
      if(c2 > c1) up.emplace_back(c2, i);
    }
    std::sort(up.begin(), up.end());
    for(const auto& u : up) {
      const Vertex_handle w = st.adj[u.second].first;
      const Cell_handle first = st.adj[u.second].second;
      const typename DT::Edge e(first, first->index(v), first->index(w));
      if(this->voronoi_polygon(e, v, w, number, cells, ids)) out.flat.add(ids.data(), ids.size(), c1, u.first);
    }
  }

  // ---- sites on one model plane ----------------------------------------------
  // A site whose cone is one model plane and none of whose neighbours is split:
  // its cell is its Voronoi cell clipped by the plane, read off the triangulation.
  // Each Voronoi face (the ring of Delaunay cells around an edge, an infinite cell
  // standing for the point at infinity of its ray) is clipped by the plane; the
  // edges the clipped faces have on the plane close the cap. The polytope would
  // give the same cell, at many more exact constructions.
  bool is_face_site(std::size_t s, const Star& st) const
  {
    if(!this->canonical_stars || pieces_[s].size() != 1 || pieces_[s][0].size() != 1 ||
       pieces_[s][0][0].label.kind != Plane_label::MODEL)
      return false;
    for(const auto& a : st.adj)
      if(!dt_.is_infinite(a.first) && pieces_[a.first->info()].size() != 1) return false;
    return true;
  }

  // Where a Delaunay cell's dual lies against the plane: its circumcentre's side, or
  // for an infinite cell the side its ray goes to (0: parallel). Interval arithmetic
  // first; where its sign is uncertain, exact constructions.
  typedef std::array<Interval_nt_advanced, 4> Interval_plane;     // a, b, c, d

  static Interval_plane interval_plane(const typename EK::Plane_3& h)
  { return {{to_interval(h.a()), to_interval(h.b()), to_interval(h.c()), to_interval(h.d())}}; }

  int side_of_dual(Cell_handle c, const typename EK::Plane_3& h, const Interval_plane& hi) const
  {
    const int inf = dt_.is_infinite(c) ? c->index(dt_.infinite_vertex()) : -1;
    const Uncertain<Sign> filtered = interval_side_of_dual(c, inf, hi);
    if(inf < 0) {
      if(is_certain(filtered)) return int(get_certain(filtered));
      const EPoint cc = EK().construct_circumcenter_3_object()(this->epoint(c->vertex(0)->info()), this->epoint(c->vertex(1)->info()),
                                                              this->epoint(c->vertex(2)->info()), this->epoint(c->vertex(3)->info()));
      return int(h.oriented_side(cc));
    }
    const Vertex_handle a = c->vertex((inf + 1) & 3), b = c->vertex((inf + 2) & 3), d = c->vertex((inf + 3) & 3);
    const Cell_handle in = c->neighbor(inf);
    const Vertex_handle q = in->vertex(in->index(c));
    const int o = int(CGAL::orientation(a->point(), b->point(), d->point(), q->point()));     // q inside the hull
    if(is_certain(filtered)) return -o * int(get_certain(filtered));
    const EPoint pa = this->epoint(a->info()), pb = this->epoint(b->info()), pd = this->epoint(d->info());
    const auto n = CGAL::cross_product(pb - pa, pd - pa);
    return -o * int(CGAL::sign(n * h.orthogonal_vector()));
  }

  // `side_of_dual()` in intervals (the plane's and the sites' coordinates as
  // intervals): a sign, or an uncertain one; for an infinite cell the side of its
  // hull facet's normal, to be turned by the facet's orientation.
  Uncertain<Sign> interval_side_of_dual(Cell_handle c, int inf, const Interval_plane& h) const
  {
    typedef Interval_nt_advanced I;
    Protect_FPU_rounding<true> rounding;
    const I &a = h[0], &b = h[1], &cc = h[2];
    auto coordinates = [&](int i) {
      const auto& p = c->vertex(i)->point();
      return std::array<I, 3>{{I(p.x()), I(p.y()), I(p.z())}};
    };
    if(inf < 0) {
      const std::array<I, 3> p = coordinates(0), q = coordinates(1), r = coordinates(2), t = coordinates(3);
      I x, y, z;
      circumcenterC3(p[0], p[1], p[2], q[0], q[1], q[2], r[0], r[1], r[2], t[0], t[1], t[2], x, y, z);
      return CGAL::sign(a * x + b * y + cc * z + h[3]);
    }
    // the ray's direction against the plane's normal: the sign of the hull facet's normal on it
    const std::array<I, 3> A = coordinates((inf + 1) & 3), B = coordinates((inf + 2) & 3), D = coordinates((inf + 3) & 3);
    const I u0 = B[0] - A[0], u1 = B[1] - A[1], u2 = B[2] - A[2], v0 = D[0] - A[0], v1 = D[1] - A[1], v2 = D[2] - A[2];
    return CGAL::sign((u1 * v2 - u2 * v1) * a + (u2 * v0 - u0 * v2) * b + (u0 * v1 - u1 * v0) * cc);
  }

  bool build_face_site_cell(std::size_t s, const Star& st, Site_out& out) const
  {
    const Constraint<EK>& h = pieces_[s][0][0];
    const Vertex_handle v = handle_[s];
    const std::size_t c1 = cell_id(s, 0);
    thread_local std::vector<signed char> side;     // of st.cells, by position (sorted by index)
    side.resize(st.cells.size());
    const Interval_plane hi = interval_plane(h.plane);
    for(std::size_t i = 0; i < st.cells.size(); ++i) {
      side[i] = static_cast<signed char>(side_of_dual(st.cells[i], h.plane, hi));
      if(side[i] <= 0 && dt_.is_infinite(st.cells[i])) return false;     // unbounded: the polytope says so
    }
    auto side_of = [&](Cell_handle c) {
      const auto it = std::lower_bound(st.cells.begin(), st.cells.end(), c,
                                       [](Cell_handle x, Cell_handle y) { return x->info() < y->info(); });
      return int(side[std::size_t(it - st.cells.begin())]);
    };
    const std::size_t verts0 = out.verts.size(), points0 = out.points.size(), faces0 = out.faces.size();
    auto undo = [&] {
      out.verts.resize(verts0);
      out.points.resize(points0);
      out.faces.resize(faces0);
      return false;
    };
    thread_local std::vector<std::pair<std::pair<std::size_t, std::size_t>, int> > crossings;   // by the other two sites
    thread_local std::vector<std::pair<int, int> > cap;     // the faces' edges on the plane, reversed
    thread_local std::vector<Cell_handle> ring;
    thread_local std::vector<std::pair<int, bool> > poly;   // vertex, on the plane
    crossings.clear();
    cap.clear();
    const EPoint site = this->epoint(s);
    auto crossing = [&](Vertex_handle w, Vertex_handle x) {
      const std::pair<std::size_t, std::size_t> k = std::minmax(w->info(), x->info());
      for(const auto& c : crossings) if(c.first == k) return c.second;
      const typename EK::Plane_3 bw = EK().construct_bisector_3_object()(this->epoint(w->info()), site);
      const typename EK::Plane_3 bx = EK().construct_bisector_3_object()(this->epoint(x->info()), site);
      const auto r = CGAL::intersection(h.plane, bw, bx);
      const EPoint* p = r ? boost::get<EPoint>(&*r) : nullptr;
      if(p == nullptr) return -1;
      Vertex_key key;
      key.add_site(s);
      key.add_site(w->info());
      key.add_site(x->info());
      key.add_plane(std::uint64_t(h.label.id), 1);
      const int id = add_point_vref(out, Vref::PLANES, *p, false, key.key());
      crossings.emplace_back(k, id);
      return id;
    };
    for(const auto& a : st.adj) {
      const Vertex_handle w = a.first;
      if(dt_.is_infinite(w)) continue;
      ring.clear();
      auto cc = dt_.incident_cells(typename DT::Edge(a.second, a.second->index(v), a.second->index(w))), done = cc;
      do { ring.push_back(cc); } while(++cc != done);
      const std::size_t m = ring.size();
      std::size_t f = 0;
      while(f < m && dt_.is_infinite(ring[f])) ++f;
      if(f == m) return undo();
      if(!this->turns_positively(ring[f], ring[(f + 1) % m], v, w)) std::reverse(ring.begin(), ring.end());
      poly.clear();
      auto push = [&](int id, bool on) { if(poly.empty() || poly.back().first != id) poly.emplace_back(id, on); };
      for(std::size_t i = 0; i < m; ++i) {
        const Cell_handle c = ring[i], n = ring[(i + 1) % m];
        const int sc = side_of(c), sn = side_of(n);
        if(sc <= 0) push(-int(cell_class_[c->info()]) - 1, sc == 0);
        if(sc * sn < 0) {
          Vertex_handle x;      // the third site of the facet c and n share
          for(int j = 0; j < 4; ++j) {
            const Vertex_handle y = c->vertex(j);
            if(y != v && y != w && n->has_vertex(y)) x = y;
          }
          if(x == Vertex_handle() || dt_.is_infinite(x)) return undo();
          const int id = crossing(w, x);
          if(id < 0) return undo();
          push(id, true);
        }
      }
      while(poly.size() > 1 && poly.front().first == poly.back().first) poly.pop_back();
      if(poly.size() < 3) continue;
      std::size_t on = 0, at = 0;
      for(std::size_t i = 0; i < poly.size(); ++i) if(poly[i].second) { ++on; at = i; }
      if(on > 2) return undo();
      if(on == 2) {     // adjacent on a convex face: the edge (A, B) in face order
        const std::size_t b = poly[(at + 1) % poly.size()].second ? (at + 1) % poly.size() : at;
        const std::size_t a0 = (b + poly.size() - 1) % poly.size();
        if(!poly[a0].second) return undo();
        cap.emplace_back(poly[b].first, poly[a0].first);
      }
      const std::size_t c2 = cell_id(w->info(), 0);
      if(c2 > c1) {
        Raw_face rf{{}, c1, std::ptrdiff_t(c2), 0};
        for(const auto& p : poly) rf.vertices.push_back(p.first);
        out.faces.push_back(std::move(rf));
      }
    }
    if(cap.size() < 3) return undo();
    Raw_face rf{{}, c1, -1, d_.faces[std::size_t(h.label.id)].patch};
    int at = cap[0].first;
    for(std::size_t k = 0; k < cap.size(); ++k) {     // one cycle through every edge
      const auto next = std::find_if(cap.begin(), cap.end(), [at](const std::pair<int, int>& e) { return e.first == at; });
      if(next == cap.end() || std::find(rf.vertices.begin(), rf.vertices.end(), at) != rf.vertices.end()) return undo();
      rf.vertices.push_back(at);
      at = next->second;
    }
    if(at != cap[0].first) return undo();
    out.faces.push_back(std::move(rf));
    return true;
  }

  [[noreturn]] void throw_unbounded(std::size_t s) const
  {
    std::ostringstream os;
    const auto& p = sites_[s].point;
    os << "the cell of the site at (" << p[0] << ", " << p[1] << ", " << p[2]
       << ") reaches outside the domain: the sampling is not boundary-conforming there";
    throw std::runtime_error(os.str());
  }

  // ---- faces ---------------------------------------------------------------
  void build_cell(std::size_t s, std::size_t p, const Bbox_3& box, const Star& st, Site_out& out) const
  {
    const Polytope P = voronoi_piece(s, p, box, st);
    if(P.is_empty()) { ++out.empty; return; }
    std::vector<int> ids(P.vertices.size(), -1);
    auto id_of = [&](int v) { if(ids[v] < 0) ids[v] = resolve(P, v, s, st, out); return ids[v]; };
    const std::size_t c1 = cell_id(s, p);
    for(const auto& f : P.faces) {
      const Plane_label& l = P.labels[f.plane];
      if(l.kind == Plane_label::BOX) throw_unbounded(s);
      if(l.kind == Plane_label::MODEL) {
        Raw_face rf{{}, c1, -1, d_.faces[std::size_t(l.id)].patch};
        rf.vertices.reserve(f.vertices.size());
        for(int v : f.vertices) rf.vertices.push_back(id_of(v));
        out.faces.push_back(std::move(rf));
      } else if(l.kind == Plane_label::NEIGHBOR) {
        emit_neighbor_faces(P, f, std::size_t(l.id), c1, id_of, out);
      } else {
        emit_cut_faces(P, f, s, p, l, c1, id_of, out);
      }
    }
  }

  template <class IdOf>
  void emit_neighbor_faces(const Polytope& P, const typename Polytope::Face& f, std::size_t w,
                           std::size_t c1, IdOf& id_of, Site_out& out) const
  {
    const auto& wp = pieces_[w];
    for(std::size_t q = 0; q < wp.size(); ++q) {
      const std::size_t c2 = cell_id(w, q);
      if(c2 < c1) continue;
      if(wp.size() == 1) { emit_face(f, c1, c2, id_of, out); continue; }
      emit_clipped(P, f, wp[q], Plane_label(), c1, c2, id_of, out);
    }
  }

  template <class IdOf>
  void emit_cut_faces(const Polytope& P, const typename Polytope::Face& f, std::size_t s, std::size_t p,
                      const Plane_label& l, std::size_t c1, IdOf& id_of, Site_out& out) const
  {
    Plane_label other = l;
    other.id ^= 1;
    for(std::size_t q = 0; q < pieces_[s].size(); ++q) {
      if(q == p || cell_id(s, q) <= c1) continue;
      bool has = false;
      for(const auto& c : pieces_[s][q]) has |= (c.label == other);
      if(has) emit_clipped(P, f, pieces_[s][q], other, c1, cell_id(s, q), id_of, out);
    }
  }

  template <class IdOf>
  void emit_face(const typename Polytope::Face& f, std::size_t c1, std::size_t c2, IdOf& id_of, Site_out& out) const
  {
    Raw_face rf{{}, c1, std::ptrdiff_t(c2), 0};
    rf.vertices.reserve(f.vertices.size());
    for(int v : f.vertices) rf.vertices.push_back(id_of(v));
    out.faces.push_back(std::move(rf));
  }

  // The part of face f inside the cone of the neighbouring piece.
  template <class IdOf>
  void emit_clipped(const Polytope& P, const typename Polytope::Face& f, const Cone<EK>& cone,
                    const Plane_label& skip, std::size_t c1, std::size_t c2, IdOf& id_of, Site_out& out) const
  {
    std::vector<EPoint> poly;
    for(int v : f.vertices) poly.push_back(P.vertices[v].point);
    std::vector<int> tags(f.vertices.begin(), f.vertices.end());
    for(const auto& c : cone) {
      if(c.label == skip) continue;
      if(!clip_polygon<EK>(poly, c.plane, &tags)) return;
    }
    Raw_face rf{{}, c1, std::ptrdiff_t(c2), 0};
    for(std::size_t k = 0; k < poly.size(); ++k)
    {
      if(tags[k] < 0) make_exact(poly[k]);
      rf.vertices.push_back(tags[k] >= 0 ? id_of(tags[k]) : add_point_vref(out, Vref::EXACT, poly[k], true));
    }
    out.faces.push_back(std::move(rf));
  }

public:
  std::string summary() const
  {
    std::ostringstream os;
    os << sites_.size() << " sites, " << dt_.number_of_finite_cells() << " Delaunay tetrahedra";
    return os.str();
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_DUAL_BUILDER_3_H
