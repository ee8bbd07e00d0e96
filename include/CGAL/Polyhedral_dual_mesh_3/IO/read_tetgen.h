// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETGEN_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETGEN_H

// TetGen piecewise linear complexes (`.smesh`, `.poly`, with an optional sibling `.node`
// file) for `IO::read_triangle_surface()`. This header is included at the end of
// read_triangle_surface.h, whose parsing helpers and `Triangle_soup` it uses; including
// it on its own includes that header first.
//
// Format (TetGen 1.5 manual, section 5.2): comments start with '#', blank lines are skipped.
//   nodes:   `N 3 nattr nbnd`, then N lines `id x y z [attributes] [marker]`;
//            N = 0: the nodes are in `<stem>.node` (same header and lines).
//            The first id (0 or 1) sets the numbering of every index in the file.
//   facets:  `.smesh`: `M nbnd`, then M lines `k v1 ... vk [marker]` (k >= 3).
//            `.poly`:  `M nbnd`, then per facet `npolygons [nholes] [marker]`,
//            `npolygons` lines `k v1 ... vk` (k = 1 or 2: a point or segment inside the
//            facet) and `nholes` lines `id x y z` (points in holes of the facet).
//   holes:   `H`, then H lines `id x y z` (points in volume holes).
//   regions: `R`, then R lines `id x y z attribute [max volume]`.
// The hole and region sections may be missing at the end of the file.
//
// Patches and regions: the patch of a facet is `patch<marker>` (marker 0 if `nbnd` is 0),
// the region seed of a region line is named `region<attribute>`. A file `<stem>.names`
// (or, if missing, `<stem>.patches`) next to the input renames them, one entry a line:
//   <marker> <patch name>
//   region <attribute> <region name>
// Facet markers written by shared/tools/msh2surf.py are gmsh physical-surface tags and
// region attributes are physical-volume tags, so the names file holds the gmsh
// $PhysicalNames: dimension-2 entries as patches, dimension-3 entries as regions.
// For mergedChecks.msh ($PhysicalNames 2 1 "top", 2 2 "bottom", 2 3 "sides",
// 2 4 "interface", 3 5 "check1", 3 6 "check2") mergedChecks.names reads
//   1 top
//   2 bottom
//   3 sides
//   4 interface
//   region 5 check1
//   region 6 check2
// Several markers given the same name share one patch.

#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {
namespace internal {

// ---------------------------------------------------------------------------
// The complex as read (node indices 0-based)
// ---------------------------------------------------------------------------

struct Tetgen_facet
{
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<Point_array> holes;   // points in holes of the facet (.poly only)
  long long marker = 0;
  std::size_t line = 0;             // where the facet starts, for messages
};

struct Tetgen_region
{
  Point_array point;
  double attribute;
};

struct Tetgen_plc
{
  std::vector<Point_array> nodes;
  long long first_id = 0;           // numbering of the indices in the file: 0 or 1
  std::vector<Tetgen_facet> facets;
  std::vector<Tetgen_region> regions;
};

// ---------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------

/// `path` with its extension replaced by `ext` (which starts with a dot).
inline std::string sibling_path(const std::string& path, const std::string& ext)
{
  const std::size_t slash = path.find_last_of("/\\");
  const std::size_t dot = path.find_last_of('.');
  const bool has_ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
  return (has_ext ? path.substr(0, dot) : path) + ext;
}

inline bool file_exists(const std::string& path) { return std::ifstream(path).good(); }

/// Parses a count (a non-negative integer); `what` names it in the message.
inline bool parse_count(std::string_view token, const char* what, std::size_t line,
                        std::size_t& count, std::string& problem)
{
  long long n = -1;
  if(!parse_integer(token, n) || n < 0)
  {
    problem = at_line(line, std::string("invalid ") + what + " '" + std::string(token) + "'");
    return false;
  }
  count = std::size_t(n);
  return true;
}

/// A count the file announces for items of a line each: the rest of the file, at two
/// bytes a line at least, must be able to hold them (nothing is allocated for a count a
/// corrupt or hostile file makes up).
inline bool count_fits(const Line_reader& reader, std::size_t count, const char* what, std::size_t line,
                       std::string& problem)
{
  if(count <= reader.bytes_left() / 2 + 1) return true;
  problem = at_line(line, std::to_string(count) + " " + what + " announced, but the rest of the file ("
                          + std::to_string(reader.bytes_left()) + " bytes) cannot hold them");
  return false;
}

/// Parses an optional non-negative integer (`value` keeps its default if `token` is empty).
inline bool parse_optional_count(std::string_view token, const char* what, std::size_t line,
                                 std::size_t& value, std::string& problem)
{
  return token.empty() || parse_count(token, what, line, value, problem);
}

/// Region attributes are numbers; integral ones are named without a decimal point.
inline std::string format_attribute(double a)
{
  if(a == std::floor(a) && std::abs(a) < 1e15) return std::to_string(static_cast<long long>(a));
  std::ostringstream os;
  os.precision(17);
  os << a;
  return os.str();
}

/// Next content line; fails with a message naming `what` at the end of the file.
inline bool expect_line(Line_reader& reader, std::string_view& line, const std::string& what,
                        std::string& problem)
{
  if(next_content_line(reader, line)) return true;
  problem = "unexpected end of file: missing " + what;
  return false;
}

inline std::string item_of(std::size_t i, std::size_t n, const char* what)
{
  return std::string(what) + " " + std::to_string(i + 1) + " of " + std::to_string(n);
}

// ---------------------------------------------------------------------------
// Nodes
// ---------------------------------------------------------------------------

/// Reads `count` node lines. The first id sets `plc.first_id`; ids must then be consecutive.
inline bool parse_tetgen_node_lines(Line_reader& reader, std::size_t count, Tetgen_plc& plc,
                                    std::string& problem)
{
  std::string_view line;
  if(!count_fits(reader, count, "nodes", reader.line_number(), problem)) return false;
  plc.nodes.reserve(count);
  for(std::size_t i = 0; i < count; ++i)
  {
    if(!expect_line(reader, line, item_of(i, count, "node"), problem)) return false;
    const std::size_t ln = reader.line_number();
    std::string_view rest = line;
    const std::string_view token = next_token(rest);
    long long id = 0;
    if(!parse_integer(token, id)) { problem = at_line(ln, "invalid node id '" + std::string(token) + "'"); return false; }
    if(i == 0 && id != 0 && id != 1)
    { problem = at_line(ln, "the first node id is " + std::to_string(id) + " (must be 0 or 1)"); return false; }
    if(i == 0) plc.first_id = id;
    if(id != plc.first_id + static_cast<long long>(i))
    {
      problem = at_line(ln, "node id " + std::to_string(id) + " out of sequence (expected "
                            + std::to_string(plc.first_id + static_cast<long long>(i)) + ")");
      return false;
    }
    Point_array p;
    std::string what;
    if(!parse_point(rest, p, what)) { problem = at_line(ln, what); return false; }
    plc.nodes.push_back(p);   // attributes and boundary marker are not used
  }
  return true;
}

/// Reads the node section header `N dim [nattr] [nbnd]`.
inline bool parse_tetgen_node_header(Line_reader& reader, std::size_t& count, std::string& problem)
{
  std::string_view line;
  if(!expect_line(reader, line, "node section header 'N 3 nattr nbnd'", problem)) return false;
  const std::size_t ln = reader.line_number();
  std::string_view rest = line;
  std::size_t dimension = 0;
  if(!parse_count(next_token(rest), "number of nodes", ln, count, problem)) return false;
  const std::string_view dim = next_token(rest);
  if(!parse_count(dim, "dimension", ln, dimension, problem)) return false;
  if(dimension != 3) { problem = at_line(ln, "dimension is " + std::string(dim) + " (only 3 is supported)"); return false; }
  return true;
}

/// Reads the nodes of the sibling `<stem>.node` file (the node count in the main file is 0).
inline bool read_tetgen_node_file(const std::string& input_path, Tetgen_plc& plc, std::string& problem)
{
  const std::string node_path = sibling_path(input_path, ".node");
  std::string content, what;
  if(!read_whole_file(node_path, content, what))
  {
    problem = "the node count is 0, so the nodes are read from " + node_path + ": " + what;
    return false;
  }
  Line_reader reader(content);
  std::size_t count = 0;
  const bool ok = parse_tetgen_node_header(reader, count, what) && parse_tetgen_node_lines(reader, count, plc, what);
  if(ok && count == 0) what = "no nodes";
  if(!ok || count == 0) { problem = node_path + ": " + what; return false; }
  return true;
}

inline bool parse_tetgen_nodes(Line_reader& reader, const std::string& path, Tetgen_plc& plc, std::string& problem)
{
  std::size_t count = 0;
  if(!parse_tetgen_node_header(reader, count, problem)) return false;
  if(count == 0) return read_tetgen_node_file(path, plc, problem);
  return parse_tetgen_node_lines(reader, count, plc, problem);
}

// ---------------------------------------------------------------------------
// Facets
// ---------------------------------------------------------------------------

inline bool parse_tetgen_index(std::string_view token, const Tetgen_plc& plc, std::size_t line,
                               std::size_t& id, std::string& problem)
{
  long long i = 0;
  const long long last = plc.first_id + static_cast<long long>(plc.nodes.size()) - 1;
  if(!parse_integer(token, i) || i < plc.first_id || i > last)
  {
    problem = at_line(line, "invalid or out-of-range node index '" + std::string(token) + "' (nodes are numbered "
                            + std::to_string(plc.first_id) + ".." + std::to_string(last) + ")");
    return false;
  }
  id = std::size_t(i - plc.first_id);
  return true;
}

/// Reads a polygon `k v1 ... vk` from `rest` (k >= `min_size`, distinct vertices).
inline bool parse_tetgen_polygon(std::string_view& rest, const Tetgen_plc& plc, std::size_t line,
                                 std::size_t min_size, std::vector<std::size_t>& polygon, std::string& problem)
{
  std::size_t k = 0;
  if(!parse_count(next_token(rest), "polygon size", line, k, problem)) return false;
  if(k < min_size)
  {
    problem = at_line(line, "polygon with " + std::to_string(k) + " vertices (at least "
                            + std::to_string(min_size) + " needed)");
    return false;
  }
  polygon.clear();
  for(std::size_t j = 0; j < k; ++j)
  {
    const std::string_view token = next_token(rest);
    if(token.empty())
    {
      problem = at_line(line, "polygon of " + std::to_string(k) + " vertices lists only " + std::to_string(j));
      return false;
    }
    std::size_t id = 0;
    if(!parse_tetgen_index(token, plc, line, id, problem)) return false;
    polygon.push_back(id);
  }
  std::vector<std::size_t> sorted = polygon;     // repeats: k log k, for polygons of any size
  std::sort(sorted.begin(), sorted.end());
  const auto repeat = std::adjacent_find(sorted.begin(), sorted.end());
  if(repeat != sorted.end())
  {
    problem = at_line(line, "polygon repeats node " + std::to_string(static_cast<long long>(*repeat) + plc.first_id));
    return false;
  }
  return true;
}

/// Reads an optional boundary marker (TetGen's default is 0).
inline bool parse_tetgen_marker(std::string_view token, std::size_t line, long long& marker, std::string& problem)
{
  marker = 0;
  if(token.empty() || parse_integer(token, marker)) return true;
  problem = at_line(line, "invalid boundary marker '" + std::string(token) + "'");
  return false;
}

/// Reads the facet section header `M [nbnd]`.
inline bool parse_tetgen_facet_header(Line_reader& reader, std::size_t& count, bool& has_markers,
                                      std::string& problem)
{
  std::string_view line;
  if(!expect_line(reader, line, "facet section header 'M nbnd'", problem)) return false;
  const std::size_t ln = reader.line_number();
  std::string_view rest = line;
  std::size_t markers = 0;
  if(!parse_count(next_token(rest), "number of facets", ln, count, problem)
     || !parse_optional_count(next_token(rest), "boundary marker flag", ln, markers, problem))
    return false;
  if(count == 0) { problem = at_line(ln, "no facets"); return false; }
  if(!count_fits(reader, count, "facets", ln, problem)) return false;
  has_markers = markers != 0;
  return true;
}

/// `.smesh` facets: one polygon a line, `k v1 ... vk [marker]`.
inline bool parse_smesh_facets(Line_reader& reader, Tetgen_plc& plc, std::string& problem)
{
  std::size_t count = 0;
  bool has_markers = false;
  if(!parse_tetgen_facet_header(reader, count, has_markers, problem)) return false;
  plc.facets.resize(count);
  std::string_view line;
  for(std::size_t i = 0; i < count; ++i)
  {
    if(!expect_line(reader, line, item_of(i, count, "facet"), problem)) return false;
    Tetgen_facet& f = plc.facets[i];
    f.line = reader.line_number();
    f.polygons.resize(1);
    std::string_view rest = line;
    if(!parse_tetgen_polygon(rest, plc, f.line, 3, f.polygons[0], problem)) return false;
    if(has_markers && !parse_tetgen_marker(next_token(rest), f.line, f.marker, problem)) return false;
  }
  return true;
}

/// Reads `count` lines `id x y z [...]` into `points`; `what` names them in messages.
inline bool parse_tetgen_points(Line_reader& reader, std::size_t count, const char* what,
                                std::vector<Point_array>& points, std::string& problem)
{
  std::string_view line;
  if(!count_fits(reader, count, what, reader.line_number(), problem)) return false;
  for(std::size_t i = 0; i < count; ++i)
  {
    if(!expect_line(reader, line, item_of(i, count, what), problem)) return false;
    std::string_view rest = line;
    long long id = 0;
    const std::string_view token = next_token(rest);
    Point_array p;
    std::string why;
    if(!parse_integer(token, id)) why = "invalid " + std::string(what) + " id '" + std::string(token) + "'";
    else parse_point(rest, p, why);
    if(!why.empty()) { problem = at_line(reader.line_number(), why); return false; }
    points.push_back(p);
  }
  return true;
}

/// One `.poly` facet: `npolygons [nholes] [marker]`, the polygon lines, the hole lines.
inline bool parse_poly_facet(Line_reader& reader, Tetgen_plc& plc, bool has_markers, Tetgen_facet& f,
                             std::string& problem)
{
  std::string_view line;
  if(!next_content_line(reader, line)) return false;   // the caller names the missing facet
  f.line = reader.line_number();
  std::string_view rest = line;
  std::size_t polygons = 0, holes = 0;
  if(!parse_count(next_token(rest), "number of polygons", f.line, polygons, problem)
     || !parse_optional_count(next_token(rest), "number of facet holes", f.line, holes, problem))
    return false;
  if(has_markers && !parse_tetgen_marker(next_token(rest), f.line, f.marker, problem)) return false;
  if(polygons == 0) { problem = at_line(f.line, "facet without polygons"); return false; }
  if(!count_fits(reader, polygons, "polygons", f.line, problem)
     || !count_fits(reader, holes, "facet holes", f.line, problem))
    return false;
  f.polygons.resize(polygons);
  for(std::size_t j = 0; j < polygons; ++j)
  {
    if(!expect_line(reader, line, item_of(j, polygons, "polygon") + " of the facet at line "
                                  + std::to_string(f.line), problem))
      return false;
    rest = line;
    if(!parse_tetgen_polygon(rest, plc, reader.line_number(), 1, f.polygons[j], problem)) return false;
  }
  return parse_tetgen_points(reader, holes, "facet hole", f.holes, problem);
}

/// `.poly` facets: each a list of polygons and facet holes.
inline bool parse_poly_facets(Line_reader& reader, Tetgen_plc& plc, std::string& problem)
{
  std::size_t count = 0;
  bool has_markers = false;
  if(!parse_tetgen_facet_header(reader, count, has_markers, problem)) return false;
  plc.facets.resize(count);
  for(std::size_t i = 0; i < count; ++i)
    if(!parse_poly_facet(reader, plc, has_markers, plc.facets[i], problem))
    {
      if(problem.empty()) problem = "unexpected end of file: missing " + item_of(i, count, "facet");
      return false;
    }
  return true;
}

// ---------------------------------------------------------------------------
// Volume holes and regions (both sections may be missing at the end of the file)
// ---------------------------------------------------------------------------

/// Reads an optional section header holding one count; `present` is false at the end of the file.
inline bool parse_tetgen_section_count(Line_reader& reader, const char* what, bool& present,
                                       std::size_t& count, std::string& problem)
{
  std::string_view line;
  present = next_content_line(reader, line);
  count = 0;
  if(!present) return true;
  std::string_view rest = line;
  return parse_count(next_token(rest), what, reader.line_number(), count, problem);
}

/// Volume holes are read to check the file but not kept: a hole point marks a part of
/// space as outside the mesh, and the mesher finds the outside from the surface itself.
inline bool parse_tetgen_holes(Line_reader& reader, bool& more, std::string& problem)
{
  std::size_t count = 0;
  std::vector<Point_array> ignored;
  return parse_tetgen_section_count(reader, "number of holes", more, count, problem)
      && parse_tetgen_points(reader, count, "hole", ignored, problem);
}

inline bool parse_tetgen_region_line(std::string_view rest, std::size_t line, Tetgen_region& r,
                                     std::string& problem)
{
  long long id = 0;
  const std::string_view token = next_token(rest);
  if(!parse_integer(token, id)) { problem = at_line(line, "invalid region id '" + std::string(token) + "'"); return false; }
  std::string what;
  if(!parse_point(rest, r.point, what)) { problem = at_line(line, what); return false; }
  const std::string_view attribute = next_token(rest);
  if(attribute.empty()) { problem = at_line(line, "region without attribute"); return false; }
  if(!parse_coordinate(attribute, r.attribute, what))
  { problem = at_line(line, "invalid region attribute '" + std::string(attribute) + "'"); return false; }
  return true;   // the maximum volume constraint is not used
}

inline bool parse_tetgen_regions(Line_reader& reader, Tetgen_plc& plc, std::string& problem)
{
  bool present = false;
  std::size_t count = 0;
  if(!parse_tetgen_section_count(reader, "number of regions", present, count, problem)) return false;
  std::string_view line;
  if(!count_fits(reader, count, "regions", reader.line_number(), problem)) return false;
  plc.regions.resize(count);
  for(std::size_t i = 0; i < count; ++i)
    if(!expect_line(reader, line, item_of(i, count, "region"), problem)
       || !parse_tetgen_region_line(line, reader.line_number(), plc.regions[i], problem))
      return false;
  return true;   // anything after the region section is ignored, as TetGen does
}

inline bool parse_tetgen_plc(const std::string& content, const std::string& path, bool poly,
                             Tetgen_plc& plc, std::string& problem)
{
  Line_reader reader(content);
  bool more = false;
  if(!parse_tetgen_nodes(reader, path, plc, problem)) return false;
  if(!(poly ? parse_poly_facets(reader, plc, problem) : parse_smesh_facets(reader, plc, problem))) return false;
  if(!parse_tetgen_holes(reader, more, problem)) return false;
  return !more || parse_tetgen_regions(reader, plc, problem);
}

// ---------------------------------------------------------------------------
// Names file: `<marker> <patch name>` and `region <attribute> <region name>`
// ---------------------------------------------------------------------------

struct Tetgen_names
{
  std::map<long long, std::string> patches;
  std::map<std::string, std::string> regions;   // formatted attribute -> name
};

inline bool parse_tetgen_names_line(std::string_view rest, std::size_t ln, Tetgen_names& names,
                                     std::string& problem)
{
  const std::string_view first = next_token(rest);
  const bool region = equals_ignoring_case(first, "region");
  const std::string_view key = region ? next_token(rest) : first;
  const std::string_view name = next_token(rest);
  long long marker = 0;
  double attribute = 0;
  std::string what;
  if(name.empty() || !next_token(rest).empty())
    problem = at_line(ln, "expected '<marker> <name>' or 'region <attribute> <name>'");
  else if(region ? !parse_coordinate(key, attribute, what) : !parse_integer(key, marker))
    problem = at_line(ln, std::string(region ? "invalid region attribute '" : "invalid marker '") + std::string(key) + "'");
  else if(region ? !names.regions.emplace(format_attribute(attribute), std::string(name)).second
                 : !names.patches.emplace(marker, std::string(name)).second)
    problem = at_line(ln, std::string(region ? "region attribute " : "marker ") + std::string(key) + " named twice");
  return problem.empty();
}

/// Reads `<stem>.names`, or else `<stem>.patches`, next to `input_path` if one exists.
inline bool read_tetgen_names(const std::string& input_path, Tetgen_names& names, std::string& problem)
{
  std::string names_path = sibling_path(input_path, ".names");
  if(!file_exists(names_path)) names_path = sibling_path(input_path, ".patches");
  if(!file_exists(names_path)) return true;
  std::string content, what;
  if(!read_whole_file(names_path, content, what)) { problem = names_path + ": " + what; return false; }
  Line_reader reader(content);
  std::string_view line;
  while(next_content_line(reader, line))
    if(!parse_tetgen_names_line(line, reader.line_number(), names, what))
    { problem = names_path + ": " + what; return false; }
  return true;
}

// ---------------------------------------------------------------------------
// Triangulation of a planar facet
//
// A facet with one triangle is taken as is. Any other facet is projected onto the
// coordinate plane most parallel to it and triangulated with a 2D constrained Delaunay
// triangulation of all its polygon edges (points and segments included), without new
// vertices. The part of the facet is what lies inside at least one polygon, minus the
// constrained pieces containing a facet hole point.
// ---------------------------------------------------------------------------

typedef std::array<std::size_t, 3> Index_triangle;

struct Tetgen_node_info { std::size_t id = std::size_t(-1); };
struct Tetgen_face_info { std::size_t piece = std::size_t(-1); };

typedef CGAL::Triangulation_vertex_base_with_info_2<Tetgen_node_info, Epick> Tetgen_vb;
typedef CGAL::Triangulation_face_base_with_info_2<Tetgen_face_info, Epick> Tetgen_fb_info;
typedef CGAL::Constrained_triangulation_face_base_2<Epick, Tetgen_fb_info> Tetgen_fb;
typedef CGAL::Triangulation_data_structure_2<Tetgen_vb, Tetgen_fb> Tetgen_tds;
typedef CGAL::Constrained_Delaunay_triangulation_2<
  Epick, Tetgen_tds, CGAL::No_constraint_intersection_requiring_constructions_tag> Tetgen_cdt;

/// Newell normal of a polygon (twice its vector area).
inline Point_array newell_normal(const std::vector<Point_array>& nodes, const std::vector<std::size_t>& polygon)
{
  Point_array n = {{0, 0, 0}};
  for(std::size_t i = 0; i < polygon.size(); ++i)
  {
    const Point_array& p = nodes[polygon[i]];
    const Point_array& q = nodes[polygon[(i + 1) % polygon.size()]];
    n[0] += (p[1] - q[1]) * (p[2] + q[2]);
    n[1] += (p[2] - q[2]) * (p[0] + q[0]);
    n[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  return n;
}

/// The projection of a facet: coordinates (axis+1, axis+2) keep the orientation of
/// polygons whose normal has a positive `axis` component.
struct Facet_projection
{
  int axis = 2;
  bool reversed = false;   // the facet's own orientation is clockwise in the projection
  Epick::Point_2 operator()(const Point_array& p) const
  { return Epick::Point_2(p[(axis + 1) % 3], p[(axis + 2) % 3]); }
};

/// Projection along the largest component of the normal of the first polygon with an area.
inline bool facet_projection(const Tetgen_plc& plc, const Tetgen_facet& f, Facet_projection& projection)
{
  for(const std::vector<std::size_t>& polygon : f.polygons)
  {
    if(polygon.size() < 3) continue;
    const Point_array n = newell_normal(plc.nodes, polygon);
    int axis = 0;
    for(int i = 1; i < 3; ++i)
      if(std::abs(n[i]) > std::abs(n[axis])) axis = i;
    if(n[axis] == 0) continue;
    projection.axis = axis;
    projection.reversed = n[axis] < 0;
    return true;
  }
  return false;
}

/// Inserts node `id`; fails if another node already projects onto the same point.
inline bool insert_facet_node(const Tetgen_plc& plc, const Facet_projection& projection, std::size_t id,
                              Tetgen_cdt& cdt, Tetgen_cdt::Vertex_handle& v)
{
  v = cdt.insert(projection(plc.nodes[id]));
  if(v->info().id == std::size_t(-1)) v->info().id = id;
  return v->info().id == id || plc.nodes[v->info().id] == plc.nodes[id];
}

/// Inserts the vertices and edges of every polygon of `f` into `cdt`.
inline bool insert_facet_constraints(const Tetgen_plc& plc, const Tetgen_facet& f, const Facet_projection& projection,
                                     Tetgen_cdt& cdt, std::string& problem)
{
  std::vector<Tetgen_cdt::Vertex_handle> vertices;
  for(const std::vector<std::size_t>& polygon : f.polygons)
  {
    vertices.resize(polygon.size());
    for(std::size_t i = 0; i < polygon.size(); ++i)
      if(!insert_facet_node(plc, projection, polygon[i], cdt, vertices[i]))
      {
        problem = "facet is not planar (two of its nodes, " + format_point(plc.nodes[polygon[i]]) + " and "
                  + format_point(plc.nodes[vertices[i]->info().id]) + ", project onto one point)";
        return false;
      }
    const std::size_t edges = polygon.size() < 3 ? polygon.size() - 1 : polygon.size();
    try
    {
      for(std::size_t i = 0; i < edges; ++i)
        if(vertices[i] != vertices[(i + 1) % vertices.size()])
          cdt.insert_constraint(vertices[i], vertices[(i + 1) % vertices.size()]);
    }
    catch(const Tetgen_cdt::Intersection_of_constraints_exception&)
    {
      problem = "facet polygons cross themselves or each other";
      return false;
    }
  }
  return true;
}

/// Numbers the pieces of `cdt` separated by constraints; `outside` gets the pieces of the infinite faces.
inline std::size_t number_facet_pieces(Tetgen_cdt& cdt, std::vector<bool>& outside)
{
  std::size_t pieces = 0;
  std::vector<Tetgen_cdt::Face_handle> stack;
  for(Tetgen_cdt::All_faces_iterator start = cdt.all_faces_begin(); start != cdt.all_faces_end(); ++start)
  {
    if(start->info().piece != std::size_t(-1)) continue;
    outside.push_back(false);
    start->info().piece = pieces;
    stack.assign(1, start);
    while(!stack.empty())
    {
      Tetgen_cdt::Face_handle f = stack.back();
      stack.pop_back();
      if(cdt.is_infinite(f)) outside[pieces] = true;
      for(int i = 0; i < 3; ++i)
        if(!cdt.is_constrained(std::make_pair(f, i)) && f->neighbor(i)->info().piece == std::size_t(-1))
        {
          f->neighbor(i)->info().piece = pieces;
          stack.push_back(f->neighbor(i));
        }
    }
    ++pieces;
  }
  return pieces;
}

inline Epick::Point_2 face_centroid(const Tetgen_cdt::Face_handle f)
{
  return CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point());
}

/// Whether `p` lies strictly inside one of the polygons of `f` (with at least 3 vertices).
inline bool is_in_facet_polygon(const Tetgen_plc& plc, const Tetgen_facet& f, const Facet_projection& projection,
                                const Epick::Point_2& p)
{
  std::vector<Epick::Point_2> ring;
  for(const std::vector<std::size_t>& polygon : f.polygons)
  {
    if(polygon.size() < 3) continue;
    ring.clear();
    for(std::size_t id : polygon) ring.push_back(projection(plc.nodes[id]));
    if(CGAL::bounded_side_2(ring.begin(), ring.end(), p, Epick()) == CGAL::ON_BOUNDED_SIDE) return true;
  }
  return false;
}

/// Decides for each piece whether it belongs to the facet, testing the centroid of its largest face.
inline std::vector<bool> select_facet_pieces(const Tetgen_plc& plc, const Tetgen_facet& f,
                                             const Facet_projection& projection, Tetgen_cdt& cdt)
{
  std::vector<bool> outside;
  const std::size_t pieces = number_facet_pieces(cdt, outside);
  std::vector<Tetgen_cdt::Face_handle> largest(pieces);
  std::vector<double> area(pieces, -1.);
  for(Tetgen_cdt::Face_handle face : cdt.finite_face_handles())
  {
    const double a = CGAL::to_double(cdt.triangle(face).area());
    if(a > area[face->info().piece]) { area[face->info().piece] = a; largest[face->info().piece] = face; }
  }
  std::vector<bool> selected(pieces, false);
  for(std::size_t k = 0; k < pieces; ++k)
    selected[k] = !outside[k] && area[k] > 0 && is_in_facet_polygon(plc, f, projection, face_centroid(largest[k]));
  for(const Point_array& hole : f.holes)
  {
    const Tetgen_cdt::Face_handle face = cdt.locate(projection(hole));
    if(face != Tetgen_cdt::Face_handle() && !cdt.is_infinite(face)) selected[face->info().piece] = false;
  }
  return selected;
}

/// Triangulates facet `f` into `out` (node indices, in the orientation of its first polygon).
inline bool triangulate_facet(const Tetgen_plc& plc, const Tetgen_facet& f, std::vector<Index_triangle>& out,
                              std::string& problem)
{
  if(f.polygons.size() == 1 && f.polygons[0].size() == 3 && f.holes.empty())
  {
    out.push_back({{f.polygons[0][0], f.polygons[0][1], f.polygons[0][2]}});
    return true;
  }
  Facet_projection projection;
  if(!facet_projection(plc, f, projection)) { problem = "facet has no area (collinear nodes)"; return false; }
  Tetgen_cdt cdt;
  if(!insert_facet_constraints(plc, f, projection, cdt, problem)) return false;
  if(cdt.dimension() < 2) { problem = "facet has no area (collinear nodes)"; return false; }
  const std::vector<bool> selected = select_facet_pieces(plc, f, projection, cdt);
  const std::size_t before = out.size();
  for(Tetgen_cdt::Face_handle face : cdt.finite_face_handles())
    if(selected[face->info().piece])
    {
      Index_triangle t = {{face->vertex(0)->info().id, face->vertex(1)->info().id, face->vertex(2)->info().id}};
      if(projection.reversed) std::swap(t[1], t[2]);
      out.push_back(t);
    }
  if(out.size() == before) { problem = "facet is empty (its holes cover it)"; return false; }
  return true;
}

// ---------------------------------------------------------------------------
// Orientation: TetGen facets have none, so the triangles are made consistent
// across every edge shared by exactly two of them (the validation in
// read_triangle_surface.h then orients them outward).
// ---------------------------------------------------------------------------

/// Flips triangles so that neighbours across two-triangle edges run that edge in opposite directions.
inline void orient_consistently(std::vector<Index_triangle>& triangles)
{
  std::vector<Edge_use> edges;
  edges.reserve(3 * triangles.size());
  for(std::size_t t = 0; t < triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t u = triangles[t][k], v = triangles[t][(k + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), t, u < v});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<std::pair<std::size_t, bool> > > neighbours(triangles.size());   // (triangle, same direction)
  for(std::size_t i = 0; i + 1 < edges.size(); ++i)
  {
    const bool pair = edges[i + 1].a == edges[i].a && edges[i + 1].b == edges[i].b
                   && (i + 2 == edges.size() || edges[i + 2].a != edges[i].a || edges[i + 2].b != edges[i].b)
                   && (i == 0 || edges[i - 1].a != edges[i].a || edges[i - 1].b != edges[i].b);
    if(!pair) continue;
    const bool same = edges[i].forward == edges[i + 1].forward;
    neighbours[edges[i].triangle].push_back(std::make_pair(edges[i + 1].triangle, same));
    neighbours[edges[i + 1].triangle].push_back(std::make_pair(edges[i].triangle, same));
  }
  std::vector<signed char> flip(triangles.size(), -1);   // -1: not reached yet
  std::vector<std::size_t> stack;
  for(std::size_t seed = 0; seed < triangles.size(); ++seed)
  {
    if(flip[seed] >= 0) continue;
    flip[seed] = 0;
    stack.assign(1, seed);
    while(!stack.empty())
    {
      const std::size_t t = stack.back();
      stack.pop_back();
      for(const std::pair<std::size_t, bool>& n : neighbours[t])
        if(flip[n.first] < 0) { flip[n.first] = static_cast<signed char>(flip[t] ^ int(n.second)); stack.push_back(n.first); }
    }
  }
  for(std::size_t t = 0; t < triangles.size(); ++t)
    if(flip[t] == 1) std::swap(triangles[t][1], triangles[t][2]);
}

// ---------------------------------------------------------------------------
// Into the triangle soup
// ---------------------------------------------------------------------------

inline std::string tetgen_patch_name(long long marker, const Tetgen_names& names)
{
  const std::map<long long, std::string>::const_iterator it = names.patches.find(marker);
  return it != names.patches.end() ? it->second : "patch" + std::to_string(marker);
}

/// Triangulates every facet; `patch_of` gets the patch of each triangle (patches numbered by marker).
inline bool triangulate_facets(const Tetgen_plc& plc, const Tetgen_names& names, Triangle_soup& soup,
                               std::vector<Index_triangle>& triangles, std::vector<std::size_t>& patch_of,
                               std::string& problem)
{
  std::set<long long> markers;
  for(const Tetgen_facet& f : plc.facets) markers.insert(f.marker);
  std::map<long long, std::size_t> patch;
  for(long long m : markers) patch[m] = soup.patch_index(tetgen_patch_name(m, names));
  std::string what;
  for(const Tetgen_facet& f : plc.facets)
  {
    if(!triangulate_facet(plc, f, triangles, what)) { problem = at_line(f.line, what); return false; }
    patch_of.resize(triangles.size(), patch[f.marker]);
  }
  return true;
}

inline void add_tetgen_regions(const Tetgen_plc& plc, const Tetgen_names& names, Triangle_soup& soup)
{
  for(const Tetgen_region& r : plc.regions)
  {
    const std::string key = format_attribute(r.attribute);
    const std::map<std::string, std::string>::const_iterator it = names.regions.find(key);
    soup.surface.region_seeds.push_back({it != names.regions.end() ? it->second : "region" + key, r.point});
  }
}

/// Reads a TetGen `.smesh` (`poly` false) or `.poly` file into `soup`.
inline bool parse_tetgen(const std::string& path, const std::string& content, bool poly,
                         Triangle_soup& soup, std::string& problem)
{
  Tetgen_plc plc;
  Tetgen_names names;
  std::vector<Index_triangle> triangles;
  std::vector<std::size_t> patch_of;
  if(!parse_tetgen_plc(content, path, poly, plc, problem) || !read_tetgen_names(path, names, problem)
     || !triangulate_facets(plc, names, soup, triangles, patch_of, problem))
    return false;
  // nodes with equal coordinates are merged first, so that their edges pair up when orienting
  Triangle_surface_3 piece;
  piece.points.swap(plc.nodes);
  piece.triangles.swap(triangles);
  merge_duplicate_points(piece);
  orient_consistently(piece.triangles);
  const std::size_t base = soup.surface.points.size();
  for(const Point_array& p : piece.points) soup.add_point(p);
  for(std::size_t t = 0; t < piece.triangles.size(); ++t)
  {
    const Index_triangle& tr = piece.triangles[t];
    soup.add_triangle(base + tr[0], base + tr[1], base + tr[2], patch_of[t]);
  }
  add_tetgen_regions(plc, names, soup);
  return true;
}

} // namespace internal
} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETGEN_H
