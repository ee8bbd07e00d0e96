// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_VTU_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_VTU_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {
namespace internal {

/// The faces of each cell, as (face index, is the cell the owner).
inline std::vector<std::vector<std::pair<std::size_t, bool> > > cell_faces(const Polyhedral_mesh_3& mesh)
{
  std::vector<std::vector<std::pair<std::size_t, bool> > > result(mesh.number_of_cells);
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    result[mesh.owner[f]].push_back(std::make_pair(f, true));
    if(f < mesh.neighbour.size()) result[mesh.neighbour[f]].push_back(std::make_pair(f, false));
  }
  return result;
}

template <class Range>
void write_data_array(std::ostream& os, const char* type, const char* name, const Range& values,
                      int components = 1)
{
  os << "        <DataArray type=\"" << type << "\" Name=\"" << name << "\"";
  if(components > 1) os << " NumberOfComponents=\"" << components << "\"";
  os << " format=\"ascii\">\n";
  std::size_t column = 0;
  for(const auto& v : values)
  {
    os << v << ((++column % 12 == 0) ? "\n" : " ");
  }
  os << "\n        </DataArray>\n";
}

inline void write_points_section(std::ostream& os, const std::vector<std::array<double, 3> >& points)
{
  std::vector<double> xyz;
  xyz.reserve(3 * points.size());
  for(const std::array<double, 3>& p : points) xyz.insert(xyz.end(), p.begin(), p.end());
  os << "      <Points>\n";
  write_data_array(os, "Float64", "Points", xyz, 3);
  os << "      </Points>\n";
}

/// Connectivity (unique points), offsets, and the polyhedron face stream of each cell.
struct Vtk_polyhedra
{
  std::vector<std::int64_t> connectivity, offsets, faces, face_offsets;
};

inline Vtk_polyhedra make_vtk_polyhedra(const Polyhedral_mesh_3& mesh)
{
  Vtk_polyhedra v;
  const std::vector<std::vector<std::pair<std::size_t, bool> > > by_cell = cell_faces(mesh);
  std::vector<std::int64_t> cell_points;
  for(const std::vector<std::pair<std::size_t, bool> >& faces : by_cell)
  {
    cell_points.clear();
    v.faces.push_back(std::int64_t(faces.size()));
    for(const std::pair<std::size_t, bool>& f : faces)
    {
      std::vector<std::size_t> ids = mesh.faces[f.first];
      if(!f.second) std::reverse(ids.begin(), ids.end());   // outward from this cell
      v.faces.push_back(std::int64_t(ids.size()));
      for(std::size_t id : ids) { v.faces.push_back(std::int64_t(id)); cell_points.push_back(std::int64_t(id)); }
    }
    std::sort(cell_points.begin(), cell_points.end());
    cell_points.erase(std::unique(cell_points.begin(), cell_points.end()), cell_points.end());
    v.connectivity.insert(v.connectivity.end(), cell_points.begin(), cell_points.end());
    v.offsets.push_back(std::int64_t(v.connectivity.size()));
    v.face_offsets.push_back(std::int64_t(v.faces.size()));
  }
  return v;
}

inline void write_vtu_stream(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  os.precision(std::numeric_limits<double>::max_digits10);
  const Vtk_polyhedra poly = make_vtk_polyhedra(mesh);
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "  <UnstructuredGrid>\n"
     << "    <Piece NumberOfPoints=\"" << mesh.points.size() << "\" NumberOfCells=\"" << mesh.number_of_cells << "\">\n";
  write_points_section(os, mesh.points);
  os << "      <Cells>\n";
  write_data_array(os, "Int64", "connectivity", poly.connectivity);
  write_data_array(os, "Int64", "offsets", poly.offsets);
  write_data_array(os, "UInt8", "types", std::vector<int>(mesh.number_of_cells, 42));   // VTK_POLYHEDRON
  write_data_array(os, "Int64", "faces", poly.faces);
  write_data_array(os, "Int64", "faceoffsets", poly.face_offsets);
  os << "      </Cells>\n      <CellData Scalars=\"region\">\n";
  std::vector<std::int64_t> ids(mesh.number_of_cells);
  for(std::size_t c = 0; c < ids.size(); ++c) ids[c] = std::int64_t(c);
  std::vector<int> region(mesh.number_of_cells, 0);
  for(std::size_t c = 0; c < mesh.cell_region.size() && c < region.size(); ++c) region[c] = mesh.cell_region[c];
  write_data_array(os, "Int64", "cell_id", ids);
  write_data_array(os, "Int32", "region", region);
  os << "      </CellData>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

inline void write_vtp_stream(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  os.precision(std::numeric_limits<double>::max_digits10);
  const std::size_t first = mesh.neighbour.size();
  const std::size_t unset = std::size_t(-1);
  std::vector<std::size_t> new_id(mesh.points.size(), unset);
  std::vector<std::array<double, 3> > points;
  std::vector<std::int64_t> connectivity, offsets;
  std::vector<int> patch(mesh.faces.size() - first, -1);
  for(std::size_t p = 0; p < mesh.patches.size(); ++p)
    for(std::size_t f = mesh.patches[p].start; f < mesh.patches[p].start + mesh.patches[p].size; ++f)
      if(f >= first && f < mesh.faces.size()) patch[f - first] = int(p);
  for(std::size_t f = first; f < mesh.faces.size(); ++f)
  {
    for(std::size_t id : mesh.faces[f])
    {
      if(new_id[id] == unset) { new_id[id] = points.size(); points.push_back(mesh.points[id]); }
      connectivity.push_back(std::int64_t(new_id[id]));
    }
    offsets.push_back(std::int64_t(connectivity.size()));
  }
  os << "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "  <PolyData>\n"
     << "    <Piece NumberOfPoints=\"" << points.size() << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\""
        " NumberOfStrips=\"0\" NumberOfPolys=\"" << offsets.size() << "\">\n";
  write_points_section(os, points);
  os << "      <Polys>\n";
  write_data_array(os, "Int64", "connectivity", connectivity);
  write_data_array(os, "Int64", "offsets", offsets);
  os << "      </Polys>\n      <CellData Scalars=\"patch\">\n";
  write_data_array(os, "Int32", "patch", patch);
  os << "      </CellData>\n    </Piece>\n  </PolyData>\n</VTKFile>\n";
}

/// Writes through `writer` into a temporary sibling of `path`, then renames it to `path`.
template <class Writer>
bool write_file_atomically(const std::string& path, Writer writer, std::string& error)
{
  std::random_device device;
  std::ostringstream suffix;
  suffix << ".tmp-" << std::hex << device();
  const std::string tmp = path + suffix.str();
  {
    errno = 0;
    std::ofstream os(tmp, std::ios::binary);
    auto reason = [] { return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string(); };
    if(!os) { error = "cannot create " + tmp + reason(); return false; }
    writer(os);
    os.close();
    if(!os) { error = "cannot write " + tmp + reason(); std::remove(tmp.c_str()); return false; }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if(ec) { error = "cannot rename " + tmp + " to " + path + ": " + ec.message(); std::remove(tmp.c_str()); return false; }
  return true;
}

inline bool check_vtk_mesh(const Polyhedral_mesh_3& mesh, std::string& error)
{
  if(mesh.owner.size() != mesh.faces.size() || mesh.neighbour.size() > mesh.faces.size())
  { error = "inconsistent mesh: owner/neighbour sizes do not match the faces"; return false; }
  for(std::size_t f = 0; f < mesh.faces.size(); ++f)
    if(mesh.owner[f] >= mesh.number_of_cells || (f < mesh.neighbour.size() && mesh.neighbour[f] >= mesh.number_of_cells))
    { error = "inconsistent mesh: cell index out of range at face " + std::to_string(f); return false; }
  return true;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Writes `mesh` as an ASCII VTK XML UnstructuredGrid (`.vtu`) of `VTK_POLYHEDRON`
cells (`faces` / `faceoffsets` arrays, faces oriented outward from each cell) with
cell data `cell_id` and `region`. If `boundary_path` is not empty, also writes the
boundary faces as a PolyData (`.vtp`) with cell data `patch` (patch index).
Each file is written to a temporary file and renamed.
*/
inline bool write_vtu(const std::string& path, const Polyhedral_mesh_3& mesh, std::string& error,
                      const std::string& boundary_path = std::string())
{
  if(!internal::check_vtk_mesh(mesh, error)) return false;
  if(!internal::write_file_atomically(path, [&](std::ostream& os) { internal::write_vtu_stream(os, mesh); }, error))
    return false;
  if(boundary_path.empty()) return true;
  return internal::write_file_atomically(boundary_path,
                                         [&](std::ostream& os) { internal::write_vtp_stream(os, mesh); }, error);
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_VTU_H
