// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_POINTS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_POINTS_H

#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>

#include <array>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Reads points from a text file of one point per line, `x y z` (further columns,
such as normals, are ignored; blank lines and lines starting with `#` are skipped), as
`CGAL::parameters::interior_points()` takes them. The file is read at once and parsed in place. Returns
false with `error` naming the file, and the line for a bad coordinate (missing, not a
number, NaN or infinite), or saying that the file holds no point.
*/
inline bool read_points(const std::string& path, std::vector<std::array<double, 3> >& points, std::string& error)
{
  std::string content, problem;
  if(!internal::read_whole_file(path, content, problem)) { error = path + ": " + problem; return false; }
  points.reserve(points.size() + content.size() / 24);     // about 24 bytes a line
  internal::Line_reader reader(content);
  std::string_view line;
  while(reader.next(line)) {
    std::string_view rest = line;
    while(!rest.empty() && internal::is_space(rest.front())) rest.remove_prefix(1);
    if(rest.empty() || rest.front() == '#') continue;
    std::array<double, 3> p;
    if(!internal::parse_point(rest, p, problem)) {
      error = path + ":" + std::to_string(reader.line_number()) + ": expected three finite coordinates (" + problem + ")";
      return false;
    }
    points.push_back(p);
  }
  if(points.empty()) { error = path + ": no points"; return false; }
  return true;
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_POINTS_H
