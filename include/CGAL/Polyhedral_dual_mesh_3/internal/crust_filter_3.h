// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// Which sites go to mend a face OpenFOAM would reject in a mesh of whole Voronoi
/// cells: of the two sites of such a face, a lattice point if there is one, else the
/// seed with the smaller cell, with its mates across the surface (the seeds on the
/// same balls), so that the surface stays between seeds of both sides. Any set of
/// sites gives closed convex cells, so removing sites never breaks the mesh; it only
/// moves the boundary locally.
class Site_remover
{
public:
  /// `site_balls`: per site, the balls it lies on (none for lattice points).
  explicit Site_remover(const std::vector<std::vector<int> >& site_balls)
    : site_balls_(site_balls), marks(site_balls.size(), 0)
  {
    std::map<std::vector<int>, std::vector<std::size_t> > seeds_on;
    for(std::size_t i = 0; i < site_balls.size(); ++i)
      if(!site_balls[i].empty()) seeds_on[site_balls[i]].push_back(i);
    group_.assign(site_balls.size(), -1);
    for(const auto& g : seeds_on) {
      for(std::size_t s : g.second) group_[s] = std::ptrdiff_t(groups_.size());
      groups_.push_back(g.second);
    }
  }

  /// Per site: whether it is marked for removal.
  std::vector<char> marks;
  /// How many sites were marked since the last `clear()`.
  std::size_t marked = 0;

  void clear() { std::fill(marks.begin(), marks.end(), 0); marked = 0; }

  /// A rejected boundary face of the cell of site a.
  void boundary_face(std::size_t a) { mark(a); }

  /// A rejected face between the cells of sites a and b, of volumes va and vb.
  void internal_face(std::size_t a, std::size_t b, double va, double vb)
  {
    if(site_balls_[a].empty() != site_balls_[b].empty()) mark(site_balls_[a].empty() ? a : b);
    else mark(va < vb ? a : b);
  }

private:
  const std::vector<std::vector<int> >& site_balls_;
  std::vector<std::ptrdiff_t> group_;                 // per seed: its group of mates
  std::vector<std::vector<std::size_t> > groups_;

  void mark(std::size_t s)
  {
    if(group_[s] < 0) { marked += !marks[s]; marks[s] = 1; return; }
    for(std::size_t t : groups_[std::size_t(group_[s])]) { marked += !marks[t]; marks[t] = 1; }
  }
};

/// OpenFOAM's rejections: skewness above `max_skewness`, non-orthogonality above
/// `max_non_orthogonality` degrees. Cell centres and volumes are OpenFOAM's.
struct Face_limits
{
  double max_skewness, cos_max_non_orthogonality;
  Face_limits(double max_skewness, double max_non_orthogonality)
    : max_skewness(max_skewness), cos_max_non_orthogonality(std::cos(max_non_orthogonality * 3.14159265358979323846 / 180))
  {}
  /// `cosine`: between the cell centres' line and the face normal (internal faces only).
  bool rejects(double skewness, bool internal, double cosine) const
  { return skewness > max_skewness || (internal && cosine < cos_max_non_orthogonality); }
};

/// Marks the sites of the rejected faces of `mesh` (`site_of_cell[c]`: the site of
/// mesh cell c), and records the centre and volume of each site's cell. Returns how
/// many sites it marked.
inline std::size_t mark_sites_of_rejected_faces(const Polyhedral_mesh_3& mesh, const std::vector<std::size_t>& site_of_cell,
                                                const Face_limits& limits, Site_remover& remover,
                                                std::vector<Vec3>& centre, std::vector<double>& volume, int threads = 1)
{
  const Mesh_geometry g = compute_geometry(mesh, threads);
  for(std::size_t c = 0; c < mesh.number_of_cells; ++c) {
    centre[site_of_cell[c]] = g.cell_centres[c];
    volume[site_of_cell[c]] = g.cell_volumes[c];
  }
  remover.clear();
  const std::size_t ni = mesh.neighbour.size();
  for(std::size_t f = 0; f < mesh.faces.size(); ++f) {
    const bool internal = f < ni;
    if(!limits.rejects(face_skewness(mesh, g, f), internal,
                       internal ? face_orthogonality(g, f, mesh.owner[f], mesh.neighbour[f]) : 1.0))
      continue;
    const std::size_t a = site_of_cell[mesh.owner[f]];
    if(f >= ni) remover.boundary_face(a);
    else remover.internal_face(a, site_of_cell[mesh.neighbour[f]], g.cell_volumes[mesh.owner[f]],
                               g.cell_volumes[mesh.neighbour[f]]);
  }
  return remover.marked;
}

/// The same on the faces `builder` (a `Crust_dual_3`) has built, before they are
/// assembled into a mesh (their vertices not merged by rounding, which moves them by
/// less than the rounding tolerance): the judgement of a first build, which the
/// mending then builds again and judges as a mesh. On `threads` threads; the marks
/// are a set, the same for any number.
template <class Builder>
std::size_t mark_sites_of_rejected_built_faces(const Builder& builder, const Face_limits& limits, Site_remover& remover,
                                               std::vector<Vec3>& centre, std::vector<double>& volume, int threads)
{
  typedef typename Builder::Built_face Built_face;
  const std::size_t nf = builder.number_of_built_faces(), nc = builder.number_of_cells();
  const auto& points = builder.vertex_coordinates();
  // the face as the assembly will have it: consecutive vertices within the rounding
  // tolerance are one (a face left with fewer than three goes)
  auto rounded = [&](const Built_face& f, std::vector<int>& ids) {
    ids.assign(f.vertices, f.vertices + f.size);
    Builder::merge_close_corners(ids, [&](int v) -> const Vec3& { return points[std::size_t(v)]; }, builder.merge_tolerance());
    return ids.size() >= 3;
  };
  std::vector<Foam_face_geometry> g(nf);
  std::vector<char> kept(nf, 0);
  for_each_index(threads, nf, [&](std::size_t k) {
    thread_local std::vector<int> ids;
    kept[k] = rounded(builder.built_face(k), ids);
    if(kept[k]) g[k] = foam_face_geometry(points, ids);
  }, 4096);
  std::vector<std::size_t> faces;
  for(std::size_t k = 0; k < nf; ++k) if(kept[k]) faces.push_back(k);
  const std::vector<std::size_t> site = builder.site_of_cell_number();
  {
    std::vector<Foam_vec> cell_centre;
    std::vector<double> cell_volume;
    foam_cell_centres_and_volumes(nc, faces.size(), [&](std::size_t i) -> const Foam_face_geometry& { return g[faces[i]]; },
                                  [&](std::size_t i) { return builder.built_face(faces[i]).owner; },
                                  [&](std::size_t i) { return builder.built_face(faces[i]).neighbour; }, cell_centre, cell_volume);
    for(std::size_t c = 0; c < nc; ++c) {
      centre[site[c]] = cell_centre[c];
      volume[site[c]] = cell_volume[c];
    }
  }
  std::vector<char> rejected(faces.size(), 0);
  for_each_index(threads, faces.size(), [&](std::size_t i) {
    thread_local std::vector<int> ids;
    const std::size_t k = faces[i];
    const Built_face f = builder.built_face(k);
    rounded(f, ids);
    const bool internal = f.neighbour >= 0;
    const Vec3& own = centre[site[f.owner]];
    const Vec3* nei = internal ? &centre[site[std::size_t(f.neighbour)]] : nullptr;
    const double skew = skewness(g[k].centre, g[k].area, own, nei, ids.size(),
                                 [&](std::size_t j) -> const Vec3& { return points[std::size_t(ids[j])]; });
    rejected[i] = limits.rejects(skew, internal, internal ? orthogonality(own, *nei, g[k].area) : 1.0);
  }, 4096);
  remover.clear();
  for(std::size_t i = 0; i < faces.size(); ++i) {
    if(!rejected[i]) continue;
    const Built_face f = builder.built_face(faces[i]);
    const std::size_t a = site[f.owner];
    if(f.neighbour < 0) remover.boundary_face(a);
    else {
      const std::size_t b = site[std::size_t(f.neighbour)];
      remover.internal_face(a, b, volume[a], volume[b]);
    }
  }
  return remover.marked;
}

/// The same for the cells of the sites `changed` only, read off the triangulation of
/// `builder` (a `Crust_dual_3`, its cells indexed: its sites may have been removed since
/// its cells were built): their centres and volumes are updated first, the others' are
/// those recorded. The cells are read and judged on the builder's threads; the marks
/// are a set, the same for any number.
template <class Builder>
std::size_t mark_sites_of_rejected_faces(const Builder& builder, const std::vector<Site>& sites,
                                         const std::vector<std::size_t>& changed, const Face_limits& limits,
                                         Site_remover& remover, std::vector<Vec3>& centre, std::vector<double>& volume)
{
  typedef typename Builder::Shape_face Shape_face;
  struct Judged { std::vector<Shape_face> faces; std::vector<Foam_face_geometry> geometry; };
  std::vector<Judged> cell(changed.size());
  for_each_index(builder.threads, changed.size(), [&](std::size_t k) {
    Judged& j = cell[k];
    builder.cell_shape(changed[k], j.faces);
    std::vector<std::size_t> ids;
    for(const Shape_face& f : j.faces) {
      ids.resize(f.points.size());
      for(std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
      j.geometry.push_back(foam_face_geometry(f.points, ids));
    }
    const auto cv = foam_cell_centre_and_volume(j.geometry, std::vector<char>(j.faces.size(), 1));
    centre[changed[k]] = cv.first;
    volume[changed[k]] = cv.second;
  }, 256);
  // the rejected faces, by the other side's site (-1: a boundary face)
  std::vector<std::vector<std::ptrdiff_t> > rejected(changed.size());
  for_each_index(builder.threads, changed.size(), [&](std::size_t k) {
    const std::size_t a = changed[k];
    for(std::size_t i = 0; i < cell[k].faces.size(); ++i) {
      const Shape_face& f = cell[k].faces[i];
      const Foam_face_geometry& fg = cell[k].geometry[i];
      const bool internal = sites[f.site].ref >= 0;
      const Vec3* nei = internal ? &centre[f.site] : nullptr;
      const double skew = skewness(fg.centre, fg.area, centre[a], nei, f.points.size(),
                                   [&](std::size_t j) -> const Vec3& { return f.points[j]; });
      if(limits.rejects(skew, internal, internal ? orthogonality(centre[a], centre[f.site], fg.area) : 1.0))
        rejected[k].push_back(internal ? std::ptrdiff_t(f.site) : -1);
    }
    std::vector<Shape_face>().swap(cell[k].faces);
  }, 256);
  remover.clear();
  for(std::size_t k = 0; k < changed.size(); ++k)
    for(std::ptrdiff_t w : rejected[k]) {
      if(w < 0) remover.boundary_face(changed[k]);
      else remover.internal_face(changed[k], std::size_t(w), volume[changed[k]], volume[std::size_t(w)]);
    }
  return remover.marked;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_FILTER_3_H
