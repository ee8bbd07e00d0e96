// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/parameters.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/collapse_skewed_faces_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/cone_decomposition_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/corner_decomposition_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/crust_dual_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/crust_filter_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/crust_sampler_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/domain_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/local_frame_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/dual_builder_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/protection_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/restricted_dual_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_sampler_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetrahedral_dual_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetgen_surface_3.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/// \ingroup PkgPolyhedralDualMesh3Functions
/// What a run did, with the time of each phase in seconds.
struct Report
{
  std::size_t model_faces = 0, model_edges = 0, concave_edges = 0, model_vertices = 0;
  std::size_t sites = 0, boundary_sites = 0, tetrahedra = 0, cells = 0, t_vertices = 0, empty_cells = 0;
  std::size_t regions = 1, background_tetrahedra = 0, cut_sites = 0;
  /// `Concave_method::CONE`: the cut cells split into cones, and the cones they became
  std::size_t decomposed_cells = 0, cone_cells = 0;
  /// `Concave_method::CONE`: cut sites whose cells stay cut, not cones (their site is not
  /// inside every piece's faces as the decomposition needs it)
  std::size_t undecomposed_sites = 0;
  /// `Concave_method::INSERT`: the strips' triangles as inserted (before TetGen refines them);
  /// the halvings of a concave surface edge's strip where it would cross or come near the
  /// surface or another strip (each halving counts), and the edges whose strip was left out
  /// after four; the vertices of the strips whose cells they do not cut (on their free
  /// edges: healed)
  std::size_t strip_triangles = 0, narrowed_strip_triangles = 0, dropped_strip_triangles = 0, healed_sites = 0;
  /// `Concave_method::INSERT`: the strips' width (the cell size; half of it, or 0 for no
  /// strips, where TetGen failed with them: the failures, in order)
  double strip_width = 0;
  std::vector<std::string> strip_failures;
  std::size_t fin_triangles = 0;     ///< tetrahedral pipeline: triangles of the input's own internal fins, inserted with the strips
  std::size_t flattened_faces = 0;  ///< general pipeline and tetrahedral duals: rejected faces flattened onto a line
  std::size_t merged_cells = 0;     ///< prism layers' tetrahedral core: cells merged into neighbours where a face flattening left rejected
  double finest_size = 0;           ///< general and crust pipelines: the smallest spacing the sizing field asks for
  std::size_t balls = 0;            ///< crust pipeline: surface balls
  std::size_t uncovered_points = 0; ///< crust pipeline: surface candidates no ball covers
  std::size_t removed_sites = 0;    ///< crust pipeline: sites removed to mend faces OpenFOAM would reject
  bool unmerged_assembly = false;   ///< crust pipeline: merging the vertices within rounding of each other broke a cell, so only equal ones were
  /// the pipeline checked the topology of the mesh it returns (`check_mesh_topology()`, as
  /// the crust pipeline and the dual of a tetrahedral mesh do): a caller need not again
  bool topology_checked = false;
  double domain_volume = 0;         ///< the volume of the meshed regions, from the input triangles
  bool general_pipeline = false;
  bool planar_pipeline = false;     ///< the cells were cut from the local cones at the sites (planar faces)
  bool tetrahedral_pipeline = false; ///< the dual of TetGen's tetrahedralization of the surface (Pipeline::TETRAHEDRAL)
  double time_classify = 0, time_sample = 0, time_delaunay = 0, time_cospherical = 0, time_cells = 0, time_assemble = 0;
  double time_mending = 0;          ///< crust pipeline: removing the sites of rejected faces (the rounds' cells and assembly are in theirs)
  double time_release = 0;          ///< freeing the triangulation and the other data of the meshing, once the mesh is made
  double time_layers = 0;           ///< `polyhedral_dual_mesh_with_prism_layers_3()`: the layers' inner surface, the walls' remeshing (curved models) and the prisms, not the core
  std::vector<std::array<double, 3> > site_points;   ///< the Delaunay sites, if `CGAL::parameters::report_site_points()`
  /// planar pipeline from a user's triangulation: its copy became the sites' Delaunay
  /// triangulation (false: its vertices were triangulated anew, see `polyhedral_dual_mesh_3()`)
  bool given_triangulation_used = false;
  std::size_t sites_inserted = 0;    ///< sites the given triangulation lacked, inserted into it
  std::size_t vertices_removed = 0;  ///< vertices of the given triangulation that are no site, removed from it
  /// dual of a tetrahedral mesh: faces between two tetrahedra whose centroid became a dual
  /// vertex, where the dual face of an edge would otherwise turn backwards
  std::size_t face_centroids = 0;
  /// dual of a weighted tetrahedral mesh (`Tetrahedral_mesh_3::point_weights`, Mesh_3's):
  /// tetrahedra whose dual vertex is their orthocentre, a vertex of the power diagram (the
  /// others have their centroid)
  std::size_t orthocentres = 0;
};

namespace internal {

// The triangulation's vertices in the order of their site indices, into the report.
template <class DT>
void report_site_points(const DT& dt, const Options& options, Report& r)
{
  if(!options.report_sites) return;
  std::vector<std::pair<std::size_t, std::array<double, 3> > > sites;
  sites.reserve(dt.number_of_vertices());
  for(auto v : dt.finite_vertex_handles())
    sites.emplace_back(v->info(), std::array<double, 3>{{v->point().x(), v->point().y(), v->point().z()}});
  std::sort(sites.begin(), sites.end());
  r.site_points.clear();
  r.site_points.reserve(sites.size());
  for(const auto& s : sites) r.site_points.push_back(s.second);
}

} // namespace internal

namespace internal {

// The corner of an edge site's cone, or -1: an end of its edge within `locality`, with a
// face of its own (not one of the edge's two) whose plane lies within `reach` of the site.
template <class EK>
int corner_near_edge_site(const Domain_3<EK>& d, const std::vector<int>& corner_of_vertex, const Site& s,
                          double reach, double locality)
{
  const auto& e = d.edges[std::size_t(s.ref)];
  int best = -1;
  double nearest = locality * locality;
  for(std::size_t v : {e.chain.front(), e.chain.back()}) {
    const auto& c = d.surface.points[v];
    const double d2 = squared_distance_between(c, s.point);
    if(corner_of_vertex[v] < 0 || !(d2 < nearest)) continue;
    for(int f : d.faces_at(v)) {
      if(f == e.face[0] || f == e.face[1]) continue;
      const auto& n = d.faces[std::size_t(f)].unit_normal;
      const double off = n[0] * (s.point[0] - c[0]) + n[1] * (s.point[1] - c[1]) + n[2] * (s.point[2] - c[2]);
      if(std::abs(off) < reach) { nearest = d2; best = corner_of_vertex[v]; break; }
    }
  }
  return best;
}

// Squared distance from p to the polyline `chain` of the surface's points; `beside`: whether
// the nearest point is none of the chain's two ends.
inline double squared_distance_to_chain(const Triangle_surface_3& s, const std::vector<std::size_t>& chain,
                                        const std::array<double, 3>& p, bool& beside)
{
  double best = 1e300;
  beside = false;
  for(std::size_t k = 0; k + 1 < chain.size(); ++k) {
    const auto &a = s.points[chain[k]], &b = s.points[chain[k + 1]];
    double ab[3], ap[3], t = 0, l2 = 0;
    for(int i = 0; i < 3; ++i) { ab[i] = b[i] - a[i]; ap[i] = p[i] - a[i]; t += ab[i] * ap[i]; l2 += ab[i] * ab[i]; }
    t = l2 > 0 ? std::min(1.0, std::max(0.0, t / l2)) : 0.0;
    double d2 = 0;
    for(int i = 0; i < 3; ++i) d2 += (ap[i] - t * ab[i]) * (ap[i] - t * ab[i]);
    if(d2 < best) { best = d2; beside = !((k == 0 && t == 0) || (k + 2 == chain.size() && t == 1)); }
  }
  return best;
}

// The acute convex model edge whose wedge a face site's cone is, or -1: an edge of its face
// (in `face_edges`) beside it, within `locality`, whose other face's plane lies within `reach`
// of it (the nearest such), and not within `reach` of an end that is a corner of a concave
// edge (beyond the edge's ends, and around such an end, the other face's plane need not
// bound the model).
template <class EK>
int acute_edge_near_face_site(const Domain_3<EK>& d, const std::vector<std::vector<int> >& face_edges,
                              const std::vector<char>& end_of_concave_edge, const Site& s, double reach, double locality)
{
  int best = -1;
  double nearest = reach;
  for(int e : face_edges[std::size_t(s.ref)]) {
    const auto& me = d.edges[std::size_t(e)];
    const int other = me.face[0] == s.ref ? me.face[1] : me.face[0];
    const auto& n = d.faces[std::size_t(other)].unit_normal;
    const auto& c = d.surface.points[me.chain.front()];
    const double off = std::abs(n[0] * (s.point[0] - c[0]) + n[1] * (s.point[1] - c[1]) + n[2] * (s.point[2] - c[2]));
    bool beside = false;
    if(!(off < nearest) || !(squared_distance_to_chain(d.surface, me.chain, s.point, beside) < locality * locality) || !beside)
      continue;
    bool near_concave_corner = false;
    for(std::size_t v : {me.chain.front(), me.chain.back()}) {
      near_concave_corner = near_concave_corner ||
                            (end_of_concave_edge[v] && squared_distance_between(d.surface.points[v], s.point) < reach * reach);
    }
    if(near_concave_corner) continue;
    nearest = off;
    best = e;
  }
  return best;
}

// The convex pieces of each site's local cone. An edge site within 2 H of the plane of
// another face of a corner of its edge (and within 8 H of that corner) takes the pieces
// of the corner's cone: its Voronoi cell may reach that plane (a concave edge at a small
// angle to a face of its corner: the cell left the model through that face), and the
// corner's cone is the model there. Likewise a face site within 2 H of the plane of the
// other face of an acute convex edge of its face (below 87 degrees: right angles, turned,
// are not; within 4 H of that edge) takes the edge's wedge: its Voronoi cell may reach that
// face's plane.
template <class EK>
std::vector<std::vector<Cone<EK> > > site_pieces(const Domain_3<EK>& d, const Surface_queries& q,
                                                 const std::vector<Site>& sites, double h)
{
  auto inside = [&q](const std::array<double, 3>& p) { return q.is_inside(Surface_queries::Point_3(p[0], p[1], p[2])); };
  Corner_decomposition_3<EK, decltype(inside)> corner(d, inside);
  std::vector<std::vector<Cone<EK> > > corner_pieces;
  std::vector<int> corner_of_vertex(d.surface.points.size(), -1);
  for(std::size_t c = 0; c < d.corners.size(); ++c) {
    corner_pieces.push_back(corner(d.corners[c]));
    corner_of_vertex[d.corners[c]] = int(c);
  }
  std::vector<std::vector<int> > acute_face_edges(d.faces.size());
  std::vector<char> end_of_concave_edge(d.surface.points.size(), 0);
  for(std::size_t e = 0; e < d.edges.size(); ++e) {      // the acute convex edges (outward normals over 93 degrees apart)
    if(d.edges[e].concave) end_of_concave_edge[d.edges[e].chain.front()] = end_of_concave_edge[d.edges[e].chain.back()] = 1;
    const auto &n0 = d.faces[std::size_t(d.edges[e].face[0])].unit_normal, &n1 = d.faces[std::size_t(d.edges[e].face[1])].unit_normal;
    if(!d.edges[e].concave && n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2] < -0.05)
      for(int f : d.edges[e].face) acute_face_edges[std::size_t(f)].push_back(int(e));
  }
  std::vector<std::vector<Cone<EK> > > out;
  out.reserve(sites.size());
  for(const Site& s : sites) {
    switch(s.kind) {
      case Site::INTERIOR: out.push_back({Cone<EK>()}); break;
      case Site::FACE: {
        const int e = acute_edge_near_face_site(d, acute_face_edges, end_of_concave_edge, s, 2 * h, 4 * h);
        out.push_back(e >= 0 ? d.edge_pieces(e) : d.face_pieces(s.ref));
        break;
      }
      case Site::EDGE: {
        const int c = corner_near_edge_site(d, corner_of_vertex, s, 2 * h, 8 * h);
        out.push_back(c >= 0 ? corner_pieces[std::size_t(c)] : d.edge_pieces(s.ref));
        break;
      }
      case Site::CORNER: out.push_back(corner_pieces[std::size_t(s.ref)]); break;
    }
  }
  return out;
}

// Face sites that would own points of other faces are dropped; then the balls
// are rebuilt from the final boundary sites and guard the interior sampling.
template <class EK>
void protect_boundary(const Domain_3<EK>& d, double h, std::vector<Site>& sites, Sampler_3<EK>& sampler,
                      std::unique_ptr<Protection_3<EK> >& protection)
{
  protection.reset(new Protection_3<EK>(d, h));
  protection->threads = sampler.threads;
  protection->build(sites);
  std::vector<char> admitted(sites.size());
  for_each_index(sampler.threads, sites.size(), [&](std::size_t i) {
    const Site& s = sites[i];
    admitted[i] = s.kind != Site::FACE || protection->admits(s.point, {s.ref});
  }, 1024);
  std::vector<Site> kept, removed;
  for(std::size_t i = 0; i < sites.size(); ++i) (admitted[i] ? kept : removed).push_back(sites[i]);
  sites.swap(kept);
  protection->remove_sites(removed, sites);
  Protection_3<EK>* p = protection.get();
  sampler.admit = [p](const std::array<double, 3>& x, double clearance) {
    return clearance >= p->max_radius() || p->admits(x, {});     // the balls are centred on the surface
  };
}

inline void remove_duplicate_sites(std::vector<Site>& sites)
{
  std::stable_sort(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.point < b.point; });
  sites.erase(std::unique(sites.begin(), sites.end(), [](const Site& a, const Site& b) { return a.point == b.point; }),
              sites.end());
}

// The sites along a Hilbert curve: neighbouring sites, hence their Delaunay stars
// and Voronoi vertices, lie near each other in memory, and the cells are numbered
// along the curve (a small bandwidth, as OpenFOAM's renumberMesh would make it).
inline void sort_sites_along_hilbert_curve(std::vector<Site>& sites)
{
  std::vector<std::array<double, 3> > points;
  points.reserve(sites.size());
  for(const Site& s : sites) points.push_back(s.point);
  std::vector<Site> sorted;
  sorted.reserve(sites.size());
  for(std::size_t i : hilbert_order(points)) sorted.push_back(sites[i]);
  sites.swap(sorted);
}

inline double default_size(const Triangle_surface_3& s)
{
  Bbox_3 b;
  for(const auto& p : s.points) b += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
  const double dx = b.xmax() - b.xmin(), dy = b.ymax() - b.ymin(), dz = b.zmax() - b.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz) / 20;
}

inline Bbox_3 enlarged_bbox(const Triangle_surface_3& s)
{
  Bbox_3 b;
  for(const auto& p : s.points) b += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
  const double m = 0.1 * std::max({b.xmax() - b.xmin(), b.ymax() - b.ymin(), b.zmax() - b.zmin()});
  return Bbox_3(b.xmin() - m, b.ymin() - m, b.zmin() - m, b.xmax() + m, b.ymax() + m, b.zmax() + m);
}

} // namespace internal

namespace internal {

// With the user's boundary points the sample may not conform to the boundary (a
// cell then leaves the model): the cells' volume must be the model's.
inline void check_user_sample_conforms(const Polyhedral_mesh_3& mesh, const Triangle_surface_3& s)
{
  const double model = enclosed_volume(s);
  const std::array<double, 3> r = reference_point(s);
  auto local = [&](std::size_t i) {
    const auto& p = mesh.points[i];
    return std::array<double, 3>{{p[0] - r[0], p[1] - r[1], p[2] - r[2]}};
  };
  double cells = 0;
  for(std::size_t f = mesh.neighbour.size(); f < mesh.faces.size(); ++f) {   // divergence theorem on the boundary faces
    const auto& F = mesh.faces[f];
    const auto o = local(F[0]);
    for(std::size_t k = 1; k + 1 < F.size(); ++k) {
      const auto b = local(F[k]), c = local(F[k + 1]);
      cells += (o[0] * (b[1] * c[2] - b[2] * c[1]) - o[1] * (b[0] * c[2] - b[2] * c[0]) + o[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
    }
  }
  if(!(std::abs(cells - model) <= 1e-9 * std::abs(model)))
    throw std::runtime_error("the given points are not boundary-conforming: the cells cover a volume of " +
                             std::to_string(cells) + " instead of " + std::to_string(model) +
                             " (give points on every model face and edge, dense enough near the boundary)");
}

/// A user's triangulation to adopt as the sites' one (planar pipeline), and the offset
/// of the local frame its points are moved by.
struct Given_triangulation
{
  typedef Site_triangulation_types_3<Site_concurrency_tag> Types;
  typename Types::Copy copy;
  std::array<double, 3> offset{{0, 0, 0}};
};

// Concave_method::CONE: each split site's pieces decomposed into cones from its apex.
inline Polyhedral_mesh_3 decompose_split_sites(Polyhedral_mesh_3 mesh, const std::vector<Split_site>& split, Report& r)
{
  std::size_t skipped = 0;
  const std::vector<Cone_group> groups = cone_groups(mesh, split, skipped);
  Cone_statistics stats;
  Polyhedral_mesh_3 out = Cone_decomposer_3(mesh, groups)(&stats);
  r.decomposed_cells = stats.decomposed_cells;
  r.cone_cells = stats.cone_cells;
  r.undecomposed_sites = skipped + stats.kept_groups;
  return out;
}

template <class EK>
Polyhedral_mesh_3 planar_pipeline(const Triangle_surface_3& surface, const Options& options, double h,
                                  Domain_3<EK>& domain, Report& r, Real_timer& timer,
                                  const Given_triangulation* given)
{
  auto phase = [&](double& t) { t = timer.time(); timer.reset(); };
  auto progress = options.progress ? options.progress : [](const std::string&, double) {};
  Surface_queries queries(domain);
  phase(r.time_classify);

  progress("sample", 0);
  Sampler_3<EK> sampler(domain, queries, h);
  sampler.threads = options.threads;
  std::vector<Site> sites;
  std::unique_ptr<Protection_3<EK> > protection;
  // user points on the boundary: they are the boundary sample (with the model vertices)
  const std::vector<std::size_t> user_order = hilbert_order(options.points);    // walked once or twice
  const bool user_boundary = sampler.user_boundary_points(options.points, sites, &user_order) > 0;
  if(user_boundary) {
    for(std::size_t c = 0; c < domain.corners.size(); ++c)
      sites.push_back({surface.points[domain.corners[c]], Site::CORNER, int(c)});
    r.boundary_sites = sites.size();
    sampler.user_interior_points(options.points, sites, &user_order);
  } else {
    sampler.sample_boundary(sites);
    protect_boundary(domain, h, sites, sampler, protection);
    r.boundary_sites = sites.size();
    if(options.points.empty()) sampler.sample_interior(sites);
    else sampler.filter_user_points(options.points, sites, &user_order);
  }
  remove_duplicate_sites(sites);
  sort_sites_along_hilbert_curve(sites);
  std::vector<std::vector<Cone<EK> > > pieces = site_pieces(domain, queries, sites, h);
  phase(r.time_sample);

  progress("delaunay", 0);
  Dual_builder_3<EK> builder(domain, sites, pieces);
  builder.progress = progress;
  builder.merge_pieces = (options.concave == Concave_method::NONE);
  builder.threads = options.threads;
  if(given) {
    const auto adoption = builder.triangulate_from(given->copy, given->offset);
    r.given_triangulation_used = adoption.adopted;
    r.sites_inserted = adoption.inserted;
    r.vertices_removed = adoption.removed;
  } else {
    builder.triangulate();
  }
  phase(r.time_delaunay);
  builder.group_cospherical_cells();
  phase(r.time_cospherical);

  builder.build_cells(enlarged_bbox(surface));
  r.t_vertices = builder.insert_t_vertices();
  phase(r.time_cells);

  progress("assemble", 0);
  r.tetrahedra = builder.triangulation().number_of_finite_cells();
  report_site_points(builder.triangulation(), options, r);
  const bool cones = options.concave == Concave_method::CONE;
  const std::vector<Split_site> split = cones ? builder.split_sites() : std::vector<Split_site>();
  builder.release_triangulation();
  std::vector<std::vector<Cone<EK> > >().swap(pieces);
  Polyhedral_mesh_3 mesh = builder.assemble_once(surface.patch_names);
  if(cones) mesh = decompose_split_sites(std::move(mesh), split, r);
  mesh.region_names = {"region0"};
  for(const auto& seed : surface.region_seeds) {      // one region: the seeds name it
    if(!queries.is_inside(Surface_queries::Point_3(seed.point[0], seed.point[1], seed.point[2])))
      throw std::invalid_argument("the seed of region " + seed.name + " lies outside the model");
    mesh.region_names[0] = seed.name;
  }
  mesh.cell_region.assign(mesh.number_of_cells, 0);
  if(user_boundary) check_user_sample_conforms(mesh, surface);
  phase(r.time_assemble);

  r.domain_volume = enclosed_volume(surface);
  r.planar_pipeline = true;
  r.model_faces = domain.faces.size();
  r.model_edges = domain.edges.size();
  r.concave_edges = std::size_t(domain.number_of_concave_edges());
  r.model_vertices = domain.corners.size();
  r.sites = sites.size();
  r.empty_cells = builder.number_of_empty_cells();
  return mesh;
}

// Output patches: input patches with boundary triangles; face zones: input
// patches with triangles between two regions.
inline void patches_and_zones(const Triangle_surface_3& s, const Background_mesh_3& bg, std::vector<int>& tri_patch,
                              std::vector<int>& tri_zone, std::vector<std::string>& patch_names,
                              std::vector<std::string>& zone_names)
{
  std::vector<int> patch_id(s.patch_names.size(), -1), zone_id(s.patch_names.size(), -1);
  tri_patch.assign(s.triangles.size(), -1);
  tri_zone.assign(s.triangles.size(), -1);
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::size_t p = s.triangle_patch[t];
    const bool internal = bg.triangle_regions[t][0] >= 0 && bg.triangle_regions[t][1] >= 0;
    std::vector<int>& id = internal ? zone_id : patch_id;
    std::vector<std::string>& names = internal ? zone_names : patch_names;
    if(id[p] < 0) { id[p] = int(names.size()); names.push_back(s.patch_names[p]); }
    (internal ? tri_zone : tri_patch)[t] = id[p];
  }
}

// The regions' volume: triangles between a region and the outside (cavities
// included) bound it; internal triangles bound none of the whole.
inline double regions_volume(const Triangle_surface_3& s, const Background_mesh_3& bg)
{
  const std::array<double, 3> o = reference_point(s);
  double v = 0;
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    const std::array<int, 2>& r = bg.triangle_regions[t];
    if((r[0] >= 0) == (r[1] >= 0)) continue;
    const double w = tetrahedron_volume(s, t, o);
    v += r[0] >= 0 ? w : -w;   // the region on the negative side: the normal points out of it
  }
  return v;
}

inline std::vector<std::string> region_names(const Triangle_surface_3& s, const Background_mesh_3& bg)
{
  std::vector<std::string> names;
  for(int r = 0; r < bg.number_of_regions; ++r) names.push_back("region" + std::to_string(r));
  for(const auto& seed : s.region_seeds) {
    const int region = bg.region_of(seed.point);
    if(region < 0) throw std::invalid_argument("the seed of region " + seed.name + " lies outside the model");
    names[std::size_t(region)] = seed.name;
  }
  return names;
}

// What the crust and general pipelines know of a model before sampling it: TetGen's
// tetrahedralization of the surface (regions, point location), the feature edges and
// smooth patches, and the curvature-aware spacing.
struct Curved_model
{
  Background_mesh_3 bg;
  Surface_features_3 features;
  std::unique_ptr<Sizing_field_3> sizing;

  // `thin_walls`: the spacing also follows the thickness of the solid and of its gaps,
  // down to H/16 (the crust's balls of two sides must not meet); else only the curvature.
  // `tetrahedra`: the background's tets are needed (else a single solid goes without).
  Curved_model(const Triangle_surface_3& s, const Options& options, double h, bool thin_walls, bool tetrahedra)
    : bg(s), features(s, bg, options.feature_angle)
  {
    bg.build(tetrahedra, h);
    features.build();
    const double h_min = options.min_size > 0 ? options.min_size : h / 2;
    const double h_thin = !thin_walls ? 0 : options.min_size > 0 ? h_min : h / 16;
    sizing.reset(new Sizing_field_3(s, features, h, h_min, h_thin, options.threads));
  }

  /// The model's part of the report: features, background, regions and their volume.
  void report(const Triangle_surface_3& s, Report& r) const
  {
    std::size_t concave = 0;
    for(const auto& c : features.concave) concave += (c.a >= 0);
    r.model_faces = std::size_t(features.number_of_patches);
    r.model_edges = features.chains.size();
    r.concave_edges = concave;
    r.model_vertices = features.corners.size();
    r.background_tetrahedra = bg.tets.size();
    r.regions = std::size_t(bg.number_of_regions);
    r.domain_volume = regions_volume(s, bg);
  }
};

// The mesh's cell regions from the builder's, through its dense renumbering (cells
// left without faces go).
template <class Builder>
void assign_cell_regions(const Builder& builder, Polyhedral_mesh_3& mesh)
{
  const std::vector<std::size_t> dense = builder.dense_cells();
  mesh.cell_region.assign(mesh.number_of_cells, 0);
  for(std::size_t c = 0; c < dense.size(); ++c) mesh.cell_region[dense[c]] = builder.cell_regions()[c];
}

template <class EK>
Polyhedral_mesh_3 general_pipeline(const Triangle_surface_3& surface, const Options& options, double h,
                                   Report& r, Real_timer& timer)
{
  auto phase = [&](double& t) { t = timer.time(); timer.reset(); };
  auto progress = options.progress ? options.progress : [](const std::string&, double) {};
  r.general_pipeline = true;
  progress("tetgen", 0);
  const Curved_model model(surface, options, h, false, true);
  const Background_mesh_3& bg = model.bg;
  const Surface_features_3& features = model.features;
  const Sizing_field_3& sizing = *model.sizing;
  r.finest_size = sizing.finest();
  phase(r.time_classify);

  progress("sample", 0);
  Surface_sampler_3 sampler(surface, features, bg, sizing);
  std::vector<Site> sites;
  sampler.sample_boundary(sites);
  r.boundary_sites = sites.size();
  if(options.points.empty()) sampler.sample_interior(sites);
  else sampler.filter_user_points(options.points, sites);
  remove_duplicate_sites(sites);
  phase(r.time_sample);

  std::vector<int> tri_patch, tri_zone;
  std::vector<std::string> patch_names, zone_names;
  patches_and_zones(surface, bg, tri_patch, tri_zone, patch_names, zone_names);
  progress("delaunay", 0);
  Restricted_dual_3<EK> builder(surface, bg, features, sites, tri_patch, tri_zone);
  builder.progress = progress;
  builder.cut_concave = (options.concave == Concave_method::CUT);
  builder.triangulate_sites();
  phase(r.time_delaunay);
  builder.group_cospherical_cells();
  phase(r.time_cospherical);

  builder.build([&](const std::array<double, 3>& p) { return sampler.distance_to_surface(p); });
  r.t_vertices = builder.insert_t_vertices();
  builder.remove_straight_vertices();
  builder.join_rejected_faces();
  phase(r.time_cells);

  Polyhedral_mesh_3 mesh = builder.assemble(patch_names, zone_names);
  mesh.region_names = region_names(surface, bg);
  assign_cell_regions(builder, mesh);
  r.flattened_faces = Skewed_face_collapser(mesh, 3.75).run();
  phase(r.time_assemble);

  model.report(surface, r);
  r.sites = sites.size();
  r.tetrahedra = builder.triangulation().number_of_finite_cells();
  r.cut_sites = builder.number_of_cut_cells();
  report_site_points(builder.triangulation(), options, r);
  return mesh;
}

// Rounds of the crust pipeline that remove the sites of rejected faces (between two
// builds of the mesh, and at most that many builds after the first), and what
// rejects a face: skewness above 3.5 (checkMesh: 4), non-orthogonality above 45
// degrees (checkMesh warns above 70). A lower non-orthogonality costs few sites: at
// 45 rather than 75 the bunny loses 25% of its cells, keeps its volume error within
// 0.2% and its average non-orthogonality falls from 19 to 15 degrees.
constexpr int crust_mending_rounds = 30, crust_mesh_builds = 4;
constexpr double crust_max_skewness = 3.5, crust_max_non_orthogonality = 45;

// The balls each site lies on (seeds; none for the other sites), found by point.
inline std::vector<std::vector<int> > balls_of_sites(const std::vector<Site>& sites,
                                                     const std::vector<Crust_sampler_3::Seed>& seeds)
{
  std::map<std::array<double, 3>, std::size_t> seed_at;
  for(std::size_t k = 0; k < seeds.size(); ++k) seed_at.emplace(seeds[k].point, k);
  std::vector<std::vector<int> > balls(sites.size());
  for(std::size_t i = 0; i < sites.size(); ++i) {
    if(sites[i].kind != Site::FACE) continue;
    auto it = seed_at.find(sites[i].point);
    if(it != seed_at.end()) balls[i] = seeds[it->second].balls;
  }
  return balls;
}

// The mesh of the crust builder's cells, their rounded vertices merged along the cells'
// edges (`unmerged` false) or, where that breaks a cell (rounding merged vertices into
// a knot), only the equal ones.
template <class Builder>
Polyhedral_mesh_3 assemble_crust_mesh(Builder& builder, const std::vector<std::string>& patch_names,
                                      const std::vector<std::string>& zone_names, bool unmerged)
{
  builder.merge_mode = unmerged ? Builder::Merge::EQUAL : Builder::Merge::EDGES;
  Polyhedral_mesh_3 mesh = builder.assemble(patch_names, zone_names);
  assign_cell_regions(builder, mesh);
  return mesh;
}

// The crust pipeline: balls on the surface, seeds at the corners of their union
// (in pairs across the surface), the graded lattice inside; the whole Voronoi
// cells of the seeds and lattice points of the regions.
template <class EK>
Polyhedral_mesh_3 crust_pipeline(const Triangle_surface_3& surface, const Options& options, double h,
                                 Report& r, Real_timer& timer)
{
  auto phase = [&](double& t) { t = timer.time(); timer.reset(); };
  auto progress = options.progress ? options.progress : [](const std::string&, double) {};
  r.general_pipeline = true;
  progress("tetgen", 0);
  const Curved_model model(surface, options, h, true, false);
  const Background_mesh_3& bg = model.bg;
  const Surface_features_3& features = model.features;
  const Sizing_field_3& sizing = *model.sizing;
  r.finest_size = sizing.finest();
  phase(r.time_classify);

  progress("sample", 0);
  Crust_sampler_3 sampler(surface, features, bg, sizing);
  sampler.threads = options.threads;
  sampler.sample_balls();
  r.balls = sampler.balls().size();
  r.uncovered_points = sampler.uncovered_points();
  std::vector<Site> sites;
  const std::vector<Crust_sampler_3::Seed> seeds = sampler.seeds();
  for(const auto& s : seeds) sites.push_back({s.point, Site::FACE, s.region});
  r.boundary_sites = sites.size();
  if(options.points.empty()) sampler.sample_interior(sites);
  else sampler.filter_user_points(options.points, sites);
  const Bbox_3 box = enlarged_bbox(surface);       // guards: no cell of a region is unbounded
  for(int k = 0; k < 8; ++k)
    sites.push_back({{{(k & 1) ? box.xmax() : box.xmin(), (k & 2) ? box.ymax() : box.ymin(), (k & 4) ? box.zmax() : box.zmin()}},
                     Site::CORNER, -1});
  remove_duplicate_sites(sites);
  sort_sites_along_hilbert_curve(sites);
  phase(r.time_sample);
  std::vector<int> tri_patch, tri_zone;
  std::vector<std::string> patch_names, zone_names;
  patches_and_zones(surface, bg, tri_patch, tri_zone, patch_names, zone_names);
  std::vector<std::array<double, 3> > centres;
  for(const auto& b : sampler.balls()) centres.push_back(b.c);
  const std::vector<std::vector<int> > site_balls = balls_of_sites(sites, seeds);
  progress("delaunay", 0);
  Crust_dual_3<EK> builder(sites, site_balls, centres, surface, tri_patch, tri_zone, sizing.finest());
  builder.progress = progress;
  builder.threads = options.threads;
  builder.triangulate();
  phase(r.time_delaunay);
  // Mesh; remove the sites of the faces OpenFOAM would reject, judging again only the
  // cells that changed (read off the triangulation), until none is rejected; mesh again
  // (building only the cells that changed, the other faces kept) and judge the whole
  // mesh, which rounding may have changed.
  Polyhedral_mesh_3 mesh;
  Site_remover remover(site_balls);
  const Face_limits limits(crust_max_skewness, crust_max_non_orthogonality);
  std::vector<Vec3> centre(sites.size());
  std::vector<double> volume(sites.size(), 0.0);
  for(int build = 0;; ++build) {
    builder.group_cospherical_cells();
    r.time_cospherical += timer.time(); timer.reset();
    builder.build_cells();
    r.time_cells += timer.time(); timer.reset();
    auto judge = [&] {
      const std::size_t n = mark_sites_of_rejected_faces(mesh, builder.site_of_cell(), limits, remover, centre, volume,
                                                         options.threads);
      r.time_mending += timer.time(); timer.reset();
      return n;
    };
    std::size_t n = 0;
    if(build == 0) {     // the first build judged as built: most of it will be mended and built again
      n = mark_sites_of_rejected_built_faces(builder, limits, remover, centre, volume, options.threads);
      r.time_mending += timer.time(); timer.reset();
    }
    if(n == 0) {      // the mesh to give, judged: its topology checked, else merged less and judged again
      progress("assemble", 0);
      mesh = assemble_crust_mesh(builder, patch_names, zone_names, false);
      r.time_assemble += timer.time(); timer.reset();
      n = build == crust_mesh_builds ? 0 : judge();
    }
    if(n == 0) {
      std::string problem;
      r.unmerged_assembly = !check_mesh_topology(mesh, problem, options.threads);
      if(r.unmerged_assembly) mesh = assemble_crust_mesh(builder, patch_names, zone_names, true);
      r.time_assemble += timer.time(); timer.reset();
      if(build < crust_mesh_builds && r.unmerged_assembly) n = judge();
    }
    if(n == 0) break;
    mesh = Polyhedral_mesh_3();     // judged: released before the mending and the next build (a lower peak)
    for(int round = 0; n > 0 && round < crust_mending_rounds; ++round) {
      const std::vector<std::size_t> changed = builder.remove_sites(remover.marks);
      n = mark_sites_of_rejected_faces(builder, sites, changed, limits, remover, centre, volume);
    }
    r.time_mending += timer.time(); timer.reset();
  }
  r.topology_checked = !r.unmerged_assembly;     // the last check passed on the mesh given out
  r.removed_sites = builder.number_of_removed_sites();
  r.tetrahedra = builder.triangulation().number_of_finite_cells();
  r.sites = builder.triangulation().number_of_vertices();
  report_site_points(builder.triangulation(), options, r);
  mesh.region_names = region_names(surface, bg);
  r.time_assemble += timer.time(); timer.reset();

  model.report(surface, r);
  return mesh;
}

} // namespace internal

namespace internal {

inline Polyhedral_mesh_3 tetrahedral_dual_mesh(const Tetrahedral_mesh_3& tets, const Options& options, Report* report);

// Pipeline::TETRAHEDRAL: the dual of TetGen's tetrahedralization of a closed single-region
// surface; with Concave_method::INSERT, with the strips of Algorithm II inside it (and the
// cut of Algorithm IV at the vertices the strips do not separate: their ends).
inline Polyhedral_mesh_3 tetgen_dual_pipeline(const Triangle_surface_3& surface, const Options& options, double h,
                                              Report& r)
{
  if(!options.points.empty())
    throw std::invalid_argument("the tetrahedral pipeline (and Concave_method::INSERT) meshes TetGen's points: "
                                "given interior points do not apply");
  for(const auto& e : edge_uses(surface.triangles))
    if(e.second != 2 || surface.region_seeds.size() > 1)
      throw std::invalid_argument("the tetrahedral pipeline (and Concave_method::INSERT) meshes one region: "
                                  "this model has several (internal surfaces)");
  const std::string region = surface.region_seeds.empty() ? std::string("region0") : surface.region_seeds[0].name;
  // TetGen may fail on the strips (near the walls of scanned models): again with strips
  // half as wide, then without (the concave vertices cut by Algorithm IV alone)
  Concave_strips_3 strips;
  Tetrahedral_mesh_3 tets;
  double used_width = 0;
  std::vector<std::string> failures;
  for(double width : {h, 0.5 * h, 0.0}) {
    if(options.concave != Concave_method::INSERT && width > 0) continue;
    strips = width > 0 ? concave_strips(surface, options.feature_angle, width) : Concave_strips_3();
    strips.triangles.insert(strips.triangles.end(), surface.fin_triangles.begin(), surface.fin_triangles.end());
    try {
      tets = tetrahedralize_with_strips(surface, strips, h, region);
      used_width = width;
      break;
    } catch(const std::runtime_error& e) {
      if(width == 0) throw;
      failures.push_back(e.what());
    }
  }
  Options dual = options;
  if(dual.concave == Concave_method::INSERT) dual.concave = Concave_method::CUT;
  Polyhedral_mesh_3 mesh = tetrahedral_dual_mesh(tets, dual, &r);
  r.concave_edges = strips.concave_segments;
  r.strip_triangles = strips.triangles.size() - surface.fin_triangles.size();
  r.fin_triangles = surface.fin_triangles.size();
  r.narrowed_strip_triangles = strips.narrowed;
  r.dropped_strip_triangles = strips.dropped;
  r.strip_width = used_width;
  r.strip_failures = failures;
  r.tetrahedral_pipeline = true;
  return mesh;
}

// polyhedral_dual_mesh_3() in the model's own coordinates
template <class EK>
Polyhedral_mesh_3 mesh_in_place(const Triangle_surface_3& surface, const Options& options, Report* report,
                                const Given_triangulation* given)
{
  Report r;
  Real_timer timer;
  if(!(options.size >= 0) || !std::isfinite(options.size))
    throw std::invalid_argument("the cell size must be a positive number (0 for the default)");
  if(!(options.min_size >= 0) || !std::isfinite(options.min_size))
    throw std::invalid_argument("the smallest cell size must be a positive number (0 for the default)");
  const double h = options.size > 0 ? options.size : default_size(surface);
  if(!(h > 0)) throw std::invalid_argument("the cell size must be a positive number");
  auto progress = options.progress ? options.progress : [](const std::string&, double) {};

  timer.start();
  progress("classify", 0);
  Polyhedral_mesh_3 mesh;
  if(options.concave == Concave_method::INSERT && options.pipeline != Pipeline::AUTOMATIC
     && options.pipeline != Pipeline::TETRAHEDRAL)
    throw std::invalid_argument("the strips of Concave_method::INSERT are inserted into a TetGen tetrahedralization "
                                "(Pipeline::TETRAHEDRAL), not into the sample of another pipeline");
  if(options.concave == Concave_method::CONE && options.pipeline == Pipeline::TETRAHEDRAL)
    throw std::invalid_argument("the conical decomposition (Concave_method::CONE) is made in the planar pipeline: "
                                "the dual of a tetrahedral mesh cuts its concave cells (CUT) or keeps them (NONE)");
  if(!surface.fin_triangles.empty() && options.concave != Concave_method::INSERT && options.pipeline != Pipeline::TETRAHEDRAL)
    throw std::invalid_argument("the surface has " + std::to_string(surface.fin_triangles.size())
                                + " triangles of internal fins (open pieces inside the solid): only the tetrahedral "
                                "pipeline heals them (Concave_method::INSERT, --concave insert)");
  bool planar = options.concave != Concave_method::INSERT
                && (options.pipeline == Pipeline::AUTOMATIC || options.pipeline == Pipeline::PLANAR);
  if(planar) {
    Domain_3<EK> domain(surface);
    domain.feature_angle = options.feature_angle;
    domain.float_rounding = options.float_rounding;
    try {
      domain.classify();
    } catch(const Needs_general_pipeline&) {
      if(options.pipeline == Pipeline::PLANAR) throw;
      planar = false;
    }
    if(planar) mesh = planar_pipeline<EK>(surface, options, h, domain, r, timer, given);
  }
  if(options.concave == Concave_method::INSERT || options.pipeline == Pipeline::TETRAHEDRAL) {
    mesh = tetgen_dual_pipeline(surface, options, h, r);
    if(report) *report = r;
    return mesh;
  }
  if(!planar && options.pipeline == Pipeline::GENERAL && options.concave == Concave_method::CONE)
    throw std::invalid_argument("the conical decomposition (Concave_method::CONE) is made in the planar pipeline: "
                                "the general pipeline cuts its concave cells (CUT) or keeps them (NONE)");
  if(!planar && options.pipeline == Pipeline::GENERAL) mesh = general_pipeline<EK>(surface, options, h, r, timer);
  else if(!planar) mesh = crust_pipeline<EK>(surface, options, h, r, timer);
  r.time_release = timer.time();
  r.cells = mesh.number_of_cells;
  if(report) *report = r;
  return mesh;
}

// mesh_in_place() in a local frame where the model is far from the origin
template <class EK>
Polyhedral_mesh_3 mesh_in_local_frame(const Triangle_surface_3& surface, const Options& options, Report* report,
                                      Given_triangulation* given)
{
  const std::array<double, 3> o = local_origin(surface);
  if(is_origin(o)) return mesh_in_place<EK>(surface, options, report, given);
  Options local = options;
  local.float_rounding = Domain_3<EK>::float_rounding_of(surface);
  move_points(local.points, o, -1);
  if(given) given->offset = o;
  Polyhedral_mesh_3 mesh = mesh_in_place<EK>(moved_to_local_frame(surface, o), local, report, given);
  move_points(mesh.points, o, +1);
  if(report) move_points(report->site_points, o, +1);
  return mesh;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Meshes the solid bounded by `surface` with polyhedral cells: the
restricted Voronoi cells of a sample of spacing `target_cell_size`, cut along the
concave model edges (Algorithm IV).

Models with planar faces and one region take the planar pipeline (cells cut
from the local cone of the model at each site; every cell convex). Curved
surfaces and models with several regions (internal surfaces) take the crust
pipeline (whole Voronoi cells of seeds in pairs across the surface; every cell
convex). `meshing_pipeline(Pipeline::GENERAL)`: TetGen tetrahedralizes the surface
as it is, and each cell is glued from the exact convex pieces (Voronoi cell ∩
tetrahedron) of one site, region and connected component; cells at concave
feature edges are cut by the edge's bisecting plane.
`meshing_pipeline(Pipeline::TETRAHEDRAL)`, or `concave_edge_method(Concave_method::INSERT)`:
the dual of TetGen's quality tetrahedralization of a single-region surface, with
INSERT the strips of the paper's Algorithm II inside it (see the user manual).

A model far from the origin (where its bounding box is nearer its centre than
the origin on some axis) is meshed in a local frame, moved exactly by a round
offset and moved back at the end: the sample, volumes and tolerances then
depend on the model's size, not on its place.

\tparam EK an exact-constructions kernel for the plane cuts (default `Epeck`)
\param surface the closed triangle surface of the model
\param np named parameters (\ref PkgPolyhedralDualMesh3Parameters): `target_cell_size`,
`minimum_cell_size`, `feature_angle`, `concave_edge_method`, `meshing_pipeline`,
`interior_points`, `number_of_threads`, `report_site_points`, `report`, and CGAL's
`visitor` (a model of `PolyhedralDualMeshVisitor_3`, default `Default_visitor`)
\pre `surface` is closed, free of self-intersections, and outward oriented
where it bounds the outside (as `IO::read_triangle_surface()` guarantees).
\throws std::invalid_argument for an impossible size or a method the pipeline does not
make (CONE outside the planar pipeline, INSERT outside the tetrahedral one or with
several regions), std::runtime_error when the model cannot be meshed (the message says why).
*/
template <class EK = Exact_predicates_exact_constructions_kernel, class T, class Tag, class Base>
Polyhedral_mesh_3 polyhedral_dual_mesh_3(const Triangle_surface_3& surface, const Named_function_parameters<T, Tag, Base>& np)
{
  return internal::mesh_in_local_frame<EK>(surface, internal::options_from(np), internal::report_of(np), nullptr);
}

/// \ingroup PkgPolyhedralDualMesh3Functions
/// `polyhedral_dual_mesh_3()` with the default parameters
template <class EK = Exact_predicates_exact_constructions_kernel>
Polyhedral_mesh_3 polyhedral_dual_mesh_3(const Triangle_surface_3& surface)
{
  return polyhedral_dual_mesh_3<EK>(surface, parameters::default_values());
}

namespace internal {

// A coordinate that is a double exactly (its interval is a point), into `d`.
template <class FT>
bool exact_double(const FT& x, double& d)
{
  const std::pair<double, double> i = CGAL::to_interval(x);
  d = i.first;
  return i.first == i.second && std::isfinite(d);
}

// copy_tds() converters from a user's triangulation to the sites' one: the points as
// doubles, flagged where some are not exactly doubles; the site numbers come later
template <class Triangulation>
struct Vertex_to_site_vertex
{
  typedef typename Triangulation::Triangulation_data_structure::Vertex Source;
  typedef typename Given_triangulation::Types::Tds::Vertex Target;
  const Source* infinite;
  bool* exact;
  Target operator()(const Source& v) const
  {
    if(&v == infinite) return Target();
    std::array<double, 3> d;
    const auto& p = v.point();
    if(!exact_double(p.x(), d[0]) || !exact_double(p.y(), d[1]) || !exact_double(p.z(), d[2])) *exact = false;
    return Target(typename Given_triangulation::Types::IK::Point_3(d[0], d[1], d[2]));
  }
  void operator()(const Source&, Target& t) const { t.info() = std::size_t(-1); }
};

template <class Triangulation>
struct Cell_to_site_cell
{
  typedef typename Given_triangulation::Types::Tds::Cell Target;
  Target operator()(const typename Triangulation::Triangulation_data_structure::Cell&) const { return Target(); }
  void operator()(const typename Triangulation::Triangulation_data_structure::Cell&, Target&) const {}
};

// the finite vertices' points, as doubles
template <class Triangulation>
std::vector<std::array<double, 3> > vertex_points(const Triangulation& t)
{
  std::vector<std::array<double, 3> > points;
  points.reserve(t.number_of_vertices());
  for(auto v = t.finite_vertices_begin(); v != t.finite_vertices_end(); ++v)
    points.push_back({{CGAL::to_double(v->point().x()), CGAL::to_double(v->point().y()), CGAL::to_double(v->point().z())}});
  return points;
}

template <class Triangulation>
Given_triangulation given_triangulation(const Triangulation& t)
{
  Given_triangulation g;
  g.copy = [&t](typename Given_triangulation::Types::Tds& tds) {
    typedef typename Given_triangulation::Types::Vertex_handle Vertex_handle;
    if(t.dimension() != 3) return Vertex_handle();
    bool exact = true;
    const Vertex_to_site_vertex<Triangulation> vertex{&*t.infinite_vertex(), &exact};
    const Vertex_handle infinite = tds.copy_tds(t.tds(), t.infinite_vertex(), vertex, Cell_to_site_cell<Triangulation>());
    return exact ? infinite : Vertex_handle();
  };
  return g;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Meshes the solid bounded by `surface` from the user's triangulation: its
vertices are the sites, as `interior_points` would be (which they replace), and on a
model with planar faces (the planar pipeline) the triangulation itself is the sites'
Delaunay triangulation: the dual is read off a copy of it, not triangulated anew.

Where the vertices lie exactly on the model's faces and edges they are the
boundary sample, and only the model's corners are added; a sample that then
does not conform to the boundary is refused. Otherwise the boundary is sampled
at `target_cell_size` and the vertices strictly inside are the interior sites,
except those within the protecting balls of the boundary sample, which would
let a cell leave the model (`Report::sites` tells how many were kept).

The copy gets only the changes the sample needs: the sites that are no vertex are
inserted into it (`Report::sites_inserted`: the corners, or the boundary sample) and
the vertices that are no site are removed (`Report::vertices_removed`: those outside
the model or too near its boundary). The copy is used where it is the Delaunay
triangulation of its points by exact tests (every cell positive, every facet locally
Delaunay) and its coordinates are doubles; otherwise, and in the general and crust
pipelines, the sites are triangulated anew (`Report::given_triangulation_used` tells
which). The user's triangulation is not changed.

\tparam Triangulation a CGAL 3D triangulation (`Delaunay_triangulation_3`,
`Triangulation_3`, ...) whose points have Cartesian coordinates
\param surface the closed triangle surface of the model
\param triangulation the user's triangulation, whose vertices are the sites
\param np the named parameters of `polyhedral_dual_mesh_3(const Triangle_surface_3&, const NamedParameters&)`
but `interior_points`
*/
template <class EK = Exact_predicates_exact_constructions_kernel, class Triangulation,
          class NamedParameters = parameters::Default_named_parameters,
          class = typename Triangulation::Finite_vertices_iterator>
Polyhedral_mesh_3 polyhedral_dual_mesh_3(const Triangle_surface_3& surface, const Triangulation& triangulation,
                                         const NamedParameters& np = parameters::default_values())
{
  internal::Options options = internal::options_from(np);
  options.points = internal::vertex_points(triangulation);
  internal::Given_triangulation given = internal::given_triangulation(triangulation);
  return internal::mesh_in_local_frame<EK>(surface, options, internal::report_of(np), &given);
}


namespace internal {

inline Polyhedral_mesh_3 tetrahedral_dual_mesh(const Tetrahedral_mesh_3& tets, const Options& options, Report* report)
{
  Report r;
  Real_timer timer;
  timer.start();
  if(options.concave == Concave_method::CONE)
    throw std::invalid_argument("the conical decomposition (Concave_method::CONE) is made in the planar pipeline: "
                                "the dual of a tetrahedral mesh cuts its concave cells (CUT) or keeps them (NONE)");
  if(options.concave == Concave_method::INSERT)
    throw std::invalid_argument("the strips of Concave_method::INSERT are inserted into TetGen's tetrahedralization of "
                                "a surface: mesh the surface, or give the strips as the mesh's fin triangles");
  auto progress = options.progress ? options.progress : [](const std::string&, double) {};
  progress("classify", 0);
  const internal::Tetrahedral_mesh_topology_3 topology(tets, options.feature_angle, options.concave == Concave_method::CUT);
  progress("classify", 1);
  r.time_classify = timer.time();
  timer.reset();
  progress("cells", 0);
  internal::Tetrahedral_dual_3 dual(topology);
  Polyhedral_mesh_3 mesh = dual.build();
  r.flattened_faces = internal::Skewed_face_collapser(mesh, 3.75, true).run();   // what checkMesh would reject
  // what the checks of the input do not catch (a region or the boundary touching itself
  // along an edge pinches a cell there): refused, never given out
  std::string problem;
  if(!check_mesh_topology(mesh, problem, options.threads))
    throw std::runtime_error("the dual of this mesh is not valid (" + problem
                             + "): a region or the boundary may touch itself along an edge");
  r.topology_checked = true;
  progress("cells", 1);
  r.time_cells = timer.time();
  r.model_faces = mesh.patches.size() + mesh.face_zones.size();
  r.model_edges = topology.model_edges;
  r.model_vertices = topology.model_vertices;
  r.sites = tets.points.size();
  r.tetrahedra = tets.tetrahedra.size();
  r.regions = tets.region_names.size();
  r.domain_volume = topology.volume;
  r.cells = mesh.number_of_cells;
  r.face_centroids = dual.face_centroids;
  r.orthocentres = dual.orthocentres;
  r.cut_sites = topology.cut_vertices + topology.fin_cut_vertices;
  r.healed_sites = topology.healed_vertices;
  if(report) *report = r;
  return mesh;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief The dual of the classified tetrahedral mesh `tets`: the paper's Algorithm I, as
OpenFOAM's `polyDualMesh` and tet-to-poly converters compute it, one or more cells per
vertex of `tets`.

- Dual vertices: the centroid of every tetrahedron and of every surface triangle, the
  midpoint of every surface edge, and the vertices where model edges meet or bend.
  Where the dual face of an edge would turn backwards between the centroids of two
  tetrahedra, the centroid of their common face goes in between (in the dual faces of
  all three of its edges).
- With `tets.point_weights` (a regular triangulation, as `tetrahedral_mesh_from_c3t3()`
  gives Mesh_3's): the power diagram where it fits. A tetrahedron's orthocentre, a surface
  triangle's orthocentre in its plane and a surface edge's radical point replace the
  centroids and midpoint where they lie strictly inside their triangle or edge, and a
  tetrahedron's orthocentre where it is on the inner side of the tetrahedron's surface
  faces and reached by a short walk that crosses no surface; around every edge the dual
  face is then a convex loop of power points (planar: the cells off the surface are power
  cells, convex), or the orthocentres on it give way to centroids until it turns
  counterclockwise about the edge. `Report::orthocentres` counts those kept.
- Surface: the triangles `tets` lists, its boundary faces and the faces between two
  regions. Model edges: surface edges where the surface is not a 2-manifold, changes
  patch or bends by more than `feature_angle` (30 degrees by default).
- Cells: one per vertex and connected set of its tetrahedra (joined across faces not on
  the surface): cells never cross an interface or listed triangle, whose faces become
  faceZones. Dual faces: one per sector of the tetrahedra around each edge, and on the
  surface one per cell and fan of triangles between model edges, or one per triangle
  where the fan is not planar. Boundary faces lie on the input triangles, so the cells'
  volume is the tetrahedra's and each patch's area the input's.

With `concave_edge_method(Concave_method::CUT)` (the default), the paper's cut along
concave edges is made on the tetrahedra: at a boundary vertex where only concave model
edges meet, or one concave edge ends among convex ones, each tetrahedron goes to the
piece of its centroid, the piece of the model face i whose n_i.(p - v) is the smallest
(n_i its unit outward normal: for two faces, the side of the plane bisecting the
edge's fluid angle; for three, pieces meeting along meeting lines); the faces between
tetrahedra of two pieces separate the vertex's cells, and only its cells (the cells of
the faces' other vertices stay whole: the paper's healing). `Report::cut_sites` counts
the vertices cut. Concave edges on an interface between regions are not cut yet.

Last, internal faces that OpenFOAM's `checkMesh` would reject (skewed, or with a pyramid
inside out: small cells next to large ones) are flattened onto a line where that makes
fewer faces fail and moves no point of the boundary (`Report::flattened_faces`), as in the
general pipeline.

Faces through centroids are in general not planar, and cells need not be convex (on the
shared models OpenFOAM's `checkMesh -allGeometry` calls 10-60% of the cells concave, as
it does for `polyDualMesh`'s dual of the same meshes).

\param tets the classified tetrahedral mesh
\param np named parameters: `feature_angle`, `concave_edge_method`, `number_of_threads`
(the checks), `report` and `visitor`; the others are not read.

\throws std::runtime_error where the dual would not be a valid mesh (a cell pinched along
an edge, where a region or the boundary touches itself there; found by fuzzing).
\throws std::invalid_argument for a mesh that is not valid: a flat tetrahedron, a face of
three tetrahedra, a listed triangle that is no face, a surface that is not a 2-manifold
around a vertex.
*/
template <class NamedParameters = parameters::Default_named_parameters>
Polyhedral_mesh_3 polyhedral_dual_mesh_3(const Tetrahedral_mesh_3& tets, const NamedParameters& np = parameters::default_values())
{
  return internal::tetrahedral_dual_mesh(tets, internal::options_from(np), internal::report_of(np));
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_H
