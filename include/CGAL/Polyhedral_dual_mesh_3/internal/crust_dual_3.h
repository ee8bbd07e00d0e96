// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_DUAL_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_DUAL_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/voronoi_dual_base_3.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The mesh of the crust construction: the whole Voronoi cells of the sites of
/// the regions (a site's region is its `ref`, -1 outside), read off CGAL's
/// Delaunay triangulation with no construction but the circumcentres. A face
/// between two sites of one region is internal; between two regions it is
/// internal and in the face zone of the nearest internal triangle; towards a
/// site outside it is a boundary face, in the patch of the nearest boundary
/// triangle. Every cell is convex and closed, and every face planar, by
/// construction.
template <class EK>
class Crust_dual_3 : public Voronoi_dual_base_3<EK, Site_concurrency_tag>
{
  typedef Voronoi_dual_base_3<EK, Site_concurrency_tag> Base;
public:
  typedef typename Base::DT DT;
  typedef typename Base::Vertex_handle Vertex_handle;
  typedef typename Base::Cell_handle Cell_handle;
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef std::array<double, 3> Vec;
  using Base::progress;
  using Base::threads;

  /// `tri_patch` / `tri_zone`: per input triangle, its output patch or face zone (-1 if none);
  /// `site_balls`: per site, the balls whose spheres it lies on (sorted; none for lattice points);
  /// `centres`: the balls' centres.
  Crust_dual_3(const std::vector<Site>& sites, const std::vector<std::vector<int> >& site_balls,
               const std::vector<Vec>& centres, const Triangle_surface_3& s, const std::vector<int>& tri_patch,
               const std::vector<int>& tri_zone, double spacing)
    : Base(sites), site_balls_(site_balls), centres_(centres), s_(s), tri_patch_(tri_patch), tri_zone_(tri_zone),
      h_(spacing)
  {
    for(std::size_t t = 0; t < s.triangles.size(); ++t) {
      const auto& T = s.triangles[t];
      const IK::Triangle_3 tri(P(T[0]), P(T[1]), P(T[2]));
      if(tri_patch[t] >= 0) { boundary_.push_back(tri); boundary_id_.push_back(t); }
      if(tri_zone[t] >= 0) { internal_.push_back(tri); internal_id_.push_back(t); }
    }
    for(Tri_tree* tree : {&boundary_tree_, &internal_tree_}) {    // built now: threads query them
      const std::vector<IK::Triangle_3>& tris = tree == &boundary_tree_ ? boundary_ : internal_;
      if(tris.empty()) continue;
      tree->insert(tris.begin(), tris.end());
      tree->build();
      tree->accelerate_distance_queries();
    }
  }

  void triangulate()
  {
    this->triangulate_sites();
    this->spacing_ = h_;
    // vertices are removed between rounds, and a parallel insertion stores the
    // triangulation in an order of its own: cells numbered and stars read by sites
    this->canonical_cell_order = this->canonical_stars = true;
    // The cells are whole convex Voronoi cells: their vertices within the rounding
    // tolerance merge only along the cells' edges (an edge contracts), never across.
    this->merge_mode = Base::Merge::EDGES;
    removed_.assign(sites_.size(), 0);
    dirty_.assign(sites_.size(), 0);
    number_cells();
  }

  /// Removes the marked sites from the triangulation (their neighbours' cells take
  /// their place); the cells a removal made are numbered after the others, and the
  /// next build rebuilds only the cells that changed. Returns the sites of the
  /// regions whose cells changed: the remaining neighbours of the removed ones.
  std::vector<std::size_t> remove_sites(const std::vector<char>& remove)
  {
    std::vector<char> changed(sites_.size(), 0);
    std::vector<Vertex_handle> nbs, gone;
    for(std::size_t i = 0; i < sites_.size(); ++i) {
      if(!remove[i] || removed_[i]) continue;
      nbs.clear();
      dt_.finite_adjacent_vertices(handle_[i], std::back_inserter(nbs));
      for(Vertex_handle w : nbs) changed[w->info()] = 1;
      gone.push_back(handle_[i]);
      handle_[i] = Vertex_handle();
      removed_[i] = 1;
      dirty_[i] = 1;
      ++removed_count_;
    }
    this->forget_cells_of(gone);
    this->remove_vertices(gone);     // on threads where there are many
    number_cells();
    std::vector<Vertex_handle> around;
    std::vector<std::size_t> out;
    for(std::size_t i = 0; i < sites_.size(); ++i) {
      if(!changed[i] || removed_[i]) continue;
      dirty_[i] = 1;
      around.push_back(handle_[i]);
      if(sites_[i].ref >= 0) out.push_back(i);
    }
    this->index_new_cells(around);     // for cell_shape(), and the next grouping
    return out;
  }

  /// How many sites `remove_sites()` removed.
  std::size_t number_of_removed_sites() const { return removed_count_; }

  /// A face of a cell read straight off the triangulation: towards `site`, on the
  /// circumcentres around their Delaunay edge (a ball's centre where the four sites
  /// lie on its sphere), oriented out of the cell.
  struct Shape_face
  {
    std::size_t site;
    std::vector<Vec> points;
  };

  // What cell_shape() finds of the cells around one site, each found once: their
  // Voronoi vertices, and whether each is the same vertex as its neighbour across
  // each facet (the faces around the site meet at each cell three times, and at
  // each facet twice).
  struct Star_memo
  {
    struct Known { bool has_point = false; Vec point; signed char same[4] = {-1, -1, -1, -1}; };
    std::vector<int> place;     // by cell index: the cell's place in the star, -1 if not in it
    std::vector<Known> known;   // by place

    void start(const std::vector<Cell_handle>& star, std::size_t cells)
    {
      if(place.size() < cells) place.resize(cells, -1);
      known.assign(star.size(), Known());
      for(std::size_t k = 0; k < star.size(); ++k) place[star[k]->info()] = int(k);
    }
    void finish(const std::vector<Cell_handle>& star) { for(Cell_handle c : star) place[c->info()] = -1; }
    const Vec& vertex_point(Cell_handle c, const Crust_dual_3& b)
    {
      Known& k = known[std::size_t(place[c->info()])];
      if(!k.has_point) { k.point = b.vertex_point(c); k.has_point = true; }
      return k.point;
    }
    bool same_vertex(Cell_handle c, Cell_handle d, const Crust_dual_3& b)     // c, d around an edge of the site
    {
      signed char& m = known[std::size_t(place[c->info()])].same[c->index(d)];
      if(m < 0) m = known[std::size_t(place[d->info()])].same[d->index(c)] = static_cast<signed char>(b.same_vertex(c, d));
      return m != 0;
    }
  };

  /// The faces of the cell of site s as the mesh will have them, up to the rounding
  /// merge, with no vertex numbered: to judge the cells a removal changed before the
  /// cells are built again. Read only (after `index_cells()`): threads may call it.
  void cell_shape(std::size_t s, std::vector<Shape_face>& faces) const
  {
    faces.clear();
    const Vertex_handle v = handle_[s];
    thread_local typename Base::Star st;
    thread_local Star_memo memo;
    this->star(v, st);
    memo.start(st.cells, this->cell_by_index_.size());
    std::vector<Cell_handle> cells;
    const double tol = this->rounding_tolerance * this->spacing_;
    for(const auto& a : st.adj) {
      if(dt_.is_infinite(a.first)) continue;
      const typename DT::Edge e(a.second, a.second->index(v), a.second->index(a.first));
      const Vertex_handle w = other(e, v);
      cells.clear();
      auto cc = dt_.incident_cells(e), done = cc;
      bool bounded = true;
      do { cells.push_back(cc); bounded = bounded && !dt_.is_infinite(cc); } while(++cc != done);
      if(!bounded) continue;
      auto same = [&](std::size_t i, std::size_t j) { return memo.same_vertex(cells[i], cells[j], *this); };
      // consecutive cospherical cells are one vertex, as in the mesh
      const std::size_t n = cells.size();
      std::size_t last = n;     // the cells from `last` on are the first cell's vertex
      while(last > 1 && same(last - 1, last % n)) --last;
      // and vertices within the rounding tolerance along an edge are one (Merge::EDGES)
      Shape_face f{w->info(), {}};
      for(std::size_t i = 0; i < last; ++i)
        if(i == 0 || !same(i - 1, i)) f.points.push_back(memo.vertex_point(cells[i], *this));
      merge_close_corners(f.points, [](const Vec& p) -> const Vec& { return p; }, tol);
      if(f.points.size() < 3) continue;
      if(!this->turns_positively(cells[0], cells[1], v, w)) std::reverse(f.points.begin(), f.points.end());
      faces.push_back(std::move(f));
    }
    memo.finish(st.cells);
  }

  /// Cells whose four sites lie on one ball's sphere are one Voronoi vertex, the
  /// ball's centre (exactly so for the seeds before rounding; the rounded seeds
  /// would give a cluster of vertices and flat cells along the balls' circles);
  /// a flat cell of four seeds on one circle (two balls) joins the lower ball's.
  /// Other cells sharing a circumsphere are one vertex, as in the base. After a
  /// build and removals, only the cells the removals made are grouped (they join
  /// the classes around them).
  void group_cospherical_cells()
  {
    if(!built_) this->index_cells(this->canonical_cell_order);
    const std::size_t from = built_ ? first_new_cell_ : 0, n = this->cell_by_index_.size();
    std::vector<int> ball_of_cell(n - from, -1);     // on threads: a few binary searches per cell
    this->for_each_index(n - from, [&](std::size_t j) {
      const Cell_handle c = this->cell_by_index_[from + j];
      if(c != Cell_handle()) ball_of_cell[j] = common_ball(c);
    }, 4096);
    auto known = [&](Cell_handle c) { return (c->info() >= from ? ball_of_cell[c->info() - from] : common_ball(c)) >= 0; };
    merged_classes_.clear();
    this->group_cospherical_cells_from(from, known, merged_classes_);
    if(!built_) class_of_ball_.assign(centres_.size(), -1);
    for(std::size_t k = from; k < n; ++k) {     // in order: a class is named by its smallest cell
      const int m = ball_of_cell[k - from];
      if(m < 0) continue;
      std::ptrdiff_t& f = class_of_ball_[std::size_t(m)];
      if(f < 0) f = std::ptrdiff_t(k);
      else this->unite_classes(std::size_t(f), k, from, merged_classes_);
    }
    this->flatten_classes();
    if(!built_) ball_of_class_.clear();
    ball_of_class_.reserve(n);
    ball_of_class_.resize(n, -1);
    for(std::size_t k = from; k < n; ++k) {
      int& m = ball_of_class_[cell_class_[k]];
      const int b = ball_of_cell[k - from];
      if(b >= 0 && (m < 0 || b < m)) m = b;
    }
  }

  // Cells numbered in site order: the sites of the regions that are still there.
  void number_cells()
  {
    cell_of_site_.assign(sites_.size(), -1);
    cell_region_.clear();
    for(std::size_t i = 0; i < sites_.size(); ++i)
      if(sites_[i].ref >= 0 && !removed_[i]) { cell_of_site_[i] = std::int64_t(cell_region_.size()); cell_region_.push_back(sites_[i].ref); }
    if(cell_region_.size() >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw std::length_error("too many cells for this build (faces hold cell indices in 32 bits)");
    this->n_cells_ = cell_region_.size();
  }

  /// The faces of every cell, each once (after `group_cospherical_cells()`). After a
  /// build and removals, the faces between two cells that did not change are kept
  /// (their cells are the same Voronoi cells), the others built anew.
  void build_cells()
  {
    const std::size_t from = built_ ? first_new_cell_ : 0;
    this->number_class_vertices(from);
    for(std::size_t k = from; k < cell_class_.size(); ++k)     // ball classes: the ball's centre
      if(cell_class_[k] == k && ball_of_class_[k] >= 0 && registry_.class_id(k) >= 0)
        registry_.coordinates[std::size_t(registry_.class_id(k))] = centres_[std::size_t(ball_of_class_[k])];
    std::vector<std::size_t> todo;     // the sites whose cells are built
    for(std::size_t s = 0; s < sites_.size(); ++s)
      if(cell_of_site_[s] >= 0 && (!built_ || dirty_[s])) todo.push_back(s);
    if(built_) keep_unchanged_faces();
    // blocks of sites on `threads` threads, each into its own lists, joined in site order
    // (the same mesh for any number of threads)
    const std::size_t n = todo.size(), block = 4096, blocks = (n + block - 1) / block;
    std::vector<Cell_faces> out(blocks);
    this->for_each_index(blocks, [&](std::size_t b) {
      for(std::size_t k = b * block; k < std::min(n, (b + 1) * block); ++k) build_cell(todo[k], out[b]);
    });
    Flat_faces built;
    for(Cell_faces& o : out) {
      built.append(o.flat);
      for(Raw_face& f : o.faces) faces_.push_back(std::move(f));
      o = Cell_faces();
    }
    this->flat_.merge(built);
    built_ = true;
    built_cell_of_site_ = cell_of_site_;
    built_cells_ = this->n_cells_;
    first_new_cell_ = this->cell_by_index_.size();
    dirty_.assign(sites_.size(), 0);
    progress("cells", 1.0);
  }

  /// A face as built, before the assembly merges rounded vertices and numbers the
  /// points: registry ids (see `vertex_coordinates()`), its cells by number
  /// (`neighbour` -1 on the boundary).
  struct Built_face
  {
    const int* vertices;
    std::size_t size;
    std::size_t owner;
    std::ptrdiff_t neighbour;
  };

  std::size_t number_of_built_faces() const { return faces_.size() + this->flat_.size(); }

  Built_face built_face(std::size_t k) const
  {
    if(k < faces_.size()) {
      const Raw_face& f = faces_[k];
      return {f.vertices.data(), f.vertices.size(), f.owner, f.neighbour};
    }
    const Flat_faces& flat = this->flat_;
    k -= faces_.size();
    const std::size_t first = flat.begin_of(k);
    return {flat.vertices.data() + first, flat.end[k] - first, flat.owner[k], std::ptrdiff_t(flat.neighbour[k])};
  }

  const Big_vector<std::array<double, 3> >& vertex_coordinates() const { return registry_.coordinates; }

  /// Vertices of a face this near become one in the assembly.
  double merge_tolerance() const { return this->rounding_tolerance * this->spacing_; }

  /// The corners of a face as the assembly's rounding merge (Merge::EDGES) keeps them:
  /// of consecutive corners within `tol` of each other around the loop, the first
  /// (`point(c)`: a corner's coordinates).
  template <class Corner, class Point_of>
  static void merge_close_corners(std::vector<Corner>& loop, const Point_of& point, double tol)
  {
    std::size_t n = 0;
    for(std::size_t i = 0; i < loop.size(); ++i)
      if(n == 0 || squared_distance_between(point(loop[n - 1]), point(loop[i])) > tol * tol) loop[n++] = loop[i];
    loop.resize(n);
    while(loop.size() > 1 && squared_distance_between(point(loop.back()), point(loop.front())) <= tol * tol) loop.pop_back();
  }

  /// The site of each cell number (the built faces' numbers).
  std::vector<std::size_t> site_of_cell_number() const
  {
    std::vector<std::size_t> out(this->n_cells_);
    for(std::size_t i = 0; i < cell_of_site_.size(); ++i)
      if(cell_of_site_[i] >= 0) out[std::size_t(cell_of_site_[i])] = i;
    return out;
  }

  /// The site of each cell of the assembled mesh (which leaves out cells that
  /// rounding left without faces).
  std::vector<std::size_t> site_of_cell() const
  {
    const std::vector<std::size_t> dense = this->dense_cells();     // in site order: an empty cell's
    std::vector<std::size_t> out(cell_region_.size());                 // number is the next one's
    for(std::size_t i = 0; i < cell_of_site_.size(); ++i)
      if(cell_of_site_[i] >= 0) out[dense[std::size_t(cell_of_site_[i])]] = i;
    return out;
  }

  /// The region of each cell.
  const std::vector<int>& cell_regions() const { return cell_region_; }

private:
  typedef std::vector<IK::Triangle_3>::const_iterator Tri_it;
  typedef AABB_tree<AABB_traits<IK, AABB_triangle_primitive<IK, Tri_it> > > Tri_tree;
  using Base::sites_;
  using Base::dt_;
  using Base::handle_;
  using Base::registry_;
  using Base::faces_;
  using Base::cell_class_;

  const std::vector<std::vector<int> >& site_balls_;
  const std::vector<Vec>& centres_;
  std::vector<int> ball_of_class_;
  const Triangle_surface_3& s_;
  const std::vector<int>& tri_patch_;
  const std::vector<int>& tri_zone_;
  double h_;
  std::vector<IK::Triangle_3> boundary_, internal_;
  std::vector<std::size_t> boundary_id_, internal_id_;
  Tri_tree boundary_tree_, internal_tree_;
  std::vector<std::int64_t> cell_of_site_;
  std::vector<char> removed_;
  // what the next build reuses: the cells' numbers at the last build, the sites whose
  // cells changed since (and the removed ones), the cells indexed since
  bool built_ = false;
  std::vector<std::int64_t> built_cell_of_site_;
  std::size_t built_cells_ = 0;
  std::vector<char> dirty_;
  std::size_t first_new_cell_ = 0;
  std::vector<std::ptrdiff_t> class_of_ball_;     // per ball: a cell of its class, -1 if none yet
  std::vector<std::size_t> merged_classes_;       // old classes joined to another by the last grouping
  std::size_t removed_count_ = 0;
  std::vector<int> cell_region_;

  IK::Point_3 P(std::size_t v) const { return IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }

  struct Cell_faces
  {
    Flat_faces flat;                 // between two cells of one region
    std::vector<Raw_face> faces;     // on the boundary and between regions
  };

  // The faces of the cell of site s towards higher cells and towards outside sites,
  // in the order of those cells (boundary faces last).
  void build_cell(std::size_t s, Cell_faces& out) const
  {
    if(cell_of_site_[s] < 0) return;
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    const std::size_t c1 = std::size_t(cell_of_site_[s]);
    const Vertex_handle v = handle_[s];
    thread_local typename Base::Star st;     // reused: their vectors keep their room
    thread_local std::vector<std::pair<std::size_t, typename DT::Edge> > up;
    thread_local std::vector<Cell_handle> cells;
    thread_local std::vector<int> ids;
    auto number = [this](Cell_handle c) {     // numbered up front: read only
      const int id = registry_.class_id(cell_class_[c->info()]);
      if(id < 0) throw_leak(c);
      return id;
    };
    this->star(v, st);
    up.clear();
    for(const auto& a : st.adj) {
      const Vertex_handle w = a.first;
      if(dt_.is_infinite(w)) throw_unbounded(s);
      const std::int64_t c2 = cell_of_site_[w->info()];
      if(c2 >= 0 && (std::size_t(c2) < c1 || (built_ && !dirty_[w->info()]))) continue;     // emitted by the other cell, or kept
      up.emplace_back(c2 < 0 ? none : std::size_t(c2), typename DT::Edge(a.second, a.second->index(v), a.second->index(w)));
    }
    std::stable_sort(up.begin(), up.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for(const auto& u : up) {
      const Vertex_handle w = other(u.second, v);
      if(!this->voronoi_polygon(u.second, v, w, number, cells, ids)) continue;
      if(u.first == none) out.faces.push_back(boundary_face(c1, ids));
      else if(sites_[w->info()].ref == sites_[s].ref) out.flat.add(ids.data(), ids.size(), c1, u.first);
      else out.faces.push_back(interface_face(c1, u.first, ids));
    }
  }

  // Before a partial build: the faces of the cells that did not change since the last
  // build stay, their cells renumbered (in the same order) and their vertices renamed
  // where two classes became one; the others go.
  void keep_unchanged_faces()
  {
    std::vector<std::int64_t> renumber(built_cells_, -1);     // -1: the cell is gone
    std::vector<char> same(built_cells_, 0);                 // the cell did not change
    for(std::size_t s = 0; s < sites_.size(); ++s) {
      const std::int64_t c = built_cell_of_site_[s];
      if(c < 0) continue;
      renumber[std::size_t(c)] = cell_of_site_[s];
      same[std::size_t(c)] = !dirty_[s];
    }
    // a face stays if a cell on its side did not change (a removal changes the cells
    // of the removed site's neighbours, and those only)
    auto stays = [&](std::size_t o, std::ptrdiff_t nb) {
      if(nb < 0) return bool(same[o]);
      return renumber[o] >= 0 && renumber[std::size_t(nb)] >= 0 && (same[o] || same[std::size_t(nb)]);
    };
    std::vector<int> rename;     // registry ids of classes joined to another
    if(!merged_classes_.empty()) {
      rename.resize(registry_.size());
      for(std::size_t i = 0; i < rename.size(); ++i) rename[i] = int(i);
      for(std::size_t b : merged_classes_) {
        const int from = registry_.class_id(b), to = registry_.class_id(cell_class_[b]);
        if(from >= 0 && to >= 0) rename[std::size_t(from)] = to;
      }
    }
    auto name = [&](int id) { return rename.empty() ? id : rename[std::size_t(id)]; };
    std::size_t kept = 0;
    for(Raw_face& f : faces_) {
      if(!stays(f.owner, f.neighbour)) continue;
      f.owner = std::size_t(renumber[f.owner]);
      if(f.neighbour >= 0) f.neighbour = std::ptrdiff_t(renumber[std::size_t(f.neighbour)]);
      for(int& v : f.vertices) v = name(v);
      if(&faces_[kept] != &f) faces_[kept] = std::move(f);
      ++kept;
    }
    faces_.resize(kept);
    Flat_faces& flat = this->flat_;     // compacted in place, in order
    std::size_t w = 0, wv = 0, begin = 0;
    for(std::size_t k = 0; k < flat.size(); ++k) {
      const std::size_t end = flat.end[k];
      if(stays(flat.owner[k], std::ptrdiff_t(flat.neighbour[k]))) {
        for(std::size_t i = begin; i < end; ++i) flat.vertices[wv++] = name(flat.vertices[i]);
        flat.end[w] = wv;
        flat.owner[w] = std::uint32_t(renumber[flat.owner[k]]);
        flat.neighbour[w] = std::uint32_t(renumber[flat.neighbour[k]]);
        ++w;
      }
      begin = end;
    }
    flat.vertices.resize(wv);
    flat.end.resize(w);
    flat.owner.resize(w);
    flat.neighbour.resize(w);
  }

  // The Voronoi vertex of finite cell c: its ball's centre, or its circumcentre.
  Vec vertex_point(Cell_handle c) const
  {
    const int m = common_ball(c);
    if(m >= 0) return centres_[std::size_t(m)];
    const IK::Point_3 p = this->circumcenter(c);
    return Vec{{p.x(), p.y(), p.z()}};
  }

  // Whether neighbouring finite cells c and d have one Voronoi vertex: on one ball's
  // sphere, or cospherical (exact test).
  bool same_vertex(Cell_handle c, Cell_handle d) const
  {
    const int m = common_ball(c);
    if(m >= 0 && m == common_ball(d)) return true;
    return dt_.side_of_sphere(c, d->vertex(d->index(c))->point()) == ON_BOUNDARY;
  }

  // The lowest ball on whose sphere all four sites of cell c lie, -1 if none.
  int common_ball(Cell_handle c) const
  {
    if(dt_.is_infinite(c)) return -1;
    const std::vector<int>& first = site_balls_[c->vertex(0)->info()];
    for(int m : first) {      // a few balls each: the first site's that the other three share
      bool all = true;
      for(int i = 1; i < 4 && all; ++i) {
        const std::vector<int>& b = site_balls_[c->vertex(i)->info()];
        all = std::binary_search(b.begin(), b.end(), m);
      }
      if(all) return m;
    }
    return -1;
  }

  static Vertex_handle other(const typename DT::Edge& e, Vertex_handle v)
  {
    const Vertex_handle a = e.first->vertex(e.second), b = e.first->vertex(e.third);
    return a == v ? b : a;
  }

  IK::Point_3 centroid(const std::vector<int>& ids) const
  {
    double c[3] = {0, 0, 0};
    for(int id : ids) for(int k = 0; k < 3; ++k) c[k] += registry_.coordinates[std::size_t(id)][k];
    return IK::Point_3(c[0] / ids.size(), c[1] / ids.size(), c[2] / ids.size());
  }

  // The input triangle nearest to the face's centroid.
  std::size_t nearest(const Tri_tree& tree, const std::vector<IK::Triangle_3>& tris, const std::vector<std::size_t>& id,
                      const std::vector<int>& ids) const
  {
    const auto hit = tree.closest_point_and_primitive(centroid(ids));
    return id[std::size_t(hit.second - tris.begin())];
  }

  Raw_face boundary_face(std::size_t c1, const std::vector<int>& ids) const
  {
    if(boundary_.empty()) throw std::runtime_error("a cell reaches outside the regions, but the model has no boundary");
    const std::size_t t = nearest(boundary_tree_, boundary_, boundary_id_, ids);
    return Raw_face{ids, c1, -1, std::size_t(tri_patch_[t])};
  }

  Raw_face interface_face(std::size_t c1, std::size_t c2, const std::vector<int>& ids) const
  {
    Raw_face f{ids, c1, std::ptrdiff_t(c2), 0};
    if(!internal_.empty()) {
      const std::size_t t = nearest(internal_tree_, internal_, internal_id_, ids);
      f.zone = tri_zone_[t];
      f.flip = newell_dot(ids, t) < 0;
    }
    return f;
  }

  // The face's area vector (Newell) dotted with triangle t's normal.
  double newell_dot(const std::vector<int>& ids, std::size_t t) const
  {
    double n[3] = {0, 0, 0};
    for(std::size_t k = 0; k < ids.size(); ++k) {
      const auto &a = registry_.coordinates[std::size_t(ids[k])], &b = registry_.coordinates[std::size_t(ids[(k + 1) % ids.size()])];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
    }
    const auto& T = s_.triangles[t];
    const IK::Vector_3 tn = CGAL::cross_product(P(T[1]) - P(T[0]), P(T[2]) - P(T[0]));
    return n[0] * tn.x() + n[1] * tn.y() + n[2] * tn.z();
  }

  [[noreturn]] void throw_unbounded(std::size_t s) const
  {
    std::ostringstream os;
    const auto& p = sites_[s].point;
    os << "the cell of the site at (" << p[0] << ", " << p[1] << ", " << p[2]
       << ") is unbounded: the surface sample does not enclose the regions there";
    throw std::runtime_error(os.str());
  }

  [[noreturn]] void throw_leak(Cell_handle) const
  { throw std::runtime_error("a cell of the regions reaches the convex hull of the sites: the surface sample leaks"); }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_DUAL_3_H
