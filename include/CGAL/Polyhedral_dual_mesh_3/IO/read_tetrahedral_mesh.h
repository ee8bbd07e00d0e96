// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETRAHEDRAL_MESH_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETRAHEDRAL_MESH_H

// Readers of classified tetrahedral meshes (ASCII):
//   Medit .mesh     Vertices, Triangles, Tetrahedra with references (other sections of
//                   vertices, edges and triangles are skipped; hexahedra, prisms and
//                   pyramids are refused). Triangle references name patches
//                   `patch<ref>`, tetrahedron references regions `region<ref>`.
//   gmsh .msh       2.2 and 4.1 (ASCII): $PhysicalNames, ($Entities,) $Nodes, $Elements:
//                   tetrahedra (type 4) and triangles (type 2) take the name of their
//                   physical tag (4.1: their entity's first one, else the entity's tag;
//                   unnamed: `region<tag>`, `patch<tag>`); points, lines, quadrangles skipped.
//   TetGen .ele     with `<stem>.node` and, if present, `<stem>.face` (faces with marker 0
//                   are not classified): markers name patches `patch<marker>`, the first
//                   element attribute regions `region<attribute>` (`region0` without).
// For .mesh and .ele a `<stem>.names` file renames them, as for TetGen's .smesh.

#include <CGAL/Polyhedral_dual_mesh_3/Tetrahedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace IO {
namespace internal {

/// Region and patch numbers of a file, named and numbered in increasing order.
struct Reference_names
{
  std::map<long long, std::size_t> regions, patches;   // file number -> index

  void number(std::vector<std::string>& names, std::map<long long, std::size_t>& index,
              const std::map<long long, std::string>& given, const char* prefix) const
  {
    names.clear();
    std::map<std::string, std::size_t> by_name;
    for(auto& entry : index) {
      auto it = given.find(entry.first);
      std::string name = it != given.end() ? it->second : prefix + std::to_string(entry.first);
      name = Triangle_soup::valid_patch_name(name);
      auto found = by_name.find(name);
      if(found == by_name.end()) { found = by_name.emplace(name, names.size()).first; names.push_back(name); }
      entry.second = found->second;
    }
  }

  /// Replaces the file numbers in `mesh` by indices into its name lists.
  void apply(Tetrahedral_mesh_3& mesh, const std::map<long long, std::string>& region_given,
             const std::map<long long, std::string>& patch_given, const std::vector<long long>& tet_ref,
             const std::vector<long long>& tri_ref)
  {
    for(long long r : tet_ref) regions.emplace(r, 0);
    for(long long p : tri_ref) patches.emplace(p, 0);
    number(mesh.region_names, regions, region_given, "region");
    number(mesh.patch_names, patches, patch_given, "patch");
    mesh.tetrahedron_region.resize(tet_ref.size());
    for(std::size_t t = 0; t < tet_ref.size(); ++t) mesh.tetrahedron_region[t] = regions[tet_ref[t]];
    mesh.triangle_patch.resize(tri_ref.size());
    for(std::size_t i = 0; i < tri_ref.size(); ++i) mesh.triangle_patch[i] = patches[tri_ref[i]];
  }
};

/// The names of `<stem>.names` as numbers (regions by their integral attribute).
inline bool read_reference_names(const std::string& path, std::map<long long, std::string>& regions,
                                 std::map<long long, std::string>& patches, std::string& problem)
{
  Tetgen_names names;
  if(!read_tetgen_names(path, names, problem)) return false;
  patches = names.patches;
  for(const auto& r : names.regions) {
    long long id = 0;
    if(parse_integer(r.first, id)) regions[id] = r.second;
  }
  return true;
}

/// Whitespace-separated tokens of a whole file, `#` comments skipped (Medit).
class Token_reader
{
public:
  explicit Token_reader(const std::string& text) : text_(text) {}

  bool next(std::string_view& token)
  {
    for(;;) {
      while(pos_ < text_.size() && is_space(text_[pos_])) { if(text_[pos_] == '\n') ++line_; ++pos_; }
      if(pos_ < text_.size() && text_[pos_] == '#') { while(pos_ < text_.size() && text_[pos_] != '\n') ++pos_; continue; }
      break;
    }
    if(pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    while(pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    token = std::string_view(text_.data() + start, pos_ - start);
    return true;
  }
  std::size_t line() const { return line_; }
  std::size_t bytes_left() const { return text_.size() - pos_; }

private:
  const std::string& text_;
  std::size_t pos_ = 0, line_ = 1;
};

inline bool medit_integer(Token_reader& in, long long& value, const std::string& what, std::string& problem)
{
  std::string_view t;
  if(!in.next(t)) { problem = "unexpected end of file: missing " + what; return false; }
  if(parse_integer(t, value)) return true;
  problem = at_line(in.line(), "invalid " + what + " '" + std::string(t) + "'");
  return false;
}

inline bool medit_count(Token_reader& in, std::size_t per_item, const std::string& what, std::size_t& count,
                        std::string& problem)
{
  long long n = 0;
  if(!medit_integer(in, n, "number of " + what, problem)) return false;
  if(n < 0 || std::size_t(n) > in.bytes_left() / (2 * per_item) + 1) {
    problem = at_line(in.line(), std::to_string(n) + " " + what + " announced, but the rest of the file cannot hold them");
    return false;
  }
  count = std::size_t(n);
  return true;
}

// `count` items of `indices` 1-based point indices and a reference each.
inline bool medit_elements(Token_reader& in, std::size_t count, std::size_t indices, std::size_t points,
                           const char* what, std::vector<std::size_t>& ids, std::vector<long long>& refs,
                           std::string& problem)
{
  ids.reserve(ids.size() + count * indices);
  refs.reserve(refs.size() + count);
  for(std::size_t i = 0; i < count; ++i) {
    for(std::size_t k = 0; k <= indices; ++k) {
      long long v = 0;
      if(!medit_integer(in, v, std::string(what) + " " + std::to_string(i + 1), problem)) return false;
      if(k == indices) { refs.push_back(v); break; }
      if(v < 1 || std::size_t(v) > points) {
        problem = at_line(in.line(), std::string(what) + " " + std::to_string(i + 1) + " refers to vertex "
                                     + std::to_string(v) + " (there are " + std::to_string(points) + ")");
        return false;
      }
      ids.push_back(std::size_t(v - 1));
    }
  }
  return true;
}

inline bool parse_medit(const std::string& content, const std::string& path, Tetrahedral_mesh_3& mesh,
                        std::string& problem)
{
  Token_reader in(content);
  std::string_view key;
  std::vector<std::size_t> tet_ids, tri_ids, skipped;
  std::vector<long long> tet_ref, tri_ref, skipped_ref;
  long long dimension = 3;
  const std::map<std::string, std::size_t> skip = {
    {"edges", 3}, {"corners", 1}, {"requiredvertices", 1}, {"ridges", 1}, {"requirededges", 1},
    {"requiredtriangles", 1}, {"normals", 3}, {"normalatvertices", 2}, {"tangents", 3}, {"tangentatvertices", 2},
    {"quadrilaterals", 5}, {"identifier", 0}};
  bool seen_header = false;
  while(in.next(key)) {
    const std::string k = to_lower(std::string(key));
    if(!seen_header && k != "meshversionformatted") {
      problem = "not a Medit mesh (it should start with MeshVersionFormatted)";
      return false;
    }
    seen_header = true;
    std::size_t count = 0;
    long long value = 0;
    if(k == "end") break;
    else if(k == "meshversionformatted") { if(!medit_integer(in, value, "mesh version", problem)) return false; }
    else if(k == "dimension") {
      if(!medit_integer(in, dimension, "dimension", problem)) return false;
      if(dimension != 3) { problem = at_line(in.line(), "dimension " + std::to_string(dimension) + " (only 3 is supported)"); return false; }
    }
    else if(k == "vertices") {
      if(!medit_count(in, 4, "vertices", count, problem)) return false;
      mesh.points.reserve(count);
      for(std::size_t i = 0; i < count; ++i) {
        Point_array p;
        std::string_view t;
        for(int c = 0; c < 4; ++c) {
          if(!in.next(t)) { problem = "unexpected end of file: missing vertex " + std::to_string(i + 1); return false; }
          std::string what;
          if(c < 3 && !parse_coordinate(t, p[std::size_t(c)], what)) { problem = at_line(in.line(), what); return false; }
        }
        mesh.points.push_back(p);
      }
    }
    else if(k == "triangles") {
      if(!medit_count(in, 4, "triangles", count, problem)
         || !medit_elements(in, count, 3, mesh.points.size(), "triangle", tri_ids, tri_ref, problem)) return false;
    }
    else if(k == "tetrahedra") {
      if(!medit_count(in, 5, "tetrahedra", count, problem)
         || !medit_elements(in, count, 4, mesh.points.size(), "tetrahedron", tet_ids, tet_ref, problem)) return false;
    }
    else if(k == "hexahedra" || k == "prisms" || k == "pyramids") {
      problem = at_line(in.line(), "the mesh has " + std::string(key) + ": only tetrahedral meshes are supported");
      return false;
    }
    else if(skip.count(k)) {
      const std::size_t per = skip.at(k);
      if(per == 0) continue;
      if(!medit_count(in, per, k, count, problem)) return false;
      std::string_view t;
      for(std::size_t i = 0; i < count * per; ++i)
        if(!in.next(t)) { problem = "unexpected end of file in section " + std::string(key); return false; }
    }
    else { problem = at_line(in.line(), "unknown section '" + std::string(key) + "'"); return false; }
  }
  if(tet_ref.empty()) { problem = "no tetrahedra"; return false; }
  for(std::size_t t = 0; t < tet_ref.size(); ++t)
    mesh.tetrahedra.push_back({{tet_ids[4 * t], tet_ids[4 * t + 1], tet_ids[4 * t + 2], tet_ids[4 * t + 3]}});
  for(std::size_t i = 0; i < tri_ref.size(); ++i)
    mesh.triangles.push_back({{tri_ids[3 * i], tri_ids[3 * i + 1], tri_ids[3 * i + 2]}});
  std::map<long long, std::string> region_names, patch_names;
  if(!read_reference_names(path, region_names, patch_names, problem)) return false;
  Reference_names().apply(mesh, region_names, patch_names, tet_ref, tri_ref);
  return true;
}

// --- gmsh 2.2 --------------------------------------------------------------

inline bool gmsh_section(Line_reader& in, std::string_view& line, const char* name)
{
  while(in.next(line)) {
    std::string_view rest = line;
    if(next_token(rest) == name) return true;
  }
  return false;
}

inline bool gmsh_physical_names(Line_reader& in, std::map<long long, std::string>& regions,
                                std::map<long long, std::string>& patches, std::string& problem)
{
  std::string_view line;
  std::size_t count = 0;
  if(!next_content_line(in, line)) { problem = "unexpected end of file in $PhysicalNames"; return false; }
  std::string_view rest = line;
  if(!parse_count(next_token(rest), "number of physical names", in.line_number(), count, problem)) return false;
  for(std::size_t i = 0; i < count; ++i) {
    if(!next_content_line(in, line)) { problem = "unexpected end of file in $PhysicalNames"; return false; }
    rest = line;
    long long dim = 0, tag = 0;
    if(!parse_integer(next_token(rest), dim) || !parse_integer(next_token(rest), tag)) {
      problem = at_line(in.line_number(), "expected 'dimension tag \"name\"'");
      return false;
    }
    std::string name(rest);
    const std::size_t a = name.find('"'), b = name.rfind('"');
    name = (a != std::string::npos && b > a) ? name.substr(a + 1, b - a - 1) : std::string(next_token(rest));
    if(dim == 3) regions[tag] = name;
    if(dim == 2) patches[tag] = name;
  }
  return true;
}

inline bool gmsh_nodes(Line_reader& in, Tetrahedral_mesh_3& mesh, std::unordered_map<long long, std::size_t>& index,
                       std::string& problem)
{
  std::string_view line;
  std::size_t count = 0;
  if(!next_content_line(in, line)) { problem = "unexpected end of file in $Nodes"; return false; }
  std::string_view rest = line;
  if(!parse_count(next_token(rest), "number of nodes", in.line_number(), count, problem)
     || !count_fits(in, count, "nodes", in.line_number(), problem)) return false;
  mesh.points.reserve(count);
  for(std::size_t i = 0; i < count; ++i) {
    if(!next_content_line(in, line)) { problem = "unexpected end of file: missing node " + std::to_string(i + 1); return false; }
    rest = line;
    long long id = 0;
    Point_array p;
    std::string what;
    if(!parse_integer(next_token(rest), id)) { problem = at_line(in.line_number(), "invalid node id"); return false; }
    if(!parse_point(rest, p, what)) { problem = at_line(in.line_number(), what); return false; }
    if(!index.emplace(id, mesh.points.size()).second) { problem = at_line(in.line_number(), "node " + std::to_string(id) + " given twice"); return false; }
    mesh.points.push_back(p);
  }
  return true;
}

inline bool gmsh_elements(Line_reader& in, const std::unordered_map<long long, std::size_t>& index,
                          Tetrahedral_mesh_3& mesh, std::vector<long long>& tet_ref, std::vector<long long>& tri_ref,
                          std::string& problem)
{
  std::string_view line;
  std::size_t count = 0;
  if(!next_content_line(in, line)) { problem = "unexpected end of file in $Elements"; return false; }
  std::string_view rest = line;
  if(!parse_count(next_token(rest), "number of elements", in.line_number(), count, problem)
     || !count_fits(in, count, "elements", in.line_number(), problem)) return false;
  for(std::size_t i = 0; i < count; ++i) {
    if(!next_content_line(in, line)) { problem = "unexpected end of file: missing element " + std::to_string(i + 1); return false; }
    rest = line;
    const std::size_t ln = in.line_number();
    long long id = 0, type = 0, ntags = 0, physical = 0, tag = 0;
    if(!parse_integer(next_token(rest), id) || !parse_integer(next_token(rest), type) || !parse_integer(next_token(rest), ntags)
       || ntags < 0) { problem = at_line(ln, "expected 'id type ntags tags... nodes'"); return false; }
    for(long long k = 0; k < ntags; ++k) {
      if(!parse_integer(next_token(rest), tag)) { problem = at_line(ln, "invalid tag"); return false; }
      if(k == 0) physical = tag;
    }
    if(type == 15 || type == 1 || type == 3 || type == 8) continue;   // points, lines, quadrangles, 2nd-order lines
    if(type != 4 && type != 2) {
      problem = at_line(ln, "element type " + std::to_string(type) + ": only linear tetrahedra (4) and triangles (2) are supported");
      return false;
    }
    const std::size_t n = type == 4 ? 4 : 3;
    std::array<std::size_t, 4> v = {{0, 0, 0, 0}};
    for(std::size_t k = 0; k < n; ++k) {
      long long node = 0;
      auto it = index.end();
      if(parse_integer(next_token(rest), node)) it = index.find(node);
      if(it == index.end()) { problem = at_line(ln, "element " + std::to_string(id) + " refers to an unknown node"); return false; }
      v[k] = it->second;
    }
    if(n == 4) { mesh.tetrahedra.push_back(v); tet_ref.push_back(physical); }
    else { mesh.triangles.push_back({{v[0], v[1], v[2]}}); tri_ref.push_back(physical); }
  }
  return true;
}

// --- gmsh 4.1: entities with physical tags, nodes and elements in entity blocks ---

typedef std::map<std::pair<long long, long long>, long long> Gmsh_entity_physicals;   // (dim, tag) -> physical

inline bool gmsh_counts(Line_reader& in, std::size_t n, std::vector<long long>& values, const char* what,
                        std::string& problem)
{
  std::string_view line;
  if(!next_content_line(in, line)) { problem = std::string("unexpected end of file in ") + what; return false; }
  values.assign(n, 0);
  for(std::size_t k = 0; k < n; ++k)
    if(!parse_integer(next_token(line), values[k]) || values[k] < 0)
    { problem = at_line(in.line_number(), std::string("invalid ") + what + " header"); return false; }
  return true;
}

// $Entities: points `tag x y z nphys phys...`, then curves, surfaces, volumes
// `tag 6 bounds nphys phys... nbound bound...`; the first physical tag of each.
inline bool gmsh4_entities(Line_reader& in, Gmsh_entity_physicals& physical, std::string& problem)
{
  std::vector<long long> count;
  if(!gmsh_counts(in, 4, count, "$Entities", problem)) return false;
  for(long long dim = 0; dim < 4; ++dim)
    for(long long i = 0; i < count[std::size_t(dim)]; ++i) {
      std::string_view line;
      if(!next_content_line(in, line)) { problem = "unexpected end of file in $Entities"; return false; }
      long long tag = 0, n = 0, first = 0;
      double x = 0;
      std::string what;
      bool ok = parse_integer(next_token(line), tag);
      for(int k = 0; ok && k < (dim == 0 ? 3 : 6); ++k) ok = parse_coordinate(next_token(line), x, what);
      ok = ok && parse_integer(next_token(line), n) && n >= 0;
      if(ok && n > 0) ok = parse_integer(next_token(line), first);
      if(!ok) { problem = at_line(in.line_number(), "invalid entity"); return false; }
      if(n > 0) physical[{dim, tag}] = first;
    }
  return true;
}

inline bool gmsh4_nodes(Line_reader& in, Tetrahedral_mesh_3& mesh, std::unordered_map<long long, std::size_t>& index,
                        std::string& problem)
{
  std::vector<long long> head, block;
  if(!gmsh_counts(in, 4, head, "$Nodes", problem)) return false;
  if(!count_fits(in, std::size_t(head[1]), "nodes", in.line_number(), problem)) return false;
  for(long long b = 0; b < head[0]; ++b) {
    if(!gmsh_counts(in, 4, block, "node block", problem)) return false;
    if(block[2] != 0) { problem = at_line(in.line_number(), "parametric nodes are not supported"); return false; }
    const std::size_t n = std::size_t(block[3]);
    if(!count_fits(in, n, "nodes", in.line_number(), problem)) return false;
    std::vector<long long> tags(n);
    std::string_view line;
    for(std::size_t k = 0; k < n; ++k)
      if(!next_content_line(in, line) || !parse_integer(next_token(line), tags[k]))
      { problem = at_line(in.line_number(), "invalid node tag"); return false; }
    for(std::size_t k = 0; k < n; ++k) {
      Point_array p;
      std::string what;
      if(!next_content_line(in, line) || !parse_point(line, p, what))
      { problem = at_line(in.line_number(), what.empty() ? "missing node coordinates" : what); return false; }
      if(!index.emplace(tags[k], mesh.points.size()).second)
      { problem = at_line(in.line_number(), "node " + std::to_string(tags[k]) + " given twice"); return false; }
      mesh.points.push_back(p);
    }
  }
  return true;
}

inline bool gmsh4_elements(Line_reader& in, const std::unordered_map<long long, std::size_t>& index,
                           const Gmsh_entity_physicals& physical, Tetrahedral_mesh_3& mesh,
                           std::vector<long long>& tet_ref, std::vector<long long>& tri_ref, std::string& problem)
{
  std::vector<long long> head, block;
  if(!gmsh_counts(in, 4, head, "$Elements", problem)) return false;
  for(long long b = 0; b < head[0]; ++b) {
    if(!gmsh_counts(in, 4, block, "element block", problem)) return false;
    const long long dim = block[0], type = block[2];
    const std::size_t n = std::size_t(block[3]);
    if(!count_fits(in, n, "elements", in.line_number(), problem)) return false;
    const bool skip = type == 15 || type == 1 || type == 3 || type == 8;
    if(!skip && type != 4 && type != 2) {
      problem = at_line(in.line_number(), "element type " + std::to_string(type) + ": only linear tetrahedra (4) and triangles (2) are supported");
      return false;
    }
    auto it = physical.find({dim, block[1]});
    const long long ref = it != physical.end() ? it->second : block[1];   // else the entity's tag
    for(std::size_t k = 0; k < n; ++k) {
      std::string_view line;
      if(!next_content_line(in, line)) { problem = "unexpected end of file in $Elements"; return false; }
      if(skip) continue;
      next_token(line);   // element tag
      std::array<std::size_t, 4> v = {{0, 0, 0, 0}};
      for(std::size_t j = 0; j < (type == 4 ? 4u : 3u); ++j) {
        long long node = 0;
        auto found = index.end();
        if(parse_integer(next_token(line), node)) found = index.find(node);
        if(found == index.end()) { problem = at_line(in.line_number(), "an element refers to an unknown node"); return false; }
        v[j] = found->second;
      }
      if(type == 4) { mesh.tetrahedra.push_back(v); tet_ref.push_back(ref); }
      else { mesh.triangles.push_back({{v[0], v[1], v[2]}}); tri_ref.push_back(ref); }
    }
  }
  return true;
}

inline bool parse_gmsh(const std::string& content, Tetrahedral_mesh_3& mesh, std::string& problem)
{
  Line_reader in(content);
  std::string_view line;
  if(!gmsh_section(in, line, "$MeshFormat") || !in.next(line)) { problem = "not a gmsh mesh (no $MeshFormat)"; return false; }
  std::string_view rest = line;
  const std::string version(next_token(rest));
  long long file_type = 0;
  parse_integer(next_token(rest), file_type);
  const bool v4 = version.compare(0, 2, "4.") == 0;
  if(version.compare(0, 2, "2.") != 0 && version != "4.1") {
    problem = "gmsh format version " + version + ": 2.2 and 4.1 are read";
    return false;
  }
  if(file_type != 0) { problem = "binary gmsh file: only ASCII is read (gmsh without -bin)"; return false; }
  Gmsh_entity_physicals physical;
  std::map<long long, std::string> region_names, patch_names;
  std::unordered_map<long long, std::size_t> index;
  std::vector<long long> tet_ref, tri_ref;
  bool nodes = false, elements = false;
  while(in.next(line)) {
    rest = line;
    const std::string_view key = next_token(rest);
    if(key == "$PhysicalNames") { if(!gmsh_physical_names(in, region_names, patch_names, problem)) return false; }
    else if(key == "$Entities" && v4) { if(!gmsh4_entities(in, physical, problem)) return false; }
    else if(key == "$Nodes") {
      if(!(v4 ? gmsh4_nodes(in, mesh, index, problem) : gmsh_nodes(in, mesh, index, problem))) return false;
      nodes = true;
    }
    else if(key == "$Elements") {
      if(!nodes) { problem = "$Elements before $Nodes"; return false; }
      if(!(v4 ? gmsh4_elements(in, index, physical, mesh, tet_ref, tri_ref, problem)
              : gmsh_elements(in, index, mesh, tet_ref, tri_ref, problem))) return false;
      elements = true;
    }
  }
  if(!elements || tet_ref.empty()) { problem = "no tetrahedra"; return false; }
  Reference_names().apply(mesh, region_names, patch_names, tet_ref, tri_ref);
  return true;
}

// --- TetGen .ele / .node / .face -------------------------------------------

// Lines `id i1 ... in [attributes]` after a header `count n [nattr]`: `n` indices each
// (the first `keep` kept), and the first attribute (0 without) into `refs`.
inline bool tetgen_elements(const std::string& path, const Tetgen_plc& plc, std::size_t keep, bool faces,
                            std::vector<std::size_t>& ids, std::vector<long long>& refs, std::string& problem)
{
  std::string content, what;
  if(!read_whole_file(path, content, what)) { problem = path + ": " + what; return false; }
  Line_reader in(content);
  std::string_view line;
  if(!expect_line(in, line, "header", what)) { problem = path + ": " + what; return false; }
  std::string_view rest = line;
  std::size_t count = 0, per = faces ? 3 : 4, attributes = 0;
  if(!parse_count(next_token(rest), "count", in.line_number(), count, what)
     || (!faces && !parse_optional_count(next_token(rest), "nodes per tetrahedron", in.line_number(), per, what))
     || !parse_optional_count(next_token(rest), faces ? "boundary markers" : "attributes", in.line_number(), attributes, what)
     || !count_fits(in, count, faces ? "faces" : "tetrahedra", in.line_number(), what))
  { problem = path + ": " + what; return false; }
  if(!faces && per != 4 && per != 10) { problem = path + ": " + std::to_string(per) + " nodes per tetrahedron (4 or 10)"; return false; }
  for(std::size_t i = 0; i < count; ++i) {
    if(!expect_line(in, line, item_of(i, count, faces ? "face" : "tetrahedron"), what)) { problem = path + ": " + what; return false; }
    rest = line;
    next_token(rest);   // id
    for(std::size_t k = 0; k < per; ++k) {
      std::size_t id = 0;
      if(!parse_tetgen_index(next_token(rest), plc, in.line_number(), id, what)) { problem = path + ": " + what; return false; }
      if(k < keep) ids.push_back(id);
    }
    double attribute = 0;
    const std::string_view a = next_token(rest);
    if(attributes > 0 && !parse_coordinate(a, attribute, what)) { problem = path + ": " + at_line(in.line_number(), what); return false; }
    refs.push_back(static_cast<long long>(attribute));
  }
  return true;
}

inline bool parse_tetgen_mesh(const std::string& ele_path, Tetrahedral_mesh_3& mesh, std::string& problem)
{
  Tetgen_plc plc;
  const std::string node_path = sibling_path(ele_path, ".node");
  std::string content, what;
  if(!read_whole_file(node_path, content, what)) { problem = node_path + ": " + what; return false; }
  Line_reader reader(content);
  std::size_t count = 0;
  if(!parse_tetgen_node_header(reader, count, what) || !parse_tetgen_node_lines(reader, count, plc, what))
  { problem = node_path + ": " + what; return false; }
  std::vector<std::size_t> tet_ids, tri_ids;
  std::vector<long long> tet_ref, tri_ref, face_ref;
  if(!tetgen_elements(ele_path, plc, 4, false, tet_ids, tet_ref, problem)) return false;
  const std::string face_path = sibling_path(ele_path, ".face");
  std::vector<std::size_t> face_ids;
  if(file_exists(face_path) && !tetgen_elements(face_path, plc, 3, true, face_ids, face_ref, problem)) return false;
  for(std::size_t i = 0; i < face_ref.size(); ++i)
    if(face_ref[i] != 0) {
      tri_ref.push_back(face_ref[i]);
      for(std::size_t k = 0; k < 3; ++k) tri_ids.push_back(face_ids[3 * i + k]);
    }
  for(const auto& p : plc.nodes) mesh.points.push_back(p);
  if(tet_ref.empty()) { problem = ele_path + ": no tetrahedra"; return false; }
  for(std::size_t t = 0; t < tet_ref.size(); ++t)
    mesh.tetrahedra.push_back({{tet_ids[4 * t], tet_ids[4 * t + 1], tet_ids[4 * t + 2], tet_ids[4 * t + 3]}});
  for(std::size_t i = 0; i < tri_ref.size(); ++i)
    mesh.triangles.push_back({{tri_ids[3 * i], tri_ids[3 * i + 1], tri_ids[3 * i + 2]}});
  std::map<long long, std::string> region_names, patch_names;
  if(!read_reference_names(ele_path, region_names, patch_names, problem)) return false;
  Reference_names().apply(mesh, region_names, patch_names, tet_ref, tri_ref);
  return true;
}

} // namespace internal

/// True for the extensions `read_tetrahedral_mesh()` reads: .mesh, .msh, .ele.
inline bool is_tetrahedral_mesh_file(const std::string& path)
{
  const std::string ext = internal::lower_extension(path);
  return ext == ".mesh" || ext == ".msh" || ext == ".ele";
}

/*!
\ingroup PkgPolyhedralDualMesh3IO
\brief Reads a classified tetrahedral mesh: Medit `.mesh`, gmsh `.msh` (versions 2.2 and
4.1, ASCII) or TetGen `.ele` (with `.node` and `.face`). Returns false with a message naming
the file and the problem (and line) in `error`.
*/
inline bool read_tetrahedral_mesh(const std::string& path, Tetrahedral_mesh_3& mesh, std::string& error)
{
  using namespace internal;
  mesh = Tetrahedral_mesh_3();
  const std::string ext = lower_extension(path);
  std::string content, problem;
  bool ok = false;
  if(ext == ".ele") ok = parse_tetgen_mesh(path, mesh, problem);
  else if(ext != ".mesh" && ext != ".msh") problem = "unknown tetrahedral mesh extension '" + ext + "' (expected .mesh, .msh or .ele)";
  else if(read_whole_file(path, content, problem))
    ok = ext == ".mesh" ? parse_medit(content, path, mesh, problem) : parse_gmsh(content, mesh, problem);
  if(!ok) { error = ext == ".ele" ? problem : path + ": " + problem; mesh = Tetrahedral_mesh_3(); }   // .ele: names its file
  return ok;
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_IO_READ_TETRAHEDRAL_MESH_H
