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

#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <functional>
#include <map>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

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

  std::vector<std::array<double, 3> > coordinates;
  std::vector<char> marked;                 // may lie inside another face's edge

  /// `approx` is used as output coordinate of a new class vertex; `exact` is
  /// computed only when asked for (T-vertex tests).
  template <class ApproxFn, class ExactFn>
  int class_vertex(std::size_t cls, const ApproxFn& approx, const ExactFn& exact)
  {
    if(cls >= class_id_.size()) class_id_.resize(std::max(cls + 1, 2 * class_id_.size()), -1);
    if(class_id_[cls] >= 0) return class_id_[cls];
    const int id = new_vertex(approx(), false);
    class_id_[cls] = id;
    exact_of_class_[std::size_t(id)] = exact;
    return id;
  }

  int exact_vertex(const EPoint& p, bool mark)
  {
    Key key(p);
    auto it = exact_id_.lower_bound(key);
    if(it != exact_id_.end() && !Less()(key, it->first)) { if(mark) marked[it->second] = 1; return it->second; }
    const int id = new_vertex({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}}, mark);
    exact_id_.emplace_hint(it, std::move(key), id);
    has_exact_[std::size_t(id)] = 1;
    exact_points_[std::size_t(id)] = p;
    return id;
  }

  /// A vertex made by three independent planes, `key` their global names
  /// (sorted): the same key is the same point, found without any exact
  /// comparison; a new key is looked up exactly (a point on more than three
  /// planes has several keys). Same ids as `exact_vertex(p, mark)`.
  int plane_vertex(const std::array<std::uint64_t, 3>& key, const EPoint& p, bool mark)
  {
    auto it = plane_id_.find(key);
    if(it != plane_id_.end()) { if(mark) marked[std::size_t(it->second)] = 1; return it->second; }
    const int id = exact_vertex(p, mark);
    plane_id_.emplace(key, id);
    return id;
  }

  EPoint exact_point(int id)
  {
    const std::size_t i = std::size_t(id);
    if(has_exact_[i]) return exact_points_[i];
    EPoint p = exact_of_class_[i]();
    has_exact_[i] = 1;
    exact_points_[i] = p;
    return p;
  }

  std::size_t size() const { return coordinates.size(); }

private:
  struct Key_hash
  {
    std::size_t operator()(const std::array<std::uint64_t, 3>& k) const
    { return std::size_t(k[0] * 0x9E3779B97F4A7C15ull ^ k[1] * 0xC2B2AE3D27D4EB4Full ^ k[2] * 0x165667B19E3779F9ull); }
  };
  std::vector<int> class_id_;                                  // class -> id, -1 if none yet
  std::map<Key, int, Less> exact_id_;
  std::unordered_map<std::array<std::uint64_t, 3>, int, Key_hash> plane_id_;
  std::vector<char> has_exact_;                                // per id: exact_points_[id] is set
  std::vector<EPoint> exact_points_;
  std::vector<std::function<EPoint()> > exact_of_class_;      // per id of a class vertex

  int new_vertex(const std::array<double, 3>& p, bool mark)
  {
    coordinates.push_back(p);
    marked.push_back(mark);
    has_exact_.push_back(0);
    exact_points_.emplace_back();
    exact_of_class_.emplace_back();
    return int(coordinates.size()) - 1;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VERTEX_REGISTRY_3_H
