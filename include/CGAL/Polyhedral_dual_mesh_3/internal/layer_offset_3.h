// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_OFFSET_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_OFFSET_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// The faces around a vertex that bend by less than the feature angle, grouped: their
/// weighted mean unit normal, and the distance the layers move their plane (the layer
/// thickness for a layered patch, 0 for a patch the layers end against).
struct Layer_normal_cluster
{
  Vec3 sum = {{0, 0, 0}};
  Vec3 unit = {{0, 0, 0}};
  double target = 0;
  bool layered = false;
};

/// Groups the unit `normals` (with `weights`, e.g. the faces' angles at the vertex) by
/// angle: a normal joins the first group of the same `layered` flag whose mean is within
/// the angle of cosine `cos_angle`, else starts a group. Exactly equal normals make an
/// exactly equal mean (the offset of an axis-aligned model stays exactly planar).
inline std::vector<Layer_normal_cluster> cluster_normals(const std::vector<Vec3>& normals, const std::vector<double>& weights,
                                                         const std::vector<char>& layered, double cos_angle,
                                                         double thickness)
{
  std::vector<Layer_normal_cluster> groups;
  for(std::size_t i = 0; i < normals.size(); ++i) {
    Layer_normal_cluster* home = nullptr;
    for(Layer_normal_cluster& g : groups)
      if(g.layered == bool(layered[i]) && dot(g.unit, normals[i]) >= cos_angle) { home = &g; break; }
    if(home == nullptr) {
      groups.emplace_back();
      home = &groups.back();
      home->layered = layered[i] != 0;
      home->target = home->layered ? thickness : 0.0;
    }
    home->sum = home->sum + weights[i] * normals[i];
    const double n = norm(home->sum);
    if(n > 0) home->unit = (1.0 / n) * home->sum;
  }
  return groups;
}

/// The displacement d with d . n_g = target_g for every group g: the point where the
/// groups' planes, each moved by its target, meet. One to three groups in closed form
/// (exact for axis-aligned normals), more by least squares of minimal norm; it is scaled
/// down to length `cap` at most (a very sharp edge).
inline Vec3 plane_offset(const std::vector<Layer_normal_cluster>& g, double cap)
{
  Vec3 d = {{0, 0, 0}};
  if(g.size() == 1) d = g[0].target * g[0].unit;
  else if(g.size() == 2) {
    const double c = dot(g[0].unit, g[1].unit), s = 1 - c * c;
    if(s > 1e-6)
      d = ((g[0].target - c * g[1].target) / s) * g[0].unit + ((g[1].target - c * g[0].target) / s) * g[1].unit;
    else d = (0.5 * (g[0].target + g[1].target)) * g[0].unit;
  }
  bool solved = g.size() <= 2;
  if(g.size() == 3) {
    const Vec3 a = cross(g[1].unit, g[2].unit), b = cross(g[2].unit, g[0].unit), c = cross(g[0].unit, g[1].unit);
    const double det = dot(g[0].unit, a);
    if(std::abs(det) > 1e-3) {
      d = (1.0 / det) * (g[0].target * a + g[1].target * b + g[2].target * c);
      solved = true;
    }
  }
  if(!solved) {
    Eigen::MatrixXd A(g.size(), 3);
    Eigen::VectorXd t(g.size());
    for(std::size_t i = 0; i < g.size(); ++i) {
      for(int k = 0; k < 3; ++k) A(Eigen::Index(i), k) = g[i].unit[std::size_t(k)];
      t(Eigen::Index(i)) = g[i].target;
    }
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeThinU | Eigen::ComputeThinV);
    svd.setThreshold(0.05);
    const Eigen::Vector3d x = svd.solve(t);
    d = {{x(0), x(1), x(2)}};
  }
  const double length = norm(d);
  if(length > cap) d = (cap / length) * d;
  return d;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_LAYER_OFFSET_3_H
