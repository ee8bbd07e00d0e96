// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_MESH_TOPOLOGY_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_MESH_TOPOLOGY_3_H

// The classification of a tetrahedral mesh that the paper's Algorithm I needs: which
// faces are on the model's surface (boundary, interfaces between regions, listed
// triangles), which vertices' tetrahedra form one dual cell, which surface edges are
// model edges. Every decision is combinatorial or an exact predicate on the input.

#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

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
namespace internal {

/// A face of the model's surface: a face of one tetrahedron (boundary) or of two.
struct Tet_surface_face
{
  std::array<std::size_t, 2> side = {{std::size_t(-1), std::size_t(-1)}};  ///< tet face 4t+i of each side
  std::array<std::size_t, 3> input = {{0, 0, 0}};  ///< the triangle as the file orients it
  std::size_t patch = 0;
};

class Tetrahedral_mesh_topology_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel K;
  typedef K::Point_3 Point;
  static constexpr std::size_t none = std::size_t(-1);

  Tetrahedral_mesh_topology_3(const Tetrahedral_mesh_3& mesh, double feature_angle_degrees)
    : patch_names(mesh.patch_names), region_names(mesh.region_names), mesh_(mesh)
  {
    read_points();
    orient_tetrahedra();
    match_faces();
    classify_surface();
    build_cells();
    build_edges();
    classify_edges(feature_angle_degrees);
  }

  // --- the mesh -----------------------------------------------------------
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 4> > tets;   ///< positively oriented
  std::vector<std::size_t> neighbour;              ///< tet face 4t+i -> tet face across it, or none
  std::vector<std::size_t> surface_of;             ///< tet face -> surface face, or none
  std::vector<Tet_surface_face> surface;
  std::vector<std::string> patch_names, region_names;
  // --- dual cells: one per connected set of a vertex's tetrahedra -----------
  std::vector<std::size_t> cell_of_corner;         ///< corner 4t+i (vertex i of tet t) -> cell
  std::vector<int> cell_region;
  std::vector<std::size_t> cell_vertex;
  // --- edges, sorted (a < b), with their tetrahedra ------------------------
  std::vector<std::array<std::size_t, 2> > edges;
  std::vector<std::size_t> edge_tet_begin, edge_tets;  ///< CSR: tets of edge e
  std::vector<std::size_t> surface_edge_index;     ///< edge -> index among surface edges, or none
  std::vector<char> model_edge;                    ///< per edge
  std::size_t surface_edges = 0, model_edges = 0;
  std::vector<char> vertex_on_model_edge_bend;     ///< a model vertex, or a bend of a model edge
  std::size_t model_vertices = 0;
  double volume = 0;

  std::size_t edge_id(std::size_t a, std::size_t b) const
  {
    if(b < a) std::swap(a, b);
    auto first = edges.begin() + std::ptrdiff_t(vertex_edge_begin_[a]);
    auto last = edges.begin() + std::ptrdiff_t(vertex_edge_begin_[a + 1]);
    auto it = std::lower_bound(first, last, std::array<std::size_t, 2>{{a, b}});
    return (it != last && (*it)[1] == b) ? std::size_t(it - edges.begin()) : none;
  }

  /// The face of tet face 4t+i, oriented out of t.
  std::array<std::size_t, 3> outward_face(std::size_t tf) const
  {
    static const int opposite[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    const std::array<std::size_t, 4>& t = tets[tf / 4];
    const int* o = opposite[tf % 4];
    return {{t[std::size_t(o[0])], t[std::size_t(o[1])], t[std::size_t(o[2])]}};
  }

  std::size_t local_index(std::size_t t, std::size_t v) const
  {
    for(std::size_t i = 0; i < 4; ++i) if(tets[t][i] == v) return i;
    return none;
  }

private:
  const Tetrahedral_mesh_3& mesh_;
  std::vector<std::size_t> vertex_edge_begin_;

  [[noreturn]] static void bad(const std::string& what) { throw std::invalid_argument(what); }

  static std::string tet_name(std::size_t t) { return "tetrahedron " + std::to_string(t + 1); }

  void read_points()
  {
    points.reserve(mesh_.points.size());
    for(std::size_t i = 0; i < mesh_.points.size(); ++i) {
      const std::array<double, 3>& p = mesh_.points[i];
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        bad("point " + std::to_string(i + 1) + " has a coordinate that is not a finite number");
      points.emplace_back(p[0], p[1], p[2]);
    }
  }

  void orient_tetrahedra()
  {
    if(mesh_.tetrahedra.empty()) bad("the mesh has no tetrahedra");
    if(mesh_.tetrahedron_region.size() != mesh_.tetrahedra.size()) bad("every tetrahedron needs a region");
    tets = mesh_.tetrahedra;
    for(std::size_t t = 0; t < tets.size(); ++t) {
      std::array<std::size_t, 4>& v = tets[t];
      for(std::size_t i = 0; i < 4; ++i)
        if(v[i] >= points.size()) bad(tet_name(t) + " refers to point " + std::to_string(v[i] + 1) + ", beyond the last");
      if(mesh_.tetrahedron_region[t] >= region_names.size()) bad(tet_name(t) + " has no region name");
      const Orientation o = CGAL::orientation(points[v[0]], points[v[1]], points[v[2]], points[v[3]]);
      if(o == COPLANAR) bad(tet_name(t) + " is flat: its four points are coplanar (or two are the same)");
      if(o == NEGATIVE) std::swap(v[2], v[3]);
      volume += CGAL::to_double(CGAL::volume(points[v[0]], points[v[1]], points[v[2]], points[v[3]]));
    }
  }

  static std::array<std::size_t, 3> sorted(std::array<std::size_t, 3> f)
  {
    std::sort(f.begin(), f.end());
    return f;
  }

  static std::array<std::size_t, 4> sorted4(std::array<std::size_t, 4> t)
  {
    std::sort(t.begin(), t.end());
    return t;
  }

  // neighbour[] from the sorted faces of all tetrahedra
  void match_faces()
  {
    std::vector<std::pair<std::array<std::size_t, 3>, std::size_t> > faces;
    faces.reserve(4 * tets.size());
    for(std::size_t tf = 0; tf < 4 * tets.size(); ++tf) faces.emplace_back(sorted(outward_face(tf)), tf);
    std::sort(faces.begin(), faces.end());
    neighbour.assign(faces.size(), none);
    for(std::size_t i = 0; i < faces.size();) {
      std::size_t j = i + 1;
      while(j < faces.size() && faces[j].first == faces[i].first) ++j;
      if(j - i > 2) bad("a face is shared by more than two tetrahedra (" + tet_name(faces[i].second / 4) + ", "
                        + tet_name(faces[i + 1].second / 4) + ", " + tet_name(faces[i + 2].second / 4) + ")");
      if(j - i == 2 && sorted4(tets[faces[i].second / 4]) == sorted4(tets[faces[i + 1].second / 4]))
        bad(tet_name(faces[i].second / 4) + " and " + tet_name(faces[i + 1].second / 4) + " are the same");
      if(j - i == 2) { neighbour[faces[i].second] = faces[i + 1].second; neighbour[faces[i + 1].second] = faces[i].second; }
      i = j;
    }
    face_keys_ = std::move(faces);
  }
  std::vector<std::pair<std::array<std::size_t, 3>, std::size_t> > face_keys_;

  std::size_t named_patch(const std::string& name)
  {
    for(std::size_t p = 0; p < patch_names.size(); ++p) if(patch_names[p] == name) return p;
    patch_names.push_back(name);
    return patch_names.size() - 1;
  }

  // Surface faces: the listed triangles, the boundary, and faces between regions.
  void classify_surface()
  {
    surface_of.assign(neighbour.size(), none);
    auto add = [&](std::size_t tf, const std::array<std::size_t, 3>& input, std::size_t patch) {
      Tet_surface_face s;
      s.side[0] = tf;
      s.side[1] = neighbour[tf];
      s.input = input;
      s.patch = patch;
      surface_of[tf] = surface.size();
      if(neighbour[tf] != none) surface_of[neighbour[tf]] = surface.size();
      surface.push_back(s);
    };
    if(mesh_.triangle_patch.size() != mesh_.triangles.size()) bad("every triangle needs a patch");
    for(std::size_t k = 0; k < mesh_.triangles.size(); ++k) {
      const std::array<std::size_t, 3>& tri = mesh_.triangles[k];
      if(mesh_.triangle_patch[k] >= patch_names.size()) bad("triangle " + std::to_string(k + 1) + " has no patch name");
      auto it = std::lower_bound(face_keys_.begin(), face_keys_.end(), std::make_pair(sorted(tri), std::size_t(0)));
      if(it == face_keys_.end() || it->first != sorted(tri))
        bad("triangle " + std::to_string(k + 1) + " (points " + std::to_string(tri[0] + 1) + " " + std::to_string(tri[1] + 1)
            + " " + std::to_string(tri[2] + 1) + ") is not a face of any tetrahedron");
      if(surface_of[it->second] == none) add(it->second, tri, mesh_.triangle_patch[k]);   // a repeated triangle counts once
    }
    face_keys_.clear();
    face_keys_.shrink_to_fit();
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> interface_patch;
    for(std::size_t tf = 0; tf < neighbour.size(); ++tf) {
      if(surface_of[tf] != none) continue;
      const std::size_t other = neighbour[tf];
      if(other == none) { add(tf, outward_face(tf), named_patch("defaultFaces")); continue; }
      std::size_t r0 = mesh_.tetrahedron_region[tf / 4], r1 = mesh_.tetrahedron_region[other / 4];
      if(r0 == r1) continue;
      if(r1 < r0) continue;   // added from the side of the lower region, oriented out of it
      auto key = std::make_pair(r0, r1);
      auto found = interface_patch.find(key);
      if(found == interface_patch.end())
        found = interface_patch.emplace(key, named_patch(region_names[r0] + "_" + region_names[r1])).first;
      add(tf, outward_face(tf), found->second);
    }
  }

  std::size_t find(std::vector<std::size_t>& parent, std::size_t x) const
  {
    while(parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
    return x;
  }

  // Corners joined across faces that are not on the surface; cells numbered by vertex.
  void build_cells()
  {
    std::vector<std::size_t> parent(4 * tets.size());
    for(std::size_t c = 0; c < parent.size(); ++c) parent[c] = c;
    for(std::size_t tf = 0; tf < neighbour.size(); ++tf) {
      const std::size_t other = neighbour[tf];
      if(other == none || other < tf || surface_of[tf] != none) continue;
      const std::size_t t = tf / 4, u = other / 4;
      for(std::size_t i = 0; i < 4; ++i) {
        if(i == tf % 4) continue;
        const std::size_t a = find(parent, 4 * t + i), b = find(parent, 4 * u + local_index(u, tets[t][i]));
        if(a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    std::vector<std::size_t> corner_begin(points.size() + 1, 0), corners(4 * tets.size());
    for(const auto& t : tets) for(std::size_t v : t) ++corner_begin[v + 1];
    for(std::size_t v = 0; v < points.size(); ++v) corner_begin[v + 1] += corner_begin[v];
    std::vector<std::size_t> fill(corner_begin.begin(), corner_begin.end() - 1);
    for(std::size_t c = 0; c < corners.size(); ++c) corners[fill[tets[c / 4][c % 4]]++] = c;
    std::vector<std::size_t> cell_of_root(parent.size(), none);
    cell_of_corner.assign(parent.size(), none);
    for(std::size_t v = 0; v < points.size(); ++v)
      for(std::size_t k = corner_begin[v]; k < corner_begin[v + 1]; ++k) {
        const std::size_t c = corners[k], root = find(parent, c);
        if(cell_of_root[root] == none) {
          cell_of_root[root] = cell_region.size();
          cell_region.push_back(int(mesh_.tetrahedron_region[c / 4]));
          cell_vertex.push_back(v);
        }
        cell_of_corner[c] = cell_of_root[root];
      }
  }

  void build_edges()
  {
    static const int pairs[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    std::vector<std::pair<std::array<std::size_t, 2>, std::size_t> > all;
    all.reserve(6 * tets.size());
    for(std::size_t t = 0; t < tets.size(); ++t)
      for(const auto& p : pairs) {
        std::size_t a = tets[t][std::size_t(p[0])], b = tets[t][std::size_t(p[1])];
        if(b < a) std::swap(a, b);
        all.push_back({{{a, b}}, t});
      }
    std::sort(all.begin(), all.end());
    edge_tets.resize(all.size());
    for(std::size_t i = 0; i < all.size(); ++i) {
      if(i == 0 || all[i].first != all[i - 1].first) { edges.push_back(all[i].first); edge_tet_begin.push_back(i); }
      edge_tets[i] = all[i].second;
    }
    edge_tet_begin.push_back(all.size());
    vertex_edge_begin_.assign(points.size() + 1, 0);
    for(const auto& e : edges) ++vertex_edge_begin_[e[0] + 1];
    for(std::size_t v = 0; v < points.size(); ++v) vertex_edge_begin_[v + 1] += vertex_edge_begin_[v];
  }

  // The bend at edge (a, b) between the half-planes through x and through y, in degrees.
  double bend(std::size_t a, std::size_t b, std::size_t x, std::size_t y) const
  {
    const K::Vector_3 e = points[b] - points[a];
    const double ee = e * e;
    K::Vector_3 u = points[x] - points[a], w = points[y] - points[a];
    u = u - ((u * e) / ee) * e;
    w = w - ((w * e) / ee) * e;
    const double c = (u * w) / std::sqrt((u * u) * (w * w));
    return 180.0 - std::acos(std::max(-1.0, std::min(1.0, c))) * 180.0 / CGAL_PI;
  }

  // Surface edges; model edges where the surface is not a 2-manifold, changes patch or
  // bends by more than the feature angle; model vertices where not exactly two model
  // edges meet, or two meet at an angle.
  void classify_edges(double feature_angle)
  {
    std::vector<std::vector<std::size_t> > faces_at(edges.size());
    std::vector<std::size_t> touched;
    for(std::size_t s = 0; s < surface.size(); ++s) {
      const std::array<std::size_t, 3> f = outward_face(surface[s].side[0]);
      for(int i = 0; i < 3; ++i) {
        const std::size_t e = edge_id(f[std::size_t(i)], f[std::size_t((i + 1) % 3)]);
        if(faces_at[e].empty()) touched.push_back(e);
        faces_at[e].push_back(s);
      }
    }
    std::sort(touched.begin(), touched.end());
    surface_edge_index.assign(edges.size(), none);
    model_edge.assign(edges.size(), 0);
    std::vector<std::size_t> model_count(points.size(), 0);
    std::vector<std::array<std::size_t, 2> > model_other(points.size(), {{none, none}});
    for(std::size_t e : touched) {
      surface_edge_index[e] = surface_edges++;
      const std::vector<std::size_t>& fs = faces_at[e];
      bool model = fs.size() != 2 || surface[fs[0]].patch != surface[fs[1]].patch;
      if(!model) model = bend(edges[e][0], edges[e][1], third(fs[0], e), third(fs[1], e)) > feature_angle;
      if(!model) continue;
      model_edge[e] = 1;
      ++model_edges;
      for(int k = 0; k < 2; ++k) {
        const std::size_t v = edges[e][std::size_t(k)];
        if(model_count[v] < 2) model_other[v][model_count[v]] = edges[e][std::size_t(1 - k)];
        ++model_count[v];
      }
    }
    vertex_on_model_edge_bend.assign(points.size(), 0);
    for(std::size_t v = 0; v < points.size(); ++v) {
      const bool corner = model_count[v] >= 3
        || (model_count[v] == 2 && !CGAL::collinear(points[model_other[v][0]], points[v], points[model_other[v][1]]));
      vertex_on_model_edge_bend[v] = char(corner);
      if(model_count[v] >= 3 || model_count[v] == 1) ++model_vertices;
    }
  }

  std::size_t third(std::size_t s, std::size_t e) const
  {
    for(std::size_t v : outward_face(surface[s].side[0])) if(v != edges[e][0] && v != edges[e][1]) return v;
    return none;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_TETRAHEDRAL_MESH_TOPOLOGY_3_H
