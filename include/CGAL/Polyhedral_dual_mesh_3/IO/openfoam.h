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

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#if defined(__linux__)
#include <fcntl.h>      // AT_FDCWD, for renameat2()
#endif

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {
namespace internal {

/// ": " and the system's reason for the last failed call, if it gave one (a full disk,
/// a file-size limit).
inline std::string system_reason()
{
  return errno != 0 ? std::string(": ") + std::strerror(errno) : std::string();
}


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

/// Raw bytes through a small buffer: `fill(push)` calls `push(x)` for each value x, in
/// order, each converted to T (no copy of the whole list).
template <class T, class Fill>
void write_raw(std::ostream& os, const Fill& fill)
{
  std::vector<T> buffer;
  buffer.reserve(std::size_t(1) << 16);
  auto flush = [&] {
    os.write(reinterpret_cast<const char*>(buffer.data()), std::streamsize(buffer.size() * sizeof(T)));
    buffer.clear();
  };
  fill([&](auto x) {
    buffer.push_back(T(x));
    if(buffer.size() == buffer.capacity()) flush();
  });
  flush();
}

/// A binary list of `n` values of type T, as OpenFOAM writes it: count, newline, '(' raw bytes ')'.
template <class T, class Fill>
void write_binary_list(std::ostream& os, std::size_t n, const Fill& fill)
{
  os << n << "\n";
  if(n == 0) return;
  os << "(";
  write_raw<T>(os, fill);
  os << ")";
}

/// Labels: binary straight from the indices, ASCII one per line.
inline void write_labels(std::ostream& os, const std::vector<std::size_t>& values, bool binary)
{
  if(binary) {
    write_binary_list<Foam_label>(os, values.size(), [&](const auto& push) { for(std::size_t v : values) push(v); });
    return;
  }
  os << values.size() << "\n(\n";
  for(std::size_t v : values) os << v << "\n";
  os << ")";
}

inline void write_points(std::ostream& os, const Polyhedral_mesh_3& mesh, bool binary)
{
  if(binary)
  {
    write_binary_list<double>(os, mesh.points.size(), [&](const auto& push) {
      for(const std::array<double, 3>& p : mesh.points) { push(p[0]); push(p[1]); push(p[2]); }
    });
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
  write_binary_list<Foam_label>(os, mesh.faces.size() + 1, [&](const auto& push) {
    std::size_t offset = 0;
    push(offset);
    for(const std::vector<std::size_t>& f : mesh.faces) push(offset += f.size());
  });
  os << "\n";
  std::size_t total = 0;
  for(const std::vector<std::size_t>& f : mesh.faces) total += f.size();
  write_binary_list<Foam_label>(os, total, [&](const auto& push) {
    for(const std::vector<std::size_t>& f : mesh.faces) for(std::size_t id : f) push(id);
  });
}

inline bool is_wall_name(const std::string& name) { return name.find("wall") != std::string::npos
                                                            || name.find("Wall") != std::string::npos; }

/// The patch's type: its own, else `wall` if the name says so, else `patch`.
inline std::string patch_type(const Polyhedral_mesh_3::Patch& p)
{
  if(!p.type.empty()) return p.type;
  return is_wall_name(p.name) ? "wall" : "patch";
}

inline void write_boundary(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  os << mesh.patches.size() << "\n(\n";
  for(const Polyhedral_mesh_3::Patch& p : mesh.patches)
  {
    const std::string type = patch_type(p);
    os << "    " << p.name << "\n    {\n"
       << "        type            " << type << ";\n";
    if(type == "wall" || type == "mappedWall") os << "        inGroups        List<word> 1(wall);\n";
    os << "        nFaces          " << p.size << ";\n"
       << "        startFace       " << p.start << ";\n";
    for(const std::pair<std::string, std::string>& e : p.entries)
    {
      os << "        " << e.first;
      for(std::size_t k = e.first.size(); k < 16; ++k) os << ' ';
      os << (e.first.size() >= 16 ? " " : "") << e.second << ";\n";
    }
    os << "    }\n";
  }
  os << ")";
}

inline void write_cell_zones(std::ostream& os, const Polyhedral_mesh_3& mesh)
{
  const bool regions = mesh.region_names.size() > 1;
  std::vector<std::vector<std::size_t> > cells(regions ? mesh.region_names.size() : 0);
  for(std::size_t c = 0; regions && c < mesh.cell_region.size(); ++c)
    cells[std::size_t(mesh.cell_region[c])].push_back(c);
  auto zone = [&](const std::string& name, const std::vector<std::size_t>& labels) {
    os << name << "\n{\n    type cellZone;\ncellLabels      List<label> " << labels.size() << "\n(\n";
    for(std::size_t c : labels) os << c << "\n";
    os << ")\n;\n}\n\n";
  };
  os << cells.size() + mesh.cell_zones.size() << "\n(\n";
  for(std::size_t r = 0; r < cells.size(); ++r) zone(mesh.region_names[r], cells[r]);
  for(const Polyhedral_mesh_3::Cell_zone& z : mesh.cell_zones) zone(z.name, z.cells);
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
  errno = 0;
  std::ofstream os(path, std::ios::binary);
  if(!os) { error = "cannot create " + path.string() + system_reason(); return false; }
  os << header;
  body(os);
  os << foam_footer();
  os.close();
  if(!os) { error = "cannot write " + path.string() + system_reason(); return false; }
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

/// Writes the polyMesh files of `mesh` into `dir`; `loc` is the location named in the headers.
inline bool write_poly_mesh(const std::filesystem::path& dir, const Polyhedral_mesh_3& mesh, bool binary,
                            std::string& error, const std::string& loc = "constant/polyMesh")
{
  return write_foam_file(dir / "points", foam_header("vectorField", loc, "points", binary),
                         [&](std::ostream& os) { write_points(os, mesh, binary); }, error)
      && write_foam_file(dir / "faces", foam_header(binary ? "faceCompactList" : "faceList", loc, "faces", binary),
                         [&](std::ostream& os) { write_faces(os, mesh, binary); }, error)
      && write_foam_file(dir / "owner", foam_header("labelList", loc, "owner", binary, mesh_note(mesh)),
                         [&](std::ostream& os) { write_labels(os, mesh.owner, binary); }, error)
      && write_foam_file(dir / "neighbour", foam_header("labelList", loc, "neighbour", binary, mesh_note(mesh)),
                         [&](std::ostream& os) { write_labels(os, mesh.neighbour, binary); }, error)
      && write_foam_file(dir / "boundary", foam_header("polyBoundaryMesh", loc, "boundary", false),
                         [&](std::ostream& os) { write_boundary(os, mesh); }, error)
      && ((mesh.region_names.size() <= 1 && mesh.cell_zones.empty())
          || write_foam_file(dir / "cellZones", foam_header("regIOobject", loc, "cellZones", false),
                             [&](std::ostream& os) { write_cell_zones(os, mesh); }, error))
      && (mesh.face_zones.empty()
          || write_foam_file(dir / "faceZones", foam_header("regIOobject", loc, "faceZones", false),
                             [&](std::ostream& os) { write_face_zones(os, mesh); }, error));
}

inline bool write_control_dict(const std::filesystem::path& dir, std::string& error)
{
  return write_foam_file(dir / "controlDict", foam_header("dictionary", "system", "controlDict", false),
                         [](std::ostream& os) { os << control_dict_body(); }, error);
}

/// fvSchemes and fvSolution into `dir`, whose location in the case is `loc`.
inline bool write_fv_files(const std::filesystem::path& dir, std::string& error, const std::string& loc = "system")
{
  return write_foam_file(dir / "fvSchemes", foam_header("dictionary", loc, "fvSchemes", false),
                         [](std::ostream& os) { os << fv_schemes_body(); }, error)
      && write_foam_file(dir / "fvSolution", foam_header("dictionary", loc, "fvSolution", false),
                         [](std::ostream& os) { os << fv_solution_body(); }, error);
}

inline bool write_system_files(const std::filesystem::path& dir, std::string& error)
{
  return write_control_dict(dir, error) && write_fv_files(dir, error);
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

/// Whether `dir` holds the VTK output of an earlier run: `VTK/mesh.vtu`, or
/// `VTK/R/mesh.vtu` for regions R.
inline bool holds_vtk_output(const std::filesystem::path& dir)
{
  std::error_code ec;
  const std::filesystem::path vtk = dir / "VTK";
  if(std::filesystem::exists(vtk / "mesh.vtu", ec)) return true;
  if(!std::filesystem::is_directory(vtk, ec)) return false;
  for(const auto& entry : std::filesystem::directory_iterator(vtk, ec))
    if(std::filesystem::exists(entry.path() / "mesh.vtu", ec)) return true;
  return false;
}

/// Whether `dir` may be replaced: absent, empty, or holding an OpenFOAM case (or the
/// VTK output of an earlier run).
inline bool is_replaceable_case(const std::filesystem::path& dir)
{
  std::error_code ec;
  if(!std::filesystem::exists(dir, ec)) return true;
  if(!std::filesystem::is_directory(dir, ec)) return false;
  if(std::filesystem::is_empty(dir, ec)) return true;
  return std::filesystem::exists(dir / "constant" / "polyMesh", ec)
      || std::filesystem::exists(dir / "system" / "controlDict", ec)
      || holds_vtk_output(dir);
}

/// Swaps the directories `a` and `b` in one step (Linux renameat2 RENAME_EXCHANGE);
/// false where the system or the file system cannot.
inline bool exchange_directories(const std::filesystem::path& a, const std::filesystem::path& b)
{
#if defined(__linux__) && defined(RENAME_EXCHANGE)
  return ::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0;
#else
  (void)a; (void)b;
  return false;
#endif
}

/// Moves the finished `tmp` case to `dir`. An older case there is exchanged with it in
/// one step, so that `dir` holds the old case or the new one whenever the process is
/// killed; then the old one, now at `tmp`, is removed. Where the exchange is not
/// available, the old case is moved aside first.
inline bool install_case(const std::filesystem::path& tmp, const std::filesystem::path& dir, std::string& error)
{
  std::error_code ec;
  if(std::filesystem::exists(dir, ec) && exchange_directories(tmp, dir))
  {
    std::filesystem::remove_all(tmp, ec);
    return true;
  }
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

/// Normalises `case_dir` (no trailing '/'), checks that it may be replaced, lets
/// `fill(tmp, error)` write the case into a fresh temporary sibling directory and renames
/// that to `case_dir`; on failure nothing is left behind.
template <class Fill>
bool write_case_atomically(const std::string& case_dir, Fill fill, std::string& error)
{
  namespace fs = std::filesystem;
  fs::path dir(case_dir);
  while(!dir.empty() && !dir.has_filename()) dir = dir.parent_path();   // drop trailing '/'
  if(dir.empty()) { error = "empty case directory name"; return false; }
  if(!is_replaceable_case(dir))
  { error = case_dir + " exists and is not an OpenFOAM case: not replaced"; return false; }

  const fs::path tmp = unused_sibling(dir, ".tmp-");
  std::error_code ec;
  fs::create_directories(tmp, ec);
  if(ec) { error = "cannot create " + tmp.string() + ": " + ec.message(); fs::remove_all(tmp, ec); return false; }
  const bool ok = fill(tmp, error) && install_case(tmp, dir, error);
  if(!ok) fs::remove_all(tmp, ec);
  return ok;
}

inline bool make_directories(const std::filesystem::path& dir, std::string& error)
{
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if(ec) { error = "cannot create " + dir.string() + ": " + ec.message(); return false; }
  return true;
}

/// Whether `name` can be an OpenFOAM word and a directory name.
inline bool is_foam_word(const std::string& name)
{
  if(name.empty() || name == "." || name == "..") return false;
  for(char c : name)
    if(std::isspace(static_cast<unsigned char>(c)) || std::string("\"'/\\;{}()").find(c) != std::string::npos)
      return false;
  return true;
}

/// `constant/regionProperties`: every region listed as a fluid, no solid.
inline bool write_region_properties(const std::filesystem::path& dir, const std::vector<std::string>& names,
                                    std::string& error)
{
  return write_foam_file(dir / "regionProperties", foam_header("dictionary", "constant", "regionProperties", false),
                         [&](std::ostream& os) {
                           os << "regions\n(\n    fluid       (";
                           for(std::size_t r = 0; r < names.size(); ++r) os << (r ? " " : "") << names[r];
                           os << ")\n    solid       ()\n);";
                         }, error);
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Lets `fill(tmp, error)` write files into a fresh temporary sibling directory `tmp`
of `dir`, which then replaces `dir` (absent, empty, an OpenFOAM case or the `VTK/` output
of an earlier run) as in `write_openfoam()`; nothing is left behind if `fill` fails.
*/
inline bool write_directory_atomically(const std::string& dir,
                                       const std::function<bool(const std::filesystem::path&, std::string&)>& fill,
                                       std::string& error)
{
  return internal::write_case_atomically(dir, fill, error);
}

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Writes `mesh` as the OpenFOAM case `case_dir`: `constant/polyMesh/{points,faces,
owner,neighbour,boundary}` (plus `cellZones`, one zone per region, if there is more than
one region) and minimal `system/{controlDict,fvSchemes,fvSolution}`.

ASCII uses full double precision; binary writes `faceCompactList` faces, 32-bit labels
and 64-bit scalars. A patch is written with its `Polyhedral_mesh_3::Patch::type` and
`entries` if it has a type; else patches whose name contains "wall" get type `wall`, the
others `patch`. Face zones are written as `faceZones`.

The case is written into a temporary sibling directory that replaces `case_dir` (an
empty directory or a previous case) only when complete, in one step on Linux: killed at
any moment, `case_dir` holds the previous case or the new one. `also(tmp, error)`, if
given, writes more files into the case before that (e.g. `VTK/mesh.vtu`).
*/
inline bool write_openfoam(const std::string& case_dir, const Polyhedral_mesh_3& mesh, bool binary,
                           std::string& error,
                           const std::function<bool(const std::filesystem::path&, std::string&)>& also = nullptr)
{
  if(!internal::check_writable_mesh(mesh, error)) return false;
  return internal::write_case_atomically(case_dir, [&](const std::filesystem::path& tmp, std::string& err) {
    return internal::make_directories(tmp / "constant" / "polyMesh", err)
        && internal::make_directories(tmp / "system", err)
        && internal::write_poly_mesh(tmp / "constant" / "polyMesh", mesh, binary, err)
        && internal::write_system_files(tmp / "system", err)
        && (!also || also(tmp, err));
  }, error);
}

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Writes the meshes `regions` (e.g. from `split_regions()`) as one multi-region
OpenFOAM case `case_dir`, the layout of `splitMeshRegions` and `chtMultiRegionFoam`:
- `constant/R/polyMesh/...` for each region `R` (its name is `regions[i].region_names[0]`),
  written as `write_openfoam()` writes `constant/polyMesh`;
- `system/R/{fvSchemes,fvSolution}` for each region and one `system/controlDict`;
- `constant/regionProperties` listing every region as a fluid:
  `regions ( fluid (R1 R2 ...) solid () );` (the list form of OpenFOAM v1912 and later);
  move the solid regions by hand for `chtMultiRegionFoam`.

Run OpenFOAM's tools with `-region R` (e.g. `checkMesh -case case_dir -region R`). Region
names must be distinct OpenFOAM words (no blank, quote, slash, `;`, braces or brackets)
other than `region0`, which OpenFOAM takes for its default region, read from
`constant/polyMesh`; `false` is returned otherwise, or if `regions` is empty. The case replaces `case_dir`
when complete, as in `write_openfoam()`, which also says what `also` does.
*/
inline bool write_openfoam_regions(const std::string& case_dir, const std::vector<Polyhedral_mesh_3>& regions,
                                   bool binary, std::string& error,
                                   const std::function<bool(const std::filesystem::path&, std::string&)>& also = nullptr)
{
  namespace fs = std::filesystem;
  if(regions.empty()) { error = "no region to write"; return false; }
  std::vector<std::string> names;
  for(const Polyhedral_mesh_3& mesh : regions)
  {
    const std::string name = mesh.region_names.empty() ? std::string() : mesh.region_names[0];
    if(!internal::is_foam_word(name)) { error = "region name '" + name + "' is not a valid OpenFOAM word"; return false; }
    if(name == "region0")
    { error = "a region may not be named region0: OpenFOAM reads that region from constant/polyMesh"; return false; }
    if(std::find(names.begin(), names.end(), name) != names.end()) { error = "two regions named " + name; return false; }
    if(!internal::check_writable_mesh(mesh, error)) { error = "region " + name + ": " + error; return false; }
    names.push_back(name);
  }
  return internal::write_case_atomically(case_dir, [&](const fs::path& tmp, std::string& err) {
    for(std::size_t r = 0; r < regions.size(); ++r)
    {
      const fs::path mesh_dir = tmp / "constant" / names[r] / "polyMesh";
      if(!internal::make_directories(mesh_dir, err) || !internal::make_directories(tmp / "system" / names[r], err)
         || !internal::write_poly_mesh(mesh_dir, regions[r], binary, err, "constant/" + names[r] + "/polyMesh")
         || !internal::write_fv_files(tmp / "system" / names[r], err, "system/" + names[r]))
        return false;
    }
    return internal::write_region_properties(tmp / "constant", names, err)
        && internal::write_control_dict(tmp / "system", err)
        && (!also || also(tmp, err));
  }, error);
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_OPENFOAM_H
