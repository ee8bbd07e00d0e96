// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ASSEMBLE_MESH_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ASSEMBLE_MESH_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

const std::size_t no_index = std::size_t(-1);

/// One face of a mesh being assembled from an existing one.
struct Mesh_face_record
{
  std::vector<std::size_t> points;   ///< indices into the source mesh's points
  std::size_t owner = no_index;      ///< cell of the new mesh
  std::size_t neighbour = no_index;  ///< cell of the new mesh, `no_index` for a boundary face
  std::size_t patch = no_index;      ///< boundary faces: index into the new patch list
  std::size_t zone = no_index;       ///< internal faces: index into the zone names, or `no_index`
  char flip = 0;                     ///< the face zone's flip entry
};

/// Appends a patch named `name` (made unique among `patches` by a numeric suffix).
inline std::size_t add_patch(std::vector<Polyhedral_mesh_3::Patch>& patches, const std::string& name,
                             const std::string& type,
                             const std::vector<std::pair<std::string, std::string> >& entries
                               = std::vector<std::pair<std::string, std::string> >())
{
  auto taken = [&](const std::string& n) {
    return std::any_of(patches.begin(), patches.end(), [&](const Polyhedral_mesh_3::Patch& p) { return p.name == n; });
  };
  std::string unique = name;
  for(int k = 1; taken(unique); ++k) unique = name + "_" + std::to_string(k);
  Polyhedral_mesh_3::Patch p;
  p.name = unique;
  p.type = type;
  p.entries = entries;
  patches.push_back(p);
  return patches.size() - 1;
}

/// The patch of each face of `mesh` (`no_index` for internal faces).
inline std::vector<std::size_t> face_patches(const Polyhedral_mesh_3& mesh)
{
  std::vector<std::size_t> patch(mesh.faces.size(), no_index);
  for(std::size_t p = 0; p < mesh.patches.size(); ++p)
    for(std::size_t f = mesh.patches[p].start; f < mesh.patches[p].start + mesh.patches[p].size && f < patch.size(); ++f)
      patch[f] = p;
  return patch;
}

/// The face zones of a mesh face by face: their names, each face's zone (`no_index`: none)
/// and flip, as `Mesh_face_record` takes them.
struct Face_zones_of_faces
{
  std::vector<std::string> names;
  std::vector<std::size_t> zone;
  std::vector<char> flip;

  explicit Face_zones_of_faces(const Polyhedral_mesh_3& mesh) : zone(mesh.faces.size(), no_index), flip(mesh.faces.size(), 0)
  {
    for(std::size_t z = 0; z < mesh.face_zones.size(); ++z) {
      const Polyhedral_mesh_3::Face_zone& fz = mesh.face_zones[z];
      names.push_back(fz.name);
      for(std::size_t k = 0; k < fz.faces.size(); ++k) {
        zone[fz.faces[k]] = z;
        flip[fz.faces[k]] = k < fz.flip.size() ? fz.flip[k] : 0;
      }
    }
  }
};

/// The cell zones of a mesh after its cells were renumbered, split, merged or removed:
/// `old_to_new` lists (old cell, new cell) pairs. A zone takes every new cell one of its old
/// cells became, once, in increasing order; zones left without a cell are dropped.
inline std::vector<Polyhedral_mesh_3::Cell_zone>
renumbered_cell_zones(const std::vector<Polyhedral_mesh_3::Cell_zone>& zones, std::size_t old_cells,
                      const std::vector<std::pair<std::size_t, std::size_t> >& old_to_new)
{
  std::vector<Polyhedral_mesh_3::Cell_zone> out;
  if(zones.empty()) return out;
  std::vector<std::size_t> begin(old_cells + 1, 0), news(old_to_new.size());
  for(const auto& p : old_to_new) ++begin[p.first + 1];
  for(std::size_t c = 0; c < old_cells; ++c) begin[c + 1] += begin[c];
  std::vector<std::size_t> at(begin.begin(), begin.end() - 1);
  for(const auto& p : old_to_new) news[at[p.first]++] = p.second;
  for(const Polyhedral_mesh_3::Cell_zone& z : zones) {
    Polyhedral_mesh_3::Cell_zone nz;
    nz.name = z.name;
    for(std::size_t c : z.cells)
      if(c < old_cells) nz.cells.insert(nz.cells.end(), news.begin() + std::ptrdiff_t(begin[c]), news.begin() + std::ptrdiff_t(begin[c + 1]));
    std::sort(nz.cells.begin(), nz.cells.end());
    nz.cells.erase(std::unique(nz.cells.begin(), nz.cells.end()), nz.cells.end());
    if(!nz.cells.empty()) out.push_back(std::move(nz));
  }
  return out;
}

/// Builds a `Polyhedral_mesh_3` from `records`: an internal face with owner > neighbour is
/// reversed (its flip toggled); internal faces are ordered upper-triangular and boundary
/// faces grouped in the order of `patches`, both keeping the order of `records` among
/// equals; points are the used points of `points`, in their old order; face zones without
/// face and, if `drop_empty_patches`, patches without face are left out.
inline Polyhedral_mesh_3 assemble_mesh(const std::vector<std::array<double, 3> >& points,
                                       std::vector<Mesh_face_record> records,
                                       const std::vector<Polyhedral_mesh_3::Patch>& patches,
                                       const std::vector<std::string>& zone_names,
                                       std::size_t number_of_cells,
                                       const std::vector<int>& cell_region,
                                       const std::vector<std::string>& region_names,
                                       bool drop_empty_patches)
{
  std::vector<std::size_t> internal_faces, boundary_faces;
  for(std::size_t i = 0; i < records.size(); ++i)
  {
    Mesh_face_record& r = records[i];
    if(r.neighbour == no_index) { boundary_faces.push_back(i); continue; }
    if(r.neighbour < r.owner)
    {
      std::swap(r.owner, r.neighbour);
      std::reverse(r.points.begin(), r.points.end());
      r.flip = char(r.flip ? 0 : 1);
    }
    internal_faces.push_back(i);
  }
  std::stable_sort(internal_faces.begin(), internal_faces.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(records[a].owner, records[a].neighbour) < std::make_pair(records[b].owner, records[b].neighbour);
  });
  std::stable_sort(boundary_faces.begin(), boundary_faces.end(),
                   [&](std::size_t a, std::size_t b) { return records[a].patch < records[b].patch; });

  Polyhedral_mesh_3 m;
  m.number_of_cells = number_of_cells;
  m.cell_region = cell_region;
  m.region_names = region_names;
  std::vector<std::size_t> new_point(points.size(), no_index);
  for(const Mesh_face_record& r : records)
    for(std::size_t id : r.points) new_point[id] = 0;
  for(std::size_t id = 0; id < points.size(); ++id)
    if(new_point[id] == 0) { new_point[id] = m.points.size(); m.points.push_back(points[id]); }
  auto add_face = [&](const Mesh_face_record& r) {
    std::vector<std::size_t> face;
    face.reserve(r.points.size());
    for(std::size_t id : r.points) face.push_back(new_point[id]);
    m.faces.push_back(face);
    m.owner.push_back(r.owner);
  };

  std::vector<Polyhedral_mesh_3::Face_zone> zones(zone_names.size());
  for(std::size_t z = 0; z < zones.size(); ++z) zones[z].name = zone_names[z];
  for(std::size_t i : internal_faces)
  {
    const Mesh_face_record& r = records[i];
    if(r.zone != no_index) { zones[r.zone].faces.push_back(m.faces.size()); zones[r.zone].flip.push_back(r.flip); }
    add_face(r);
    m.neighbour.push_back(r.neighbour);
  }
  for(Polyhedral_mesh_3::Face_zone& z : zones)
    if(!z.faces.empty()) m.face_zones.push_back(z);

  std::size_t next = 0;
  for(std::size_t p = 0; p < patches.size(); ++p)
  {
    Polyhedral_mesh_3::Patch patch = patches[p];
    patch.start = m.faces.size();
    for(; next < boundary_faces.size() && records[boundary_faces[next]].patch == p; ++next) add_face(records[boundary_faces[next]]);
    patch.size = m.faces.size() - patch.start;
    if(patch.size > 0 || !drop_empty_patches) m.patches.push_back(patch);
  }
  CGAL_assertion(next == boundary_faces.size());   // every boundary record names a patch
  return m;
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_ASSEMBLE_MESH_H
