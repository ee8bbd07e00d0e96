// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VORONOI_DUAL_BASE_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VORONOI_DUAL_BASE_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/ball_grid_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/convex_polytope_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/huge_page_allocator.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/vertex_registry_3.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Delaunay_triangulation_cell_base_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>
#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/scalable_allocator.h>
#endif


#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// A mesh face before numbering: owner, neighbour (-1 on the boundary) or patch;
/// an internal face on an internal surface also names its face zone.
struct Raw_face
{
  std::vector<int> vertices;
  std::size_t owner;
  std::ptrdiff_t neighbour;
  std::size_t patch;
  int zone = -1;
  bool flip = false;      // the face points against the internal surface's triangles
  int surface = -1;       // smooth patch of the input surface it lies on (general pipeline), or -1
};

/// Internal faces between two whole Voronoi cells, flat: the bulk of a mesh, kept
/// apart from `Raw_face` to spare an allocation per face. Vertices are registry ids;
/// owner < neighbour, and the faces are in (owner, neighbour) order.
struct Flat_faces
{
  Big_vector<int> vertices;
  Big_vector<std::size_t> end;                      // per face: one past its last vertex
  Big_vector<std::uint32_t> owner, neighbour;

  std::size_t size() const { return owner.size(); }
  std::size_t begin_of(std::size_t f) const { return f == 0 ? 0 : end[f - 1]; }
  void add(const int* v, std::size_t n, std::size_t c1, std::size_t c2)
  {
    vertices.insert(vertices.end(), v, v + n);
    end.push_back(vertices.size());
    owner.push_back(std::uint32_t(c1));
    neighbour.push_back(std::uint32_t(c2));
  }
  void append(const Flat_faces& o)
  {
    const std::size_t shift = vertices.size();
    vertices.insert(vertices.end(), o.vertices.begin(), o.vertices.end());
    for(std::size_t e : o.end) end.push_back(e + shift);
    owner.insert(owner.end(), o.owner.begin(), o.owner.end());
    neighbour.insert(neighbour.end(), o.neighbour.begin(), o.neighbour.end());
  }
  void clear() { vertices.clear(); end.clear(); owner.clear(); neighbour.clear(); }

  /// Merges the faces of `o` (emptied), both in (owner, neighbour) order, in place
  /// from the back.
  void merge(Flat_faces& o)
  {
    if(size() == 0) std::swap(*this, o);
    if(o.size() == 0) return;
    const std::size_t na = size(), nb = o.size();
    vertices.resize(vertices.size() + o.vertices.size());
    end.resize(na + nb);
    owner.resize(na + nb);
    neighbour.resize(na + nb);
    std::size_t i = na, j = nb, w = na + nb, wv = vertices.size();
    auto put = [&](const Flat_faces& from, std::size_t k, std::size_t first) {
      const std::size_t n = from.end[k] - first;
      std::copy_backward(from.vertices.begin() + std::ptrdiff_t(first), from.vertices.begin() + std::ptrdiff_t(first + n),
                         vertices.begin() + std::ptrdiff_t(wv));     // moves right: overlaps are safe
      end[w] = wv;
      wv -= n;
      owner[w] = from.owner[k];
      neighbour[w] = from.neighbour[k];
    };
    while(j > 0) {
      --w;
      if(i > 0 && std::make_pair(owner[i - 1], neighbour[i - 1]) > std::make_pair(o.owner[j - 1], o.neighbour[j - 1])) {
        --i;
        put(*this, i, begin_of(i));
      } else {
        --j;
        put(o, j, o.begin_of(j));
      }
    }
    o.clear();
  }
};

/// The triangulation of the sites of the planar and crust pipelines: CGAL's parallel one
/// where TBB is there (inserted on threads from `min_sites_for_parallel_insertion` sites).
#ifdef CGAL_LINKED_WITH_TBB
typedef Parallel_tag Site_concurrency_tag;
#else
typedef Sequential_tag Site_concurrency_tag;
#endif

/// The Delaunay triangulation of the sites (vertex info: the site; cell info: the cell's
/// number), whatever the exact kernel of the cuts.
template <class ConcurrencyTag>
struct Site_triangulation_types_3
{
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef Triangulation_vertex_base_with_info_3<std::size_t, IK> Vb;
  typedef Triangulation_cell_base_with_info_3<std::size_t, IK, Delaunay_triangulation_cell_base_3<IK> > Cb;
  typedef Triangulation_data_structure_3<Vb, Cb, ConcurrencyTag> Tds;
  typedef Delaunay_triangulation_3<IK, Tds> DT;
  typedef typename DT::Vertex_handle Vertex_handle;
  /// fills a data structure with a copy of a user's triangulation, returns its infinite
  /// vertex, or a null handle where it cannot (see `Voronoi_dual_base_3::adopt_triangulation()`)
  typedef std::function<Vertex_handle(Tds&)> Copy;
};

/// What the dual builders share: CGAL's Delaunay triangulation of the sites,
/// Voronoi vertices named by their class of cospherical Delaunay cells, the
/// Voronoi polygon of a Delaunay edge, T-vertex insertion and the assembly of
/// the raw faces into an OpenFOAM-ordered `Polyhedral_mesh_3`.
///
/// With `ConcurrencyTag` = `Parallel_tag` the sites are inserted on `threads` threads
/// (CGAL's parallel triangulation, a grid of locks). The triangulation is the same
/// as the sequential one (CGAL's symbolic perturbation makes it unique even where
/// sites are cospherical), but it is stored in another order: the cells are then
/// numbered by their sites and stars are read in that order (`canonical_cell_order`,
/// `canonical_stars`), so that the mesh does not depend on the number of threads.
template <class EK, class ConcurrencyTag = Sequential_tag>
class Voronoi_dual_base_3
{
public:
  typedef Site_triangulation_types_3<ConcurrencyTag> Types;
  typedef Exact_predicates_inexact_constructions_kernel IK;     // = Types::IK
  typedef typename Types::Tds Tds;
  typedef typename Types::DT DT;
  static constexpr bool parallel_insertion = std::is_same<ConcurrencyTag, Parallel_tag>::value;
  typedef typename DT::Vertex_handle Vertex_handle;
  typedef typename DT::Cell_handle Cell_handle;
  typedef typename EK::Point_3 EPoint;
  typedef typename EK::Plane_3 EPlane;
  typedef Convex_polytope_3<EK> Polytope;
  typedef std::function<void(const std::string&, double)> Progress;

  explicit Voronoi_dual_base_3(const std::vector<Site>& sites) : sites_(sites) {}

  Progress progress = [](const std::string&, double) {};
  /// Exact vertices closer than this (relative to the site spacing) cannot be told
  /// apart once rounded to double: they become one output point, and a face that
  /// shrinks below three points goes (near-cospherical sites give such faces).
  double rounding_tolerance = 1e-9;     // of the spacing
  /// Which rounded vertices become one: those within the tolerance (NEAR), the ends of
  /// the faces' edges within it (EDGES: whole Voronoi cells), or equal ones (EQUAL).
  enum class Merge { NEAR, EDGES, EQUAL };
  Merge merge_mode = Merge::NEAR;

  void triangulate_sites()
  {
    std::vector<std::pair<IK::Point_3, std::size_t> > pts;
    for(std::size_t i = 0; i < sites_.size(); ++i)
      pts.emplace_back(IK::Point_3(sites_[i].point[0], sites_[i].point[1], sites_[i].point[2]), i);
    insert_sites(pts);
    index_site_vertices();
  }

  /// Fills a triangulation data structure with a copy of the user's triangulation and
  /// returns its infinite vertex; a null handle where it cannot (not of dimension 3, or
  /// coordinates that are no doubles).
  typedef typename Types::Copy Triangulation_copy;

  /// What `adopt_triangulation()` did.
  struct Adoption
  {
    bool adopted = false;            ///< the copy is the sites' triangulation (false: triangulated anew)
    std::size_t inserted = 0;        ///< sites that were no vertex of it, inserted
    std::size_t removed = 0;         ///< vertices that are no site (outside, or where the sample has none), removed
  };

  /// The sites' triangulation taken from a copy of the user's instead of triangulating
  /// them: its points moved by -`offset` (the local frame, as the sites were), the
  /// vertices that are no site removed, the sites that are no vertex inserted. Where the
  /// copy is not the Delaunay triangulation of its points (exact tests: every cell
  /// positive, every facet locally Delaunay), the sites are triangulated anew.
  Adoption adopt_triangulation(const Triangulation_copy& copy, const std::array<double, 3>& offset)
  {
    Adoption a;
    const Vertex_handle infinite = copy(dt_.tds());
    if(infinite != Vertex_handle()) {
      dt_.set_infinite_vertex(infinite);
      a.adopted = move_copied_points(offset) && is_delaunay();
    }
    if(!a.adopted) {
      dt_.clear();
      triangulate_sites();
      return a;
    }
    std::vector<Vertex_handle> strangers;
    std::vector<bool> present(sites_.size(), false);
    std::unordered_map<std::array<double, 3>, std::size_t, Point_hash> site_of;
    site_of.reserve(sites_.size());
    for(std::size_t i = 0; i < sites_.size(); ++i) site_of.emplace(sites_[i].point, i);
    for(auto v : dt_.finite_vertex_handles()) {
      const auto& p = v->point();
      const auto it = site_of.find({{p.x(), p.y(), p.z()}});
      if(it == site_of.end()) { strangers.push_back(v); continue; }
      v->info() = it->second;
      present[it->second] = true;
    }
    remove_vertices(strangers);
    std::vector<std::pair<IK::Point_3, std::size_t> > missing;
    for(std::size_t i = 0; i < sites_.size(); ++i)
      if(!present[i]) missing.emplace_back(IK::Point_3(sites_[i].point[0], sites_[i].point[1], sites_[i].point[2]), i);
    insert_sites(missing);
    a.removed = strangers.size();
    a.inserted = missing.size();
    index_site_vertices();
    return a;
  }

  /// Removes `vertices` on `threads` threads (CGAL's parallel removal, a grid of locks)
  /// where there are enough: the triangulation is the Delaunay one of the rest either way.
  void remove_vertices(std::vector<Vertex_handle>& vertices)
  {
    if(threads != 1 && vertices.size() >= min_sites_for_parallel_insertion / 4) {
      Bbox_3 box;
      for(auto v : dt_.finite_vertex_handles()) box += v->point().bbox();
      if(under_locks(box, [&] { dt_.remove(vertices.begin(), vertices.end()); })) return;
    }
    for(Vertex_handle v : vertices) dt_.remove(v);
  }

  /// Before `vertices` are removed: their cells, which the removal deletes, leave
  /// the numbering (their index then names no cell). Every cell must be indexed.
  void forget_cells_of(const std::vector<Vertex_handle>& vertices)
  {
    std::vector<Cell_handle> cells;
    for(Vertex_handle v : vertices) {
      cells.clear();
      dt_.incident_cells(v, std::back_inserter(cells));
      for(Cell_handle c : cells) cell_by_index_[c->info()] = Cell_handle();
    }
  }

  /// After a removal (`forget_cells_of()` first): numbers the cells it made after the
  /// others, in the order of their sites (the same for any number of threads), and
  /// returns the first of their indices. Each of them has a vertex among `around`
  /// (the removed vertices' neighbours: a removal refills the removed vertex's
  /// star, whose outer vertices those are).
  std::size_t index_new_cells(const std::vector<Vertex_handle>& around)
  {
    const std::size_t first = cell_by_index_.size();
    std::vector<Cell_handle> cells, fresh;
    for(Vertex_handle v : around) {
      cells.clear();
      dt_.incident_cells(v, std::back_inserter(cells));
      for(Cell_handle c : cells) {
        // a new cell's info is whatever its memory held: it names no cell, or another
        const std::size_t i = c->info();
        if(i < first ? cell_by_index_[i] == c : i - first < fresh.size() && fresh[i - first] == c) continue;
        c->info() = first + fresh.size();
        fresh.push_back(c);
      }
    }
    std::vector<std::pair<std::array<std::size_t, 4>, Cell_handle> > keyed;
    for(Cell_handle c : fresh) keyed.emplace_back(sorted_sites(c), c);
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    cell_by_index_.reserve(first + keyed.size());     // exactly: no doubling of the largest array
    for(const auto& k : keyed) {
      k.second->info() = cell_by_index_.size();
      cell_by_index_.push_back(k.second);
    }
    return first;
  }

  /// Below this many sites the parallel insertion is not worth its locks.
  std::size_t min_sites_for_parallel_insertion = 20000;

  template <class Points>
  void insert_sites(Points& pts)
  {
    if(threads != 1 && pts.size() >= min_sites_for_parallel_insertion) {
      Bbox_3 box;
      for(const auto& p : pts) box += p.first.bbox();
      if(under_locks(box, [&] { dt_.insert(pts.begin(), pts.end()); })) return;
    }
    dt_.insert(pts.begin(), pts.end());
  }

  /// Runs `operation` on `threads` threads with the triangulation under a grid of locks
  /// over `box` and returns true; false (nothing done) without a parallel triangulation.
  template <class Operation>
  bool under_locks(const Bbox_3& box, const Operation& operation)
  {
#ifdef CGAL_LINKED_WITH_TBB
    if constexpr(parallel_insertion) {
      typename DT::Lock_data_structure locks(box, 50);
      dt_.set_lock_data_structure(&locks);
      try {
        internal::in_arena(threads, operation);
      } catch(...) {
        dt_.set_lock_data_structure(nullptr);
        throw;
      }
      dt_.set_lock_data_structure(nullptr);
      return true;
    }
#endif
    (void)box;
    (void)operation;
    return false;
  }

  /// Cells sharing a circumsphere are one Voronoi vertex (exact in-sphere test).
  void group_cospherical_cells() { group_cospherical_cells([](Cell_handle) { return false; }); }

  /// The same, without testing the cells for which `known(c)` is true (a builder
  /// that knows their vertex: the exact tests of nearly cospherical sites are slow).
  template <class Known>
  void group_cospherical_cells(const Known& known)
  {
    index_cells(canonical_cell_order);
    group_indexed_cospherical_cells(known);
  }

  /// The same, the cells already numbered by `index_cells(canonical_cell_order)`.
  template <class Known>
  void group_indexed_cospherical_cells(const Known& known)
  {
    std::vector<std::size_t> merged;     // none: every cell is new
    group_cospherical_cells_from(0, known, merged);
    flatten_classes();
  }

  /// The cells from index `from` on (all, or those `index_new_cells()` numbered) join
  /// the classes by exact in-sphere tests with their neighbours, old and new (the tests
  /// in parallel, the unions in sequence), without testing the cells for which
  /// `known(c)` is true; the older cells keep theirs. A new cell cospherical with two
  /// old classes joins them: the larger root goes into `merged` (its vertex is then the
  /// smaller's). Call `flatten_classes()` after the last union.
  template <class Known>
  void group_cospherical_cells_from(std::size_t from, const Known& known, std::vector<std::size_t>& merged)
  {
    const std::size_t n = cell_by_index_.size();
    cell_class_.reserve(n);
    cell_class_.resize(n);
    for(std::size_t i = from; i < n; ++i) cell_class_[i] = i;
    Big_vector<unsigned char> cospherical(n - from, 0);
    for_each_index(n - from, [&](std::size_t j) {
      const std::size_t k = from + j;
      const Cell_handle c = cell_by_index_[k];
      if(c == Cell_handle() || dt_.is_infinite(c) || known(c)) return;
      for(int i = 0; i < 4; ++i) {
        const Cell_handle nb = c->neighbor(i);
        if(dt_.is_infinite(nb) || (nb->info() >= from && nb->info() < k) || known(nb)) continue;
        const IK::Point_3& p = nb->vertex(nb->index(c))->point();
        if(dt_.side_of_sphere(c, p) == ON_BOUNDARY) cospherical[j] |= (1u << i);
      }
    }, 4096);
    for(std::size_t j = 0; j < n - from; ++j)
      for(int i = 0; i < 4; ++i)
        if(cospherical[j] & (1u << i)) unite_classes(from + j, cell_by_index_[from + j]->neighbor(i)->info(), from, merged);
  }

  /// The root of cell i's class in the union of `group_cospherical_cells_from()` (a
  /// class is named by its smallest cell, whatever the order of the unions).
  std::size_t class_root(std::size_t i)
  {
    while(cell_class_[i] != i) { cell_class_[i] = cell_class_[cell_class_[i]]; i = cell_class_[i]; }
    return i;
  }

  void unite_classes(std::size_t a, std::size_t b, std::size_t from, std::vector<std::size_t>& merged)
  {
    a = class_root(a);
    b = class_root(b);
    if(a == b) return;
    if(a > b) std::swap(a, b);
    cell_class_[b] = a;
    if(b < from) merged.push_back(b);
  }

  /// Every cell's class named by its root again.
  void flatten_classes()
  {
    for(std::size_t i = 0; i < cell_class_.size(); ++i) cell_class_[i] = class_root(i);
  }

  /// Numbers the Delaunay cells (their `info()`), as `star()` needs them: in storage
  /// order, or by their sites if `canonical`.
  void index_cells(bool canonical = false)
  {
    cell_by_index_.clear();
    cell_by_index_.reserve(dt_.number_of_cells());
    for(auto c : dt_.all_cell_handles()) cell_by_index_.push_back(c);
    if(canonical) sort_cells_by_sites();
    for(std::size_t i = 0; i < cell_by_index_.size(); ++i) cell_by_index_[i]->info() = i;
  }

  /// Number the cells by their sites (sorted site indices) rather than by where the
  /// triangulation stores them. The storage order is fixed for a triangulation built by
  /// insertion only; after vertices are removed it may depend on memory addresses, and
  /// the numbering picks each class's vertex (among ulp-close circumcentres): set it to
  /// get the same mesh run after run.
  bool canonical_cell_order = false;

  void sort_cells_by_sites()
  {
    if(parallel_insertion && dt_.dimension() == 3) sort_cells_by_stars();
    else sort_cells_globally();
  }

  /// The four sites of a cell, sorted (the infinite vertex last).
  std::array<std::size_t, 4> sorted_sites(Cell_handle c) const
  {
    std::array<std::size_t, 4> k;
    for(int i = 0; i < 4; ++i)
      k[std::size_t(i)] = dt_.is_infinite(c->vertex(i)) ? std::numeric_limits<std::size_t>::max() : c->vertex(i)->info();
    std::sort(k.begin(), k.end());
    return k;
  }

  void sort_cells_globally()
  {
    std::vector<std::pair<std::array<std::size_t, 4>, Cell_handle> > keyed;
    keyed.reserve(cell_by_index_.size());
    for(Cell_handle c : cell_by_index_) keyed.emplace_back(sorted_sites(c), c);
    std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for(std::size_t i = 0; i < keyed.size(); ++i) cell_by_index_[i] = keyed[i].second;
  }

  /// The same order, on threads and without a global sort: the cells bucketed by
  /// their smallest site (a counting sort), each bucket sorted by the other sites.
  void sort_cells_by_stars()
  {
    const std::size_t m = cell_by_index_.size(), n = sites_.size();
    Big_vector<std::size_t> smallest(m);
    for_each_index(m, [&](std::size_t i) { smallest[i] = sorted_sites(cell_by_index_[i])[0]; }, 4096);
    Big_vector<std::size_t> begin(n + 1, 0);
    for(std::size_t i = 0; i < m; ++i) {
      if(smallest[i] >= n) CGAL_error_msg("a Delaunay cell has no finite vertex");
      ++begin[smallest[i] + 1];
    }
    for(std::size_t s = 0; s < n; ++s) begin[s + 1] += begin[s];
    Big_vector<Cell_handle> bucketed(m);
    {
      Big_vector<std::size_t> next(begin.begin(), begin.end() - 1);
      for(std::size_t i = 0; i < m; ++i) bucketed[next[smallest[i]]++] = cell_by_index_[i];
    }
    Big_vector<std::size_t>().swap(smallest);
    for_each_index(n, [&](std::size_t s) {
      thread_local std::vector<std::pair<std::array<std::size_t, 4>, Cell_handle> > keyed;
      keyed.clear();
      for(std::size_t k = begin[s]; k < begin[s + 1]; ++k) keyed.emplace_back(sorted_sites(bucketed[k]), bucketed[k]);
      std::sort(keyed.begin(), keyed.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
      for(std::size_t k = begin[s]; k < begin[s + 1]; ++k) bucketed[k] = keyed[k - begin[s]].second;
    }, 1024);
    cell_by_index_.swap(bucketed);
  }

  /// Read stars in the order of the cell numbers and sites, not of the storage.
  bool canonical_stars = false;

  /// Numbers the Voronoi vertex of every finite class up front, in the order of
  /// the classes, its circumcentre computed on `threads` threads: cells built in
  /// parallel then write final ids.
  /// With `from`: only the classes of the cells from that index on that have none yet
  /// (cells a removal made, `index_new_cells()`), after the vertices so far.
  void number_class_vertices(std::size_t from = 0)
  {
    const std::size_t n = cell_class_.size(), m = n - std::min(n, from), block = std::size_t(1) << 15,
                      blocks = (m + block - 1) / block;
    std::vector<char> numbered(m, 0);
    std::vector<std::size_t> first(blocks + 1, 0);     // per block of cells: its first id
    for_each_index(blocks, [&](std::size_t b) {
      for(std::size_t i = from + b * block; i < std::min(n, from + (b + 1) * block); ++i) {
        const Cell_handle c = cell_by_index_[i];
        numbered[i - from] = cell_class_[i] == i && c != Cell_handle() && !dt_.is_infinite(c) &&
                             (from == 0 || registry_.class_id(i) < 0);
        first[b + 1] += numbered[i - from];
      }
    });
    for(std::size_t b = 0; b < blocks; ++b) first[b + 1] += first[b];
    const std::size_t id0 = registry_.add_class_slots(first.back(), n);
    for_each_index(blocks, [&](std::size_t b) {
      std::size_t id = id0 + first[b];
      for(std::size_t i = from + b * block; i < std::min(n, from + (b + 1) * block); ++i)
        if(numbered[i - from]) {
          const IK::Point_3 c = circumcenter(cell_by_index_[i]);
          registry_.set_class_vertex(id++, i, {{c.x(), c.y(), c.z()}});
        }
    });
  }


  /// Threads (with TBB): 1 sequential, 0 all cores. The mesh is the same for any
  /// number: `group_cospherical_cells()` unites its parallel tests in order,
  /// `assemble()` numbers points in face order, and a builder's cells are built
  /// in parallel, each into its own list, their vertices numbered in site order.
  int threads = 1;

  /// Where a cut ends inside the edge of a neighbouring face, that face gets the
  /// cut's vertex too, so that every cell closes edge by edge (exact tests).
  std::size_t insert_t_vertices()
  {
    Marked_grid grid(registry_, spacing_);
    if(grid.empty()) return 0;
    std::size_t inserted = 0;
    for(Raw_face& f : faces_) inserted += insert_t_vertices(f.vertices, grid);
    if(flat_.size() == 0) return inserted;
    Flat_faces out;
    std::vector<int> face;
    for(std::size_t f = 0; f < flat_.size(); ++f) {
      face.assign(flat_.vertices.begin() + std::ptrdiff_t(flat_.begin_of(f)), flat_.vertices.begin() + std::ptrdiff_t(flat_.end[f]));
      inserted += insert_t_vertices(face, grid);
      out.add(face.data(), face.size(), flat_.owner[f], flat_.neighbour[f]);
    }
    flat_ = std::move(out);
    return inserted;
  }

  Polyhedral_mesh_3 assemble(const std::vector<std::string>& patch_names,
                             const std::vector<std::string>& zone_names = {}) const
  {
    return assemble(patch_names, zone_names, [] {});
  }

  /// The same, once: the raw faces are released as soon as they have become output
  /// faces, before the mesh's own lists are made (a lower peak).
  Polyhedral_mesh_3 assemble_once(const std::vector<std::string>& patch_names,
                                  const std::vector<std::string>& zone_names = {})
  {
    return assemble(patch_names, zone_names, [this] {
      std::vector<Raw_face>().swap(faces_);
      flat_ = Flat_faces();
    });
  }

  template <class Release>
  Polyhedral_mesh_3 assemble(const std::vector<std::string>& patch_names, const std::vector<std::string>& zone_names,
                             const Release& release_raw_faces) const
  {
    const std::vector<std::size_t> cell_map = dense_cells();
    if(n_cells_ >= std::size_t(std::numeric_limits<std::uint32_t>::max()))
      throw std::length_error("too many cells for this build (assembly holds cell indices in 32 bits)");
    Output_order out;
    Big_vector<int> rep;
    run_both([&] { order_faces(cell_map, patch_names.size(), out); },
             [&] { rep = merge_rounded_duplicates(rounding_tolerance * spacing_); });
    // each chunk of groups becomes its output faces on its own (in parallel), then
    // points are numbered in the order the faces first use them
    const std::size_t groups = out.group_begin.size() - 1, per_chunk = 2048;
    std::vector<Assembled> chunks((groups + per_chunk - 1) / per_chunk);
    for_each_index(chunks.size(), [&](std::size_t c) {
      const std::size_t g1 = std::min(groups, (c + 1) * per_chunk);
      std::vector<Raw_face> group;
      std::vector<std::size_t> reps;
      for(std::size_t g = c * per_chunk; g < g1; ++g) {
        const std::size_t k0 = out.group_begin[g], k1 = out.group_begin[g + 1];
        if(k1 == k0 + 1 && out.order[k0] >= faces_.size() &&      // the common case: a whole Voronoi face
           add_flat_face(out.order[k0] - faces_.size(), cell_map, rep, reps, chunks[c])) {
          out.group_faces[g] = 1;
          continue;
        }
        for(std::size_t k = k0; k < k1; ++k) {
          if(out.order[k] < faces_.size()) add_face(faces_[out.order[k]], cell_map, rep, reps, group);
          else add_face(flat_face(out.order[k] - faces_.size()), cell_map, rep, reps, group);
        }
        drop_folds(group);
        out.group_faces[g] = group.size();
        for(const Raw_face& f : group) chunks[c].add(f, cell_map);
        group.clear();
      }
    });
    Big_vector<int>().swap(rep);
    Big_vector<std::size_t>().swap(out.order);
    release_raw_faces();
    return collect(chunks, out, patch_names, zone_names);
  }

  // The faces in output order: internal faces by cell pair, then boundary faces by
  // patch and cell; a group (one cell pair, or one cell and patch) holds the only
  // faces that can fold onto each other.
  struct Output_order
  {
    Big_vector<std::size_t> order;             // into faces_, then flat_ (from faces_.size() on)
    Big_vector<std::size_t> group_begin;       // into order, one past the end last
    std::vector<std::size_t> patch_group;      // per patch: its first group; internal groups before patch 0's
    Big_vector<std::size_t> group_faces;       // per group: how many faces it gives
  };

  // Output faces of a chunk of groups, flat and small (they all live at once):
  // vertices as registry ids, cells as dense indices (below 2^32, checked).
  struct Assembled
  {
    std::vector<int> vertices;
    std::vector<std::uint32_t> end, owner, neighbour;   // per face: one past its last vertex, its cells
    std::vector<int> zone;
    std::vector<char> flip;
    template <class Ids>
    void add(const Ids& ids, std::uint32_t o, std::uint32_t n, int z, bool fl)
    {
      vertices.insert(vertices.end(), ids.begin(), ids.end());
      end.push_back(std::uint32_t(vertices.size()));
      owner.push_back(o);
      neighbour.push_back(n);
      zone.push_back(z);
      flip.push_back(fl);
    }
    void add(const Raw_face& f, const std::vector<std::size_t>& cell_map)
    {
      add(f.vertices, std::uint32_t(cell_map[f.owner]),
          f.neighbour < 0 ? std::uint32_t(-1) : std::uint32_t(cell_map[std::size_t(f.neighbour)]), f.zone, f.flip);
    }
  };

  void order_faces(const std::vector<std::size_t>& cell_map, std::size_t patches, Output_order& out) const
  {
    typedef std::pair<std::size_t, std::size_t> Cell_pair;
    std::vector<std::size_t> internal, boundary;
    internal.reserve(faces_.size());
    for(std::size_t i = 0; i < faces_.size(); ++i) (faces_[i].neighbour >= 0 ? internal : boundary).push_back(i);
    auto lo_hi = [&](const Raw_face& f) {
      const std::size_t a = cell_map[f.owner], b = cell_map[std::size_t(f.neighbour)];
      return Cell_pair(std::min(a, b), std::max(a, b));
    };
    auto flat_pair = [&](std::size_t k) { return Cell_pair(cell_map[flat_.owner[k]], cell_map[flat_.neighbour[k]]); };
    bool flat_sorted = true;
    for(std::size_t k = 1; k < flat_.size() && flat_sorted; ++k) flat_sorted = flat_pair(k - 1) < flat_pair(k);
    // by cell pair, then by index: a total order, whatever the sort; the flat faces,
    // already in order, are merged in
    std::vector<std::pair<Cell_pair, std::size_t> > by_pair;
    by_pair.reserve(internal.size());
    for(std::size_t i : internal) by_pair.emplace_back(lo_hi(faces_[i]), i);
    if(!flat_sorted)
      for(std::size_t k = 0; k < flat_.size(); ++k) by_pair.emplace_back(flat_pair(k), faces_.size() + k);
    parallel_sort(by_pair);
    std::stable_sort(boundary.begin(), boundary.end(), [&](std::size_t a, std::size_t b) {
      return std::make_pair(faces_[a].patch, cell_map[faces_[a].owner]) < std::make_pair(faces_[b].patch, cell_map[faces_[b].owner]);
    });
    out.order.reserve(faces_.size() + flat_.size());
    Cell_pair last(0, 0);
    auto put = [&](const Cell_pair& pair, std::size_t ref) {
      if(out.order.empty() || pair != last) out.group_begin.push_back(out.order.size());
      last = pair;
      out.order.push_back(ref);
    };
    const std::size_t flat_left = flat_sorted ? flat_.size() : 0;
    for(std::size_t a = 0, b = 0; a < by_pair.size() || b < flat_left;) {
      if(b == flat_left || (a < by_pair.size() && by_pair[a].first <= flat_pair(b))) { put(by_pair[a].first, by_pair[a].second); ++a; }
      else { put(flat_pair(b), faces_.size() + b); ++b; }
    }
    std::size_t b = 0;
    for(std::size_t p = 0; p < patches; ++p) {
      out.patch_group.push_back(out.group_begin.size());
      for(std::size_t first = b; b < boundary.size() && faces_[boundary[b]].patch == p; ++b) {
        if(b == first || faces_[boundary[b]].owner != faces_[boundary[b - 1]].owner) out.group_begin.push_back(out.order.size());
        out.order.push_back(boundary[b]);
      }
    }
    out.patch_group.push_back(out.group_begin.size());
    out.group_begin.push_back(out.order.size());
    out.group_faces.assign(out.group_begin.size() - 1, 0);
  }

  Raw_face flat_face(std::size_t k) const
  {
    Raw_face f{{}, flat_.owner[k], std::ptrdiff_t(flat_.neighbour[k]), 0};
    f.vertices.assign(flat_.vertices.begin() + std::ptrdiff_t(flat_.begin_of(k)), flat_.vertices.begin() + std::ptrdiff_t(flat_.end[k]));
    return f;
  }

  // The representatives of the registry vertices [first, last) after the rounding
  // merge, without repeats along the loop; true if they are a face as they are
  // (else rounding pinched it).
  template <class It>
  static bool rounded_face(It first, It last, const Big_vector<int>& rep, std::vector<std::size_t>& reps)
  {
    reps.clear();
    for(; first != last; ++first) {
      const std::size_t v = std::size_t(rep[std::size_t(*first)]);
      if(reps.empty() || reps.back() != v) reps.push_back(v);
    }
    while(reps.size() > 1 && reps.front() == reps.back()) reps.pop_back();
    return reps.size() >= 3 && all_distinct(reps);
  }

  // Flat face k straight into the output, unless rounding pinched it (false: it
  // then takes the general way, `add_face`).
  bool add_flat_face(std::size_t k, const std::vector<std::size_t>& cell_map, const Big_vector<int>& rep,
                     std::vector<std::size_t>& reps, Assembled& a) const
  {
    const auto v = flat_.vertices.begin();
    if(!rounded_face(v + std::ptrdiff_t(flat_.begin_of(k)), v + std::ptrdiff_t(flat_.end[k]), rep, reps)) return false;
    a.add(reps, std::uint32_t(cell_map[flat_.owner[k]]), std::uint32_t(cell_map[flat_.neighbour[k]]), -1, false);
    return true;
  }

  // Face f with owner < neighbour, on the representatives of its rounded vertices;
  // a face that rounding pinched splits into loops (nothing is lost).
  static void add_face(const Raw_face& f0, const std::vector<std::size_t>& cell_map, const Big_vector<int>& rep,
                       std::vector<std::size_t>& reps, std::vector<Raw_face>& group)
  {
    const bool swap = f0.neighbour >= 0 && cell_map[f0.owner] > cell_map[std::size_t(f0.neighbour)];
    const bool whole = swap ? rounded_face(f0.vertices.rbegin(), f0.vertices.rend(), rep, reps)
                            : rounded_face(f0.vertices.begin(), f0.vertices.end(), rep, reps);
    auto push = [&](const std::vector<std::size_t>& ids) {
      Raw_face f{{}, f0.owner, f0.neighbour, f0.patch, f0.zone, f0.flip, f0.surface};
      f.vertices.assign(ids.begin(), ids.end());
      if(swap) {
        f.owner = std::size_t(f0.neighbour);
        f.neighbour = std::ptrdiff_t(f0.owner);
        f.flip = !f.flip;
      }
      group.push_back(std::move(f));
    };
    if(whole) push(reps);
    else for(const std::vector<std::size_t>& loop : pinched_loops(reps)) push(loop);
  }

  Polyhedral_mesh_3 collect(std::vector<Assembled>& chunks, const Output_order& out,
                            const std::vector<std::string>& patch_names, const std::vector<std::string>& zone_names) const
  {
    Polyhedral_mesh_3 m;
    std::vector<std::size_t> first_face(chunks.size() + 1, 0);
    for(std::size_t c = 0; c < chunks.size(); ++c) first_face[c + 1] = first_face[c] + chunks[c].owner.size();
    const std::size_t n = first_face.back();
    std::size_t internal = 0;
    for(std::size_t g = 0; g < out.patch_group.front(); ++g) internal += out.group_faces[g];
    Big_vector<std::ptrdiff_t> point_map(registry_.size(), -1);
    run_both([&] {     // the points by first use, while the face lists are made
      m.points.reserve(registry_.size());
      for(const Assembled& a : chunks)
        for(int v : a.vertices)
          if(point_map[std::size_t(v)] < 0) {
            point_map[std::size_t(v)] = std::ptrdiff_t(m.points.size());
            m.points.push_back(registry_.coordinates[std::size_t(v)]);
          }
    }, [&] {
      m.faces.resize(n);
      m.owner.resize(n);
      m.neighbour.resize(internal);
    });
    for_each_index(chunks.size(), [&](std::size_t c) {
      Assembled& a = chunks[c];
      for(std::size_t j = 0, begin = 0; j < a.owner.size(); begin = a.end[j++]) {
        const std::size_t f = first_face[c] + j;
        m.faces[f].reserve(a.end[j] - begin);
        for(std::size_t k = begin; k < a.end[j]; ++k) m.faces[f].push_back(std::size_t(point_map[std::size_t(a.vertices[k])]));
        m.owner[f] = a.owner[j];
        if(f < internal) m.neighbour[f] = a.neighbour[j];
      }
      a.vertices = std::vector<int>();
    });
    m.face_zones.resize(zone_names.size());
    for(std::size_t z = 0; z < zone_names.size(); ++z) m.face_zones[z].name = zone_names[z];
    for(std::size_t c = 0; c < chunks.size(); ++c)
      for(std::size_t j = 0; j < chunks[c].zone.size(); ++j)
        if(chunks[c].zone[j] >= 0) {
          m.face_zones[std::size_t(chunks[c].zone[j])].faces.push_back(first_face[c] + j);
          m.face_zones[std::size_t(chunks[c].zone[j])].flip.push_back(chunks[c].flip[j] != 0);
        }
    std::size_t start = internal;
    for(std::size_t p = 0; p < patch_names.size(); ++p) {
      Polyhedral_mesh_3::Patch patch;
      patch.name = patch_names[p];
      patch.start = start;
      for(std::size_t g = out.patch_group[p]; g < out.patch_group[p + 1]; ++g) start += out.group_faces[g];
      patch.size = start - patch.start;
      m.patches.push_back(patch);
    }
    m.number_of_cells = 0;
    for(std::size_t c : m.owner) m.number_of_cells = std::max(m.number_of_cells, c + 1);
    for(std::size_t c : m.neighbour) m.number_of_cells = std::max(m.number_of_cells, c + 1);
    return m;
  }

  /// Two faces of one cell (towards the same neighbour or patch) on the same points
  /// in opposite directions enclose nothing: a fold, left where rounding or an
  /// absorbed cell made a cell meet its neighbour twice. Both go; each cell stays
  /// closed since their edges cancel. Keeps the order of the other faces.
  static void drop_folds(std::vector<Raw_face>& faces)
  {
    if(faces.size() < 2) return;
    // only faces sharing owner and neighbour (or patch) with another can fold
    std::vector<std::size_t> order(faces.size());
    for(std::size_t i = 0; i < faces.size(); ++i) order[i] = i;
    auto pair_of = [&](std::size_t i) { return std::make_pair(faces[i].owner, faces[i].neighbour); };
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return pair_of(a) < pair_of(b); });
    std::vector<char> candidate(faces.size(), 0);
    for(std::size_t k = 0; k + 1 < order.size(); ++k)
      if(pair_of(order[k]) == pair_of(order[k + 1])) candidate[order[k]] = candidate[order[k + 1]] = 1;
    std::map<std::tuple<std::size_t, std::ptrdiff_t, std::vector<int> >, std::vector<std::size_t> > by_points;
    for(std::size_t i = 0; i < faces.size(); ++i) {
      if(!candidate[i]) continue;
      std::vector<int> key = faces[i].vertices;
      std::sort(key.begin(), key.end());
      by_points[std::make_tuple(faces[i].owner, faces[i].neighbour, key)].push_back(i);
    }
    std::vector<char> drop(faces.size(), 0);
    for(const auto& group : by_points)
      for(std::size_t a = 0; a < group.second.size(); ++a)
        for(std::size_t b = a + 1; b < group.second.size(); ++b) {
          const std::size_t i = group.second[a], j = group.second[b];
          if(!drop[i] && !drop[j] && reversed(faces[i].vertices, faces[j].vertices)) drop[i] = drop[j] = 1;
        }
    std::size_t kept = 0;
    for(std::size_t i = 0; i < faces.size(); ++i)
      if(!drop[i]) { if(kept != i) faces[kept] = std::move(faces[i]); ++kept; }
    faces.resize(kept);
  }

  static bool reversed(const std::vector<int>& a, const std::vector<int>& b)
  {
    const std::size_t n = a.size();
    if(b.size() != n || n == 0) return false;
    const std::size_t s = std::size_t(std::find(b.begin(), b.end(), a[0]) - b.begin());
    if(s == n) return false;
    for(std::size_t k = 0; k < n; ++k) if(a[k] != b[(s + n - k) % n]) return false;
    return true;
  }

  /// Dense renumbering of the cells that got faces (empty cells dropped).
  /// Whether each cell has a face (an empty piece has none).
  std::vector<char> used_cells() const
  {
    std::vector<char> used(n_cells_, 0);
    for(const Raw_face& f : faces_) { used[f.owner] = 1; if(f.neighbour >= 0) used[std::size_t(f.neighbour)] = 1; }
    for(std::size_t f = 0; f < flat_.size(); ++f) used[flat_.owner[f]] = used[flat_.neighbour[f]] = 1;
    return used;
  }

  /// The cells' numbers in the assembled mesh: the used cells, in order.
  std::vector<std::size_t> dense_cells() const { return dense_cells(used_cells()); }

  /// The same, from the used cells.
  static std::vector<std::size_t> dense_cells(const std::vector<char>& used)
  {
    std::vector<std::size_t> map(used.size(), 0);
    std::size_t n = 0;
    for(std::size_t c = 0; c < used.size(); ++c) { map[c] = n; n += used[c]; }
    return map;
  }

  static bool all_distinct(const std::vector<std::size_t>& ids)
  {
    for(std::size_t a = 0; a < ids.size(); ++a)
      for(std::size_t b = a + 1; b < ids.size(); ++b) if(ids[a] == ids[b]) return false;
    return true;
  }

  /// Rounding can pinch a face where two of its exact vertices round together:
  /// the face splits there into loops; those of fewer than three points go.
  static std::vector<std::vector<std::size_t> > pinched_loops(const std::vector<std::size_t>& ids)
  {
    std::vector<std::vector<std::size_t> > loops;
    std::vector<std::size_t> stack;
    for(std::size_t v : ids) {
      auto it = std::find(stack.begin(), stack.end(), v);
      if(it == stack.end()) { stack.push_back(v); continue; }
      std::vector<std::size_t> loop(it + 1, stack.end());   // closed at v
      loop.insert(loop.begin(), v);
      stack.erase(it + 1, stack.end());
      if(loop.size() >= 3) loops.push_back(loop);
    }
    if(stack.size() >= 3) loops.push_back(stack);
    return loops;
  }

  std::size_t number_of_cells() const { return n_cells_; }
  const std::vector<Raw_face>& faces() const { return faces_; }
  const DT& triangulation() const { return dt_; }

  /// Frees the triangulation and what names its cells, once the cells are built:
  /// `assemble()` needs only the faces and the vertex registry.
  void release_triangulation()
  {
    dt_.clear();
#ifdef CGAL_LINKED_WITH_TBB
    // the parallel triangulation's memory comes from TBB's allocator, which keeps
    // it for itself: give it back, for the assembly's own vectors
    if constexpr(parallel_insertion) scalable_allocation_command(TBBMALLOC_CLEAN_ALL_BUFFERS, nullptr);
#endif
    std::vector<Vertex_handle>().swap(handle_);
    Big_vector<std::size_t>().swap(cell_class_);
    Big_vector<Cell_handle>().swap(cell_by_index_);
  }
  double spacing() const { return spacing_; }

protected:
  // a hash of exact coordinates (sites, rounded vertices)
  struct Point_hash
  {
    std::size_t operator()(const std::array<double, 3>& p) const
    { return std::hash<double>()(p[0]) * 0x9E3779B97F4A7C15ull ^ std::hash<double>()(p[1]) * 0xC2B2AE3D27D4EB4Full ^ std::hash<double>()(p[2]); }
  };

  void index_site_vertices()
  {
    handle_.assign(sites_.size(), Vertex_handle());
    for(auto v : dt_.finite_vertex_handles()) handle_[v->info()] = v;
    for(std::size_t i = 0; i < sites_.size(); ++i)
      if(handle_[i] == Vertex_handle()) CGAL_error_msg("duplicate site");
    spacing_ = site_spacing();
  }

  // the copied points moved to the local frame, as the sites were (false where a
  // point is not finite)
  bool move_copied_points(const std::array<double, 3>& offset)
  {
    for(auto v : dt_.finite_vertex_handles()) {
      const auto& p = v->point();
      const double x = p.x() - offset[0], y = p.y() - offset[1], z = p.z() - offset[2];
      if(!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) return false;
      v->set_point(IK::Point_3(x, y, z));
    }
    return true;
  }

  // every finite cell positively oriented and every facet between finite cells locally
  // Delaunay, by exact tests: then the triangulation is a Delaunay one
  bool is_delaunay() const
  {
    if(dt_.dimension() != 3) return false;
    const auto orientation = dt_.geom_traits().orientation_3_object();
    for(auto c : dt_.finite_cell_handles()) {
      if(orientation(c->vertex(0)->point(), c->vertex(1)->point(), c->vertex(2)->point(), c->vertex(3)->point())
         != POSITIVE)
        return false;
      for(int i = 0; i < 4; ++i) {
        const Cell_handle n = c->neighbor(i);
        const Vertex_handle opposite = n->vertex(n->index(c));
        if(!dt_.is_infinite(opposite) && dt_.side_of_sphere(c, opposite->point()) == ON_BOUNDED_SIDE) return false;
      }
    }
    return true;
  }

  const std::vector<Site>& sites_;
  DT dt_;
  std::vector<Vertex_handle> handle_;
  Big_vector<std::size_t> cell_class_;
  Big_vector<Cell_handle> cell_by_index_;     // the cells in the order of their info()
  Vertex_registry_3<EK> registry_;
  std::vector<Raw_face> faces_;
  Flat_faces flat_;                            // face k of it is face faces_.size() + k
  std::size_t n_cells_ = 0;
  double spacing_ = 1;

  // The star of a site, in the order of CGAL's incident_cells()/adjacent_vertices()
  // (the same traversal, without the marks those put into the triangulation, so
  // that threads may share it).
  struct Star
  {
    std::vector<Cell_handle> cells;                         // all incident cells
    std::vector<std::pair<Vertex_handle, Cell_handle> > adj;  // each neighbour, with its first cell
    std::vector<Cell_handle> stack;                         // scratch space
  };

  void star(Vertex_handle v, Star& st) const
  {
    // marks by cell index and site, this thread's own, cleared after use
    thread_local std::vector<char> cell_seen, site_seen;
    if(cell_seen.size() < this->cell_by_index_.size()) cell_seen.resize(this->cell_by_index_.size(), 0);
    if(site_seen.size() < sites_.size()) site_seen.resize(sites_.size(), 0);
    st.cells.clear();
    st.adj.clear();
    std::vector<Cell_handle>& stack = st.stack;
    const Cell_handle d = v->cell();
    stack.push_back(d);
    st.cells.push_back(d);
    cell_seen[d->info()] = 1;
    do {
      const Cell_handle c = stack.back();
      stack.pop_back();
      for(int i = 0; i < 4; ++i) {
        if(c->vertex(i) == v) continue;
        const Cell_handle next = c->neighbor(i);
        if(cell_seen[next->info()]) continue;
        cell_seen[next->info()] = 1;
        stack.push_back(next);
        st.cells.push_back(next);
      }
    } while(!stack.empty());
    if(canonical_stars)
      std::sort(st.cells.begin(), st.cells.end(), [](Cell_handle a, Cell_handle b) { return a->info() < b->info(); });
    char infinite_seen = 0;
    for(Cell_handle c : st.cells) {
      cell_seen[c->info()] = 0;
      for(int j = 0; j < 4; ++j) {
        const Vertex_handle w = c->vertex(j);
        if(w == v) continue;
        char& seen = dt_.is_infinite(w) ? infinite_seen : site_seen[w->info()];
        if(seen) continue;
        seen = 1;
        st.adj.emplace_back(w, c);
      }
    }
    for(const auto& a : st.adj) if(!dt_.is_infinite(a.first)) site_seen[a.first->info()] = 0;
    if(canonical_stars)
      std::sort(st.adj.begin(), st.adj.end(), [this](const auto& a, const auto& b) {
        const bool ia = dt_.is_infinite(a.first), ib = dt_.is_infinite(b.first);
        return ia != ib ? ib : (!ia && a.first->info() < b.first->info());
      });
  }

  EPoint epoint(std::size_t s) const
  { const auto& p = sites_[s].point; return EPoint(p[0], p[1], p[2]); }

  /// The exact bisector planes of site s, nearest neighbour first (they cut most).
  std::vector<std::size_t> neighbours_nearest_first(std::size_t s) const
  {
    std::vector<Vertex_handle> nbs;
    dt_.finite_adjacent_vertices(handle_[s], std::back_inserter(nbs));
    const IK::Point_3& p = handle_[s]->point();
    std::sort(nbs.begin(), nbs.end(), [&](Vertex_handle a, Vertex_handle b) {
      return CGAL::compare_distance_to_point(p, a->point(), b->point()) == SMALLER;
    });
    std::vector<std::size_t> out;
    for(Vertex_handle w : nbs) out.push_back(w->info());
    return out;
  }

  /// Clips P to the Voronoi cell of s; false if nothing is left.
  bool clip_to_voronoi_cell(Polytope& P, std::size_t s, const std::vector<std::size_t>& nbs) const
  {
    const EPoint v = epoint(s);
    for(std::size_t w : nbs) {
      Plane_label l; l.kind = Plane_label::NEIGHBOR; l.id = std::int64_t(w);
      if(P.clip(EK().construct_bisector_3_object()(epoint(w), v), l) == Polytope::EMPTY) return false;
    }
    return true;
  }

  /// The registry id of a vertex made by three bisector planes of `site` (a
  /// Voronoi vertex: named by its cospherical class), -1 otherwise.
  int voronoi_vertex_id(const Polytope& P, int v, std::size_t site)
  {
    const auto& vx = P.vertices[v];
    std::size_t nb[3];
    for(int k = 0; k < 3; ++k) {
      const Plane_label& l = P.labels[vx.planes[k]];
      if(l.kind != Plane_label::NEIGHBOR) return -1;
      nb[k] = std::size_t(l.id);
    }
    Cell_handle c;
    int i0, i1, i2, i3;
    if(dt_.is_cell(handle_[site], handle_[nb[0]], handle_[nb[1]], handle_[nb[2]], c, i0, i1, i2, i3))
      return class_vertex(c);
    Cell_handle m = incident_cell_with_circumcenter(site, vx.point);
    if(m != Cell_handle()) return class_vertex(m);
    return -1;
  }

  int class_vertex(Cell_handle c) { return class_vertex_of_cell(c->info()); }

  /// The same, by the index of the cell (touches the cell only for a new vertex).
  int class_vertex_of_cell(std::size_t index)
  {
    return registry_.class_vertex(cell_class_[index], [index, this]() {
      const IK::Point_3 cc = circumcenter(cell_by_index_[index]);
      return std::array<double, 3>{{cc.x(), cc.y(), cc.z()}};
    });
  }

  /// The exact point of registry vertex `id` (a class vertex: the circumcentre
  /// of the class's first cell).
  EPoint exact_point(int id)
  {
    return registry_.exact_point(id, [this](std::size_t cls) {
      const Cell_handle c = cell_by_index_[cls];
      return EK().construct_circumcenter_3_object()(epoint(c->vertex(0)->info()), epoint(c->vertex(1)->info()),
                                                     epoint(c->vertex(2)->info()), epoint(c->vertex(3)->info()));
    });
  }

  /// The circumcentre of a finite cell in double. In double its error is about
  /// 1e-16 L^4 / |det| (L its longest edge): a sliver flatter than 1e-4 L^3 (nearly
  /// cospherical sites, as the seed pairs of the crust construction make them) gets
  /// its exact circumcentre, rounded, which lies where the Delaunay property says.
  IK::Point_3 circumcenter(Cell_handle c) const
  {
    int o[4] = {0, 1, 2, 3};     // canonical stars: the vertices by site, as rounding depends on their order
    if(canonical_stars) std::sort(o, o + 4, [c](int i, int j) { return c->vertex(i)->info() < c->vertex(j)->info(); });
    const IK::Point_3 &p = c->vertex(o[0])->point(), &q = c->vertex(o[1])->point(), &r = c->vertex(o[2])->point(),
                      &t = c->vertex(o[3])->point();
    const double den = CGAL::determinant(q.x() - p.x(), q.y() - p.y(), q.z() - p.z(), r.x() - p.x(), r.y() - p.y(),
                                         r.z() - p.z(), t.x() - p.x(), t.y() - p.y(), t.z() - p.z());
    const double l2 = std::max({CGAL::squared_distance(p, q), CGAL::squared_distance(p, r), CGAL::squared_distance(p, t),
                                CGAL::squared_distance(q, r), CGAL::squared_distance(q, t), CGAL::squared_distance(r, t)});
    if(std::isfinite(den) && std::abs(den) > 1e-4 * l2 * std::sqrt(l2))
      return canonical_stars ? IK().construct_circumcenter_3_object()(p, q, r, t) : dt_.dual(c);
    const EPoint e = EK().construct_circumcenter_3_object()(epoint(c->vertex(0)->info()), epoint(c->vertex(1)->info()),
                                                           epoint(c->vertex(2)->info()), epoint(c->vertex(3)->info()));
    // rounded from the exact value (a lazy number's to_double may stop at a wide interval)
    return IK::Point_3(CGAL::to_double(CGAL::exact(e.x())), CGAL::to_double(CGAL::exact(e.y())),
                       CGAL::to_double(CGAL::exact(e.z())));
  }

  // The Voronoi face of Delaunay edge (v,w) into `ids`, oriented from v towards w,
  // its vertices named by `id_of(cell)`: cospherical neighbours around the edge are
  // one vertex. False (ids empty) if fewer than three are left. `cells` is scratch.
  template <class IdOf>
  bool voronoi_polygon(const typename DT::Edge& e, Vertex_handle v, Vertex_handle w, const IdOf& id_of,
                       std::vector<Cell_handle>& cells, std::vector<int>& ids) const
  {
    cells.clear();
    auto cc = dt_.incident_cells(e), done = cc;
    do { cells.push_back(cc); } while(++cc != done);
    ids.clear();
    for(Cell_handle c : cells) {
      const int id = id_of(c);
      if(ids.empty() || ids.back() != id) ids.push_back(id);
    }
    while(ids.size() > 1 && ids.front() == ids.back()) ids.pop_back();
    if(ids.size() < 3) { ids.clear(); return false; }
    if(!turns_positively(cells[0], cells[1], v, w)) std::reverse(ids.begin(), ids.end());
    return true;
  }

  /// Emits the faces of the whole Voronoi cell of interior site s (no construction);
  /// `cell_of(w)` is the cell beyond the face towards site w, or -1 if that side emits.
  template <class CellOf>
  void emit_voronoi_cell(std::size_t s, std::size_t c1, const CellOf& cell_of)
  {
    const Vertex_handle v = handle_[s];
    std::vector<typename DT::Edge> edges;
    dt_.finite_incident_edges(v, std::back_inserter(edges));
    std::vector<Cell_handle> cells;
    for(const auto& e : edges) {
      const Vertex_handle a = e.first->vertex(e.second), b = e.first->vertex(e.third);
      const Vertex_handle w = (a == v) ? b : a;
      const std::ptrdiff_t c2 = cell_of(w->info());
      if(c2 < 0) continue;
      Raw_face rf{{}, c1, c2, 0};
      if(voronoi_polygon(e, v, w, [this](Cell_handle c) { return class_vertex(c); }, cells, rf.vertices))
        faces_.push_back(std::move(rf));
    }
  }

  // Do the cells c0, c1 (consecutive around edge vw) turn positively about v->w?
  bool turns_positively(Cell_handle c0, Cell_handle c1, Vertex_handle v, Vertex_handle w) const
  {
    Vertex_handle p, r;
    for(int i = 0; i < 4; ++i) {
      Vertex_handle x = c0->vertex(i);
      if(x == v || x == w) continue;
      if(c1->has_vertex(x)) p = x; else r = x;
    }
    return CGAL::orientation(v->point(), w->point(), r->point(), p->point()) == POSITIVE;
  }

  Cell_handle incident_cell_with_circumcenter(std::size_t site, const EPoint& p) const
  {
    std::vector<Cell_handle> cells;
    dt_.finite_incident_cells(handle_[site], std::back_inserter(cells));
    for(Cell_handle c : cells) {
      const EPoint cc = EK().construct_circumcenter_3_object()(epoint(c->vertex(0)->info()), epoint(c->vertex(1)->info()),
                                                              epoint(c->vertex(2)->info()), epoint(c->vertex(3)->info()));
      if(cc == p) return c;
    }
    return Cell_handle();
  }

  // ---- T-vertices -----------------------------------------------------------
  class Marked_grid
  {
  public:
    Marked_grid(const Vertex_registry_3<EK>& r, double h) : h_(h)
    {
      for(std::size_t v = 0; v < r.size(); ++v)
        if(r.marked[v]) cells_[key(r.coordinates[v])].push_back(int(v));
    }
    bool empty() const { return cells_.empty(); }
    template <class Fn>
    void for_each_near(const std::array<double, 3>& a, const std::array<double, 3>& b, const Fn& fn) const
    {
      if(cells_.empty()) return;
      long lo[3], hi[3];
      for(int i = 0; i < 3; ++i) {
        lo[i] = long(std::floor(std::min(a[i], b[i]) / h_)) - 1;
        hi[i] = long(std::floor(std::max(a[i], b[i]) / h_)) + 1;
      }
      for(long x = lo[0]; x <= hi[0]; ++x) for(long y = lo[1]; y <= hi[1]; ++y) for(long z = lo[2]; z <= hi[2]; ++z) {
        auto it = cells_.find(pack(x, y, z));
        if(it != cells_.end()) for(int v : it->second) fn(v);
      }
    }
  private:
    double h_;
    std::unordered_map<std::uint64_t, std::vector<int> > cells_;
    static std::uint64_t pack(long x, long y, long z)
    { return (std::uint64_t(x & 0x1fffff) << 42) | (std::uint64_t(y & 0x1fffff) << 21) | std::uint64_t(z & 0x1fffff); }
    std::uint64_t key(const std::array<double, 3>& p) const
    { return pack(long(std::floor(p[0] / h_)), long(std::floor(p[1] / h_)), long(std::floor(p[2] / h_))); }
  };

  // Mean site spacing: the cube root of the sites' bounding box volume per site.
  double site_spacing() const
  {
    const double n = std::max<double>(1.0, double(sites_.size()));
    if(dt_.number_of_vertices() == 0) return 1;
    Bbox_3 all = dt_.finite_vertices_begin()->point().bbox();
    for(auto v : dt_.finite_vertex_handles()) all += v->point().bbox();
    const double vol = (all.xmax() - all.xmin()) * (all.ymax() - all.ymin()) * (all.zmax() - all.zmin());
    return std::max(1e-300, std::cbrt(vol / n));
  }

  std::size_t insert_t_vertices(std::vector<int>& face, const Marked_grid& grid)
  {
    std::vector<int> out;
    std::size_t inserted = 0;
    const std::size_t n = face.size();
    for(std::size_t k = 0; k < n; ++k) {
      const int a = face[k], b = face[(k + 1) % n];
      out.push_back(a);
      std::vector<int> on_edge;
      grid.for_each_near(registry_.coordinates[a], registry_.coordinates[b], [&](int v) {
        if(v != a && v != b && strictly_inside_edge(a, v, b)) on_edge.push_back(v);
      });
      if(on_edge.empty()) continue;
      const EPoint A = this->exact_point(a);
      std::sort(on_edge.begin(), on_edge.end());
      on_edge.erase(std::unique(on_edge.begin(), on_edge.end()), on_edge.end());
      std::sort(on_edge.begin(), on_edge.end(), [&](int u, int w) {
        return CGAL::has_smaller_distance_to_point(A, this->exact_point(u), this->exact_point(w));
      });
      out.insert(out.end(), on_edge.begin(), on_edge.end());
      inserted += on_edge.size();
    }
    face.swap(out);
    return inserted;
  }

  bool strictly_inside_edge(int a, int v, int b)
  {
    const auto &pa = registry_.coordinates[a], &pb = registry_.coordinates[b], &pv = registry_.coordinates[v];
    for(int i = 0; i < 3; ++i) {   // cheap reject: outside the edge's box, with a slack far above the
      const double lo = std::min(pa[i], pb[i]), hi = std::max(pa[i], pb[i]);   // error of the rounded coordinates
      const double slack = 1e-9 * (hi - lo) + 1e-7 * spacing_ + 1e-12 * (std::abs(lo) + std::abs(hi)) + 1e-300;
      if(pv[i] < lo - slack || pv[i] > hi + slack) return false;
    }
    const EPoint A = this->exact_point(a), B = this->exact_point(b), V = this->exact_point(v);
    return CGAL::collinear(A, V, B) && CGAL::collinear_are_strictly_ordered_along_line(A, V, B);
  }

  template <class F>
  bool in_arena(const F& parallel) const { return internal::in_arena(threads, parallel); }

  // fn(0), ..., fn(n - 1), on `threads` threads: each writes its own output.
  template <class Fn>
  void for_each_index(std::size_t n, const Fn& fn, std::size_t grain = 1) const
  { internal::for_each_index(threads, n, fn, grain); }

  template <class F, class G>
  void run_both(const F& f, const G& g) const { internal::run_both(threads, f, g); }

  template <class Vector>
  void parallel_sort(Vector& v) const { internal::parallel_sort(threads, v); }

  Big_vector<int> merge_rounded_duplicates(double tol) const
  {
    const std::size_t n = registry_.size();
    Big_vector<int> rep(n);
    for(std::size_t i = 0; i < n; ++i) rep[i] = int(i);
    if(merge_mode == Merge::EDGES) return collapse_short_edges(rep, tol);
    if(merge_mode == Merge::EQUAL) return merge_equal_points(rep);
    std::unordered_map<Cell_index, std::vector<int>, Cell_index_hash> grid;
    auto cell = [&](double v) {     // a tolerance of 0 (exact merging) gives inf or 0/0: clamped
      const double c = std::floor(v / tol);
      if(!(c == c)) return std::int64_t(0);
      return c >= 0x1p62 ? std::int64_t(1) << 62 : c <= -0x1p62 ? -(std::int64_t(1) << 62) : std::int64_t(c);
    };
    auto key = [&](const std::array<double, 3>& p, int dx, int dy, int dz) {
      return Cell_index{{long(cell(p[0]) + dx), long(cell(p[1]) + dy), long(cell(p[2]) + dz)}};
    };
    // Only points with another point within tol can merge, and only with such a
    // point: find them by a sweep along a generic direction (points of one
    // model plane or lattice row share x, not this height), and run the grid on
    // them alone: the same representatives as the grid on all points.
    const auto& c = registry_.coordinates;
    Big_vector<std::pair<double, int> > by_h(n);
    double mag = 0;
    for(std::size_t i = 0; i < n; ++i) {
      by_h[i] = std::make_pair(c[i][0] + 0.7548776662466927 * c[i][1] + 0.5698402909980532 * c[i][2], int(i));
      mag = std::max(mag, std::abs(c[i][0]) + std::abs(c[i][1]) + std::abs(c[i][2]));
    }
    parallel_sort(by_h);
    const double window = 2.33 * tol + 1e-14 * mag;   // |dh| <= 2.3247 tol for points within tol, plus rounding
    std::vector<char> close(n, 0);
    for(std::size_t a = 0; a < n; ++a) {
      const auto& p = c[std::size_t(by_h[a].second)];
      for(std::size_t b = a + 1; b < n && by_h[b].first - by_h[a].first <= window; ++b) {
        const auto& q = c[std::size_t(by_h[b].second)];
        if(std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol && std::abs(p[2] - q[2]) <= tol)
          close[std::size_t(by_h[a].second)] = close[std::size_t(by_h[b].second)] = 1;
      }
    }
    for(std::size_t i = 0; i < n; ++i) {
      if(!close[i]) continue;
      const auto& p = registry_.coordinates[i];
      int found = -1;
      for(int dx = -1; dx <= 1 && found < 0; ++dx) for(int dy = -1; dy <= 1 && found < 0; ++dy) for(int dz = -1; dz <= 1 && found < 0; ++dz) {
        auto it = grid.find(key(p, dx, dy, dz));
        if(it == grid.end()) continue;
        for(int j : it->second) {
          const auto& q = registry_.coordinates[std::size_t(j)];
          if(std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol && std::abs(p[2] - q[2]) <= tol) { found = j; break; }
        }
      }
      if(found >= 0) rep[i] = found; else grid[key(p, 0, 0, 0)].push_back(int(i));
    }
    return rep;
  }

  // Points of equal coordinates as one (the lowest), in a hash of the coordinates.
  Big_vector<int> merge_equal_points(Big_vector<int>& rep) const
  {
    std::unordered_map<std::array<double, 3>, int, Point_hash> first;
    first.reserve(rep.size());
    for(std::size_t i = 0; i < rep.size(); ++i) rep[i] = first.emplace(registry_.coordinates[i], int(i)).first->second;
    return std::move(rep);
  }

  // The ends of the faces' edges within tol of each other as one (the lowest of each
  // group joined by such edges): contracting edges of convex cells keeps them cells;
  // merging two near points that share no edge could pinch faces into loops that
  // close no cell.
  Big_vector<int> collapse_short_edges(Big_vector<int>& rep, double tol) const
  {
    const auto& c = registry_.coordinates;
    auto find = [&](int i) {
      while(rep[std::size_t(i)] != i) { rep[std::size_t(i)] = rep[std::size_t(rep[std::size_t(i)])]; i = rep[std::size_t(i)]; }
      return i;
    };
    auto edge = [&](int a, int b) {
      const auto &p = c[std::size_t(a)], &q = c[std::size_t(b)];
      if(!(std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol && std::abs(p[2] - q[2]) <= tol)) return;
      const int ra = find(a), rb = find(b);
      if(ra != rb) rep[std::size_t(std::max(ra, rb))] = std::min(ra, rb);
    };
    auto loop = [&](const int* v, std::size_t n) { for(std::size_t k = 0; k < n; ++k) edge(v[k], v[(k + 1) % n]); };
    for(const Raw_face& f : faces_) loop(f.vertices.data(), f.vertices.size());
    for(std::size_t f = 0; f < flat_.size(); ++f) loop(&flat_.vertices[flat_.begin_of(f)], flat_.end[f] - flat_.begin_of(f));
    for(std::size_t i = 0; i < rep.size(); ++i) rep[i] = find(int(i));
    return std::move(rep);
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VORONOI_DUAL_BASE_3_H
