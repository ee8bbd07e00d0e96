// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_FOAM_FACE_CHECKS_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_FOAM_FACE_CHECKS_3_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

// OpenFOAM's view of faces under construction (checkMesh's face pyramid and skewness
// tests), on points given by index into `points`: to find the faces it would reject.

typedef std::array<double, 3> Foam_vec;

/// OpenFOAM's constants (doubleScalar.H).
const double foam_small = 1e-15;
const double foam_v_small = 1e-300;
const double foam_root_v_small = 1e-150;

struct Foam_face_geometry { Foam_vec centre, area; };

inline double foam_dot(const Foam_vec& a, const Foam_vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/// Centre and area vector of a face as OpenFOAM computes them
/// (primitiveMeshFaceCentresAndAreas.C): a triangle directly, a larger face by the
/// triangles fanned around the mean of its points. `face` holds indices into `points`.
template <class Points, class Indices>
Foam_face_geometry foam_face_geometry(const Points& points, const Indices& face)
{
  const std::size_t n = face.size();
  auto at = [&](std::size_t i) -> const auto& { return points[std::size_t(face[i])]; };
  Foam_face_geometry g{{{0, 0, 0}}, {{0, 0, 0}}};
  if(n == 3) {
    const auto &a = at(0), &b = at(1), &c = at(2);
    const Foam_vec u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, w{{c[0] - a[0], c[1] - a[1], c[2] - a[2]}};
    for(int k = 0; k < 3; ++k) g.centre[k] = (1.0 / 3.0) * (a[k] + b[k] + c[k]);
    g.area = {{0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]), 0.5 * (u[0] * w[1] - u[1] * w[0])}};
    return g;
  }
  Foam_vec mean{{0, 0, 0}};
  for(std::size_t i = 0; i < n; ++i) for(int k = 0; k < 3; ++k) mean[k] += at(i)[k];
  for(int k = 0; k < 3; ++k) mean[k] *= 1.0 / double(n);
  Foam_vec sum_n{{0, 0, 0}}, sum_ac{{0, 0, 0}};
  double sum_a = 0;
  for(std::size_t i = 0; i < n; ++i) {
    const auto &a = at(i), &b = at(i + 1 < n ? i + 1 : 0);
    const Foam_vec u{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}}, w{{mean[0] - a[0], mean[1] - a[1], mean[2] - a[2]}};
    const Foam_vec t{{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]}};
    const double m = std::sqrt(foam_dot(t, t));
    sum_a += m;
    for(int k = 0; k < 3; ++k) { sum_n[k] += t[k]; sum_ac[k] += m * (a[k] + b[k] + mean[k]); }
  }
  if(sum_a < foam_root_v_small) { g.centre = mean; return g; }
  for(int k = 0; k < 3; ++k) { g.centre[k] = (1.0 / (3.0 * sum_a)) * sum_ac[k]; g.area[k] = 0.5 * sum_n[k]; }
  return g;
}

/// The centre and volume of one cell as OpenFOAM computes them
/// (primitiveMeshCellCentresAndVols.C): the mean of its face centres estimates the
/// centre, and the pyramids from there to the faces, with their signed volumes, weigh
/// their centres. `g[i]` is the geometry of its face i, `owned[i]` whether the cell owns
/// that face (its area vector points out).
inline std::pair<Foam_vec, double> foam_cell_centre_and_volume(const std::vector<Foam_face_geometry>& g,
                                                               const std::vector<char>& owned)
{
  Foam_vec mean{{0, 0, 0}}, centre{{0, 0, 0}};
  for(const Foam_face_geometry& x : g) for(int k = 0; k < 3; ++k) mean[k] += x.centre[k];
  if(g.empty()) return {mean, 0.0};
  for(double& x : mean) x /= double(g.size());
  double volume = 0;
  for(std::size_t i = 0; i < g.size(); ++i) {
    const Foam_vec d{{g[i].centre[0] - mean[0], g[i].centre[1] - mean[1], g[i].centre[2] - mean[2]}};
    const double v = (owned[i] ? 1.0 : -1.0) * foam_dot(g[i].area, d);
    volume += v;
    for(int k = 0; k < 3; ++k) centre[k] += v * (0.75 * g[i].centre[k] + 0.25 * mean[k]);
  }
  if(!(std::abs(volume) > foam_v_small)) return {mean, volume / 3};
  for(double& x : centre) x /= volume;
  return {centre, volume / 3};
}

/// The centre alone (see foam_cell_centre_and_volume()).
inline Foam_vec foam_cell_centre(const std::vector<Foam_face_geometry>& g, const std::vector<char>& owned)
{
  return foam_cell_centre_and_volume(g, owned).first;
}

/// The centres and volumes of all cells, as foam_cell_centre_and_volume() computes
/// them, in two passes over the faces: `geometry(k)`, `owner(k)` and `neighbour(k)`
/// (negative on the boundary) of faces k < `n_faces`. Each cell sums its faces in
/// face order.
template <class Geometry, class Owner, class Neighbour>
void foam_cell_centres_and_volumes(std::size_t n_cells, std::size_t n_faces, const Geometry& geometry, const Owner& owner,
                                   const Neighbour& neighbour, std::vector<Foam_vec>& centre, std::vector<double>& volume)
{
  std::vector<Foam_vec> mean(n_cells, Foam_vec{{0, 0, 0}});
  std::vector<std::uint32_t> count(n_cells, 0);
  auto add_centre = [&](std::size_t c, const Foam_vec& x) {
    for(int k = 0; k < 3; ++k) mean[c][k] += x[k];
    ++count[c];
  };
  for(std::size_t f = 0; f < n_faces; ++f) {
    const Foam_face_geometry& g = geometry(f);
    add_centre(std::size_t(owner(f)), g.centre);
    if(neighbour(f) >= 0) add_centre(std::size_t(neighbour(f)), g.centre);
  }
  for(std::size_t c = 0; c < n_cells; ++c)
    if(count[c] > 0) for(double& x : mean[c]) x /= double(count[c]);
  centre.assign(n_cells, Foam_vec{{0, 0, 0}});
  volume.assign(n_cells, 0.0);
  auto add_pyramid = [&](std::size_t c, const Foam_face_geometry& g, double sign) {
    const Foam_vec d{{g.centre[0] - mean[c][0], g.centre[1] - mean[c][1], g.centre[2] - mean[c][2]}};
    const double v = sign * foam_dot(g.area, d);
    volume[c] += v;
    for(int k = 0; k < 3; ++k) centre[c][k] += v * (0.75 * g.centre[k] + 0.25 * mean[c][k]);
  };
  for(std::size_t f = 0; f < n_faces; ++f) {
    const Foam_face_geometry& g = geometry(f);
    add_pyramid(std::size_t(owner(f)), g, 1.0);
    if(neighbour(f) >= 0) add_pyramid(std::size_t(neighbour(f)), g, -1.0);
  }
  for(std::size_t c = 0; c < n_cells; ++c) {
    if(!(std::abs(volume[c]) > foam_v_small)) centre[c] = mean[c];
    else for(double& x : centre[c]) x /= volume[c];
    volume[c] /= 3;
  }
}

/// The centres of all cells (see foam_cell_centre()). `Face` has `vertices`, `owner` and
/// `neighbour` (negative on the boundary).
template <class Points, class Face>
std::vector<Foam_vec> foam_cell_centres(const Points& points, const std::vector<Face>& faces, std::size_t n_cells)
{
  std::vector<Foam_face_geometry> g;
  for(const Face& f : faces) g.push_back(foam_face_geometry(points, f.vertices));
  std::vector<Foam_vec> centre;
  std::vector<double> volume;
  foam_cell_centres_and_volumes(n_cells, faces.size(), [&](std::size_t k) -> const Foam_face_geometry& { return g[k]; },
                                [&](std::size_t k) { return faces[k].owner; },
                                [&](std::size_t k) { return std::ptrdiff_t(faces[k].neighbour); }, centre, volume);
  return centre;
}

// The face's reach from its centre along the unit direction `t`, at least `least`.
template <class Points, class Indices>
double foam_reach(const Points& points, const Indices& face, const Foam_vec& centre, const Foam_vec& t, double least)
{
  double reach = least;
  for(const auto v : face) {
    const auto& p = points[std::size_t(v)];
    const Foam_vec r{{p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]}};
    reach = std::max(reach, std::abs(foam_dot(t, r)));
  }
  return reach;
}

/// A boundary face passes when the pyramid from the cell centre has a positive
/// volume and the face centre's offset from the normal through the cell centre,
/// over the face's reach in that direction (at least 0.4 times the distance along
/// the normal), is at most `max_skewness`.
template <class Points, class Indices>
bool foam_boundary_face_ok(const Points& points, const Indices& face, const Foam_vec& cell, double max_skewness)
{
  const Foam_face_geometry g = foam_face_geometry(points, face);
  const Foam_vec d{{g.centre[0] - cell[0], g.centre[1] - cell[1], g.centre[2] - cell[2]}};
  const double a = std::sqrt(foam_dot(g.area, g.area));
  if(!(a > 0)) return false;
  const double normal = foam_dot(g.area, d) / a;
  if(!(normal > 0)) return false;
  Foam_vec t;
  for(int k = 0; k < 3; ++k) t[k] = d[k] - normal * g.area[k] / a;
  const double offset = std::sqrt(foam_dot(t, t));
  if(!(offset > 0)) return true;
  for(double& x : t) x /= offset;
  return offset <= max_skewness * foam_reach(points, face, g.centre, t, 0.4 * normal);
}

/// An internal face passes when the pyramids from both cell centres are positive
/// and the face centre's offset from the line through the cell centres, over the
/// face's reach in that direction (at least 0.2 times the distance between the
/// centres), is at most `max_skewness`.
template <class Points, class Indices>
bool foam_internal_face_ok(const Points& points, const Indices& face, const Foam_vec& own, const Foam_vec& nei,
                           double max_skewness)
{
  const Foam_face_geometry g = foam_face_geometry(points, face);
  const Foam_vec d{{nei[0] - own[0], nei[1] - own[1], nei[2] - own[2]}};
  const Foam_vec cpf{{g.centre[0] - own[0], g.centre[1] - own[1], g.centre[2] - own[2]}};
  const double sd = foam_dot(g.area, d), sc = foam_dot(g.area, cpf);
  if(!(sc > 0) || !(sd - sc > 0)) return false;
  Foam_vec sv;
  for(int k = 0; k < 3; ++k) sv[k] = cpf[k] - sc / sd * d[k];
  const double offset = std::sqrt(foam_dot(sv, sv));
  if(!(offset > 0)) return true;
  for(double& x : sv) x /= offset;
  return offset <= max_skewness * foam_reach(points, face, g.centre, sv, 0.2 * std::sqrt(foam_dot(d, d)));
}

/// Whether face f of `mesh` (a `Polyhedral_mesh_3`) passes checkMesh's face tests with the
/// cell centres `centre` (indexed by cell): internal or boundary as it is.
template <class Mesh, class Centres>
bool foam_face_ok(const Mesh& mesh, std::size_t f, const Centres& centre, double max_skewness)
{
  const Foam_vec& own = centre[mesh.owner[f]];
  return f < mesh.neighbour.size() ? foam_internal_face_ok(mesh.points, mesh.faces[f], own, centre[mesh.neighbour[f]], max_skewness)
                                   : foam_boundary_face_ok(mesh.points, mesh.faces[f], own, max_skewness);
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_FOAM_FACE_CHECKS_3_H
