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

#include <array>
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

  struct Less
  {
    bool operator()(const EPoint& a, const EPoint& b) const { return CGAL::compare_xyz(a, b) == SMALLER; }
  };

  std::vector<std::array<double, 3> > coordinates;
  std::vector<char> marked;                 // may lie inside another face's edge

  /// `approx` is used as output coordinate of a new class vertex; `exact` is
  /// computed only when asked for (T-vertex tests).
  template <class ApproxFn, class ExactFn>
  int class_vertex(std::size_t cls, const ApproxFn& approx, const ExactFn& exact)
  {
    auto it = class_id_.find(cls);
    if(it != class_id_.end()) return it->second;
    const int id = new_vertex(approx(), false);
    class_id_.emplace(cls, id);
    exact_of_class_.emplace(id, exact);
    return id;
  }

  int exact_vertex(const EPoint& p, bool mark)
  {
    auto it = exact_id_.find(p);
    if(it != exact_id_.end()) { if(mark) marked[it->second] = 1; return it->second; }
    const int id = new_vertex({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}}, mark);
    exact_id_.emplace(p, id);
    exact_points_.emplace(id, p);
    return id;
  }

  EPoint exact_point(int id)
  {
    auto it = exact_points_.find(id);
    if(it != exact_points_.end()) return it->second;
    auto c = exact_of_class_.find(id);
    EPoint p = c->second();
    exact_points_.emplace(id, p);
    return p;
  }

  std::size_t size() const { return coordinates.size(); }

private:
  std::unordered_map<std::size_t, int> class_id_;
  std::map<EPoint, int, Less> exact_id_;
  std::unordered_map<int, EPoint> exact_points_;
  std::unordered_map<int, std::function<EPoint()> > exact_of_class_;

  int new_vertex(const std::array<double, 3>& p, bool mark)
  {
    coordinates.push_back(p);
    marked.push_back(mark);
    return int(coordinates.size()) - 1;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_VERTEX_REGISTRY_3_H
