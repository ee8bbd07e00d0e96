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

  /// With `cut_concave`, the cells of vertices where only concave model edges meet are
  /// cut into one cell per model face there (see `cut_concave_vertices()`).
  Tetrahedral_mesh_topology_3(const Tetrahedral_mesh_3& mesh, double feature_angle_degrees, bool cut_concave = false)
    : patch_names(mesh.patch_names), region_names(mesh.region_names), mesh_(mesh)
  {
    read_points();
    orient_tetrahedra();
    match_faces();
    classify_surface();
    build_corners();
    check_vertex_stars();
    build_edges();
    classify_edges(feature_angle_degrees);
    cut_mask.assign(neighbour.size(), 0);
    cut_along_fins();
    if(cut_concave) cut_concave_vertices();
    collect_cut_faces();
    build_cells();
    check_surface_sides();
  }

  // --- the mesh -----------------------------------------------------------
  std::vector<Point> points;
  std::vector<double> weights;                     ///< empty, or the points' weights (squared radii)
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
  // --- cuts at concave vertices ----------------------------------------------
  std::vector<unsigned char> cut_mask;             ///< tet face 4t+i: bit j if it separates cells of t's vertex j
  std::vector<std::size_t> cut_faces;              ///< one tet face of each cut face
  std::vector<std::size_t> cut_of;                 ///< tet face -> index into cut_faces, or none
  std::size_t cut_vertices = 0;
  // --- fins (Tetrahedral_mesh_3::fin_triangles) ------------------------------
  std::vector<char> fin_face;                      ///< tet face 4t+i -> on a fin
  std::size_t fin_cut_vertices = 0;                ///< vertices whose cells the fins cut
  std::size_t healed_vertices = 0;                 ///< vertices of fins they do not separate (free edges)

  /// Whether face tf separates the cells of its vertex v: on the surface, or cut there.
  bool blocks(std::size_t tf, std::size_t v) const
  {
    if(surface_of[tf] != none) return true;
    return (cut_mask[tf] >> local_index(tf / 4, v)) & 1;
  }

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
    if(!mesh_.point_weights.empty() && mesh_.point_weights.size() != mesh_.points.size())
      bad("there are " + std::to_string(mesh_.point_weights.size()) + " point weights for "
          + std::to_string(mesh_.points.size()) + " points");
    for(std::size_t i = 0; i < mesh_.point_weights.size(); ++i)
      if(!std::isfinite(mesh_.point_weights[i]))
        bad("the weight of point " + std::to_string(i + 1) + " is not a finite number");
    weights = mesh_.point_weights;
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
      if(j - i == 2) {
        const std::size_t tf = faces[i].second, uf = faces[i + 1].second;
        const std::array<std::size_t, 3> f = outward_face(tf);
        if(CGAL::orientation(points[f[0]], points[f[1]], points[f[2]], points[tets[uf / 4][uf % 4]]) != POSITIVE)
          bad(tet_name(tf / 4) + " and " + tet_name(uf / 4) + " overlap: they lie on the same side of their common face");
        neighbour[tf] = uf;
        neighbour[uf] = tf;
      }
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
    find_fins();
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

  // fin_face[] from the fin triangles: faces between two tetrahedra of one region
  void find_fins()
  {
    fin_face.assign(neighbour.size(), 0);
    for(std::size_t k = 0; k < mesh_.fin_triangles.size(); ++k) {
      const std::array<std::size_t, 3>& tri = mesh_.fin_triangles[k];
      auto it = std::lower_bound(face_keys_.begin(), face_keys_.end(), std::make_pair(sorted(tri), std::size_t(0)));
      const std::string name = "fin triangle " + std::to_string(k + 1) + " (points " + std::to_string(tri[0] + 1) + " "
                               + std::to_string(tri[1] + 1) + " " + std::to_string(tri[2] + 1) + ")";
      if(it == face_keys_.end() || it->first != sorted(tri)) bad(name + " is not a face of any tetrahedron");
      const std::size_t tf = it->second, other = neighbour[tf];
      if(other == none || surface_of[tf] != none
         || mesh_.tetrahedron_region[tf / 4] != mesh_.tetrahedron_region[other / 4])
        bad(name + " is not a face between two tetrahedra of one region");
      fin_face[tf] = fin_face[other] = 1;
    }
  }

  std::size_t find(std::vector<std::size_t>& parent, std::size_t x) const
  {
    while(parent[x] != x) { parent[x] = parent[parent[x]]; x = parent[x]; }
    return x;
  }

  // corners 4t+i by vertex (CSR)
  std::vector<std::size_t> corner_begin_, corners_;

  void build_corners()
  {
    corner_begin_.assign(points.size() + 1, 0);
    corners_.resize(4 * tets.size());
    for(const auto& t : tets) for(std::size_t v : t) ++corner_begin_[v + 1];
    for(std::size_t v = 0; v < points.size(); ++v) corner_begin_[v + 1] += corner_begin_[v];
    std::vector<std::size_t> fill(corner_begin_.begin(), corner_begin_.end() - 1);
    for(std::size_t c = 0; c < corners_.size(); ++c) corners_[fill[tets[c / 4][c % 4]]++] = c;
  }

  // Corners 4t+i joined across the faces of the mesh, except those blocked for the
  // corner's vertex (faces on the surface, cuts) when `blocking`.
  std::vector<std::size_t> join_corners(bool blocking) const
  {
    std::vector<std::size_t> parent(4 * tets.size());
    for(std::size_t c = 0; c < parent.size(); ++c) parent[c] = c;
    for(std::size_t tf = 0; tf < neighbour.size(); ++tf) {
      const std::size_t other = neighbour[tf];
      if(other == none || other < tf || (blocking && surface_of[tf] != none)) continue;
      const std::size_t t = tf / 4, u = other / 4;
      for(std::size_t i = 0; i < 4; ++i) {
        if(i == tf % 4 || (blocking && ((cut_mask[tf] >> i) & 1))) continue;
        const std::size_t a = find(parent, 4 * t + i), b = find(parent, 4 * u + local_index(u, tets[t][i]));
        if(a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
    return parent;
  }

  // The tetrahedra at each vertex are connected through their faces: a mesh of a solid
  // (else two parts touch at a point, or a tetrahedron is misplaced).
  void check_vertex_stars() const
  {
    std::vector<std::size_t> parent = join_corners(false);
    for(std::size_t v = 0; v < points.size(); ++v)
      for(std::size_t k = corner_begin_[v] + 1; k < corner_begin_[v + 1]; ++k)
        if(find(parent, corners_[k]) != find(parent, corners_[corner_begin_[v]]))
          bad("the tetrahedra at point " + std::to_string(v + 1) + " are not connected through their faces ("
              + tet_name(corners_[corner_begin_[v]] / 4) + " and " + tet_name(corners_[k] / 4)
              + "): the mesh is not a manifold there");
  }

  // Corners joined across faces that do not block them; cells numbered by vertex.
  void build_cells()
  {
    std::vector<std::size_t> parent = join_corners(true);
    std::vector<std::size_t> cell_of_root(parent.size(), none);
    cell_of_corner.assign(parent.size(), none);
    for(std::size_t v = 0; v < points.size(); ++v)
      for(std::size_t k = corner_begin_[v]; k < corner_begin_[v + 1]; ++k) {
        const std::size_t c = corners_[k], root = find(parent, c);
        if(cell_of_root[root] == none) {
          cell_of_root[root] = cell_region.size();
          cell_region.push_back(int(mesh_.tetrahedron_region[c / 4]));
          cell_vertex.push_back(v);
        }
        cell_of_corner[c] = cell_of_root[root];
      }
  }

  // Each face between two tetrahedra on the surface separates two cells at each of its
  // vertices: an internal surface that ends inside a region (a free edge) does not.
  void check_surface_sides() const
  {
    for(const Tet_surface_face& s : surface) {
      if(s.side[1] == none) continue;
      for(std::size_t v : outward_face(s.side[0])) {
        const std::size_t t = s.side[0] / 4, u = s.side[1] / 4;
        if(cell_of_corner[4 * t + local_index(t, v)] == cell_of_corner[4 * u + local_index(u, v)])
          bad("the triangle (points " + std::to_string(s.input[0] + 1) + " " + std::to_string(s.input[1] + 1) + " "
              + std::to_string(s.input[2] + 1) + ") of patch " + patch_names[s.patch]
              + " inside a region does not separate it at point " + std::to_string(v + 1)
              + ": internal surfaces that end inside a region are not supported");
      }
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
    std::vector<std::vector<std::size_t> >& faces_at = edge_surface_faces_;
    faces_at.assign(edges.size(), std::vector<std::size_t>());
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

  std::vector<std::vector<std::size_t> > edge_surface_faces_;   // per edge: its surface faces

  // The paper's cut along concave edges, on the tetrahedra: at a boundary vertex v where
  // only concave model edges meet, the fluid is the union of the half-spaces below its
  // model faces (unit outward normals n_i), cut into the convex pieces where n_i.(p - v)
  // is the smallest (for two faces: by the plane bisecting the edge's fluid angle; for
  // three, with meeting lines). Each tetrahedron at v goes to the piece of its centroid;
  // the faces between tetrahedra of two pieces separate v's cells (only v's: the cells of
  // their other vertices stay whole, the paper's healing). Where a cut meets the surface
  // (the end of a concave edge on a convex face), it splits v's fan of that face. A
  // vertex is left uncut when a piece's tetrahedra are not connected. At a vertex on an
  // internal surface each of its cells (one per side, between regions) is cut on its own,
  // its faces oriented out of it: a model edge is concave for the region it bounds.
  // Vertices whose cells the fins already cut are left as they are.
  void cut_concave_vertices()
  {
    std::vector<std::vector<std::size_t> > at(points.size());
    for(std::size_t k = 0; k < surface.size(); ++k)
      for(std::size_t v : outward_face(surface[k].side[0])) at[v].push_back(k);
    for(std::size_t v = 0; v < points.size(); ++v) {
      if(at[v].empty() || fin_cut_[v]) continue;
      bool cut = false;
      for(const std::vector<std::size_t>& set : tet_sets_at(v)) {     // one per region side
        std::vector<std::size_t> fan;     // the set's surface faces at v, as its tets' faces (outward)
        bool two_sided = false;
        for(std::size_t k : at[v]) {
          std::size_t sides = 0;
          for(std::size_t tf : surface[k].side)
            if(tf != none && std::binary_search(set.begin(), set.end(), tf / 4)) { fan.push_back(tf); ++sides; }
          two_sided = two_sided || sides == 2;
        }
        if(!two_sided && cut_vertex(v, fan, set)) cut = true;
      }
      cut_vertices += cut;
    }
  }

  // v's tetrahedra joined across the faces on no surface, sorted, one set per cell of v
  // before any cut (several where internal surfaces meet at v).
  std::vector<std::vector<std::size_t> > tet_sets_at(std::size_t v) const
  {
    std::vector<std::size_t> parent;
    join_corners_at(v, false, parent);
    std::map<std::size_t, std::vector<std::size_t> > sets;
    for(std::size_t k = 0; k < parent.size(); ++k) sets[find(parent, k)].push_back(corners_[corner_begin_[v] + k] / 4);
    std::vector<std::vector<std::size_t> > out;
    for(auto& s : sets) out.push_back(std::move(s.second));
    return out;
  }

  // The index k of tetrahedron t among v's corners (corners_[corner_begin_[v] + k]: sorted
  // by tetrahedron).
  std::size_t corner_index(std::size_t v, std::size_t t) const
  {
    const auto b = corners_.begin() + std::ptrdiff_t(corner_begin_[v]), e = corners_.begin() + std::ptrdiff_t(corner_begin_[v + 1]);
    return std::size_t(std::lower_bound(b, e, 4 * t) - b);
  }

  // v's corners (by index k) joined, in the union-find `parent`, across the faces of their
  // tetrahedra at v that are on no surface (nor on a fin, with `fins_separate`).
  void join_corners_at(std::size_t v, bool fins_separate, std::vector<std::size_t>& parent) const
  {
    const std::size_t first = corner_begin_[v], n = corner_begin_[v + 1] - first;
    parent.resize(n);
    for(std::size_t k = 0; k < n; ++k) parent[k] = k;
    for(std::size_t k = 0; k < n; ++k) {
      const std::size_t t = corners_[first + k] / 4, lv = corners_[first + k] % 4;
      for(std::size_t f = 0; f < 4; ++f) {
        const std::size_t tf = 4 * t + f, other = neighbour[tf];
        if(f == lv || other == none || surface_of[tf] != none || (fins_separate && fin_face[tf])) continue;
        const std::size_t a = find(parent, k), b = find(parent, corner_index(v, other / 4));
        if(a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }

  // The paper's Algorithm II on the tetrahedra: at each vertex v of a fin, v's tetrahedra
  // joined across the faces that are neither on the surface nor on a fin; a fin face
  // between two such sets separates v's cells (as a cut, for v only), one within a set is
  // healed for v (v is on the fin's free edge there: its cell stays whole, and the face's
  // point is on the dual edge through it, as for a cut made for another vertex).
  void cut_along_fins()
  {
    fin_cut_.assign(points.size(), 0);
    std::vector<char> on_fin(points.size(), 0);
    for(std::size_t tf = 0; tf < fin_face.size(); ++tf)
      if(fin_face[tf]) for(std::size_t v : outward_face(tf)) on_fin[v] = 1;
    std::vector<std::size_t> parent;
    for(std::size_t v = 0; v < points.size(); ++v) {
      if(!on_fin[v]) continue;
      const std::size_t first = corner_begin_[v], n = corner_begin_[v + 1] - first;
      join_corners_at(v, true, parent);
      bool cut = false;
      for(std::size_t k = 0; k < n; ++k) {
        const std::size_t t = corners_[first + k] / 4, lv = corners_[first + k] % 4;
        for(std::size_t f = 0; f < 4; ++f) {
          const std::size_t tf = 4 * t + f, other = neighbour[tf];
          if(f == lv || !fin_face[tf] || find(parent, k) == find(parent, corner_index(v, other / 4))) continue;
          cut_mask[tf] |= (unsigned char)(1u << lv);
          cut = true;
        }
      }
      fin_cut_[v] = char(cut);
      if(cut) ++fin_cut_vertices; else ++healed_vertices;
    }
  }
  std::vector<char> fin_cut_;

  // cut_faces and cut_of from cut_mask, and a midpoint on every edge of a cut face at
  // a vertex it cuts
  void collect_cut_faces()
  {
    cut_of.assign(neighbour.size(), none);
    for(std::size_t tf = 0; tf < neighbour.size(); ++tf) {
      if(cut_mask[tf] == 0 || neighbour[tf] < tf) continue;
      cut_of[tf] = cut_of[neighbour[tf]] = cut_faces.size();
      cut_faces.push_back(tf);
      const std::array<std::size_t, 4>& t = tets[tf / 4];
      for(std::size_t j = 0; j < 4; ++j) {
        if(!((cut_mask[tf] >> j) & 1)) continue;
        for(std::size_t x : outward_face(tf)) {
          if(x == t[j]) continue;
          const std::size_t e = edge_id(t[j], x);
          if(surface_edge_index[e] == none) surface_edge_index[e] = surface_edges++;   // a midpoint for the cut
        }
      }
    }
  }

  // The unit normals of the model faces whose pieces v's cells are cut into: of all
  // fans of surface faces at v between model edges if every model edge at v is concave,
  // of the two fans at the concave edge if only one is (the cut along it ends there, in
  // the convex part of the cone); nothing otherwise, or at an interface.
  // The face of `fan` other than fan[i] with the edge (v, x), none if there is none.
  std::size_t other_fan_face(const std::vector<std::size_t>& fan, std::size_t i, std::size_t v, std::size_t x) const
  {
    for(std::size_t j = 0; j < fan.size(); ++j) {
      if(j == i) continue;
      const std::array<std::size_t, 3> f = outward_face(fan[j]);
      if(std::find(f.begin(), f.end(), v) != f.end() && std::find(f.begin(), f.end(), x) != f.end()) return j;
    }
    return none;
  }

  // The unit normals of the fans of `fan` (a cell's surface faces at v, as faces of its
  // tetrahedra: oriented out of it) to cut between, none if v is not to be cut: fans are
  // joined across edges that are no model edges; a model edge (v, x) is concave for the
  // cell where the fluid turns about it by more than 180 degrees (exact test).
  std::vector<K::Vector_3> concave_fan_normals(std::size_t v, const std::vector<std::size_t>& fan) const
  {
    std::vector<std::size_t> group(fan.size());
    for(std::size_t i = 0; i < fan.size(); ++i) group[i] = i;
    std::vector<std::size_t> concave;   // the concave model edges at v
    std::vector<std::array<std::size_t, 2> > concave_faces;
    std::size_t convex = 0;
    for(std::size_t i = 0; i < fan.size(); ++i) {
      const std::array<std::size_t, 3> f = outward_face(fan[i]);
      for(std::size_t x : f) {
        if(x == v) continue;
        const std::size_t e = edge_id(v, x), j = other_fan_face(fan, i, v, x);
        if(j == none) return {};     // not a closed fan
        if(model_edge[e]) {
          const std::array<std::size_t, 3> g = outward_face(fan[j]);
          const std::size_t third = g[0] != v && g[0] != x ? g[0] : g[1] != v && g[1] != x ? g[1] : g[2];
          if(CGAL::orientation(points[f[0]], points[f[1]], points[f[2]], points[third]) != POSITIVE) ++convex;
          else if(std::find(concave.begin(), concave.end(), e) == concave.end()) {
            concave.push_back(e);
            concave_faces.push_back({{i, j}});
          }
          continue;
        }
        std::size_t a = find(group, i), b = find(group, j);
        if(a != b) group[std::max(a, b)] = std::min(a, b);
      }
    }
    if(concave.empty() || (convex > 0 && concave.size() != 1)) return {};
    std::map<std::size_t, K::Vector_3> sum;
    for(std::size_t i = 0; i < fan.size(); ++i) {
      const std::array<std::size_t, 3> f = outward_face(fan[i]);
      const K::Vector_3 n = CGAL::cross_product(points[f[1]] - points[f[0]], points[f[2]] - points[f[0]]);
      auto it = sum.emplace(find(group, i), K::Vector_3(0, 0, 0)).first;
      it->second = it->second + n;
    }
    std::vector<std::size_t> roots;   // the fans to cut between
    if(convex == 0) for(const auto& g : sum) roots.push_back(g.first);
    else for(std::size_t i : concave_faces[0]) roots.push_back(find(group, i));
    std::vector<K::Vector_3> normals;
    for(std::size_t r : roots) normals.push_back(sum[r] / std::sqrt(sum[r] * sum[r]));
    if(normals.size() < 2 || (normals.size() == 2 && roots[0] == roots[1])) normals.clear();
    return normals;
  }

  // Cuts the cell of v whose tetrahedra are `set` (sorted), bounded at v by `fan`.
  bool cut_vertex(std::size_t v, const std::vector<std::size_t>& fan, const std::vector<std::size_t>& set)
  {
    const std::vector<K::Vector_3> normals = concave_fan_normals(v, fan);
    if(normals.empty()) return false;
    // the piece of each tetrahedron at v, by its centroid
    std::vector<std::pair<std::size_t, std::size_t> > piece;   // (tet, piece), by tet
    for(std::size_t tet : set) {
      const std::array<std::size_t, 4>& t = tets[tet];
      const K::Vector_3 g = CGAL::centroid(points[t[0]], points[t[1]], points[t[2]], points[t[3]]) - points[v];
      std::size_t best = 0;
      for(std::size_t i = 1; i < normals.size(); ++i) if(normals[i] * g < normals[best] * g) best = i;
      piece.emplace_back(tet, best);
    }
    std::sort(piece.begin(), piece.end());
    auto index_of = [&](std::size_t t) {
      return std::size_t(std::lower_bound(piece.begin(), piece.end(), std::make_pair(t, std::size_t(0))) - piece.begin());
    };
    auto piece_of = [&](std::size_t t) { return piece[index_of(t)].second; };
    std::vector<std::size_t> cuts, group(piece.size());
    for(std::size_t i = 0; i < group.size(); ++i) group[i] = i;
    for(std::size_t i = 0; i < piece.size(); ++i) {
      const std::size_t t = piece[i].first, lv = local_index(t, v);
      for(std::size_t f = 0; f < 4; ++f) {
        const std::size_t tf = 4 * t + f, other = neighbour[tf];
        if(f == lv || other == none || surface_of[tf] != none) continue;
        if(piece_of(other / 4) != piece[i].second) { if(tf < other) cuts.push_back(tf); continue; }
        const std::size_t j = std::size_t(std::lower_bound(piece.begin(), piece.end(), std::make_pair(other / 4, std::size_t(0))) - piece.begin());
        std::size_t a = find(group, i), b = find(group, j);
        if(a != b) group[std::max(a, b)] = std::min(a, b);
      }
    }
    // one connected set of tetrahedra per piece
    std::map<std::size_t, std::size_t> root_of_piece;
    for(std::size_t i = 0; i < piece.size(); ++i) {
      auto it = root_of_piece.emplace(piece[i].second, find(group, i)).first;
      if(it->second != find(group, i)) return false;
    }
    if(cuts.empty() || root_of_piece.size() < 2) return false;
    for(std::size_t tf : cuts) {
      cut_mask[tf] |= (unsigned char)(1u << local_index(tf / 4, v));
      cut_mask[neighbour[tf]] |= (unsigned char)(1u << local_index(neighbour[tf] / 4, v));
    }
    return true;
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
