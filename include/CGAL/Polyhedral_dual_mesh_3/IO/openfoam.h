// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_OPENFOAM_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_OPENFOAM_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>

#include <cstdint>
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

typedef std::int32_t Foam_label;

inline std::string foam_header(const std::string& class_name, const std::string& location,
                               const std::string& object, bool binary, const std::string& note = std::string())
{
  std::ostringstream os;
  os << "/*--------------------------------*- C++ -*----------------------------------*\\\n"
        "  Written by CGAL Polyhedral_dual_mesh_3\n"
        "\\*---------------------------------------------------------------------------*/\n"
        "FoamFile\n{\n"
        "    version     2.0;\n"
        "    format      " << (binary ? "binary" : "ascii") << ";\n";
  if(binary) os << "    arch        \"LSB;label=32;scalar=64\";\n";
  os << "    class       " << class_name << ";\n";
  if(!note.empty()) os << "    note        \"" << note << "\";\n";
  if(!location.empty()) os << "    location    \"" << location << "\";\n";
  os << "    object      " << object << ";\n}\n"
        "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
  return os.str();
}

inline const char* foam_footer()
{
  return "\n\n// ************************************************************************* //\n";
}

/// Writes a binary contiguous list as OpenFOAM does: count, newline, '(' raw bytes ')'.
template <class T>
void write_binary_list(std::ostream& os, const std::vector<T>& values)
{
  os << values.size() << "\n";
  if(values.empty()) return;
  os << "(";
  os.write(reinterpret_cast<const char*>(values.data()), std::streamsize(values.size() * sizeof(T)));
  os << ")";
}

inline void write_labels(std::ostream& os, const std::vector<Foam_label>& labels, bool binary)
{
  if(binary) { write_binary_list(os, labels); return; }
  os << labels.size() << "\n(\n";
  for(Foam_label l : labels) os << l << "\n";
  os << ")";
}

inline std::vector<Foam_label> to_labels(const std::vector<std::size_t>& values)
{
  return std::vector<Foam_label>(values.begin(), values.end());
}

inline void write_points(std::ostream& os, const Polyhedral_mesh_3& mesh, bool binary)
{
  if(binary)
  {
    std::vector<double> xyz;
    xyz.reserve(3 * mesh.points.size());
    for(const std::array<double, 3>& p : mesh.points) xyz.insert(xyz.end(), p.begin(), p.end());
    os << mesh.points.size() << "\n";
    if(!mesh.points.empty())
    {
      os << "(";
      os.write(reinterpret_cast<const char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(double)));
      os << ")";
    }
    return;
  }
  os.precision(std::numeric_limits<double>::max_digits10);
  os << mesh.points.size() << "\n(\n";
  for(const std::array<double, 3>& p : mesh.points) os << "(" << p[0] << " " << p[1] << " " << p[2] << ")\n";
  os << ")";
}

/// ASCII: faceList `n(i j k ...)`; binary: faceCompactList (offsets list then point list).
inline void write_faces(std::ostream& os, const Polyhedral_mesh_3& mesh, bool binary)
{
  if(!binary)
  {
    os << mesh.faces.size() << "\n(\n";
    for(const std::vector<std::size_t>& f : mesh.faces)
    {
      os << f.size() << "(";
      for(std::size_t i = 0; i < f.size(); ++i) os << (i ? " " : "") << f[i];
      os << ")\n";
    }
    os << ")";
    return;
  }
  std::vector<Foam_label> offsets(1, 0), ids;
  for(const std::vector<std::size_t>& f : mesh.faces)
  {
    ids.insert(ids.end(), f.begin(), f.end());
    offsets.push_back(Foam_label(ids.size()));
  }
  write_binary_list(os, offsets);
  os << "\n";
  write_binary_list(os, ids);
}

inline bool is_wall_name(const std::string& name) { return name.find("wall") != std::string::npos
                                                            || name.find("Wall") != std::string::npos; }

inline void write_boundary(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  os << mesh.patches.size() << "\n(\n";
  for(const Polyhedral_mesh_3::Patch& p : mesh.patches)
  {
    const bool wall = is_wall_name(p.name);
    os << "    " << p.name << "\n    {\n"
       << "        type            " << (wall ? "wall" : "patch") << ";\n";
    if(wall) os << "        inGroups        List<word> 1(wall);\n";
    os << "        nFaces          " << p.size << ";\n"
       << "        startFace       " << p.start << ";\n    }\n";
  }
  os << ")";
}

inline void write_cell_zones(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  std::vector<std::vector<std::size_t> > cells(mesh.region_names.size());
  for(std::size_t c = 0; c < mesh.cell_region.size(); ++c)
    cells[std::size_t(mesh.cell_region[c])].push_back(c);
  os << mesh.region_names.size() << "\n(\n";
  for(std::size_t r = 0; r < mesh.region_names.size(); ++r)
  {
    os << mesh.region_names[r] << "\n{\n    type cellZone;\ncellLabels      List<label> "
       << cells[r].size() << "\n(\n";
    for(std::size_t c : cells[r]) os << c << "\n";
    os << ")\n;\n}\n\n";
  }
  os << ")";
}

/// faceZones: the internal faces on each internal surface, with their flip map.
inline void write_face_zones(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  os << mesh.face_zones.size() << "\n(\n";
  for(const Polyhedral_mesh_3::Face_zone& z : mesh.face_zones)
  {
    os << z.name << "\n{\n    type faceZone;\nfaceLabels      List<label> " << z.faces.size() << "\n(\n";
    for(std::size_t f : z.faces) os << f << "\n";
    os << ")\n;\nflipMap         List<bool> " << z.flip.size() << "\n(\n";
    for(char b : z.flip) os << (b ? 1 : 0) << "\n";
    os << ")\n;\n}\n\n";
  }
  os << ")";
}

inline const char* control_dict_body()
{
  return "application     checkMesh;\nstartFrom       startTime;\nstartTime       0;\nstopAt          endTime;\n"
         "endTime         1;\ndeltaT          1;\nwriteControl    timeStep;\nwriteInterval   1;\n"
         "purgeWrite      0;\nwriteFormat     ascii;\nwritePrecision  17;\nwriteCompression off;\n"
         "timeFormat      general;\ntimePrecision   6;\nrunTimeModifiable false;";
}

inline const char* fv_schemes_body()
{
  return "ddtSchemes\n{\n    default         Euler;\n}\n\ngradSchemes\n{\n    default         Gauss linear;\n}\n\n"
         "divSchemes\n{\n    default         none;\n}\n\nlaplacianSchemes\n{\n    default         Gauss linear corrected;\n}\n\n"
         "interpolationSchemes\n{\n    default         linear;\n}\n\nsnGradSchemes\n{\n    default         corrected;\n}";
}

inline const char* fv_solution_body()
{
  return "solvers\n{\n}\n\nPISO\n{\n    nCorrectors     2;\n    nNonOrthogonalCorrectors 0;\n}";
}

/// Writes one file; `body` writes the data after the header.
template <class Body>
bool write_foam_file(const std::filesystem::path& path, const std::string& header, Body body, std::string& error)
{
  std::ofstream os(path, std::ios::binary);
  if(!os) { error = "cannot create " + path.string(); return false; }
  os << header;
  body(os);
  os << foam_footer();
  os.close();
  if(!os) { error = "write error on " + path.string(); return false; }
  return true;
}

inline std::string mesh_note(const Polyhedral_mesh_3& mesh)
{
  std::ostringstream os;
  os << "nPoints:" << mesh.points.size() << "  nCells:" << mesh.number_of_cells << "  nFaces:"
     << mesh.faces.size() << "  nInternalFaces:" << mesh.neighbour.size();
  return os.str();
}

inline bool check_writable_mesh(const Polyhedral_mesh_3& mesh, std::string& error)
{
  const std::size_t max_label = std::size_t(std::numeric_limits<Foam_label>::max());
  std::size_t total = 0;
  for(const std::vector<std::size_t>& f : mesh.faces) total += f.size();
  if(mesh.points.size() > max_label || mesh.faces.size() > max_label || total > max_label
     || mesh.number_of_cells > max_label)
  { error = "mesh too large for 32-bit OpenFOAM labels"; return false; }
  if(mesh.owner.size() != mesh.faces.size() || mesh.neighbour.size() > mesh.faces.size())
  { error = "inconsistent mesh: owner/neighbour sizes do not match the faces"; return false; }
  if(mesh.region_names.size() > 1 && mesh.cell_region.size() != mesh.number_of_cells)
  { error = "inconsistent mesh: cell_region size differs from number_of_cells"; return false; }
  for(int r : mesh.cell_region)
    if(mesh.region_names.size() > 1 && (r < 0 || std::size_t(r) >= mesh.region_names.size()))
    { error = "inconsistent mesh: cell region index out of range"; return false; }
  return true;
}

inline bool write_poly_mesh(const std::filesystem::path& dir, const Polyhedral_mesh_3& mesh, bool binary,
                            std::string& error)
{
  const std::string loc = "constant/polyMesh";
  return write_foam_file(dir / "points", foam_header("vectorField", loc, "points", binary),
                         [&](std::ostream& os) { write_points(os, mesh, binary); }, error)
      && write_foam_file(dir / "faces", foam_header(binary ? "faceCompactList" : "faceList", loc, "faces", binary),
                         [&](std::ostream& os) { write_faces(os, mesh, binary); }, error)
      && write_foam_file(dir / "owner", foam_header("labelList", loc, "owner", binary, mesh_note(mesh)),
                         [&](std::ostream& os) { write_labels(os, to_labels(mesh.owner), binary); }, error)
      && write_foam_file(dir / "neighbour", foam_header("labelList", loc, "neighbour", binary, mesh_note(mesh)),
                         [&](std::ostream& os) { write_labels(os, to_labels(mesh.neighbour), binary); }, error)
      && write_foam_file(dir / "boundary", foam_header("polyBoundaryMesh", loc, "boundary", false),
                         [&](std::ostream& os) { write_boundary(os, mesh); }, error)
      && (mesh.region_names.size() <= 1
          || write_foam_file(dir / "cellZones", foam_header("regIOobject", loc, "cellZones", false),
                             [&](std::ostream& os) { write_cell_zones(os, mesh); }, error))
      && (mesh.face_zones.empty()
          || write_foam_file(dir / "faceZones", foam_header("regIOobject", loc, "faceZones", false),
                             [&](std::ostream& os) { write_face_zones(os, mesh); }, error));
}

inline bool write_system_files(const std::filesystem::path& dir, std::string& error)
{
  return write_foam_file(dir / "controlDict", foam_header("dictionary", "system", "controlDict", false),
                         [](std::ostream& os) { os << control_dict_body(); }, error)
      && write_foam_file(dir / "fvSchemes", foam_header("dictionary", "system", "fvSchemes", false),
                         [](std::ostream& os) { os << fv_schemes_body(); }, error)
      && write_foam_file(dir / "fvSolution", foam_header("dictionary", "system", "fvSolution", false),
                         [](std::ostream& os) { os << fv_solution_body(); }, error);
}

/// A path `base + ".tmp-XXXXXXXX"` (or `.old-`) that does not exist yet.
inline std::filesystem::path unused_sibling(const std::filesystem::path& base, const char* tag)
{
  std::random_device device;
  std::mt19937_64 generator((std::uint64_t(device()) << 32) ^ device());
  for(;;)
  {
    std::ostringstream name;
    name << base.string() << tag << std::hex << (generator() & 0xffffffffu);
    std::error_code ec;
    if(!std::filesystem::exists(name.str(), ec)) return name.str();
  }
}

/// Whether `dir` may be replaced: absent, empty, or holding an OpenFOAM case.
inline bool is_replaceable_case(const std::filesystem::path& dir)
{
  std::error_code ec;
  if(!std::filesystem::exists(dir, ec)) return true;
  if(!std::filesystem::is_directory(dir, ec)) return false;
  if(std::filesystem::is_empty(dir, ec)) return true;
  return std::filesystem::exists(dir / "constant" / "polyMesh", ec)
      || std::filesystem::exists(dir / "system" / "controlDict", ec);
}

/// Moves the finished `tmp` case to `dir`, replacing an older case only after that.
inline bool install_case(const std::filesystem::path& tmp, const std::filesystem::path& dir, std::string& error)
{
  std::error_code ec;
  std::filesystem::path old;
  if(std::filesystem::exists(dir, ec))
  {
    old = unused_sibling(dir, ".old-");
    std::filesystem::rename(dir, old, ec);
    if(ec) { error = "cannot move the previous case " + dir.string() + " aside: " + ec.message(); return false; }
  }
  std::filesystem::rename(tmp, dir, ec);
  if(ec)
  {
    error = "cannot rename " + tmp.string() + " to " + dir.string() + ": " + ec.message();
    if(!old.empty()) std::filesystem::rename(old, dir, ec);
    return false;
  }
  if(!old.empty()) std::filesystem::remove_all(old, ec);
  return true;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Writes `mesh` as the OpenFOAM case `case_dir`: `constant/polyMesh/{points,faces,
owner,neighbour,boundary}` (plus `cellZones`, one zone per region, if there is more than
one region) and minimal `system/{controlDict,fvSchemes,fvSolution}`.

ASCII uses full double precision; binary writes `faceCompactList` faces, 32-bit labels
and 64-bit scalars. Patches whose name contains "wall" get type `wall`, the others
`patch`. The case is written into a temporary sibling directory that replaces
`case_dir` (an empty directory or a previous case) only when complete.
*/
inline bool write_openfoam(const std::string& case_dir, const Polyhedral_mesh_3& mesh, bool binary,
                           std::string& error)
{
  namespace fs = std::filesystem;
  if(!internal::check_writable_mesh(mesh, error)) return false;
  fs::path dir(case_dir);
  while(!dir.empty() && !dir.has_filename()) dir = dir.parent_path();   // drop trailing '/'
  if(dir.empty()) { error = "empty case directory name"; return false; }
  if(!internal::is_replaceable_case(dir))
  { error = case_dir + " exists and is not an OpenFOAM case: not replaced"; return false; }

  const fs::path tmp = internal::unused_sibling(dir, ".tmp-");
  std::error_code ec;
  fs::create_directories(tmp / "constant" / "polyMesh", ec);
  if(!ec) fs::create_directories(tmp / "system", ec);
  if(ec) { error = "cannot create " + tmp.string() + ": " + ec.message(); fs::remove_all(tmp, ec); return false; }

  const bool ok = internal::write_poly_mesh(tmp / "constant" / "polyMesh", mesh, binary, error)
               && internal::write_system_files(tmp / "system", error)
               && internal::install_case(tmp, dir, error);
  if(!ok) fs::remove_all(tmp, ec);
  return ok;
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_OPENFOAM_H
