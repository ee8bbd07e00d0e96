// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_MAKE_BAFFLES_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_MAKE_BAFFLES_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/assemble_mesh.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief Returns `mesh` with every internal surface turned into a baffle: each internal face
listed in a face zone becomes two boundary faces on the same points, one owned by each of
the two cells that shared it.

For a face zone `Z` two patches of type `wall` are appended after the existing patches, as
OpenFOAM's `createBaffles` names its patch pairs:
- `Z_master` holds the faces oriented as the zone (as the input triangles of the internal
  surface; the face zone's flip map says which way that is), owned by the cell those faces
  point out of;
- `Z_slave` holds the same faces with reversed point order, owned by the cell on the other
  side.

So each patch lies entirely on one side of the surface. A name already taken gets a
numeric suffix (`Z_master_1`). A face listed in several zones is baffled once, in the first.
The remaining internal faces keep their relative order, so they stay upper-triangular, the
existing patches keep their faces and their order, and the cells, the points and the
regions do not change. The face zones are dropped: all their faces are boundary faces now
(OpenFOAM can recreate a zone from the `Z_master` patch with `setSet`/`setsToZones`).
A mesh whose face zones hold no internal face (e.g. one without face zones) is returned
unchanged.

The two faces of a baffle have the same points; `check_mesh_topology()` accepts such pairs.
*/
inline Polyhedral_mesh_3 make_baffles(const Polyhedral_mesh_3& mesh)
{
  using internal::no_index;
  const std::size_t ni = mesh.neighbour.size();
  std::vector<std::size_t> zone_of(ni, no_index);
  std::vector<char> flip_of(ni, 0);
  std::vector<std::size_t> baffled_faces(mesh.face_zones.size(), 0);
  for(std::size_t z = 0; z < mesh.face_zones.size(); ++z)
  {
    const Polyhedral_mesh_3::Face_zone& zone = mesh.face_zones[z];
    for(std::size_t k = 0; k < zone.faces.size(); ++k)
    {
      const std::size_t f = zone.faces[k];
      if(f >= ni || zone_of[f] != no_index) continue;   // not internal, or claimed by an earlier zone
      zone_of[f] = z;
      flip_of[f] = k < zone.flip.size() ? zone.flip[k] : 0;
      ++baffled_faces[z];
    }
  }

  if(std::all_of(baffled_faces.begin(), baffled_faces.end(), [](std::size_t n) { return n == 0; })) return mesh;

  std::vector<Polyhedral_mesh_3::Patch> patches = mesh.patches;
  std::vector<std::size_t> master(mesh.face_zones.size(), no_index), slave(master);
  for(std::size_t z = 0; z < mesh.face_zones.size(); ++z)
  {
    if(baffled_faces[z] == 0) continue;
    master[z] = internal::add_patch(patches, mesh.face_zones[z].name + "_master", "wall");
    slave[z] = internal::add_patch(patches, mesh.face_zones[z].name + "_slave", "wall");
  }

  const std::vector<std::size_t> patch_of = internal::face_patches(mesh);
  std::vector<internal::Mesh_face_record> records;
  records.reserve(mesh.faces.size() + ni);
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    internal::Mesh_face_record r;
    r.points = mesh.faces[f];
    r.owner = mesh.owner[f];
    if(f < ni && zone_of[f] == no_index) r.neighbour = mesh.neighbour[f];
    else if(f < ni)
    {
      internal::Mesh_face_record other = r;
      other.owner = mesh.neighbour[f];
      std::reverse(other.points.begin(), other.points.end());
      // flip 0: the face points as the zone, out of its owner
      r.patch = flip_of[f] ? slave[zone_of[f]] : master[zone_of[f]];
      other.patch = flip_of[f] ? master[zone_of[f]] : slave[zone_of[f]];
      records.push_back(other);
    }
    else r.patch = patch_of[f];
    records.push_back(r);
  }
  Polyhedral_mesh_3 baffled = internal::assemble_mesh(mesh.points, records, patches, std::vector<std::string>(),
                                                      mesh.number_of_cells, mesh.cell_region, mesh.region_names, false);
  baffled.cell_zones = mesh.cell_zones;   // the same cells
  return baffled;
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_MAKE_BAFFLES_H
