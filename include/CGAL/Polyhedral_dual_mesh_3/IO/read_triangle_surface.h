// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TRIANGLE_SURFACE_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TRIANGLE_SURFACE_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_mesh_of_3.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Side_of_triangle_mesh.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {
namespace internal {

typedef std::array<double, 3> Point_array;

// ---------------------------------------------------------------------------
// Small string helpers
// ---------------------------------------------------------------------------

inline std::string to_lower(std::string s)
{
  for(char& c : s)
    if(c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
  return s;
}

inline std::string file_name(const std::string& path)
{
  const std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

inline std::string file_stem(const std::string& path)
{
  const std::string name = file_name(path);
  const std::size_t dot = name.find_last_of('.');
  return (dot == std::string::npos || dot == 0) ? name : name.substr(0, dot);
}

inline std::string lower_extension(const std::string& path)
{
  const std::string name = file_name(path);
  const std::size_t dot = name.find_last_of('.');
  return dot == std::string::npos ? std::string() : to_lower(name.substr(dot));
}

inline bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

/// Removes and returns the first whitespace-separated token of `s`.
inline std::string_view next_token(std::string_view& s)
{
  std::size_t b = 0;
  while(b < s.size() && is_space(s[b])) ++b;
  std::size_t e = b;
  while(e < s.size() && !is_space(s[e])) ++e;
  std::string_view token = s.substr(b, e - b);
  s.remove_prefix(e);
  return token;
}

inline bool equals_ignoring_case(std::string_view a, const char* b)
{
  const std::size_t n = std::strlen(b);
  if(a.size() != n) return false;
  for(std::size_t i = 0; i < n; ++i)
  {
    char c = a[i];
    if(c >= 'A' && c <= 'Z') c = char(c - 'A' + 'a');
    if(c != b[i]) return false;
  }
  return true;
}

inline std::string format_point(const Point_array& p)
{
  std::ostringstream os;
  os.precision(10);
  os << "(" << p[0] << "," << p[1] << "," << p[2] << ")";
  return os.str();
}

/// Iterates over the lines of a text buffer, counting them from 1.
class Line_reader
{
public:
  explicit Line_reader(const std::string& text) : text_(text) {}

  bool next(std::string_view& line)
  {
    if(pos_ >= text_.size()) return false;
    std::size_t end = text_.find('\n', pos_);
    if(end == std::string::npos) end = text_.size();
    line = std::string_view(text_.data() + pos_, end - pos_);
    pos_ = end + 1;
    ++line_number_;
    return true;
  }

  std::size_t line_number() const { return line_number_; }
  std::size_t bytes_left() const { return pos_ < text_.size() ? text_.size() - pos_ : 0; }

private:
  const std::string& text_;
  std::size_t pos_ = 0;
  std::size_t line_number_ = 0;
};

// ---------------------------------------------------------------------------
// Parse errors
// ---------------------------------------------------------------------------

inline std::string at_line(std::size_t line, const std::string& what)
{
  return "line " + std::to_string(line) + ": " + what;
}

/// Parses a finite double; on failure fills `problem`.
inline bool parse_coordinate(std::string_view token, double& value, std::string& problem)
{
  if(token.empty()) { problem = "missing coordinate"; return false; }
  std::string_view t = token;
  if(t.front() == '+') t.remove_prefix(1);
  const char* first = t.data();
  const char* last = t.data() + t.size();
  std::from_chars_result r = std::from_chars(first, last, value);
  if(r.ec != std::errc() || r.ptr != last)
  {
    problem = "cannot parse coordinate '" + std::string(token) + "'";
    return false;
  }
  if(!std::isfinite(value))
  {
    problem = "non-finite coordinate '" + std::string(token) + "' (NaN or inf)";
    return false;
  }
  return true;
}

inline bool parse_point(std::string_view& rest, Point_array& p, std::string& problem)
{
  for(int i = 0; i < 3; ++i)
    if(!parse_coordinate(next_token(rest), p[i], problem)) return false;
  return true;
}

inline bool parse_integer(std::string_view token, long long& value)
{
  if(token.empty()) return false;
  if(token.front() == '+') token.remove_prefix(1);
  std::from_chars_result r = std::from_chars(token.data(), token.data() + token.size(), value);
  return r.ec == std::errc() && r.ptr == token.data() + token.size();
}

// ---------------------------------------------------------------------------
// Triangle soup under construction (before duplicate vertices are merged)
// ---------------------------------------------------------------------------

class Triangle_soup
{
public:
  Triangle_surface_3 surface;

  /// A patch name OpenFOAM reads as a word: no blanks, quotes, braces, slashes or
  /// semicolons, and not starting like a number ("3holes" -> "patch_3holes").
  static std::string valid_patch_name(const std::string& raw)
  {
    std::string name;
    for(char c : raw)
      name += (is_space(c) || c == '"' || c == '\'' || c == '/' || c == '\\' || c == ';' || c == '{' || c == '}'
               || c == '(' || c == ')' || c == '$' || c == '#') ? '_' : c;
    if(name.empty()) return "patch";
    if((name[0] >= '0' && name[0] <= '9') || name[0] == '-' || name[0] == '+' || name[0] == '.') name = "patch_" + name;
    return name;
  }

  std::size_t patch_index(const std::string& raw_name)
  {
    const std::string name = valid_patch_name(raw_name);
    std::unordered_map<std::string, std::size_t>::iterator it = patch_ids_.find(name);
    if(it != patch_ids_.end()) return it->second;
    const std::size_t id = surface.patch_names.size();
    surface.patch_names.push_back(name);
    patch_ids_.emplace(name, id);
    return id;
  }

  std::size_t add_point(const Point_array& p)
  {
    surface.points.push_back(p);
    return surface.points.size() - 1;
  }

  void add_triangle(std::size_t a, std::size_t b, std::size_t c, std::size_t patch)
  {
    surface.triangles.push_back({{a, b, c}});
    surface.triangle_patch.push_back(patch);
  }

  /// Fan-triangulates the polygon `ids` (already absolute point indices).
  void add_polygon(const std::vector<std::size_t>& ids, std::size_t patch)
  {
    for(std::size_t i = 1; i + 1 < ids.size(); ++i)
      add_triangle(ids[0], ids[i], ids[i + 1], patch);
  }

private:
  std::unordered_map<std::string, std::size_t> patch_ids_;
};

// ---------------------------------------------------------------------------
// File access
// ---------------------------------------------------------------------------

inline bool read_whole_file(const std::string& path, std::string& content, std::string& problem)
{
  std::ifstream in(path, std::ios::binary);
  if(!in) { problem = "cannot open file"; return false; }
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if(size < 0) { problem = "cannot determine the file size"; return false; }
  in.seekg(0, std::ios::beg);
  content.resize(static_cast<std::size_t>(size));
  if(size > 0 && !in.read(&content[0], size)) { problem = "read error"; return false; }
  bool blank = true;
  for(char c : content)
    if(!is_space(c)) { blank = false; break; }
  if(blank) { problem = "file is empty"; return false; }
  return true;
}

// ---------------------------------------------------------------------------
// STL
// ---------------------------------------------------------------------------

inline bool is_binary_stl(const std::string& content)
{
  if(content.size() < 84) return false;
  std::uint32_t n = 0;
  std::memcpy(&n, content.data() + 80, 4);
  return static_cast<std::uint64_t>(content.size()) == 84u + 50u * static_cast<std::uint64_t>(n);
}

inline bool parse_binary_stl(const std::string& content, const std::string& stem,
                             Triangle_soup& soup, std::string& problem)
{
  std::uint32_t n = 0;
  std::memcpy(&n, content.data() + 80, 4);
  const std::size_t patch = soup.patch_index(stem);
  for(std::uint32_t t = 0; t < n; ++t)
  {
    const char* record = content.data() + 84 + 50 * std::size_t(t);
    std::size_t ids[3];
    for(int v = 0; v < 3; ++v)
    {
      float xyz[3];
      std::memcpy(xyz, record + 12 * (v + 1), 12);
      Point_array p = {{double(xyz[0]), double(xyz[1]), double(xyz[2])}};
      if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      {
        problem = "triangle " + std::to_string(t) + ": non-finite coordinate (NaN or inf)";
        return false;
      }
      ids[v] = soup.add_point(p);
    }
    soup.add_triangle(ids[0], ids[1], ids[2], patch);
  }
  return true;
}

inline bool parse_ascii_stl(const std::string& content, const std::string& stem,
                            Triangle_soup& soup, std::string& problem)
{
  Line_reader reader(content);
  std::string_view line;
  bool in_solid = false, in_facet = false;
  std::size_t patch = 0, facets = 0;
  std::vector<std::size_t> facet_points;
  while(reader.next(line))
  {
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    const std::size_t ln = reader.line_number();
    if(keyword.empty()) continue;
    if(equals_ignoring_case(keyword, "solid"))
    {
      if(in_solid) { problem = at_line(ln, "'solid' inside a solid"); return false; }
      const std::string_view name = next_token(rest);
      patch = soup.patch_index(name.empty() ? stem : std::string(name));
      in_solid = true;
    }
    else if(equals_ignoring_case(keyword, "endsolid"))
    {
      if(!in_solid || in_facet) { problem = at_line(ln, "unexpected 'endsolid'"); return false; }
      in_solid = false;
    }
    else if(equals_ignoring_case(keyword, "facet"))
    {
      if(!in_solid || in_facet) { problem = at_line(ln, "unexpected 'facet'"); return false; }
      in_facet = true;
      facet_points.clear();
    }
    else if(equals_ignoring_case(keyword, "vertex"))
    {
      if(!in_facet) { problem = at_line(ln, "'vertex' outside a facet"); return false; }
      Point_array p;
      std::string what;
      if(!parse_point(rest, p, what)) { problem = at_line(ln, what); return false; }
      facet_points.push_back(soup.add_point(p));
    }
    else if(equals_ignoring_case(keyword, "endfacet"))
    {
      if(!in_facet) { problem = at_line(ln, "unexpected 'endfacet'"); return false; }
      if(facet_points.size() < 3)
      {
        problem = at_line(ln, "facet with " + std::to_string(facet_points.size()) + " vertices");
        return false;
      }
      soup.add_polygon(facet_points, patch);
      in_facet = false;
      ++facets;
    }
    else if(equals_ignoring_case(keyword, "outer") || equals_ignoring_case(keyword, "endloop"))
    {
      if(!in_facet) { problem = at_line(ln, "'" + std::string(keyword) + "' outside a facet"); return false; }
    }
    else
    {
      problem = at_line(ln, "unexpected keyword '" + std::string(keyword) + "'");
      return false;
    }
  }
  if(in_facet) { problem = "unterminated facet at end of file"; return false; }
  if(facets == 0) { problem = "no facets"; return false; }
  return true;
}

inline bool starts_with_solid(const std::string& content)
{
  std::string_view s(content.data(), std::min<std::size_t>(content.size(), 512));
  return equals_ignoring_case(next_token(s), "solid");
}

inline bool parse_stl(const std::string& content, const std::string& stem,
                      Triangle_soup& soup, std::string& problem)
{
  if(is_binary_stl(content)) return parse_binary_stl(content, stem, soup, problem);
  if(starts_with_solid(content)) return parse_ascii_stl(content, stem, soup, problem);
  problem = "neither ASCII STL (no 'solid' keyword) nor binary STL (file size is not 84 + 50 * number of triangles)";
  return false;
}

// ---------------------------------------------------------------------------
// OFF
// ---------------------------------------------------------------------------

/// Next line that is neither blank nor a comment, with the comment removed.
inline bool next_content_line(Line_reader& reader, std::string_view& line)
{
  while(reader.next(line))
  {
    const std::size_t hash = line.find('#');
    if(hash != std::string_view::npos) line = line.substr(0, hash);
    std::string_view probe = line;
    if(!next_token(probe).empty()) return true;
  }
  return false;
}

inline bool parse_off_counts(Line_reader& reader, std::size_t& nv, std::size_t& nf, std::string& problem)
{
  std::string_view line;
  if(!next_content_line(reader, line)) { problem = "missing OFF header"; return false; }
  std::string_view rest = line;
  std::string_view token = next_token(rest);
  const std::string lower = to_lower(std::string(token));
  const bool has_keyword = lower.size() >= 3 && lower.compare(lower.size() - 3, 3, "off") == 0;
  if(has_keyword)
  {
    if(lower.find('4') != std::string::npos || token.front() == 'n') // 4D or n-dimensional OFF
    { problem = at_line(reader.line_number(), "unsupported OFF variant '" + std::string(token) + "'"); return false; }
    token = next_token(rest);
    if(token.empty())
    {
      if(!next_content_line(reader, line)) { problem = "missing OFF counts"; return false; }
      rest = line;
      token = next_token(rest);
    }
  }
  long long v = -1, f = -1;
  if(!parse_integer(token, v) || !parse_integer(next_token(rest), f) || v < 0 || f < 0)
  { problem = at_line(reader.line_number(), "invalid OFF counts"); return false; }
  nv = std::size_t(v);
  nf = std::size_t(f);
  return true;
}

inline bool parse_off(const std::string& content, const std::string& stem,
                      Triangle_soup& soup, std::string& problem)
{
  Line_reader reader(content);
  std::size_t nv = 0, nf = 0;
  if(!parse_off_counts(reader, nv, nf, problem)) return false;
  const std::size_t base = soup.surface.points.size();
  std::string_view line;
  for(std::size_t i = 0; i < nv; ++i)
  {
    if(!next_content_line(reader, line))
    { problem = "unexpected end of file: " + std::to_string(i) + " of " + std::to_string(nv) + " vertices read"; return false; }
    std::string_view rest = line;
    Point_array p;
    std::string what;
    if(!parse_point(rest, p, what)) { problem = at_line(reader.line_number(), what); return false; }
    soup.add_point(p);
  }
  const std::size_t patch = soup.patch_index(stem);
  std::vector<std::size_t> ids;
  for(std::size_t i = 0; i < nf; ++i)
  {
    if(!next_content_line(reader, line))
    { problem = "unexpected end of file: " + std::to_string(i) + " of " + std::to_string(nf) + " faces read"; return false; }
    std::string_view rest = line;
    long long n = 0;
    if(!parse_integer(next_token(rest), n) || n < 3)
    { problem = at_line(reader.line_number(), "invalid face size (need at least 3 vertices)"); return false; }
    ids.clear();
    for(long long k = 0; k < n; ++k)
    {
      long long id = -1;
      if(!parse_integer(next_token(rest), id) || id < 0 || std::size_t(id) >= nv)
      { problem = at_line(reader.line_number(), "invalid or out-of-range vertex index"); return false; }
      ids.push_back(base + std::size_t(id));
    }
    soup.add_polygon(ids, patch);
  }
  if(nf == 0) { problem = "no faces"; return false; }
  return true;
}

// ---------------------------------------------------------------------------
// OBJ
// ---------------------------------------------------------------------------

inline bool parse_obj_index(std::string_view token, std::size_t first_point, std::size_t point_count,
                            std::size_t& id)
{
  const std::size_t slash = token.find('/');
  if(slash != std::string_view::npos) token = token.substr(0, slash);
  long long i = 0;
  if(!parse_integer(token, i) || i == 0) return false;
  const long long local = (i > 0) ? i - 1 : static_cast<long long>(point_count) + i;
  if(local < 0 || local >= static_cast<long long>(point_count)) return false;
  id = first_point + std::size_t(local);
  return true;
}

inline bool parse_obj(const std::string& content, const std::string& stem,
                      Triangle_soup& soup, std::string& problem)
{
  Line_reader reader(content);
  const std::size_t base = soup.surface.points.size();
  std::size_t patch = soup.patch_index(stem);
  std::size_t faces = 0;
  std::vector<std::size_t> ids;
  std::string_view line;
  while(next_content_line(reader, line))
  {
    std::string_view rest = line;
    const std::string_view keyword = next_token(rest);
    const std::size_t ln = reader.line_number();
    if(keyword == "v")
    {
      Point_array p;
      std::string what;
      if(!parse_point(rest, p, what)) { problem = at_line(ln, what); return false; }
      soup.add_point(p);
    }
    else if(keyword == "f")
    {
      ids.clear();
      const std::size_t count = soup.surface.points.size() - base;
      for(std::string_view t = next_token(rest); !t.empty(); t = next_token(rest))
      {
        std::size_t id = 0;
        if(!parse_obj_index(t, base, count, id))
        { problem = at_line(ln, "invalid or out-of-range vertex index '" + std::string(t) + "'"); return false; }
        ids.push_back(id);
      }
      if(ids.size() < 3) { problem = at_line(ln, "face with fewer than 3 vertices"); return false; }
      soup.add_polygon(ids, patch);
      ++faces;
    }
    else if(keyword == "g" || keyword == "o")
    {
      const std::string_view name = next_token(rest);
      patch = soup.patch_index(name.empty() ? stem : std::string(name));
    }
    // other records (vt, vn, usemtl, mtllib, s, l, p, ...) are ignored
  }
  if(faces == 0) { problem = "no faces"; return false; }
  return true;
}

// ---------------------------------------------------------------------------
// TetGen .smesh / .poly: defined in IO/read_tetgen.h, included at the end of this file
// ---------------------------------------------------------------------------

inline bool parse_tetgen(const std::string& path, const std::string& content, bool poly,
                         Triangle_soup& soup, std::string& problem);

inline bool is_known_extension(const std::string& ext)
{
  return ext == ".stl" || ext == ".off" || ext == ".obj" || ext == ".smesh" || ext == ".poly";
}

/// Reads one file into `soup` (no merging, no validation).
inline bool read_triangle_soup(const std::string& path, Triangle_soup& soup, std::string& error)
{
  const std::string ext = lower_extension(path);
  if(!is_known_extension(ext))
  {
    error = path + ": unknown file extension '" + ext + "' (expected .stl, .off, .obj, .smesh or .poly)";
    return false;
  }
  std::string content, problem;
  bool ok = read_whole_file(path, content, problem);
  if(ok)
  {
    const std::string stem = file_stem(path);
    if(ext == ".stl") ok = parse_stl(content, stem, soup, problem);
    else if(ext == ".off") ok = parse_off(content, stem, soup, problem);
    else if(ext == ".obj") ok = parse_obj(content, stem, soup, problem);
    else ok = parse_tetgen(path, content, ext == ".poly", soup, problem);
  }
  if(!ok) error = path + ": " + problem;
  return ok;
}

class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) { parent_[x] = parent_[parent_[x]]; x = parent_[x]; }
    return x;
  }
  void unite(std::size_t x, std::size_t y)
  { x = find(x); y = find(y); if(x != y) parent_[std::max(x, y)] = std::min(x, y); }
private:
  std::vector<std::size_t> parent_;
};

// ---------------------------------------------------------------------------
// Merging duplicate vertices (sort based, O(n log n))
// ---------------------------------------------------------------------------

/// Points that differ only in their last digits (within 1e-12 of the model's size, or
/// 4 ulps of its largest coordinate): CAD exports write a shared vertex of two facets
/// twice, rounded differently. Each such point is sent to the first of its group in
/// `representative`; returns how many were.
inline std::size_t weld_nearly_equal_points(const Triangle_surface_3& s, std::vector<std::size_t>& representative)
{
  const std::size_t n = s.points.size();
  if(n == 0) return 0;
  Point_array lo = s.points[0], hi = s.points[0];
  double magnitude = 0;
  for(const Point_array& p : s.points)
    for(int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], p[k]);
      hi[k] = std::max(hi[k], p[k]);
      magnitude = std::max(magnitude, std::abs(p[k]));
    }
  const double diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1])
                                    + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  const double tol = std::max(1e-12 * diagonal, 4 * std::numeric_limits<double>::epsilon() * magnitude);
  // the distinct points swept along a generic direction (the points of a model plane
  // share x, not this height): points within tol on every axis are within 2.33 tol of
  // height, plus its rounding
  std::vector<std::pair<double, std::size_t> > by_height;
  for(std::size_t i = 0; i < n; ++i)
    if(representative[i] == i) {
      const Point_array& p = s.points[i];
      by_height.emplace_back(p[0] + 0.7548776662466927 * p[1] + 0.5698402909980532 * p[2], i);
    }
  std::sort(by_height.begin(), by_height.end());
  const double window = 2.33 * tol + 8 * std::numeric_limits<double>::epsilon() * 2.33 * magnitude;
  Union_find groups(n);
  for(std::size_t i = 0; i < by_height.size(); ++i)
    for(std::size_t j = i + 1; j < by_height.size() && by_height[j].first - by_height[i].first <= window; ++j) {
      const Point_array &p = s.points[by_height[i].second], &q = s.points[by_height[j].second];
      if(std::abs(p[0] - q[0]) <= tol && std::abs(p[1] - q[1]) <= tol && std::abs(p[2] - q[2]) <= tol)
        groups.unite(by_height[i].second, by_height[j].second);
    }
  std::size_t welded = 0;
  for(const auto& h : by_height)
    if(groups.find(h.second) != h.second) ++welded;
  for(std::size_t i = 0; i < n; ++i) representative[i] = groups.find(representative[i]);
  return welded;
}

/// Merges points with exactly equal coordinates, welds those that differ only in their
/// last digits, and drops unreferenced points; returns how many were welded.
/// New points are numbered in the order of their first use by a triangle.
inline std::size_t merge_duplicate_points(Triangle_surface_3& s)
{
  const std::size_t n = s.points.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&s](std::size_t a, std::size_t b) {
    const Point_array& p = s.points[a];
    const Point_array& q = s.points[b];
    if(p[0] != q[0]) return p[0] < q[0];
    if(p[1] != q[1]) return p[1] < q[1];
    if(p[2] != q[2]) return p[2] < q[2];
    return a < b;
  });
  std::vector<std::size_t> representative(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const bool same = i > 0 && s.points[order[i]] == s.points[order[i - 1]];
    representative[order[i]] = same ? representative[order[i - 1]] : order[i];
  }
  const std::size_t welded = weld_nearly_equal_points(s, representative);
  const std::size_t unset = std::size_t(-1);
  std::vector<std::size_t> new_id(n, unset);
  std::vector<Point_array> points;
  points.reserve(n);
  for(std::array<std::size_t, 3>& t : s.triangles)
    for(std::size_t& v : t)
    {
      const std::size_t r = representative[v];
      if(new_id[r] == unset)
      {
        new_id[r] = points.size();
        points.push_back(s.points[r]);
      }
      v = new_id[r];
    }
  points.shrink_to_fit();
  s.points.swap(points);
  return welded;
}

/// Removes patches that hold no triangle, renumbering the others.
inline void remove_empty_patches(Triangle_surface_3& s)
{
  std::vector<std::size_t> count(s.patch_names.size(), 0);
  for(std::size_t p : s.triangle_patch) ++count[p];
  std::vector<std::size_t> new_id(s.patch_names.size(), 0);
  std::vector<std::string> names;
  for(std::size_t p = 0; p < s.patch_names.size(); ++p)
    if(count[p] > 0) { new_id[p] = names.size(); names.push_back(s.patch_names[p]); }
  for(std::size_t& p : s.triangle_patch) p = new_id[p];
  s.patch_names.swap(names);
}

// ---------------------------------------------------------------------------
// Validation
//
// The surface may be a single closed 2-manifold or several closed regions that
// share triangles (internal interfaces, where an edge is used by more than two
// triangles). Each triangle has two sides; the sides are glued across every edge
// in the radial order of the triangles around that edge, which splits them into
// shells: the boundaries of the regions and of the outside. Every shell must be
// a 2-manifold. Shells with positive signed volume (side normals pointing away
// from the enclosed space) face the outside.
// ---------------------------------------------------------------------------

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Epick_point;
typedef CGAL::Surface_mesh<Epick_point> Epick_surface_mesh;

inline Epick_point to_epick(const Point_array& p) { return Epick_point(p[0], p[1], p[2]); }

inline bool is_degenerate(const Triangle_surface_3& s, const std::array<std::size_t, 3>& t)
{
  if(t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return true;
  return CGAL::collinear(to_epick(s.points[t[0]]), to_epick(s.points[t[1]]), to_epick(s.points[t[2]]));
}

inline void check_degenerate_triangles(const Triangle_surface_3& s, std::vector<std::string>& problems)
{
  std::size_t count = 0, first = 0;
  for(std::size_t i = 0; i < s.triangles.size(); ++i)
    if(is_degenerate(s, s.triangles[i]))
      if(count++ == 0) first = i;
  if(count > 0)
    problems.push_back(std::to_string(count) + " degenerate triangles (zero area), first at "
                       + format_point(s.points[s.triangles[first][0]]));
}

/// Two triangles on the same three vertices (a triangle listed twice, or twice with
/// opposite orientations): named as such, before they show up as non-manifold edges.
inline void check_duplicate_triangles(const Triangle_surface_3& s, std::vector<std::string>& problems)
{
  std::vector<std::pair<std::array<std::size_t, 3>, std::size_t> > sorted;
  sorted.reserve(s.triangles.size());
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    std::array<std::size_t, 3> v = s.triangles[t];
    std::sort(v.begin(), v.end());
    sorted.emplace_back(v, t);
  }
  std::sort(sorted.begin(), sorted.end());
  std::size_t count = 0, first = 0, second = 0;
  for(std::size_t i = 1; i < sorted.size(); ++i)
    if(sorted[i].first == sorted[i - 1].first && count++ == 0) {
      first = sorted[i - 1].second;
      second = sorted[i].second;
    }
  if(count > 0)
    problems.push_back(std::to_string(count) + " duplicated triangles (on the same three vertices), first: triangles "
                       + std::to_string(first) + " and " + std::to_string(second) + " at "
                       + format_point(s.points[s.triangles[first][0]]));
}

struct Edge_use
{
  std::size_t a, b;     // a < b
  std::size_t triangle;
  bool forward;         // true if the triangle runs a -> b
  bool operator<(const Edge_use& o) const
  { return a != o.a ? a < o.a : (b != o.b ? b < o.b : triangle < o.triangle); }
};


/// Side `positive` of triangle `t` (the side its normal points to) has index 2t, the other 2t+1.
inline std::size_t side_index(std::size_t t, bool positive) { return 2 * t + (positive ? 0 : 1); }

/// Corner of side `side` at vertex `v`.
inline std::size_t corner_index(const Triangle_surface_3& s, std::size_t side, std::size_t v)
{
  const std::array<std::size_t, 3>& tr = s.triangles[side / 2];
  return 3 * side + (tr[0] == v ? 0 : (tr[1] == v ? 1 : 2));
}

inline std::size_t opposite_vertex(const std::array<std::size_t, 3>& t, std::size_t a, std::size_t b)
{
  for(std::size_t v : t)
    if(v != a && v != b) return v;
  return t[0];
}

inline std::string format_edge(const Triangle_surface_3& s, const Edge_use& e)
{
  return format_point(s.points[e.a]) + "-" + format_point(s.points[e.b]);
}

/// The sides on both sides of each wedge around one edge, and the gluing data.
struct Side_gluing
{
  Union_find sides, corners;
  std::vector<std::pair<std::size_t, std::size_t> > wedges;   // (the two sides facing each wedge)
  explicit Side_gluing(std::size_t triangles) : sides(2 * triangles), corners(6 * triangles) {}
};

inline void glue(const Triangle_surface_3& s, Side_gluing& g, std::size_t side1, std::size_t side2,
                 std::size_t a, std::size_t b)
{
  g.sides.unite(side1, side2);
  g.corners.unite(corner_index(s, side1, a), corner_index(s, side2, a));
  g.corners.unite(corner_index(s, side1, b), corner_index(s, side2, b));
  g.wedges.push_back(std::make_pair(side1, side2));
}

/// Glues the sides of the triangles around edge `uses[0..n)` in radial order.
inline void glue_radially(const Triangle_surface_3& s, const Edge_use* uses, std::size_t n, Side_gluing& g)
{
  const Point_array& pa = s.points[uses[0].a];
  const Point_array& pb = s.points[uses[0].b];
  const Epick::Vector_3 d(pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]);
  const Epick::Vector_3 u = Epick::Plane_3(Epick::Point_3(0, 0, 0), d).base1();
  const Epick::Vector_3 w = CGAL::cross_product(d, u);
  std::vector<std::pair<double, std::size_t> > order(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_array& pc = s.points[opposite_vertex(s.triangles[uses[i].triangle], uses[i].a, uses[i].b)];
    const Epick::Vector_3 r(pc[0] - pa[0], pc[1] - pa[1], pc[2] - pa[2]);
    order[i] = std::make_pair(std::atan2(r * w / std::sqrt(w.squared_length()),
                                         r * u / std::sqrt(u.squared_length())), i);
  }
  std::sort(order.begin(), order.end());
  for(std::size_t k = 0; k < n; ++k)
  {
    const Edge_use& lower = uses[order[k].second];           // wedge from `lower` (increasing angle)
    const Edge_use& upper = uses[order[(k + 1) % n].second]; // to `upper`
    glue(s, g, side_index(lower.triangle, lower.forward), side_index(upper.triangle, !upper.forward),
         lower.a, lower.b);
  }
}

struct Edge_report
{
  std::size_t open = 0, non_manifold = 0, inconsistent = 0, non_manifold_vertices = 0, pinched_vertices = 0;
  std::size_t junctions = 0;   // edges used by more than two triangles (region junctions)
  std::string first_open, first_non_manifold, first_inconsistent, first_vertex, first_pinch;
};

inline void add_problems(const Edge_report& r, std::vector<std::string>& problems)
{
  if(r.open > 0)
    problems.push_back("surface is open: " + std::to_string(r.open) + " boundary edges, first at " + r.first_open);
  if(r.non_manifold > 0)
    problems.push_back(std::to_string(r.non_manifold) + " non-manifold edges (a region or the outside "
                       "meets itself there), first non-manifold edge at " + r.first_non_manifold);
  if(r.inconsistent > 0)
    problems.push_back("inconsistently oriented triangles: " + std::to_string(r.inconsistent)
                       + " edges used twice in the same direction, first at " + r.first_inconsistent);
  if(r.non_manifold_vertices > 0)
    problems.push_back(std::to_string(r.non_manifold_vertices) + " non-manifold vertices, first at "
                       + r.first_vertex);
  if(r.pinched_vertices > 0 && r.non_manifold_vertices == 0)
    problems.push_back(std::to_string(r.pinched_vertices) + " vertices where the surface pinches (solids "
                       "touching at a point: separate fans of triangles), first at " + r.first_pinch);
}

/// Counts, for each (vertex, shell), the fans of corners; more than one is a non-manifold vertex.
inline void check_vertex_fans(const Triangle_surface_3& s, Side_gluing& g, Edge_report& r)
{
  std::vector<std::pair<std::size_t, std::size_t> > fans;   // (vertex, shell) per fan
  for(std::size_t c = 0; c < 6 * s.triangles.size(); ++c)
    if(g.corners.find(c) == c)
      fans.push_back(std::make_pair(s.triangles[c / 6][c % 3], g.sides.find(c / 3)));
  std::sort(fans.begin(), fans.end());
  std::size_t last_vertex = std::size_t(-1);
  for(std::size_t i = 1; i < fans.size(); ++i)
    if(fans[i] == fans[i - 1] && fans[i].first != last_vertex)
    {
      last_vertex = fans[i].first;
      if(r.non_manifold_vertices++ == 0) r.first_vertex = format_point(s.points[last_vertex]);
    }
}

/// The triangles around a vertex, joined across the edges they share there, form one
/// fan (or, where regions meet, fans joined at junction edges). Two solids touching at
/// a vertex give two fans: the vertex pinches, and no cell can be built around it.
inline void check_vertex_pinches(const Triangle_surface_3& s, const std::vector<Edge_use>& edges, Edge_report& r)
{
  auto corner = [&](std::size_t t, std::size_t v) {
    const std::array<std::size_t, 3>& tr = s.triangles[t];
    return 3 * t + (tr[0] == v ? 0 : (tr[1] == v ? 1 : 2));
  };
  Union_find fans(3 * s.triangles.size());
  for(std::size_t i = 0, j = 0; i < edges.size(); i = j) {
    for(j = i + 1; j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b; ++j) {
      fans.unite(corner(edges[i].triangle, edges[i].a), corner(edges[j].triangle, edges[i].a));
      fans.unite(corner(edges[i].triangle, edges[i].b), corner(edges[j].triangle, edges[i].b));
    }
  }
  std::vector<std::size_t> root(s.points.size(), std::size_t(-1));
  std::vector<char> pinched(s.points.size(), 0);
  for(std::size_t c = 0; c < 3 * s.triangles.size(); ++c) {
    const std::size_t v = s.triangles[c / 3][c % 3], f = fans.find(c);
    if(root[v] == std::size_t(-1)) root[v] = f;
    else if(root[v] != f && !pinched[v]) {
      pinched[v] = 1;
      if(r.pinched_vertices++ == 0) r.first_pinch = format_point(s.points[v]);
    }
  }
}

/// A shell passing twice through one edge makes that edge non-manifold.
inline bool shell_repeats(Side_gluing& g, std::size_t begin, std::size_t end)
{
  std::vector<std::size_t> shells;
  for(std::size_t k = begin; k < end; ++k) shells.push_back(g.sides.find(g.wedges[k].first));
  std::sort(shells.begin(), shells.end());
  return std::adjacent_find(shells.begin(), shells.end()) != shells.end();
}

/// Builds the side gluing and checks edges and vertices.
inline void check_edges_and_vertices(const Triangle_surface_3& s, Side_gluing& g, Edge_report& r)
{
  std::vector<Edge_use> edges;
  edges.reserve(3 * s.triangles.size());
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    for(int k = 0; k < 3; ++k)
    {
      const std::size_t u = s.triangles[t][k], v = s.triangles[t][(k + 1) % 3];
      edges.push_back({std::min(u, v), std::max(u, v), t, u < v});
    }
  std::sort(edges.begin(), edges.end());

  std::vector<std::pair<std::size_t, std::size_t> > wedge_ranges;   // (begin, end) per edge
  std::vector<std::size_t> range_edge;
  for(std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while(j < edges.size() && edges[j].a == edges[i].a && edges[j].b == edges[i].b) ++j;
    const std::size_t uses = j - i, begin = g.wedges.size();
    if(uses == 1) { if(r.open++ == 0) r.first_open = format_edge(s, edges[i]); }
    else if(uses == 2 && edges[i].forward == edges[i + 1].forward)
    { if(r.inconsistent++ == 0) r.first_inconsistent = format_edge(s, edges[i]); }
    else if(uses == 2)
    {
      for(bool positive : {true, false})
        glue(s, g, side_index(edges[i].triangle, positive), side_index(edges[i + 1].triangle, positive),
             edges[i].a, edges[i].b);
    }
    else
    {
      ++r.junctions;
      glue_radially(s, &edges[i], uses, g);
    }
    if(g.wedges.size() > begin) { wedge_ranges.push_back(std::make_pair(begin, g.wedges.size())); range_edge.push_back(i); }
    i = j;
  }
  for(std::size_t k = 0; k < wedge_ranges.size(); ++k)
    if(shell_repeats(g, wedge_ranges[k].first, wedge_ranges[k].second))
      if(r.non_manifold++ == 0) r.first_non_manifold = format_edge(s, edges[range_edge[k]]);
  check_vertex_fans(s, g, r);
  check_vertex_pinches(s, edges, r);
}

inline double six_signed_volume(const Point_array& c, const Point_array& p, const Point_array& q,
                                const Point_array& w)
{
  const double a[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const double b[3] = {q[0] - c[0], q[1] - c[1], q[2] - c[2]};
  const double d[3] = {w[0] - c[0], w[1] - c[1], w[2] - c[2]};
  return a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0])
       + a[2] * (b[0] * d[1] - b[1] * d[0]);
}

inline Point_array bounding_box_centre(const Triangle_surface_3& s)
{
  Point_array lo = s.points.front(), hi = s.points.front();
  for(const Point_array& p : s.points)
    for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], p[i]); hi[i] = std::max(hi[i], p[i]); }
  return {{0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])}};
}

/// Orients every triangle with exactly one side on an outward shell towards that side.
/// Returns false if some triangle has the outside on both sides.
inline bool orient_towards_outside(Triangle_surface_3& s, Side_gluing& g, std::string& problem)
{
  const Point_array c = bounding_box_centre(s);
  std::vector<double> shell_volume(2 * s.triangles.size(), 0.);
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const std::array<std::size_t, 3>& tr = s.triangles[t];
    const double v = six_signed_volume(c, s.points[tr[0]], s.points[tr[1]], s.points[tr[2]]);
    shell_volume[g.sides.find(side_index(t, true))] += v;
    shell_volume[g.sides.find(side_index(t, false))] -= v;
  }
  std::size_t two_sided = 0;
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const bool plus_out = shell_volume[g.sides.find(side_index(t, true))] > 0;
    const bool minus_out = shell_volume[g.sides.find(side_index(t, false))] > 0;
    if(plus_out && minus_out) ++two_sided;
    else if(minus_out) std::swap(s.triangles[t][1], s.triangles[t][2]);
  }
  if(two_sided > 0)
  {
    problem = std::to_string(two_sided) + " triangles have the outside on both sides (dangling sheets)";
    return false;
  }
  return true;
}

// ---------------------------------------------------------------------------
// Self-intersection of the triangle set (shared vertices and edges are allowed)
// ---------------------------------------------------------------------------

inline Epick::Triangle_3 epick_triangle(const Triangle_surface_3& s, std::size_t t)
{
  const std::array<std::size_t, 3>& tr = s.triangles[t];
  return Epick::Triangle_3(to_epick(s.points[tr[0]]), to_epick(s.points[tr[1]]), to_epick(s.points[tr[2]]));
}

/// Whether triangles `t1` and `t2` intersect in more than their shared vertices / edge.
inline bool do_triangles_intersect(const Triangle_surface_3& s, std::size_t t1, std::size_t t2)
{
  const std::array<std::size_t, 3>& a = s.triangles[t1];
  const std::array<std::size_t, 3>& b = s.triangles[t2];
  int shared = 0, ia = -1, ib = -1;
  for(int i = 0; i < 3; ++i)
    for(int j = 0; j < 3; ++j)
      if(a[i] == b[j]) { ++shared; ia = i; ib = j; }
  const Epick::Triangle_3 ta = epick_triangle(s, t1), tb = epick_triangle(s, t2);
  if(shared == 0) return CGAL::do_intersect(ta, tb);
  if(shared == 1)
  {
    const Epick::Segment_3 sa(to_epick(s.points[a[(ia + 1) % 3]]), to_epick(s.points[a[(ia + 2) % 3]]));
    const Epick::Segment_3 sb(to_epick(s.points[b[(ib + 1) % 3]]), to_epick(s.points[b[(ib + 2) % 3]]));
    return CGAL::do_intersect(sa, tb) || CGAL::do_intersect(sb, ta);
  }
  if(shared == 2)
  {
    std::size_t e0 = 0, e1 = 0, oa = 0, ob = 0;
    int found = 0;
    for(std::size_t v : a)
      if(std::find(b.begin(), b.end(), v) != b.end()) (found++ == 0 ? e0 : e1) = v; else oa = v;
    for(std::size_t v : b)
      if(std::find(a.begin(), a.end(), v) == a.end()) ob = v;
    const Epick_point pe0 = to_epick(s.points[e0]), pe1 = to_epick(s.points[e1]);
    const Epick_point pa = to_epick(s.points[oa]), pb = to_epick(s.points[ob]);
    if(CGAL::orientation(pe0, pe1, pa, pb) != CGAL::COPLANAR) return false;
    return CGAL::coplanar_orientation(pe0, pe1, pa, pb) == CGAL::POSITIVE;
  }
  return true;   // the same three vertices twice: overlapping triangles
}

inline std::size_t count_self_intersections(const Triangle_surface_3& s)
{
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t> Box;
  std::vector<Box> boxes;
  boxes.reserve(s.triangles.size());
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
    boxes.push_back(Box(epick_triangle(s, t).bbox(), t));
  std::size_t pairs = 0;
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), [&](const Box& x, const Box& y) {
    if(do_triangles_intersect(s, x.info(), y.info())) ++pairs;
  });
  return pairs;
}

// ---------------------------------------------------------------------------
// Orientation of several disjoint closed 2-manifold pieces (cavities)
// ---------------------------------------------------------------------------

/// Copies the face orientation of `sm` (same face and vertex numbering) back to `s`.
inline void copy_orientation(const Epick_surface_mesh& sm, Triangle_surface_3& s)
{
  for(Epick_surface_mesh::Face_index f : sm.faces())
  {
    std::array<std::size_t, 3>& t = s.triangles[std::size_t(f)];
    const std::size_t u = std::size_t(sm.source(sm.halfedge(f)));
    const std::size_t v = std::size_t(sm.target(sm.halfedge(f)));
    const int k = (t[0] == u) ? 0 : (t[1] == u ? 1 : 2);
    if(t[(k + 1) % 3] != v) std::swap(t[1], t[2]);
  }
}

/// For a 2-manifold surface of several pieces, orients nested pieces as cavities.
inline void orient_nested_pieces(Triangle_surface_3& s)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  Epick_surface_mesh sm;
  if(!Polyhedral_dual_meshes_3::internal::add_triangle_surface(s, sm)) return;
  Epick_surface_mesh::Property_map<Epick_surface_mesh::Face_index, std::size_t> component =
    sm.add_property_map<Epick_surface_mesh::Face_index, std::size_t>("f:pdm3_component", 0).first;
  if(PMP::connected_components(sm, component) < 2 || PMP::does_bound_a_volume(sm)) return;
  PMP::orient_to_bound_a_volume(sm);
  copy_orientation(sm, s);
}

/// Checks `s` (merged) and orients it outward. Returns false with `problem` set.
inline bool validate_and_orient(Triangle_surface_3& s, bool& flipped, std::string& problem)
{
  flipped = false;
  if(s.triangles.empty()) { problem = "surface is empty (no triangles)"; return false; }

  std::vector<std::string> problems;
  check_degenerate_triangles(s, problems);
  check_duplicate_triangles(s, problems);
  if(problems.empty())
  {
    Side_gluing gluing(s.triangles.size());
    Edge_report report;
    check_edges_and_vertices(s, gluing, report);
    add_problems(report, problems);
    if(problems.empty())
    {
      const std::size_t pairs = count_self_intersections(s);
      if(pairs > 0)
        problems.push_back("surface self-intersects: " + std::to_string(pairs) + " pairs of triangles");
    }
    if(problems.empty())
    {
      // each piece outward, then nested pieces as cavities: a cavity given facing
      // into itself is flipped twice, and is not flipped in the end
      const std::vector<std::array<std::size_t, 3> > given = s.triangles;
      if(!orient_towards_outside(s, gluing, problem)) return false;
      if(report.junctions == 0) orient_nested_pieces(s);
      flipped = s.triangles != given;
    }
  }
  problem.clear();
  for(std::size_t i = 0; i < problems.size(); ++i) problem += (i ? "; " : "") + problems[i];
  return problems.empty();
}

// ---------------------------------------------------------------------------
// Internal fins: open pieces inside a closed one
// ---------------------------------------------------------------------------

/// Moves the pieces (sets of triangles joined through their points) with free edges into
/// `s.fin_triangles` when some other piece has none: a user's internal fins. A surface with
/// no closed piece keeps them (and is refused as open).
inline void split_off_fins(Triangle_surface_3& s)
{
  std::vector<std::size_t> parent(s.points.size());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) { while(parent[x] != x) x = parent[x] = parent[parent[x]]; return x; };
  for(const auto& t : s.triangles)
    for(int k = 1; k < 3; ++k) {
      const std::size_t a = find(t[0]), b = find(t[std::size_t(k)]);
      if(a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  const std::map<std::pair<std::size_t, std::size_t>, int> uses = Polyhedral_dual_meshes_3::internal::edge_uses(s.triangles);
  std::set<std::size_t> open, pieces;
  for(const auto& t : s.triangles) pieces.insert(find(t[0]));
  for(const auto& e : uses) if(e.second == 1) open.insert(find(e.first.first));
  if(open.empty() || open.size() == pieces.size()) return;
  Triangle_surface_3 kept = s;
  kept.triangles.clear();
  kept.triangle_patch.clear();
  for(std::size_t t = 0; t < s.triangles.size(); ++t) {
    if(open.count(find(s.triangles[t][0]))) { kept.fin_triangles.push_back(s.triangles[t]); continue; }
    kept.triangles.push_back(s.triangles[t]);
    kept.triangle_patch.push_back(s.triangle_patch[t]);
  }
  std::swap(s, kept);
}

/// The fins of `s` (oriented, closed part checked): not degenerate, each edge of at most two
/// of them, crossing neither the surface nor each other, inside the solid.
inline bool validate_fins(const Triangle_surface_3& s, std::string& problem)
{
  if(s.fin_triangles.empty()) return true;
  Triangle_surface_3 fins = s;
  fins.triangles = s.fin_triangles;
  fins.triangle_patch.assign(fins.triangles.size(), 0);
  fins.patch_names = {"fins"};
  std::vector<std::string> problems;
  check_degenerate_triangles(fins, problems);
  check_duplicate_triangles(fins, problems);
  for(const auto& e : Polyhedral_dual_meshes_3::internal::edge_uses(fins.triangles))
    if(e.second >= 3) { problems.push_back("an edge of an internal fin has three triangles"); break; }
  if(problems.empty()) {
    Triangle_surface_3 all = s;
    all.triangles.insert(all.triangles.end(), s.fin_triangles.begin(), s.fin_triangles.end());
    const std::size_t pairs = count_self_intersections(all);
    if(pairs > 0) problems.push_back("an internal fin crosses the surface or another fin: " + std::to_string(pairs) + " pairs of triangles");
  }
  if(problems.empty()) {
    Epick_surface_mesh sm;
    if(Polyhedral_dual_meshes_3::internal::add_triangle_surface(s, sm)) {
      const CGAL::Side_of_triangle_mesh<Epick_surface_mesh, CGAL::Exact_predicates_inexact_constructions_kernel> inside(sm);
      bool outside = false;
      for(const auto& t : s.fin_triangles)
        for(std::size_t v : t) outside = outside || inside(to_epick(s.points[v])) != CGAL::ON_BOUNDED_SIDE;
      if(outside) problems.push_back("an open piece of the surface (an internal fin?) is not inside the solid");
    }
  }
  for(std::size_t i = 0; i < problems.size(); ++i) problem += (i ? "; " : "") + problems[i];
  return problems.empty();
}

inline std::string describe_inputs(const std::vector<std::string>& paths)
{
  if(paths.size() == 1) return paths.front();
  std::string all = "surface from";
  for(std::size_t i = 0; i < paths.size(); ++i) all += (i ? ", " : " ") + paths[i];
  return all;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Reads several surface files (`.stl`, `.off`, `.obj`, TetGen `.smesh` and `.poly`,
case-insensitive) into one surface, keeping patch names (equal names from different files
share a patch) and region seeds, and merging vertices with exactly equal coordinates
across files. Vertices that differ only in their last digits (within 1e-12 of the
model's size, or 4 ulps of its largest coordinate, as CAD exports round a shared vertex
differently in two facets) are welded; `*welded` (if not null) tells how many.

The result is checked: not empty, no degenerate or duplicated triangles, closed, edge-
and vertex-manifold (no pinched vertex where solids touch at a point), consistently
oriented and free of self-intersections. Open pieces inside a closed one that share no
point with it (a user's internal fins) go to `Triangle_surface_3::fin_triangles`, checked
the same way and inside the solid. The surface is then
oriented outward (enclosed volume positive), pieces nested in another without
sharing triangles as cavities (the meshes leave them out); `*flipped` (if not null)
tells whether triangles were reversed. On failure `out` is left unchanged and `error` names the
file and the problem.
*/
inline bool read_triangle_surfaces(const std::vector<std::string>& paths, Triangle_surface_3& out,
                                   std::string& error, bool* flipped = nullptr, std::size_t* welded = nullptr)
{
  if(paths.empty()) { error = "no input file given"; return false; }
  internal::Triangle_soup soup;
  for(const std::string& path : paths)
    if(!internal::read_triangle_soup(path, soup, error)) return false;

  Triangle_surface_3 surface;
  surface.points.swap(soup.surface.points);
  surface.triangles.swap(soup.surface.triangles);
  surface.triangle_patch.swap(soup.surface.triangle_patch);
  surface.patch_names.swap(soup.surface.patch_names);
  surface.region_seeds.swap(soup.surface.region_seeds);
  const std::size_t welded_points = internal::merge_duplicate_points(surface);
  internal::split_off_fins(surface);
  internal::remove_empty_patches(surface);

  bool was_flipped = false;
  std::string problem;
  if(!internal::validate_and_orient(surface, was_flipped, problem) || !internal::validate_fins(surface, problem))
  {
    error = internal::describe_inputs(paths) + ": " + problem;
    return false;
  }
  if(flipped != nullptr) *flipped = was_flipped;
  if(welded != nullptr) *welded = welded_points;
  std::swap(out, surface);
  return true;
}

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Reads one triangle surface file; see `read_triangle_surfaces()`.

ASCII STL: each `solid NAME` section is a patch (named after the file stem if
`NAME` is empty). Binary STL (file size = 84 + 50 n), OFF and OBJ: one patch named
after the file stem; OBJ `g` / `o` records start a patch of that name. Polygons are
fan-triangulated.

TetGen `.smesh` / `.poly` (piecewise linear complex; nodes in the file or, if its node
count is 0, in the sibling `.node` file): each facet is a patch `patch<marker>` and each
region line a region seed `region<attribute>`, unless `<stem>.names` (or `<stem>.patches`)
next to the file renames them with lines `<marker> <name>` and `region <attribute> <name>`.
Facets are triangulated in their plane (non-convex polygons, points and segments inside
a facet and facet holes are supported) and, having no orientation in TetGen, made
consistently oriented before the checks. Volume holes are read but not used. See
`IO/read_tetgen.h` for the format.
*/
inline bool read_triangle_surface(const std::string& path, Triangle_surface_3& out,
                                  std::string& error, bool* flipped = nullptr, std::size_t* welded = nullptr)
{
  return read_triangle_surfaces(std::vector<std::string>(1, path), out, error, flipped, welded);
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

// Defines internal::parse_tetgen(), declared above; it uses the helpers of this file.
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetgen.h>

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TRIANGLE_SURFACE_H
