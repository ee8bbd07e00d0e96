// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BALL_GRID_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BALL_GRID_3_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// A cell of a grid: its integer coordinates.
typedef std::array<long, 3> Cell_index;

/// A hash of a cell's coordinates, for hash tables keyed by the whole cell (the
/// coordinates mixed one after another: an xor of their products would give
/// (x, 1, -z) and (x, -1, z) the same value, cells a few apart).
struct Cell_index_hash
{
  std::size_t operator()(const Cell_index& c) const
  {
    std::uint64_t h = std::uint64_t(c[0]) * 0x9E3779B97F4A7C15ull;
    h = (h ^ (h >> 29)) + std::uint64_t(c[1]) * 0xC2B2AE3D27D4EB4Full;
    h = (h ^ (h >> 32)) + std::uint64_t(c[2]) * 0x165667B19E3779F9ull;
    return std::size_t(h ^ (h >> 29));
  }
};

// The ids of each occupied cell of a hash grid, by the cell: open addressing (linear
// probing, at most half full) into lists of ids, the queries' inner loop.
class Grid_cells
{
public:
  typedef std::array<double, 3> Vec;

  static long index(double x, double cell) { return long(std::floor(x / cell)); }
  static Cell_index cell_of(const Vec& p, double cell) { return {{index(p[0], cell), index(p[1], cell), index(p[2], cell)}}; }

  // The ids of the cells (of side `cell`) that the box of half side `range` around p
  // meets, until pred(id) holds (true then): cells in lexicographic order, ids in
  // the order they were added.
  template <class Pred>
  bool visit(const Vec& p, double cell, double range, const Pred& pred) const
  {
    if(empty()) return false;
    long lo[3], hi[3];
    for(int a = 0; a < 3; ++a) { lo[a] = index(p[a] - range, cell); hi[a] = index(p[a] + range, cell); }
    for(long x = lo[0]; x <= hi[0]; ++x) for(long y = lo[1]; y <= hi[1]; ++y) for(long z = lo[2]; z <= hi[2]; ++z) {
      if(const std::vector<int>* ids = find({{x, y, z}}))
        for(int b : *ids) if(pred(b)) return true;
    }
    return false;
  }

  bool empty() const { return lists_.empty(); }
  std::vector<int>& operator[](const Cell_index& c)
  {
    if(2 * (lists_.size() + 1) > slots_.size()) grow();
    std::size_t i = home(c);
    for(; slots_[i].list >= 0; i = (i + 1) & mask_)
      if(same(slots_[i].cell, c)) return lists_[std::size_t(slots_[i].list)];
    slots_[i] = {c, int(lists_.size())};
    lists_.emplace_back();
    return lists_.back();
  }
  const std::vector<int>* find(const Cell_index& c) const
  {
    if(slots_.empty()) return nullptr;
    for(std::size_t i = home(c); slots_[i].list >= 0; i = (i + 1) & mask_)
      if(same(slots_[i].cell, c)) return &lists_[std::size_t(slots_[i].list)];
    return nullptr;
  }
private:
  struct Slot { Cell_index cell; int list; };
  // written out: std::array's == is a call to memcmp, in the innermost loop of the queries
  static bool same(const Cell_index& a, const Cell_index& b) { return a[0] == b[0] && a[1] == b[1] && a[2] == b[2]; }
  std::vector<Slot> slots_;
  std::vector<std::vector<int> > lists_;
  std::size_t mask_ = 0;
  int shift_ = 64;
  std::size_t home(const Cell_index& c) const { return std::size_t((std::uint64_t(Cell_index_hash()(c)) * 0x9E3779B97F4A7C15ull) >> shift_); }
  void grow()
  {
    const std::size_t n = std::max<std::size_t>(64, 2 * slots_.size());
    std::vector<Slot> old(n, Slot{{{0, 0, 0}}, -1});
    old.swap(slots_);
    mask_ = n - 1;
    shift_ = 64;
    for(std::size_t m = n; m > 1; m >>= 1) --shift_;
    for(const Slot& o : old) {
      if(o.list < 0) continue;
      std::size_t i = home(o.cell);
      while(slots_[i].list >= 0) i = (i + 1) & mask_;
      slots_[i] = o;
    }
  }
};

/// Balls (or points: radius 0) of a graded sample, for the query "every ball within
/// `reach` of p" (|p - c| < r + reach). Balls are kept by radius class: class L
/// holds the radii in (R / 2^(L+1), R / 2^L] (R the largest, the last class also the
/// smaller ones), each class in hash grids of cells 2 R / 2^L (twice its largest
/// radius), twice that, ... up to 2R. A query looks, per class, at the cells that its
/// box (p within r + reach) meets in the finest grid whose cells are as large as
/// that reach: 27 cells at most (below 2R), and a fine ball is found among its peers, not among
/// every ball of a coarse cell. Each ball is also listed in every cell of its class
/// that its sphere's box meets: "which balls may contain p" is then one cell per
/// class.
class Ball_grid
{
public:
  typedef std::array<double, 3> Vec;

  explicit Ball_grid(double largest_radius) : R_(largest_radius) {}

  void insert(int id, const Vec& c, double r = 0)
  {
    const int L = radius_class(r);
    Class& k = classes_[std::size_t(L)];
    k.grids.resize(std::size_t(L) + 1);
    for(int j = 0; j <= L; ++j) k.grids[std::size_t(j)][Grid_cells::cell_of(c, cell_size(L, j))].push_back(id);
    const double cell = cell_size(L, 0);      // and in every cell of the class that the box of its sphere meets
    auto at = [cell](double x) { return Grid_cells::index(x, cell); };
    for(long x = at(c[0] - r); x <= at(c[0] + r); ++x)
      for(long y = at(c[1] - r); y <= at(c[1] + r); ++y)
        for(long z = at(c[2] - r); z <= at(c[2] + r); ++z) k.cover[{{x, y, z}}].push_back(id);
    k.used = true;
  }

  /// Calls fn(id) for every ball within `reach` of p (and maybe a few more).
  template <class Fn>
  void for_each_near(const Vec& p, double reach, const Fn& fn) const
  {
    any_near(p, reach, [&](int id) { fn(id); return false; });
  }

  /// Whether `pred(id)` holds for a ball within `reach` of p (or one of the few more):
  /// the same visit, stopped at the first ball for which it does.
  template <class Pred>
  bool any_near(const Vec& p, double reach, const Pred& pred) const
  {
    for(int L = 0; L < levels; ++L) {
      const Class& k = classes_[std::size_t(L)];
      if(!k.used) continue;
      const double range = R_ / double(1 << L) + reach;
      int j = 0;
      while(j < L && range > cell_size(L, j)) ++j;
      if(k.grids[std::size_t(j)].visit(p, cell_size(L, j), range, pred)) return true;
    }
    return false;
  }

  /// Whether `pred(id)` holds for a ball whose sphere's box contains p: the query at
  /// reach 0 for a `pred` that holds only inside a ball (|p - c| < r at most), one
  /// cell per class.
  template <class Pred>
  bool any_containing(const Vec& p, const Pred& pred) const
  {
    for(int L = 0; L < levels; ++L) {
      const Class& k = classes_[std::size_t(L)];
      if(!k.used) continue;
      if(const std::vector<int>* ids = k.cover.find(Grid_cells::cell_of(p, cell_size(L, 0))))
        for(int b : *ids) if(pred(b)) return true;
    }
    return false;
  }

private:
  static constexpr int levels = 8;

  struct Class
  {
    std::vector<Grid_cells> grids;     // by the centres, in cells 2 R / 2^L, twice that, ..., 2R
    Grid_cells cover;                  // by the cells (2 R / 2^L) that each sphere's box meets
    bool used = false;
  };
  double R_;
  std::array<Class, levels> classes_;

  int radius_class(double r) const
  {
    if(!(r > 0) || !(R_ > 0)) return levels - 1;
    return std::max(0, std::min(levels - 1, int(std::floor(std::log2(R_ / r)))));
  }
  double cell_size(int L, int j) const { return 2 * R_ / double(1 << (L - j)); }     // j = 0 ... L

};

/// Points in a hash grid of one cell size, for the query "the points within `reach`
/// of p" where reach is about the cell size: the few cells around p.
class Point_grid
{
public:
  typedef std::array<double, 3> Vec;

  explicit Point_grid(double cell) : cell_(cell) {}
  void insert(int id, const Vec& p) { cells_[Grid_cells::cell_of(p, cell_)].push_back(id); }

  /// Whether `pred(id)` holds for a point within `reach` of p (or one of a few more),
  /// stopped at the first: the cells in lexicographic order, each one's points in the
  /// order they were inserted.
  template <class Pred>
  bool any_near(const Vec& p, double reach, const Pred& pred) const { return cells_.visit(p, cell_, reach, pred); }

private:
  double cell_;
  Grid_cells cells_;
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BALL_GRID_3_H
