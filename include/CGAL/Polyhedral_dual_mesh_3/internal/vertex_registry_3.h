// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VERTEX_REGISTRY_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VERTEX_REGISTRY_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/huge_page_allocator.h>

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <map>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Evaluates a lazy object exactly (a no-op for other kernels): its interval,
/// hence its rounded coordinates, are then the tightest, whatever was done with
/// it before, and on any thread.
template <class T>
auto make_exact(const T& x) -> decltype(CGAL::exact(x), void()) { CGAL::exact(x); }
inline void make_exact(...) {}

/// The name of a vertex made by three independent planes through a site s: a
/// bisector of s and a site x contributes the sites s and x, any other plane
/// its own name. A vertex on bisectors is the point of the other planes
/// equidistant to those sites, so it gets the same name from each of them
/// (from s's cell, x's and y's for a vertex on a model face and the bisectors
/// of s, x and s, y): it is looked up without any exact construction.
class Vertex_key
{
public:
  void add_site(std::size_t s) { add(std::uint64_t(s) << 2); }
  /// `tag` in 1..3 tells the kinds of plane apart.
  void add_plane(std::uint64_t name, unsigned tag) { add(name << 2 | tag); }
  std::array<std::uint64_t, 4> key() const
  {
    std::array<std::uint64_t, 4> k = items_;
    std::sort(k.begin(), k.begin() + n_);
    return k;
  }

private:
  std::array<std::uint64_t, 4> items_{{~std::uint64_t(0), ~std::uint64_t(0), ~std::uint64_t(0), ~std::uint64_t(0)}};
  int n_ = 0;      // at most 4: the site, and one item per plane
  void add(std::uint64_t item)
  {
    if(std::find(items_.begin(), items_.begin() + n_, item) == items_.begin() + n_) items_[std::size_t(n_++)] = item;
  }
};

/// Numbers the mesh vertices. A Voronoi vertex is named by its class of
/// cospherical Delaunay cells (no construction needed); any other vertex (on a
/// model plane or a cut plane) by its exact point, compared exactly.
template <class EK>
class Vertex_registry_3
{
public:
  typedef typename EK::Point_3 EPoint;

  typedef typename EK::FT FT;

  /// An exact point and its height along a fixed generic direction: distinct
  /// points are ordered by the height's interval almost always, so that points on
  /// one axis-aligned plane (equal x) need no exact evaluation to be told apart.
  /// The order is exact: by the height, then lexicographically.
  struct Key
  {
    EPoint point;
    FT height;
    std::pair<double, double> interval;
    explicit Key(const EPoint& p)
      : point(p), height(p.x() + p.y() * FT(0.7548776662466927) + p.z() * FT(0.5698402909980532)),
        interval(CGAL::to_interval(height)) {}
  };
  struct Less
  {
    bool operator()(const Key& a, const Key& b) const
    {
      if(a.interval.second < b.interval.first) return true;
      if(b.interval.second < a.interval.first) return false;
      const Comparison_result c = CGAL::compare(a.height, b.height);
      if(c != EQUAL) return c == SMALLER;
      return CGAL::compare_xyz(a.point, b.point) == SMALLER;
    }
  };

  Big_vector<std::array<double, 3> > coordinates;
  Big_vector<char> marked;                  // may lie inside another face's edge

  /// `approx()` is the output coordinate of a new vertex of class `cls`; its
  /// exact point is computed only when asked for (T-vertex tests).
  template <class ApproxFn>
  int class_vertex(std::size_t cls, const ApproxFn& approx)
  {
    if(cls >= class_id_.size()) class_id_.resize(std::max(cls + 1, 2 * class_id_.size()), -1);
    if(class_id_[cls] >= 0) return class_id_[cls];
    const int id = new_vertex(approx(), false, cls);
    class_id_[cls] = id;
    return id;
  }

  /// Makes room for `count` class vertices (of classes below `n_classes`) after
  /// the vertices so far and returns the first id; `set_class_vertex()` then
  /// fills each, on any thread. `class_vertex()` never grows its table after
  /// this: threads may read `class_id()` while one thread numbers other vertices.
  std::size_t add_class_slots(std::size_t count, std::size_t n_classes)
  {
    const std::size_t first = coordinates.size();
    if(class_id_.size() < n_classes) {
      class_id_.reserve(n_classes);     // exactly: a few more classes must not double the tables
      class_id_.resize(n_classes, -1);
    }
    reserve(first + count);
    coordinates.resize(first + count);
    marked.resize(first + count, 0);
    source_.resize(first + count);
    return first;
  }

  void set_class_vertex(std::size_t id, std::size_t cls, const std::array<double, 3>& p)
  {
    class_id_[cls] = int(id);
    source_[id] = cls;
    coordinates[id] = p;
  }

  /// The id of class `cls`, -1 if it has none yet.
  int class_id(std::size_t cls) const { return cls < class_id_.size() ? class_id_[cls] : -1; }

  int exact_vertex(const EPoint& p, bool mark)
  {
    Key key(p);
    auto it = exact_id_.lower_bound(key);
    if(it != exact_id_.end() && !Less()(key, it->first)) { if(mark) marked[it->second] = 1; return it->second; }
    const int id = new_vertex(rounded(p), mark, STORED | exact_store_.size());
    exact_store_.push_back(p);
    exact_id_.emplace_hint(it, std::move(key), id);
    return id;
  }

  /// A vertex made by three independent planes, named by `key` (see
  /// `Vertex_key`): the same key is the same point, found without any exact
  /// comparison; a new key is looked up exactly (a point on more than three
  /// planes has several keys). Same ids as `exact_vertex(p, mark)`.
  int plane_vertex(const std::array<std::uint64_t, 4>& key, const EPoint& p, bool mark)
  {
    auto it = plane_id_.find(key);
    if(it != plane_id_.end()) { if(mark) marked[std::size_t(it->second)] = 1; return it->second; }
    const int id = exact_vertex(p, mark);
    plane_id_.emplace(key, id);
    return id;
  }

  /// The exact point of vertex `id`; `exact_of_class(cls)` gives that of a class
  /// vertex (computed once, then kept).
  template <class ExactOfClass>
  EPoint exact_point(int id, const ExactOfClass& exact_of_class)
  {
    std::size_t& src = source_[std::size_t(id)];
    if(!(src & STORED)) {
      exact_store_.push_back(exact_of_class(src));
      src = STORED | (exact_store_.size() - 1);
    }
    return exact_store_[src & ~STORED];
  }

  std::size_t size() const { return coordinates.size(); }
  void reserve(std::size_t n) { coordinates.reserve(n); marked.reserve(n); source_.reserve(n); }

private:
  struct Key_hash
  {
    std::size_t operator()(const std::array<std::uint64_t, 4>& k) const
    { return std::size_t(k[0] * 0x9E3779B97F4A7C15ull ^ k[1] * 0xC2B2AE3D27D4EB4Full ^ k[2] * 0x165667B19E3779F9ull ^ k[3] * 0x27D4EB2F165667C5ull); }
  };
  static constexpr std::size_t STORED = std::size_t(1) << (8 * sizeof(std::size_t) - 1);
  Big_vector<int> class_id_;                                   // class -> id, -1 if none yet
  std::map<Key, int, Less> exact_id_;
  std::unordered_map<std::array<std::uint64_t, 4>, int, Key_hash> plane_id_;
  Big_vector<std::size_t> source_;     // per id: STORED | index into exact_store_, or its class
  std::vector<EPoint> exact_store_;

  // The output coordinates of a new exact vertex, within a relative 1e-12 of its
  // exact point: its interval's midpoint when that is tight enough, else its
  // exact point rounded (`to_double` alone only promises a relative 1e-5).
  std::array<double, 3> rounded(const EPoint& p) const
  {
    const std::array<std::pair<double, double>, 3> i{{CGAL::to_interval(p.x()), CGAL::to_interval(p.y()), CGAL::to_interval(p.z())}};
    std::array<double, 3> mid;
    bool tight = true;
    for(int k = 0; k < 3; ++k) {
      mid[k] = 0.5 * (i[k].first + i[k].second);
      tight = tight && i[k].second - i[k].first <= 1e-12 * std::abs(mid[k]);
    }
    if(tight) return mid;
    make_exact(p);
    return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
  }

  int new_vertex(const std::array<double, 3>& p, bool mark, std::size_t source)
  {
    coordinates.push_back(p);
    marked.push_back(mark);
    source_.push_back(source);
    return int(coordinates.size()) - 1;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VERTEX_REGISTRY_3_H
