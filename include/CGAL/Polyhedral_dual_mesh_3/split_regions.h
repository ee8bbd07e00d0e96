// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_SPLIT_REGIONS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_SPLIT_REGIONS_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

namespace internal {

inline std::string region_name(const Polyhedral_mesh_3& mesh, std::size_t r)
{
  return r < mesh.region_names.size() ? mesh.region_names[r] : "region" + std::to_string(r);
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Splits `mesh` into one mesh per region, as OpenFOAM's `splitMeshRegions` does for
multi-region cases (`chtMultiRegionFoam`).

Region `r` (cells `c` with `cell_region[c] == r`; all cells if `cell_region` is empty)
gives a mesh with
- its cells, numbered in their old order, and the points its faces use, in their old order;
- the internal faces between two of its cells, still upper-triangular;
- its boundary faces, in the patches of `mesh` (patches without a face in the region are
  left out);
- for each other region `s` it touches, the faces between the two as boundary faces of a
  patch `R_to_S` (`R`, `S` the region names), oriented out of the region's cells, of type
  `mappedWall` with the entries `sampleMode nearestPatchFace; sampleRegion S;
  samplePatch S_to_R;`, so that the mesh of `S` holds the same faces in its patch
  `S_to_R`. These patches come after the others, in the order of the regions;
- the face zones of `mesh` restricted to its internal faces (zones that only separate it
  from other regions are left out);
- a single region: `region_names == {R}` and `cell_region` all 0, so no cellZone is written.

The meshes come in the order of the regions; a region without cells gives no mesh (read a
mesh's name from `region_names[0]`). A mesh with one region gives one mesh, equal to
`mesh` but for patches without faces. Region names are used as given: for OpenFOAM they
must be valid words.
*/
inline std::vector<Polyhedral_mesh_3> split_regions(const Polyhedral_mesh_3& mesh)
{
  using internal::no_index;
  const std::size_t ni = mesh.neighbour.size();
  const std::size_t nr = std::max<std::size_t>(1, mesh.region_names.size());
  auto region = [&](std::size_t c) { return mesh.cell_region.empty() ? std::size_t(0) : std::size_t(mesh.cell_region[c]); };

  std::vector<std::size_t> new_cell(mesh.number_of_cells), cells_in(nr, 0);
  for(std::size_t c = 0; c < mesh.number_of_cells; ++c) new_cell[c] = cells_in[region(c)]++;

  // the zone of each internal face
  std::vector<std::size_t> zone_of(ni, no_index);
  std::vector<char> flip_of(ni, 0);
  std::vector<std::string> zone_names;
  for(std::size_t z = 0; z < mesh.face_zones.size(); ++z)
  {
    const Polyhedral_mesh_3::Face_zone& zone = mesh.face_zones[z];
    zone_names.push_back(zone.name);
    for(std::size_t k = 0; k < zone.faces.size(); ++k)
      if(zone.faces[k] < ni && zone_of[zone.faces[k]] == no_index)
      {
        zone_of[zone.faces[k]] = z;
        flip_of[zone.faces[k]] = k < zone.flip.size() ? zone.flip[k] : 0;
      }
  }
  const std::vector<std::size_t> patch_of = internal::face_patches(mesh);

  std::vector<Polyhedral_mesh_3> result;
  for(std::size_t r = 0; r < nr; ++r)
  {
    if(cells_in[r] == 0) continue;
    const std::string name = internal::region_name(mesh, r);

    // interface patches, in the order of the other regions
    std::vector<bool> touches(nr, false);
    for(std::size_t f = 0; f < ni; ++f)
    {
      const std::size_t ro = region(mesh.owner[f]), rn = region(mesh.neighbour[f]);
      if(ro == r && rn != r) touches[rn] = true;
      if(rn == r && ro != r) touches[ro] = true;
    }
    std::vector<Polyhedral_mesh_3::Patch> patches = mesh.patches;
    std::vector<std::size_t> interface_patch(nr, no_index);
    for(std::size_t s = 0; s < nr; ++s)
    {
      if(!touches[s]) continue;
      const std::string other = internal::region_name(mesh, s);
      interface_patch[s] = internal::add_patch(patches, name + "_to_" + other, "mappedWall",
                                               {{"sampleMode", "nearestPatchFace"},
                                                {"sampleRegion", other},
                                                {"samplePatch", other + "_to_" + name}});
    }

    std::vector<internal::Mesh_face_record> records;
    for(std::size_t f = 0; f < mesh.faces.size(); ++f)
    {
      internal::Mesh_face_record rec;
      const std::size_t ro = region(mesh.owner[f]);
      if(f >= ni)
      {
        if(ro != r) continue;
        rec.points = mesh.faces[f];
        rec.owner = new_cell[mesh.owner[f]];
        rec.patch = patch_of[f];
      }
      else
      {
        const std::size_t rn = region(mesh.neighbour[f]);
        if(ro != r && rn != r) continue;
        rec.points = mesh.faces[f];
        if(ro == r && rn == r)
        {
          rec.owner = new_cell[mesh.owner[f]];
          rec.neighbour = new_cell[mesh.neighbour[f]];
          rec.zone = zone_of[f];
          rec.flip = flip_of[f];
        }
        else if(ro == r) { rec.owner = new_cell[mesh.owner[f]]; rec.patch = interface_patch[rn]; }
        else
        {
          rec.owner = new_cell[mesh.neighbour[f]];
          rec.patch = interface_patch[ro];
          std::reverse(rec.points.begin(), rec.points.end());   // out of this region's cell
        }
      }
      records.push_back(rec);
    }
    result.push_back(internal::assemble_mesh(mesh.points, records, patches, zone_names, cells_in[r],
                                             std::vector<int>(cells_in[r], 0), std::vector<std::string>(1, name),
                                             true));
    for(const Polyhedral_mesh_3::Cell_zone& z : mesh.cell_zones) {   // each zone's cells of this region
      Polyhedral_mesh_3::Cell_zone part;
      part.name = z.name;
      for(std::size_t c : z.cells)
        if(region(c) == r) part.cells.push_back(new_cell[c]);
      if(!part.cells.empty()) result.back().cell_zones.push_back(part);
    }
  }
  return result;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_SPLIT_REGIONS_H
