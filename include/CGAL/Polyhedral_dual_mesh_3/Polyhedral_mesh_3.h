// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_POLYHEDRAL_MESH_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_POLYHEDRAL_MESH_3_H

#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief A polyhedral cell complex in the face-based layout of an OpenFOAM `polyMesh`.

- `points` are the rounded coordinates of the exact mesh vertices;
- `faces[i]` lists point indices; the face normal (right-hand rule) points out of
  `owner[i]` and, for an internal face, into `neighbour[i]`;
- internal faces come first (`neighbour.size()` of them), ordered upper-triangular:
  by owner, then by neighbour, with `owner[i] < neighbour[i]`;
- boundary faces follow, grouped by patch: patch `p` holds faces
  `patches[p].start` to `patches[p].start + patches[p].size - 1`;
- `cell_region[c]` is the region of cell `c`, an index into `region_names`;
- `cell_zones` are further named sets of cells (the prism layers' `layers`);
- `face_zones` name the internal faces that lie on an internal surface of the
  input (OpenFOAM faceZones); `flip[k]` is 1 when face `faces[k]` points against
  the input triangles' orientation.

`make_baffles()` and `split_regions()` derive meshes with internal surfaces turned into
boundary patches and with one mesh per region.
*/
struct Polyhedral_mesh_3
{
  /// A boundary patch. `type` is the OpenFOAM patch type; if it is empty, the writer
  /// picks `wall` for names containing "wall" (or "Wall") and `patch` otherwise.
  /// `entries` are further (keyword, value) lines of the patch's `boundary` dictionary,
  /// e.g. ("sampleRegion", "solid") for a `mappedWall`.
  struct Patch
  {
    std::string name;
    std::size_t start = 0;
    std::size_t size = 0;
    std::string type;
    std::vector<std::pair<std::string, std::string> > entries;
  };

  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<std::size_t> owner;
  std::vector<std::size_t> neighbour;
  /// A face zone (OpenFOAM faceZone): the internal faces on an internal surface of the input.
  struct Face_zone
  {
    std::string name;                ///< the zone's name
    std::vector<std::size_t> faces;  ///< the zone's faces, indices into `Polyhedral_mesh_3::faces`
    std::vector<char> flip;          ///< `flip[k]` is 1 when face `faces[k]` points against the input triangles
  };

  /// A further cell zone (OpenFOAM cellZone) beside those of the regions, e.g. the prism layers.
  struct Cell_zone
  {
    std::string name;                ///< the zone's name
    std::vector<std::size_t> cells;  ///< the zone's cells
  };

  std::vector<Patch> patches;
  std::vector<Face_zone> face_zones;
  std::vector<Cell_zone> cell_zones;   ///< written after one zone per region (those only if there are several)
  std::size_t number_of_cells = 0;
  std::vector<int> cell_region;
  std::vector<std::string> region_names;

  std::size_t number_of_internal_faces() const { return neighbour.size(); }
  std::size_t number_of_faces() const { return faces.size(); }
};

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_POLYHEDRAL_MESH_3_H
