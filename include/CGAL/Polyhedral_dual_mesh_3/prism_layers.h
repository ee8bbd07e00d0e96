// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_PRISM_LAYERS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_PRISM_LAYERS_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/layer_fan_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/layer_offset_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/layer_surface_map_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief The polygonal prism layers to grow on the walls (the paper's Procedure I).

Layer `k` (0 at the wall) is `first_thickness * growth^k` thick; the layers together are
`total_layer_thickness()` thick.
*/
struct Prism_layer_parameters
{
  std::size_t layers = 0;          ///< number of layers (0: none)
  double first_thickness = 0;      ///< thickness of the layer on the wall
  double growth = 1.2;             ///< ratio of a layer's thickness to the one below it
  /// the patches that get layers; empty: every patch but those whose name contains inlet,
  /// outlet, farfield or symmetry (any case), where the layers end against the patch
  std::vector<std::string> patches;
  double feature_angle = 30;       ///< degrees: faces bending more than this meet at a sharp edge
};

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief What `add_prism_layers()` built, measured on the mesh it returns.
*/
struct Prism_layer_statistics
{
  std::size_t layer_cells = 0;        ///< cells in the layers
  std::size_t wall_faces = 0;         ///< faces of the walls under the layers
  std::size_t shrunk_points = 0;      ///< points of the inner surface moved less than the layers' thickness (narrow places)
  std::size_t fanned_points = 0;      ///< points of planar walls whose move fans out round a sharp edge or corner (layers thicker than the walls' triangles near it)
  std::size_t shrunk_faces = 0;       ///< wall faces whose first layer is thinner than 95% of `first_thickness`
  double smallest_shrink = 1;         ///< the smallest first-layer thickness over `first_thickness`
  double min_first_thickness = 0, max_first_thickness = 0, mean_first_thickness = 0;  ///< from a wall face's plane to the centre of the face over it
  double max_aspect_ratio = 0;        ///< over the first layer: the square root of the wall face's area over its thickness
  std::vector<std::string> patch_names;  ///< the patches with layers
  std::vector<double> coverage;          ///< per patch of `patch_names`: the fraction of its area under all the layers
  std::size_t wall_triangles = 0;        ///< triangles of the walls the layers grew from (`polyhedral_dual_mesh_with_prism_layers_3()`)
  bool planar_core = false;              ///< the core is the planar pipeline's (else the dual of a TetGen mesh)
};

/// The thickness of all the layers together.
inline double total_layer_thickness(const Prism_layer_parameters& p)
{
  double total = 0, t = p.first_thickness;
  for(std::size_t k = 0; k < p.layers; ++k, t *= p.growth) total += t;
  return total;
}

/// The first layer's thickness that makes the layers together a quarter of the cell size `h`.
inline double default_first_thickness(const Prism_layer_parameters& p, double h)
{
  Prism_layer_parameters unit = p;
  unit.first_thickness = 1;
  const double sum = total_layer_thickness(unit);
  return sum > 0 ? 0.25 * h / sum : 0;
}

/// Whether a patch named `name` gets layers unless the patches are named: not an inlet,
/// outlet, far field or symmetry plane.
inline bool is_layered_by_default(const std::string& name)
{
  const std::string n = IO::internal::to_lower(name);
  for(const char* open : {"inlet", "outlet", "farfield", "symmetry"})
    if(n.find(open) != std::string::npos) return false;
  return true;
}

/// One flag per patch of `s`: 1 where the layers grow. Throws `std::invalid_argument` for a
/// patch name in `p.patches` that `s` does not have.
inline std::vector<char> layered_patches(const Triangle_surface_3& s, const Prism_layer_parameters& p)
{
  std::vector<char> layered(s.patch_names.size(), 0);
  for(std::size_t i = 0; i < s.patch_names.size(); ++i)
    layered[i] = p.patches.empty() ? char(is_layered_by_default(s.patch_names[i])) : 0;
  for(const std::string& name : p.patches) {
    auto it = std::find(s.patch_names.begin(), s.patch_names.end(), name);
    if(it == s.patch_names.end()) {
      std::string known;
      for(const std::string& n : s.patch_names) known += (known.empty() ? "" : ", ") + n;
      throw std::invalid_argument("prism layers: the model has no patch named '" + name + "' (its patches: " + known + ")");
    }
    layered[std::size_t(it - s.patch_names.begin())] = 1;
  }
  return layered;
}

namespace internal {

/// The triangles around each vertex of `s`, with the triangle's angle there.
inline Vertex_triangle_angles triangles_around_vertices(const Triangle_surface_3& s)
{
  Vertex_triangle_angles around(s.points.size());
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    for(std::size_t k = 0; k < 3; ++k) {
      const Vec3& o = s.points[s.triangles[t][k]];
      const double angle = angle_degrees(s.points[s.triangles[t][(k + 1) % 3]] - o, s.points[s.triangles[t][(k + 2) % 3]] - o);
      around[s.triangles[t][k]].push_back(std::make_pair(t, angle));
    }
  return around;
}

inline void check_single_region(const Triangle_surface_3& s)
{
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for(const std::array<std::size_t, 3>& t : s.triangles)
    for(std::size_t k = 0; k < 3; ++k) ++uses[std::make_pair(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]))];
  std::size_t shared = 0;
  for(const auto& u : uses) shared += u.second > 2;
  if(shared > 0)
    throw std::invalid_argument("prism layers: the model has internal surfaces (" + std::to_string(shared)
                                + " edges of more than two triangles); layers in models of several regions are not "
                                  "implemented yet");
}

/// The distance from point `v` of `s` along `-d` (into the solid) to the first triangle not
/// around `v`; -1 if the ray leaves through none.
template <class Tree>
double inward_gap(const Tree& tree, const Triangle_surface_3& s, const std::vector<Epick::Triangle_3>& triangles,
                  const Vertex_triangle_angles& around, std::size_t v, const Vec3& d)
{
  const Vec3& p = s.points[v];
  const Epick::Ray_3 ray(Epick::Point_3(p[0], p[1], p[2]), Epick::Vector_3(-d[0], -d[1], -d[2]));
  const Vec3 u = (-1.0 / norm(d)) * d;
  auto skip = [&](typename std::vector<Epick::Triangle_3>::const_iterator it) {
    const std::size_t t = std::size_t(it - triangles.begin());
    for(const auto& ta : around[v]) if(ta.first == t) return true;
    return std::abs(dot(triangle_unit_normal(s, t), u)) < 1e-9;   // the ray runs along its plane (a patch the layers end at)
  };
  const auto hit = tree.first_intersection(ray, skip);
  if(!hit) return -1;
  const Epick::Point_3* q = boost::get<Epick::Point_3>(&hit->first);
  if(q == nullptr) return 0;
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(*q, ray.source())));
}

/// Per point of `s`, the factor (at most 1) of the layers' thickness that fits: 45% of the
/// gap to the opposite wall over the displacement, then limited to grow by at most 1 per two
/// thicknesses of distance, so the layers narrow smoothly.
inline std::vector<double> layer_shrink_factors(const Triangle_surface_3& s, const Vertex_triangle_angles& around,
                                                const std::vector<Vec3>& displacement, double thickness)
{
  typedef AABB_tree<AABB_traits<Epick, AABB_triangle_primitive<Epick, std::vector<Epick::Triangle_3>::const_iterator> > > Tree;
  std::vector<Epick::Triangle_3> triangles;
  for(const std::array<std::size_t, 3>& t : s.triangles) {
    auto P = [&](std::size_t v) { return Epick::Point_3(s.points[v][0], s.points[v][1], s.points[v][2]); };
    triangles.push_back(Epick::Triangle_3(P(t[0]), P(t[1]), P(t[2])));
  }
  Tree tree(triangles.begin(), triangles.end());
  std::vector<double> factor(s.points.size(), 1.0);
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    const double length = norm(displacement[v]);
    if(length == 0) continue;
    const double gap = inward_gap(tree, s, triangles, around, v, displacement[v]);
    if(gap >= 0) factor[v] = std::min(1.0, 0.45 * gap / length);
  }
  for(int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for(const std::array<std::size_t, 3>& t : s.triangles)
      for(std::size_t k = 0; k < 3; ++k) {
        const std::size_t a = t[k], b = t[(k + 1) % 3];
        const double slope = norm(s.points[a] - s.points[b]) / (2 * thickness);
        if(factor[a] > factor[b] + slope) { factor[a] = factor[b] + slope; changed = true; }
        if(factor[b] > factor[a] + slope) { factor[b] = factor[a] + slope; changed = true; }
      }
    if(!changed) break;
  }
  return factor;
}

/// Where the walls are smooth (`smooth`: one group of layered triangles around the point),
/// the displacements' directions are averaged with the neighbours' a few times, their length
/// kept: on a finely curved or noisy surface the triangles' normals turn faster than the
/// layers are thick, and the moved triangles would fold.
inline void smooth_displacements(const Triangle_surface_3& s, const std::vector<char>& smooth,
                                 std::vector<Vec3>& displacement, double thickness)
{
  std::vector<std::vector<std::size_t> > neighbours(s.points.size());
  for(const std::array<std::size_t, 3>& t : s.triangles)
    for(std::size_t k = 0; k < 3; ++k) {
      neighbours[t[k]].push_back(t[(k + 1) % 3]);
      neighbours[t[(k + 1) % 3]].push_back(t[k]);
    }
  for(int round = 0; round < 5; ++round) {
    std::vector<Vec3> next = displacement;
    for(std::size_t v = 0; v < s.points.size(); ++v) {
      if(!smooth[v]) continue;
      Vec3 sum = displacement[v];
      for(std::size_t w : neighbours[v]) sum = sum + (1.0 / (norm(displacement[w]) > 0 ? norm(displacement[w]) : 1.0)) * (thickness * displacement[w]);
      const double l = norm(sum);
      if(l > 0) next[v] = (thickness / l) * sum;
    }
    displacement.swap(next);
  }
}

/// Per point of `s`: its triangles grouped where they bend less than the feature angle
/// (`groups`), and the move to where the groups' planes, moved by their targets, meet.
inline std::vector<Vec3> mitred_displacements(const Triangle_surface_3& s, const Vertex_triangle_angles& around,
                                              const std::vector<char>& layered, double cos_feature, double thickness,
                                              std::vector<std::vector<Layer_normal_cluster> >& groups)
{
  std::vector<Vec3> displacement(s.points.size(), Vec3{{0, 0, 0}});
  groups.assign(s.points.size(), {});
  for(std::size_t v = 0; v < s.points.size(); ++v) {
    std::vector<Vec3> normals;
    std::vector<double> weights;
    std::vector<char> flags;
    for(const auto& ta : around[v]) {
      normals.push_back(triangle_unit_normal(s, ta.first));
      weights.push_back(ta.second);
      flags.push_back(layered[s.triangle_patch[ta.first]]);
    }
    groups[v] = cluster_normals(normals, weights, flags, cos_feature, thickness);
    displacement[v] = plane_offset(groups[v], 3 * thickness);
  }
  return displacement;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The inner surface of the layers (the paper's pseudo-geometry): `walls` with each
point moved into the solid so that the planes of its triangles on layered patches move by
the layers' thickness and those of the other patches stay (the layers end against them).

Around each point the triangles are grouped where they bend less than `p.feature_angle`;
the point moves to where the groups' moved planes meet (at a sharp edge or corner the
layers keep their thickness on both sides). Where that would turn triangles over (layers
thicker than the triangles next to an edge or corner), the points of planar walls near a
convex sharp edge or corner also move part of the way to the moved plane of the face
across it, fully at the edge and not at all three extra moves away: the move fans out
from the edge (without `smooth_directions`; `stats->fanned_points` counts them). Where the
solid is narrower than about twice the layers (a gap, an opposite wall), the move shrinks
to 45% of the gap, and smoothly around it. The core is meshed on the result; `add_prism_layers()` then fills the space
between it and `walls`.

With `smooth_directions`, where the walls are smooth the directions of the moves are
averaged with the neighbours' a few times (curved and noisy walls; on planar walls this
would bend the moved planes).

Throws `std::invalid_argument` for a model of several regions, or when the moved surface
folds or intersects itself (layers too thick for the walls' triangles or for the model).
*/
inline Triangle_surface_3 prism_layer_core_surface(const Triangle_surface_3& walls, const Prism_layer_parameters& p,
                                                   Prism_layer_statistics* stats = nullptr, bool smooth_directions = false)
{
  using namespace internal;
  check_single_region(walls);
  const double thickness = total_layer_thickness(p);
  const double cos_feature = std::cos(p.feature_angle * 3.14159265358979323846 / 180.0);
  const std::vector<char> layered = layered_patches(walls, p);
  const Vertex_triangle_angles around = triangles_around_vertices(walls);
  std::vector<std::vector<Layer_normal_cluster> > groups_at;
  std::vector<Vec3> displacement = mitred_displacements(walls, around, layered, cos_feature, thickness, groups_at);
  if(smooth_directions) {
    std::vector<char> smooth(walls.points.size(), 0);
    for(std::size_t v = 0; v < walls.points.size(); ++v) smooth[v] = groups_at[v].size() == 1 && groups_at[v][0].layered;
    smooth_displacements(walls, smooth, displacement, thickness);
  }
  Triangle_surface_3 inner = walls;
  std::size_t shrunk = 0, folded = 0, fanned = 0;
  auto move = [&]() {
    const std::vector<double> factor = layer_shrink_factors(walls, around, displacement, thickness);
    shrunk = folded = 0;
    for(std::size_t v = 0; v < walls.points.size(); ++v) {
      shrunk += factor[v] < 1;
      inner.points[v] = walls.points[v] - factor[v] * displacement[v];
    }
    for(std::size_t t = 0; t < walls.triangles.size(); ++t)
      folded += dot(triangle_unit_normal(walls, t), triangle_unit_normal(inner, t)) <= 0;
  };
  move();
  const Wall_faces faces = folded > 0 && !smooth_directions ? wall_faces(walls, layered, cos_feature) : Wall_faces();
  if(folded > 0 && !smooth_directions && std::find(faces.planar.begin(), faces.planar.end(), 0) == faces.planar.end()) {
    const std::vector<Vec3> mitred = displacement;     // the mitres turn triangles of planar walls over: fan them out
    fan_out_mitres(walls, around, faces, groups_at, thickness, displacement);
    for(std::size_t v = 0; v < walls.points.size(); ++v) fanned += displacement[v] != mitred[v];
    move();
  }
  if(folded > 0)
    throw std::invalid_argument("prism layers: " + std::to_string(folded) + " triangles of the walls turn over when "
                                "moved by the layers' thickness " + std::to_string(thickness)
                                + ": the walls' triangles are too small for it (thinner layers, or a coarser surface)");
  if(const std::size_t pairs = IO::internal::count_self_intersections(inner))
    throw std::invalid_argument("prism layers: the layers' inner surface intersects itself (" + std::to_string(pairs)
                                + " pairs of triangles): the layers are too thick for this model");
  if(stats) { stats->shrunk_points = shrunk; stats->fanned_points = fanned; }
  return inner;
}

namespace internal {

/// The boundary faces of a mesh around each of its points.
inline std::vector<std::vector<std::size_t> > boundary_faces_around_points(const Polyhedral_mesh_3& m)
{
  std::vector<std::vector<std::size_t> > around(m.points.size());
  for(std::size_t f = m.number_of_internal_faces(); f < m.faces.size(); ++f)
    for(std::size_t v : m.faces[f]) around[v].push_back(f);
  return around;
}

/// The layers' points above one point of the core's boundary: they run from `wall` (on
/// the walls) along `direction` to the core's point, `length` away; `nominal` is the
/// layers' thickness there (the distance from the inner surface to the walls).
struct Layer_column
{
  Vec3 wall, direction;
  double nominal = 0, length = 0;
};

/// The column of core point `v`: from where the nearest point of `v` on the inner surface's
/// triangles of `patches` (the layered patches of its faces) lands on the walls
/// (`Layer_surface_map_3`) up to `v`.
inline Layer_column layer_column(const Vec3& v, const std::vector<std::size_t>& patches, const Layer_surface_map_3& map)
{
  Layer_column c;
  Vec3 on_inner;
  map.map(v, patches, on_inner, c.wall);
  c.nominal = norm(on_inner - c.wall);
  const Vec3 span = v - c.wall;
  c.length = norm(span);
  if(!(c.length > 0) || !(c.nominal > 0))
    throw std::runtime_error("prism layers: a point of the core's boundary on a layered patch lies on the walls "
                             "(no room for the layers)");
  c.direction = (1.0 / c.length) * span;
  return c;
}

/// The fractions of the layers' thickness below each layer: 0, then growing as `p.growth`.
inline std::vector<double> layer_fractions(const Prism_layer_parameters& p)
{
  std::vector<double> fraction(p.layers + 1, 0.0);
  double t = p.first_thickness;
  for(std::size_t k = 0; k < p.layers; ++k, t *= p.growth) fraction[k + 1] = fraction[k] + t;
  for(double& f : fraction) f /= fraction.back();
  return fraction;
}

/// The point of layer k of a column: the first layers at their nominal thickness, the last
/// taking what remains up to the core; the whole column scaled down when the core is nearer
/// the wall than that allows (the layers shrink).
inline Vec3 column_point(const Layer_column& c, const std::vector<double>& fraction, std::size_t k)
{
  const std::size_t n = fraction.size() - 1;
  const double last = fraction[n - 1] + 0.5 * (1 - fraction[n - 1]);
  const double scale = c.length >= c.nominal * last ? c.nominal : c.length;
  return c.wall + (fraction[k] * scale) * c.direction;
}

/// The first layer's thickness over wall face `f` of layer cell `c`: the distance from the
/// face's plane to the centre of the cell's face on the other side (to the next layer, or to
/// the core's cells above when there is one layer).
inline double first_layer_thickness(const Polyhedral_mesh_3& m, const Mesh_geometry& g, const Faces_of_cells& of,
                                    std::size_t f, std::size_t c, std::size_t core_cells, std::size_t layers)
{
  const Vec3 n = (1.0 / norm(g.face_areas[f])) * g.face_areas[f];
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) {
    const std::size_t cap = of.face[k];
    if(cap >= m.number_of_internal_faces()) continue;
    const std::size_t other = m.owner[cap] == c ? m.neighbour[cap] : m.owner[cap];
    if(layers > 1 ? other == c + 1 : other < core_cells) return dot(g.face_centres[f] - g.face_centres[cap], n);
  }
  return 0;
}

/// The layers' measures on the mesh `mesh` with layers (its cells from `core_cells` on, in
/// columns of `p.layers`): the first layer over every wall face, the coverage of the
/// layered patches (`patch_layered`, one flag per patch).
inline void measure_layers(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, const Faces_of_cells& of,
                           std::size_t nc, const std::vector<char>& patch_layered, const Prism_layer_parameters& p,
                           Prism_layer_statistics& s)
{
  const std::size_t n = p.layers, cells = mesh.number_of_cells;
  s.layer_cells = cells - nc;
  s.wall_faces = 0;
  double sum = 0;
  s.min_first_thickness = -1;
  std::vector<double> covered(mesh.patches.size(), 0), area(mesh.patches.size(), 0);
  for(std::size_t q = 0; q < mesh.patches.size(); ++q)
    for(std::size_t f = mesh.patches[q].start; f < mesh.patches[q].start + mesh.patches[q].size; ++f) {
      const double a = norm(g.face_areas[f]);
      area[q] += a;
      const std::size_t c = mesh.owner[f];
      if(!patch_layered[q] || c < nc) continue;   // only the walls' faces under the layers
      covered[q] += a;
      const double t = first_layer_thickness(mesh, g, of, f, c, nc, n);
      ++s.wall_faces;
      sum += t;
      s.min_first_thickness = s.min_first_thickness < 0 ? t : std::min(s.min_first_thickness, t);
      s.max_first_thickness = std::max(s.max_first_thickness, t);
      s.max_aspect_ratio = std::max(s.max_aspect_ratio, std::sqrt(a) / t);
      if(t < 0.95 * p.first_thickness) { ++s.shrunk_faces; s.smallest_shrink = std::min(s.smallest_shrink, t / p.first_thickness); }
    }
  s.mean_first_thickness = s.wall_faces ? sum / double(s.wall_faces) : 0;
  s.patch_names.clear();
  s.coverage.clear();
  for(std::size_t q = 0; q < mesh.patches.size(); ++q)
    if(q < patch_layered.size() && patch_layered[q]) {
      s.patch_names.push_back(mesh.patches[q].name);
      s.coverage.push_back(area[q] > 0 ? covered[q] / area[q] : 0);
    }
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The mesh `core`, meshed on `inner = prism_layer_core_surface(walls, p)` with its
boundary on that surface, with polygonal prism layers between its boundary and `walls`, on
the patches that `p` names (the paper's Procedure I, steps 8 to 11).

Each point of the core's boundary on a layered patch goes to its nearest point on `inner`'s
triangles of those patches, and by its barycentric coordinates in that triangle to the same
triangle of `walls`: there starts its column of `p.layers` points, on the segment up to the
core's point, spaced by the layers' thicknesses (the last layer takes what remains; where
the core is nearer the walls than the layers' thickness, they all shrink alike). Each
boundary face of a layered patch becomes `p.layers` prism cells, its polygon repeated on
every layer, with quadrilateral sides shared with the prisms of the neighbouring faces or,
next to a patch without layers, in that patch (the layers end against it). The layer cells
keep the region of the core cell above them and form the cell zone `layers`.

\throws std::runtime_error if a layer cell would be inverted (no mesh is returned), or the
core's boundary is not a closed 2-manifold.
*/
inline Polyhedral_mesh_3 add_prism_layers(const Polyhedral_mesh_3& core, const Triangle_surface_3& walls,
                                          const Triangle_surface_3& inner, const Prism_layer_parameters& p,
                                          Prism_layer_statistics* stats = nullptr)
{
  using namespace internal;
  const std::size_t n = p.layers;
  if(n == 0) return core;
  const std::size_t ni = core.number_of_internal_faces(), nc = core.number_of_cells;
  const std::vector<char> wall_layered = layered_patches(walls, p);
  std::vector<char> patch_layered(core.patches.size(), 0);
  std::vector<std::size_t> wall_patch(core.patches.size(), no_index);
  for(std::size_t q = 0; q < core.patches.size(); ++q) {
    auto it = std::find(walls.patch_names.begin(), walls.patch_names.end(), core.patches[q].name);
    if(it == walls.patch_names.end()) continue;
    wall_patch[q] = std::size_t(it - walls.patch_names.begin());
    patch_layered[q] = wall_layered[wall_patch[q]];
  }
  const std::vector<std::size_t> face_patch = face_patches(core);

  // the layer cells: boundary face f of a layered patch has cells first_cell[f] + k, k = 0 at the wall
  std::vector<std::size_t> first_cell(core.faces.size(), no_index);
  std::size_t cells = nc;
  for(std::size_t f = ni; f < core.faces.size(); ++f)
    if(patch_layered[face_patch[f]]) { first_cell[f] = cells; cells += n; }

  // the columns of points under the core's boundary points on layered faces
  const std::vector<std::vector<std::size_t> > around = boundary_faces_around_points(core);
  const Layer_surface_map_3 map(inner, walls);
  const std::vector<double> fraction = layer_fractions(p);
  std::vector<std::array<double, 3> > points = core.points;
  std::vector<std::size_t> first_point(core.points.size(), no_index);
  for(std::size_t v = 0; v < core.points.size(); ++v) {
    std::vector<std::size_t> patches;
    for(std::size_t f : around[v])
      if(first_cell[f] != no_index) patches.push_back(wall_patch[face_patch[f]]);
    if(patches.empty()) continue;
    std::sort(patches.begin(), patches.end());
    patches.erase(std::unique(patches.begin(), patches.end()), patches.end());
    const Layer_column c = layer_column(core.points[v], patches, map);
    first_point[v] = points.size();
    for(std::size_t k = 0; k < n; ++k) points.push_back(column_point(c, fraction, k));
  }
  auto column = [&](std::size_t v, std::size_t k) { return k == n ? v : first_point[v] + k; };
  // the core's boundary edges and their two boundary faces
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t> > edge_faces;
  for(std::size_t f = ni; f < core.faces.size(); ++f)
    for(std::size_t k = 0; k < core.faces[f].size(); ++k) {
      const std::size_t a = core.faces[f][k], b = core.faces[f][(k + 1) % core.faces[f].size()];
      edge_faces[std::make_pair(std::min(a, b), std::max(a, b))].push_back(f);
    }

  const Face_zones_of_faces zones(core);
  std::vector<Mesh_face_record> records;
  auto record = [&](std::vector<std::size_t> pts, std::size_t owner, std::size_t neighbour, std::size_t patch) {
    Mesh_face_record r;
    r.points = std::move(pts);
    r.owner = owner;
    r.neighbour = neighbour;
    r.patch = patch;
    records.push_back(std::move(r));
  };
  for(std::size_t f = 0; f < ni; ++f) {
    record(core.faces[f], core.owner[f], core.neighbour[f], no_index);
    records.back().zone = zones.zone[f];
    records.back().flip = zones.flip[f];
  }
  for(std::size_t f = ni; f < core.faces.size(); ++f) {
    const std::vector<std::size_t>& face = core.faces[f];
    if(first_cell[f] == no_index) { record(face, core.owner[f], no_index, face_patch[f]); continue; }
    const std::size_t L = first_cell[f];
    record(face, core.owner[f], L + n - 1, no_index);
    for(std::size_t k = 0; k < n; ++k) {
      std::vector<std::size_t> cap;
      for(std::size_t v : face) cap.push_back(column(v, k));
      if(k == 0) record(cap, L, no_index, face_patch[f]);
      else record(cap, L + k, L + k - 1, no_index);
    }
    for(std::size_t i = 0; i < face.size(); ++i) {
      const std::size_t a = face[i], b = face[(i + 1) % face.size()];
      const std::vector<std::size_t>& pair = edge_faces[std::make_pair(std::min(a, b), std::max(a, b))];
      if(pair.size() != 2)
        throw std::runtime_error("prism layers: an edge of the core's boundary has " + std::to_string(pair.size())
                                 + " boundary faces (a non-manifold boundary)");
      const std::size_t g = pair[0] == f ? pair[1] : pair[0];
      if(first_cell[g] != no_index && g < f) continue;   // made with g
      for(std::size_t k = 0; k < n; ++k) {
        std::vector<std::size_t> side = {column(a, k), column(a, k + 1), column(b, k + 1), column(b, k)};
        if(first_cell[g] != no_index) record(side, L + k, first_cell[g] + k, no_index);
        else record(side, L + k, no_index, face_patch[g]);
      }
    }
  }

  std::vector<int> region = core.cell_region;
  if(!region.empty()) {
    region.resize(cells, 0);
    for(std::size_t f = ni; f < core.faces.size(); ++f)
      if(first_cell[f] != no_index)
        for(std::size_t k = 0; k < n; ++k) region[first_cell[f] + k] = core.cell_region[core.owner[f]];
  }
  std::vector<Polyhedral_mesh_3::Patch> patches = core.patches;
  Polyhedral_mesh_3 mesh = assemble_mesh(points, std::move(records), patches, zones.names, cells, region,
                                         core.region_names, false);
  Polyhedral_mesh_3::Cell_zone zone;
  zone.name = "layers";
  for(std::size_t c = nc; c < cells; ++c) zone.cells.push_back(c);
  mesh.cell_zones = core.cell_zones;
  mesh.cell_zones.push_back(zone);

  // measured on the result: every layer cell the right way round, the first layer's thickness
  const Faces_of_cells of(mesh);
  const Mesh_geometry g = compute_geometry(mesh, of);
  std::size_t inverted = 0;
  for(std::size_t c = nc; c < cells; ++c) inverted += !(g.cell_volumes[c] > 0);
  if(inverted > 0)
    throw std::runtime_error("prism layers: " + std::to_string(inverted) + " layer cells would be inverted "
                             "(the walls bend faster than the layers allow)");
  if(stats) measure_layers(mesh, g, of, nc, patch_layered, p, *stats);
  return mesh;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_PRISM_LAYERS_H
