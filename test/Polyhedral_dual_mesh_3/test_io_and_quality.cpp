// Tests of the readers, the OpenFOAM / VTK writers and the mesh quality checks.
// Usage: test_io_and_quality [path/to/shared/geometry]

#include <CGAL/Polyhedral_dual_mesh_3/IO/read_points.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/vtu.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/make_baffles.h>
#include <CGAL/Polyhedral_dual_mesh_3/split_regions.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/huge_page_allocator.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/local_frame_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_utilities.h"

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
namespace fs = std::filesystem;

typedef std::array<double, 3> Point;
typedef std::array<Point, 3> Triangle;

// ---------------------------------------------------------------------------
// Hex blocks as Polyhedral_mesh_3
// ---------------------------------------------------------------------------

std::size_t block_point(std::size_t nx, std::size_t i, std::size_t j, std::size_t k)
{
  return i + (nx + 1) * (j + 2 * k);
}

/// Quad of the block at constant `axis` = `level`, cell column `i`, normal towards +axis.
std::vector<std::size_t> block_quad(std::size_t nx, int axis, std::size_t level, std::size_t i, bool positive)
{
  std::vector<std::size_t> q;
  if(axis == 0)
    q = {block_point(nx, level, 0, 0), block_point(nx, level, 1, 0), block_point(nx, level, 1, 1), block_point(nx, level, 0, 1)};
  else if(axis == 1)
    q = {block_point(nx, i, level, 0), block_point(nx, i, level, 1), block_point(nx, i + 1, level, 1), block_point(nx, i + 1, level, 0)};
  else
    q = {block_point(nx, i, 0, level), block_point(nx, i + 1, 0, level), block_point(nx, i + 1, 1, level), block_point(nx, i, 1, level)};
  if(!positive) std::reverse(q.begin(), q.end());
  return q;
}

void add_patch(PDM::Polyhedral_mesh_3& m, const std::string& name,
               const std::vector<std::pair<std::vector<std::size_t>, std::size_t> >& faces)
{
  PDM::Polyhedral_mesh_3::Patch p;
  p.name = name;
  p.start = m.faces.size();
  p.size = faces.size();
  for(const auto& f : faces) { m.faces.push_back(f.first); m.owner.push_back(f.second); }
  m.patches.push_back(p);
}

/// nx unit hex cells along x; patches inlet (x=0), outlet (x=nx), lid (z=1), fixedWalls (others).
PDM::Polyhedral_mesh_3 make_block(std::size_t nx)
{
  PDM::Polyhedral_mesh_3 m;
  for(std::size_t k = 0; k < 2; ++k)
    for(std::size_t j = 0; j < 2; ++j)
      for(std::size_t i = 0; i <= nx; ++i) m.points.push_back({{double(i), double(j), double(k)}});
  for(std::size_t i = 1; i < nx; ++i)
  {
    m.faces.push_back(block_quad(nx, 0, i, 0, true));
    m.owner.push_back(i - 1);
    m.neighbour.push_back(i);
  }
  add_patch(m, "inlet", {{block_quad(nx, 0, 0, 0, false), 0}});
  add_patch(m, "outlet", {{block_quad(nx, 0, nx, 0, true), nx - 1}});
  std::vector<std::pair<std::vector<std::size_t>, std::size_t> > lid, walls;
  for(std::size_t c = 0; c < nx; ++c)
  {
    lid.push_back({block_quad(nx, 2, 1, c, true), c});
    walls.push_back({block_quad(nx, 1, 0, c, false), c});
    walls.push_back({block_quad(nx, 1, 1, c, true), c});
    walls.push_back({block_quad(nx, 2, 0, c, false), c});
  }
  add_patch(m, "lid", lid);
  add_patch(m, "fixedWalls", walls);
  m.number_of_cells = nx;
  m.cell_region.assign(nx, 0);
  m.region_names = {"fluid"};
  return m;
}

bool near(double a, double b, double tol = 1e-12) { return std::abs(a - b) <= tol; }

void test_unit_cube()
{
  const PDM::Polyhedral_mesh_3 cube = make_block(1);
  std::string problem;
  PDM3_CHECK(PDM::check_mesh_topology(cube, problem));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(cube);
  PDM3_CHECK(q.cells == 1 && q.faces == 6 && q.internal_faces == 0 && q.points == 8);
  PDM3_CHECK(near(q.min_volume, 1) && near(q.max_volume, 1) && near(q.total_volume, 1));
  PDM3_CHECK(q.max_skewness < 1e-12 && q.max_warpage < 1e-12);
  PDM3_CHECK(q.concave_cells == 0 && q.non_closed_cells == 0 && q.negative_volume_cells == 0);
  PDM3_CHECK(q.wrongly_oriented_faces == 0);
  PDM3_CHECK(q.patch_area.size() == 4 && near(q.patch_area[0], 1) && near(q.patch_area[3], 3));
  PDM::print_mesh_quality(std::cout, q, cube);
}

// Warpage: a square with one corner lifted by d is warped by atan(d / 4 / half diagonal); a
// planar pentagon with an edge of 1e-12 whose end carries rounding noise is not warped.
void test_warpage()
{
  namespace I = CGAL::Polyhedral_dual_meshes_3::internal;
  PDM::Polyhedral_mesh_3 m;
  const double d = 1e-3;
  m.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1, 1, d}}, {{0, 1, 0}}};
  std::vector<std::size_t> quad{0, 1, 2, 3};
  I::Vec3 c, a;
  I::face_centre_and_area(m, quad, c, a);
  const double expected = std::atan2(0.25 * d, std::sqrt(0.5)) * 180 / 3.14159265358979323846;
  PDM3_CHECK(std::abs(I::face_warpage(m, quad, a) - expected) < 1e-3 * expected);   // every corner d / 4 off the plane
  m.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{1 + 1e-12, 1e-12, 3e-16}}, {{1, 1, 0}}, {{0, 1, 0}}};
  std::vector<std::size_t> pentagon{0, 1, 2, 3, 4};
  I::face_centre_and_area(m, pentagon, c, a);
  PDM3_CHECK(I::face_warpage(m, pentagon, a) < 1e-12);
}

void test_two_hexes()
{
  const PDM::Polyhedral_mesh_3 block = make_block(2);
  std::string problem;
  PDM3_CHECK(PDM::check_mesh_topology(block, problem));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(block);
  PDM3_CHECK(q.cells == 2 && q.faces == 11 && q.internal_faces == 1 && q.points == 12);
  PDM3_CHECK(near(q.total_volume, 2) && near(q.max_volume_ratio, 1));
  PDM3_CHECK(q.max_non_orthogonality < 1e-6 && q.average_non_orthogonality < 1e-6);
  PDM3_CHECK(q.max_skewness < 1e-12 && q.concave_cells == 0 && q.non_closed_cells == 0);
  PDM3_CHECK(near(q.patch_area[2], 2) && near(q.patch_area[3], 6));
}

void test_wrong_orientation()
{
  PDM::Polyhedral_mesh_3 cube = make_block(1);
  std::reverse(cube.faces[cube.patches[2].start].begin(), cube.faces[cube.patches[2].start].end());
  std::string problem;
  PDM3_CHECK(!PDM::check_mesh_topology(cube, problem));
  std::cout << "flipped face: " << problem << "\n";
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(cube);
  PDM3_CHECK(q.wrongly_oriented_faces == 1);
  PDM3_CHECK(q.non_closed_cells == 1);

  PDM::Polyhedral_mesh_3 block = make_block(2);
  std::swap(block.owner[0], block.neighbour[0]);   // owner > neighbour
  PDM3_CHECK(!PDM::check_mesh_topology(block, problem));

  PDM::Polyhedral_mesh_3 extra = make_block(1);
  extra.points.push_back({{5, 5, 5}});
  PDM3_CHECK(!PDM::check_mesh_topology(extra, problem) && problem.find("not used") != std::string::npos);
}

// The hash-table topology checks, on one and two threads: a missing face, a face used
// twice, a repeated point, a duplicate face; and the concavity test on a dented cell.
void test_topology_defects()
{
  for(int threads : {1, 2}) {
    std::string problem;
    PDM::Polyhedral_mesh_3 open = make_block(2);
    open.faces.pop_back(); open.owner.pop_back(); --open.patches.back().size;   // a wall face gone
    PDM3_CHECK(!PDM::check_mesh_topology(open, problem, threads) && problem.find("not closed") != std::string::npos);

    PDM::Polyhedral_mesh_3 repeated = make_block(1);
    repeated.faces[2][1] = repeated.faces[2][0];
    PDM3_CHECK(!PDM::check_mesh_topology(repeated, problem, threads) && problem.find("repeated point") != std::string::npos);

    // a face listed twice in one cell: an edge used twice in one direction
    PDM::Polyhedral_mesh_3 block = make_block(2);
    PDM::Polyhedral_mesh_3 listed_twice = block;
    listed_twice.faces.insert(listed_twice.faces.begin(), block.faces[0]);
    listed_twice.owner.insert(listed_twice.owner.begin(), block.owner[0]);
    listed_twice.neighbour.insert(listed_twice.neighbour.begin(), block.neighbour[0]);
    for(auto& patch : listed_twice.patches) ++patch.start;
    PDM3_CHECK(!PDM::check_mesh_topology(listed_twice, problem, threads) && problem.find("used twice") != std::string::npos);

    // two copies of the block on the same points: every cell closed, every face twice
    PDM::Polyhedral_mesh_3 copies;
    copies.points = block.points;
    copies.faces = {block.faces[0], block.faces[0]};
    copies.owner = {0, 2};
    copies.neighbour = {1, 3};
    for(const auto& patch : block.patches) {
      std::vector<std::pair<std::vector<std::size_t>, std::size_t> > faces;
      for(std::size_t copy = 0; copy < 2; ++copy)
        for(std::size_t f = patch.start; f < patch.start + patch.size; ++f) faces.push_back({block.faces[f], block.owner[f] + 2 * copy});
      add_patch(copies, patch.name, faces);
    }
    copies.number_of_cells = 4;
    PDM3_CHECK(!PDM::check_mesh_topology(copies, problem, threads) && problem == "faces 0 and 1 have the same points");

    // the internal quad as two triangles: valid
    PDM::Polyhedral_mesh_3 split = block;
    const std::vector<std::size_t> quad = block.faces[0];
    split.faces[0] = {quad[0], quad[1], quad[2]};
    split.faces.insert(split.faces.begin() + 1, std::vector<std::size_t>{quad[0], quad[2], quad[3]});
    split.owner.insert(split.owner.begin() + 1, split.owner[0]);
    split.neighbour.insert(split.neighbour.begin() + 1, split.neighbour[0]);
    for(auto& patch : split.patches) ++patch.start;
    PDM3_CHECK(PDM::check_mesh_topology(split, problem, threads));
    PDM3_CHECK(PDM::compute_mesh_quality(split, threads).concave_cells == 0);

    // a cube whose lid's centre is pushed in (four triangles): concave, still closed
    PDM::Polyhedral_mesh_3 dent = make_block(1);
    const std::vector<std::size_t> top = dent.faces[dent.patches[2].start];
    dent.points.push_back({{0.5, 0.5, 0.8}});
    const std::size_t apex = dent.points.size() - 1;
    std::vector<std::pair<std::vector<std::size_t>, std::size_t> > fan;
    for(std::size_t i = 0; i < 4; ++i) fan.push_back({{top[i], top[(i + 1) % 4], apex}, 0});
    PDM::Polyhedral_mesh_3 dented;
    dented.points = dent.points;
    for(std::size_t p = 0; p < dent.patches.size(); ++p) {
      std::vector<std::pair<std::vector<std::size_t>, std::size_t> > faces;
      if(p == 2) faces = fan;
      else for(std::size_t f = dent.patches[p].start; f < dent.patches[p].start + dent.patches[p].size; ++f) faces.push_back({dent.faces[f], 0});
      add_patch(dented, dent.patches[p].name, faces);
    }
    dented.number_of_cells = 1;
    PDM3_CHECK(PDM::check_mesh_topology(dented, problem, threads));
    const PDM::Mesh_quality q = PDM::compute_mesh_quality(dented, threads);
    PDM3_CHECK(q.concave_cells == 1 && q.non_closed_cells == 0 && near(q.total_volume, 1 - 0.2 / 3, 1e-12));
  }
}

// ---------------------------------------------------------------------------
// Surface files
// ---------------------------------------------------------------------------

/// The 12 outward triangles of the cube [o, o+size]^3; the two z=max triangles first.
std::vector<Triangle> cube_triangles(const Point& o, double size)
{
  const PDM::Polyhedral_mesh_3 cube = make_block(1);
  std::vector<Triangle> result;
  std::vector<std::size_t> order;
  for(std::size_t f = cube.patches[2].start; f < cube.patches[2].start + 1; ++f) order.push_back(f);
  for(std::size_t f = 0; f < cube.faces.size(); ++f) if(f != cube.patches[2].start) order.push_back(f);
  for(std::size_t f : order)
  {
    const std::vector<std::size_t>& q = cube.faces[f];
    Point p[4];
    for(int i = 0; i < 4; ++i)
      for(int d = 0; d < 3; ++d) p[i][d] = o[d] + size * cube.points[q[i]][d];
    result.push_back({{p[0], p[1], p[2]}});
    result.push_back({{p[0], p[2], p[3]}});
  }
  return result;
}

void write_ascii_solid(std::ostream& os, const std::string& name, const std::vector<Triangle>& t,
                       std::size_t begin, std::size_t end)
{
  os.precision(17);
  os << "solid " << name << "\n";
  for(std::size_t i = begin; i < end; ++i)
  {
    os << "  facet normal 0 0 0\n    outer loop\n";
    for(const Point& p : t[i]) os << "      vertex " << p[0] << " " << p[1] << " " << p[2] << "\n";
    os << "    endloop\n  endfacet\n";
  }
  os << "endsolid " << name << "\n";
}

void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

void write_binary_stl(const fs::path& path, const std::vector<Triangle>& t)
{
  std::ofstream os(path, std::ios::binary);
  char header[80] = "solid binary file whose header starts with solid";
  os.write(header, 80);
  const std::uint32_t n = std::uint32_t(t.size());
  os.write(reinterpret_cast<const char*>(&n), 4);
  for(const Triangle& tr : t)
  {
    float data[12] = {0, 0, 0};
    for(int v = 0; v < 3; ++v)
      for(int d = 0; d < 3; ++d) data[3 + 3 * v + d] = float(tr[v][d]);
    os.write(reinterpret_cast<const char*>(data), 48);
    const std::uint16_t attribute = 0;
    os.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

std::string cube_off(double x0)
{
  const PDM::Polyhedral_mesh_3 cube = make_block(1);
  std::ostringstream os;
  os << "OFF\n# a unit cube\n8 6 0\n";
  for(const Point& p : cube.points) os << p[0] + x0 << " " << p[1] << " " << p[2] << "\n";
  for(const std::vector<std::size_t>& f : cube.faces) os << "4 " << f[0] << " " << f[1] << " " << f[2] << " " << f[3] << "\n";
  return os.str();
}

std::size_t triangles_in_patch(const PDM::Triangle_surface_3& s, const std::string& name)
{
  std::size_t count = 0;
  for(std::size_t p = 0; p < s.patch_names.size(); ++p)
    if(s.patch_names[p] == name)
      for(std::size_t q : s.triangle_patch) count += (q == p);
  return count;
}

double surface_volume(const PDM::Triangle_surface_3& s)
{
  double v = 0;
  for(const auto& t : s.triangles)
  {
    const Point& a = s.points[t[0]]; const Point& b = s.points[t[1]]; const Point& c = s.points[t[2]];
    v += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
  }
  return v / 6;
}

bool read_ok(const fs::path& path, PDM::Triangle_surface_3& s, bool* flipped = nullptr)
{
  std::string error;
  const bool ok = PDM::IO::read_triangle_surface(path.string(), s, error, flipped);
  if(!ok) std::cout << "  read failed: " << error << "\n";
  return ok;
}

/// Reading must fail with `expected` in the message (and the file name).
void expect_failure(const fs::path& path, const std::string& expected)
{
  PDM::Triangle_surface_3 s;
  std::string error;
  const bool ok = PDM::IO::read_triangle_surface(path.string(), s, error);
  std::cout << "  expected failure: " << error << "\n";
  PDM3_CHECK(!ok);
  PDM3_CHECK(error.find(expected) != std::string::npos);
  PDM3_CHECK(error.find(path.filename().string()) != std::string::npos);
}

void test_readers(const fs::path& dir)
{
  const std::vector<Triangle> cube = cube_triangles({{0, 0, 0}}, 1);
  PDM::Triangle_surface_3 s;
  bool flipped = true;

  { std::ofstream os(dir / "cube.stl"); write_ascii_solid(os, "top", cube, 0, 2); write_ascii_solid(os, "sides", cube, 2, 12); }
  PDM3_CHECK(read_ok(dir / "cube.stl", s, &flipped));
  PDM3_CHECK(!flipped && s.points.size() == 8 && s.triangles.size() == 12 && s.patch_names.size() == 2);
  PDM3_CHECK(triangles_in_patch(s, "top") == 2 && triangles_in_patch(s, "sides") == 10);
  PDM3_CHECK(near(surface_volume(s), 1));

  write_binary_stl(dir / "binCube.STL", cube);
  PDM3_CHECK(read_ok(dir / "binCube.STL", s));
  PDM3_CHECK(s.points.size() == 8 && s.triangles.size() == 12 && triangles_in_patch(s, "binCube") == 12);

  write_text(dir / "offCube.off", cube_off(0));
  PDM3_CHECK(read_ok(dir / "offCube.off", s));
  PDM3_CHECK(s.points.size() == 8 && s.triangles.size() == 12 && triangles_in_patch(s, "offCube") == 12);
  PDM3_CHECK(near(surface_volume(s), 1));

  {
    const PDM::Polyhedral_mesh_3 c = make_block(1);
    std::ostringstream os;
    os << "# cube\no cube\n";
    for(const Point& p : c.points) os << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    os << "vn 0 0 1\n";
    for(std::size_t f = 0; f < c.faces.size(); ++f)
    {
      if(f == 0) os << "g first\n";
      if(f == 1) os << "g rest\n";
      os << "f";
      for(std::size_t id : c.faces[f]) os << " " << id + 1 << (f == 2 ? "//1" : "");
      os << "\n";
    }
    write_text(dir / "objCube.obj", os.str());
  }
  PDM3_CHECK(read_ok(dir / "objCube.obj", s));
  PDM3_CHECK(s.triangles.size() == 12 && triangles_in_patch(s, "first") == 2 && triangles_in_patch(s, "rest") == 10);
  PDM3_CHECK(s.patch_names.size() == 2);   // the empty "cube" / stem patches are dropped

  // two files, two disjoint cubes: both patches kept
  write_text(dir / "offCube2.off", cube_off(2));
  {
    std::string error;
    PDM3_CHECK(PDM::IO::read_triangle_surfaces({(dir / "offCube.off").string(), (dir / "offCube2.off").string()}, s, error)
               || (std::cout << error << "\n", false));
    PDM3_CHECK(s.points.size() == 16 && s.triangles.size() == 24 && s.patch_names.size() == 2);
    PDM3_CHECK(near(surface_volume(s), 2));
  }

  // inward oriented cube
  {
    std::vector<Triangle> inward = cube;
    for(Triangle& t : inward) std::swap(t[1], t[2]);
    std::ofstream os(dir / "inward.stl");
    write_ascii_solid(os, "", inward, 0, 12);
  }
  PDM3_CHECK(read_ok(dir / "inward.stl", s, &flipped));
  PDM3_CHECK(flipped && near(surface_volume(s), 1) && triangles_in_patch(s, "inward") == 12);

  { std::ofstream os(dir / "open.stl"); write_ascii_solid(os, "walls", cube, 0, 11); }
  expect_failure(dir / "open.stl", "open");

  {
    std::vector<Triangle> bad = cube;
    std::swap(bad[5][1], bad[5][2]);
    std::ofstream os(dir / "inconsistent.stl");
    write_ascii_solid(os, "walls", bad, 0, 12);
  }
  expect_failure(dir / "inconsistent.stl", "inconsistently oriented");

  {
    std::vector<Triangle> bad = cube;
    bad.push_back({{Point{{0, 0, 0}}, Point{{0.5, 0, 0}}, Point{{1, 0, 0}}}});
    std::ofstream os(dir / "degenerate.stl");
    write_ascii_solid(os, "walls", bad, 0, bad.size());
  }
  expect_failure(dir / "degenerate.stl", "degenerate");

  {
    std::string off = cube_off(0);
    off.replace(off.find("0 0 0\n"), 5, "0 nan 0");
    write_text(dir / "nan.off", off);
  }
  expect_failure(dir / "nan.off", "line");

  write_text(dir / "empty.stl", "");
  expect_failure(dir / "empty.stl", "empty");
  write_text(dir / "cube.xyz", "0 0 0\n");
  expect_failure(dir / "cube.xyz", "unknown file extension");
  expect_failure(dir / "missing.off", "cannot open");
  write_text(dir / "garbage.obj", "v 0 0 0\nf 1 2 3\n");
  expect_failure(dir / "garbage.obj", "line 2");

  {
    const std::vector<Triangle> other = cube_triangles({{0.5, 0.5, 0.5}}, 1);
    std::ofstream os(dir / "overlap.stl");
    write_ascii_solid(os, "a", cube, 0, 12);
    write_ascii_solid(os, "b", other, 0, 12);
  }
  expect_failure(dir / "overlap.stl", "self-intersects");
}

// ---------------------------------------------------------------------------
// TetGen .smesh / .poly
// ---------------------------------------------------------------------------

/// Unit cube with quad facets, 0-based; facets 2 and 4 run against the others (TetGen
/// facets have no orientation). One region seed, attribute 7.
const char* const tetgen_cube_poly =
  "# unit cube\n"
  "8 3 0 0\n"
  "0 0 0 0\n1 1 0 0\n2 1 1 0\n3 0 1 0\n4 0 0 1\n5 1 0 1\n6 1 1 1\n7 0 1 1\n"
  "6 1\n"
  "1 0 1   # bottom: 1 polygon, 0 holes, marker 1\n"
  "4 0 1 2 3\n"
  "1 0 2\n"
  "4 4 5 6 7\n"
  "1 0 3\n4 0 1 5 4\n"
  "1 0 3\n4 5 6 2 1\n"
  "1 0 3\n4 2 3 7 6\n"
  "1 0 3\n4 0 4 7 3\n"
  "\n# no volume holes\n0\n"
  "1\n1 0.5 0.5 0.5 7 0.01\n";

/// L-shaped prism (three unit squares, height 1). The top facet is the L hexagon with a
/// square hole (an inner polygon plus a hole point), closed by a separate plug facet.
const char* const tetgen_l_prism_poly =
  "16 3 0 1\n"
  "1 0 0 0\n2 2 0 0\n3 2 1 0\n4 1 1 0\n5 1 2 0\n6 0 2 0\n"
  "7 0 0 1\n8 2 0 1\n9 2 1 1\n10 1 1 1\n11 1 2 1\n12 0 2 1\n"
  "13 0.25 0.25 1\n14 0.75 0.25 1\n15 0.75 0.75 1\n16 0.25 0.75 1\n"
  "9 1\n"
  "3 0 1\n6 1 2 3 4 5 6\n2 1 3\n1 4\n"            // non-convex, with a segment and a point
  "2 1 2\n6 7 8 9 10 11 12\n4 13 14 15 16\n1 0.5 0.5 1\n"
  "1 0 3\n4 13 14 15 16\n"
  "1 0 4\n4 1 2 8 7\n1 0 4\n4 2 3 9 8\n1 0 4\n4 3 4 10 9\n"
  "1 0 4\n4 4 5 11 10\n1 0 4\n4 5 6 12 11\n1 0 4\n4 6 1 7 12\n"
  "0\n";

void test_read_points(const fs::path& dir)
{
  std::vector<std::array<double, 3> > pts;
  std::string error;
  write_text(dir / "p.xyz", "# points\n0 0 0\r\n\n  1.5 -2e-3 +3 0 0 1\n\t# more\n4 5 6");
  PDM3_CHECK(PDM::IO::read_points((dir / "p.xyz").string(), pts, error));
  PDM3_CHECK(pts.size() == 3 && pts[1][0] == 1.5 && pts[1][1] == -2e-3 && pts[1][2] == 3 && pts[2][2] == 6);
  for(const char* bad : {"0 0 0\n1 nan 2\n", "0 0\n", "1 2 x\n", "1 2 inf\n"}) {
    pts.clear();
    write_text(dir / "bad.xyz", bad);
    PDM3_CHECK(!PDM::IO::read_points((dir / "bad.xyz").string(), pts, error));
    std::cout << "  expected failure: " << error << "\n";
    PDM3_CHECK(error.find("bad.xyz:") != std::string::npos);
  }
  write_text(dir / "empty.xyz", "# nothing\n\n");
  PDM3_CHECK(!PDM::IO::read_points((dir / "empty.xyz").string(), pts, error) && error.find("no points") != std::string::npos);
  PDM3_CHECK(!PDM::IO::read_points((dir / "missing.xyz").string(), pts, error) && error.find("cannot open") != std::string::npos);
}

void test_tetgen_readers(const fs::path& dir)
{
  PDM::Triangle_surface_3 s;
  write_text(dir / "tgCube.poly", tetgen_cube_poly);
  PDM3_CHECK(read_ok(dir / "tgCube.poly", s));
  PDM3_CHECK(s.points.size() == 8 && s.triangles.size() == 12 && near(surface_volume(s), 1));
  PDM3_CHECK(s.patch_names.size() == 3 && triangles_in_patch(s, "patch3") == 8);
  PDM3_CHECK(s.region_seeds.size() == 1 && s.region_seeds[0].name == "region7");
  PDM3_CHECK(s.region_seeds[0].point == (Point{{0.5, 0.5, 0.5}}));

  write_text(dir / "tgCube.names", "# marker name\n1 floor\n2 lid\n3 walls\nregion 7 fluid\n");
  PDM3_CHECK(read_ok(dir / "tgCube.poly", s));
  PDM3_CHECK(triangles_in_patch(s, "floor") == 2 && triangles_in_patch(s, "lid") == 2
             && triangles_in_patch(s, "walls") == 8 && s.region_seeds[0].name == "fluid");
  write_text(dir / "tgCube.names", "1 floor\n2\n");
  expect_failure(dir / "tgCube.poly", "tgCube.names: line 2");
  fs::remove(dir / "tgCube.names");

  // nodes 4, 5, 6 repeat nodes 1, 2, 3: the slanted facet, given through the copies and
  // the wrong way round, is oriented once the copies are merged
  write_text(dir / "tgCopies.smesh", "7 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n4 1 0 0\n5 0 1 0\n6 0 0 1\n"
                                     "4 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 4 6 5\n0\n");
  PDM3_CHECK(read_ok(dir / "tgCopies.smesh", s));
  PDM3_CHECK(s.points.size() == 4 && s.triangles.size() == 4 && near(surface_volume(s), 1. / 6));
  PDM3_CHECK(s.patch_names.size() == 1 && s.patch_names[0] == "patch0");

  // .smesh with the nodes in the sibling .node file (node count 0), 1-based
  write_text(dir / "tgNodes.node", "8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
                                   "5 0 0 1\n6 1 0 1\n7 1 1 1\n8 0 1 1\n");
  write_text(dir / "tgNodes.smesh", "0 3 0 0\n6 1\n4 1 2 3 4 1\n4 5 8 7 6 1\n4 1 5 6 2 2\n"
                                    "4 2 6 7 3 2\n4 3 7 8 4 2\n4 4 8 5 1 2\n0\n");
  PDM3_CHECK(read_ok(dir / "tgNodes.smesh", s));
  PDM3_CHECK(s.triangles.size() == 12 && near(surface_volume(s), 1) && s.region_seeds.empty());
  PDM3_CHECK(triangles_in_patch(s, "patch1") == 4 && triangles_in_patch(s, "patch2") == 8);

  write_text(dir / "tgL.poly", tetgen_l_prism_poly);
  PDM3_CHECK(read_ok(dir / "tgL.poly", s));
  PDM3_CHECK(s.points.size() == 16 && s.triangles.size() == 28 && near(surface_volume(s), 3));
  PDM3_CHECK(triangles_in_patch(s, "patch1") == 4 && triangles_in_patch(s, "patch2") == 10
             && triangles_in_patch(s, "patch3") == 2);

  // malformed: node index 9 of 8 nodes (0-based) in the polygon on line 21
  std::string bad = tetgen_cube_poly;
  bad.replace(bad.find("4 2 3 7 6"), 9, "4 2 3 9 6");
  write_text(dir / "tgBadIndex.poly", bad);
  expect_failure(dir / "tgBadIndex.poly", "line 21: invalid or out-of-range node index '9'");
  write_text(dir / "tgBadId.smesh", "3 3 0 0\n1 0 0 0\n2 1 0 0\n4 0 1 0\n1 0\n3 1 2 3\n");
  expect_failure(dir / "tgBadId.smesh", "line 4: node id 4 out of sequence");
  write_text(dir / "tgNoNodes.smesh", "0 3 0 0\n1 0\n3 1 2 3\n");
  expect_failure(dir / "tgNoNodes.smesh", "tgNoNodes.node");
}

/// Whether `a` and `b` hold the same oriented triangles (by coordinates) in equally named patches.
bool same_triangles(const PDM::Triangle_surface_3& a, const PDM::Triangle_surface_3& b)
{
  typedef std::pair<std::string, Triangle> Key;
  auto keys = [](const PDM::Triangle_surface_3& s) {
    std::vector<Key> k;
    for(std::size_t t = 0; t < s.triangles.size(); ++t)
    {
      Triangle tr = {{s.points[s.triangles[t][0]], s.points[s.triangles[t][1]], s.points[s.triangles[t][2]]}};
      std::rotate(tr.begin(), std::min_element(tr.begin(), tr.end()), tr.end());
      k.push_back(Key(s.patch_names[s.triangle_patch[t]], tr));
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  return keys(a) == keys(b);
}

void test_shared_tetgen(const fs::path& geometry, const fs::path& dir)
{
  PDM::Triangle_surface_3 stl, s;
  PDM3_CHECK(read_ok(geometry / "box" / "box.stl", stl));
  PDM3_CHECK(read_ok(geometry / "box" / "box.smesh", s));
  PDM3_CHECK(s.triangles.size() == stl.triangles.size() && s.points.size() == stl.points.size());
  PDM3_CHECK(s.patch_names.size() == 2 && triangles_in_patch(s, "patch1") == 410 && triangles_in_patch(s, "patch2") == 2012);
  PDM3_CHECK(s.region_seeds.size() == 1 && s.region_seeds[0].name == "region3");

  PDM3_CHECK(read_ok(geometry / "mergedChecks" / "mergedChecks.stl", stl));
  PDM3_CHECK(read_ok(geometry / "mergedChecks" / "mergedChecks.smesh", s));
  PDM3_CHECK(s.triangles.size() == stl.triangles.size() && s.triangles.size() == 4946);
  PDM3_CHECK(s.patch_names.size() == 4 && triangles_in_patch(s, "patch4") == 396);
  PDM3_CHECK(s.region_seeds.size() == 2 && s.region_seeds[0].name == "region5" && s.region_seeds[1].name == "region6");

  // with the gmsh physical names (msh2surf.py: facet marker = physical tag) the smesh gives the STL
  fs::copy_file(geometry / "mergedChecks" / "mergedChecks.smesh", dir / "mergedChecks.smesh",
                fs::copy_options::overwrite_existing);
  write_text(dir / "mergedChecks.names", "1 top\n2 bottom\n3 sides\n4 interface\nregion 5 check1\nregion 6 check2\n");
  PDM3_CHECK(read_ok(dir / "mergedChecks.smesh", s));
  PDM3_CHECK(same_triangles(s, stl));
  PDM3_CHECK(s.region_seeds.size() == 2 && s.region_seeds[0].name == "check1" && s.region_seeds[1].name == "check2");
}

void test_shared_geometry(const fs::path& geometry)
{
  PDM::Triangle_surface_3 s;
  PDM3_CHECK(read_ok(geometry / "cavityClipped" / "cavityClipped.stl", s));
  PDM3_CHECK(s.patch_names.size() == 2);
  PDM3_CHECK(triangles_in_patch(s, "lid") == 406 && triangles_in_patch(s, "walls") == 1924);
  expect_failure(geometry / "external" / "halftunnel.off", "open");
  PDM3_CHECK(read_ok(geometry / "mergedChecks" / "mergedChecks.stl", s));
  PDM3_CHECK(triangles_in_patch(s, "interface") == 396);
}

// ---------------------------------------------------------------------------
// Writers
// ---------------------------------------------------------------------------

/// Runs checkMesh on `case_dir` (on its region `region` if not empty) and expects
/// "Mesh OK" with `cells` cells.
void test_writers(const fs::path& dir)
{
  PDM::Polyhedral_mesh_3 block = make_block(2);
  std::string error;
  const fs::path ascii_case = dir / "ascii_case";
  PDM3_CHECK(PDM::IO::write_openfoam(ascii_case.string(), block, false, error));
  PDM3_CHECK(fs::exists(ascii_case / "constant/polyMesh/faces") && fs::exists(ascii_case / "system/controlDict"));
  PDM3_CHECK(!fs::exists(ascii_case / "constant/polyMesh/cellZones"));
  PDM3_CHECK(read_text(ascii_case / "constant/polyMesh/owner").find("nCells:2") != std::string::npos);
  PDM3_CHECK(read_text(ascii_case / "constant/polyMesh/boundary").find("type            wall") != std::string::npos);
  run_check_mesh(ascii_case, 2);

  block.region_names = {"left", "right"};
  block.cell_region = {0, 1};
  const fs::path binary_case = dir / "binary_case";
  PDM3_CHECK(PDM::IO::write_openfoam(binary_case.string(), block, true, error));
  PDM3_CHECK(read_text(binary_case / "constant/polyMesh/cellZones").find("right") != std::string::npos);
  run_check_mesh(binary_case, 2);
  // replace the previous case; no temporary directory is left behind
  PDM3_CHECK(PDM::IO::write_openfoam(binary_case.string(), block, true, error));
  run_check_mesh(binary_case, 2);
  for(const fs::directory_entry& e : fs::directory_iterator(dir))
    PDM3_CHECK(e.path().filename().string().find(".tmp-") == std::string::npos);
  // refuses to replace something that is not a case
  fs::create_directories(dir / "not_a_case");
  write_text(dir / "not_a_case" / "precious.txt", "keep");
  PDM3_CHECK(!PDM::IO::write_openfoam((dir / "not_a_case").string(), block, false, error));
  PDM3_CHECK(fs::exists(dir / "not_a_case" / "precious.txt"));

  const fs::path vtu = dir / "block.vtu", vtp = dir / "block_boundary.vtp";
  PDM3_CHECK(PDM::IO::write_vtu(vtu.string(), block, error, vtp.string()));
  const std::string text = read_text(vtu);
  PDM3_CHECK(text.find("Name=\"faceoffsets\"") != std::string::npos && text.find("42 42") != std::string::npos);
  PDM3_CHECK(read_text(vtp).find("NumberOfPolys=\"10\"") != std::string::npos);
}

// ---------------------------------------------------------------------------
// Baffles and region meshes
// ---------------------------------------------------------------------------

/// Four unit hexes along x: regions left (cells 0, 1) and right (2, 3); face zone
/// "interface" on the face between cells 1 and 2 (as oriented, flip 0) and "thin" on the
/// face between cells 0 and 1 (against the zone, flip 1).
PDM::Polyhedral_mesh_3 make_two_region_block()
{
  PDM::Polyhedral_mesh_3 m = make_block(4);
  m.region_names = {"left", "right"};
  m.cell_region = {0, 0, 1, 1};
  PDM::Polyhedral_mesh_3::Face_zone interface, thin;
  interface.name = "interface";
  interface.faces = {1};
  interface.flip = {0};
  thin.name = "thin";
  thin.faces = {0};
  thin.flip = {1};
  m.face_zones = {interface, thin};
  return m;
}

std::size_t patch_index(const PDM::Polyhedral_mesh_3& m, const std::string& name)
{
  for(std::size_t p = 0; p < m.patches.size(); ++p)
    if(m.patches[p].name == name) return p;
  std::cerr << "no patch " << name << "\n";
  std::exit(EXIT_FAILURE);
}

/// Sorted point coordinates of face `f` (to compare faces of different meshes).
std::vector<Point> face_points(const PDM::Polyhedral_mesh_3& m, std::size_t f)
{
  std::vector<Point> p;
  for(std::size_t id : m.faces[f]) p.push_back(m.points[id]);
  std::sort(p.begin(), p.end());
  return p;
}

void check_valid(const PDM::Polyhedral_mesh_3& m, double volume)
{
  std::string problem;
  if(!PDM::check_mesh_topology(m, problem)) std::cerr << problem << "\n";
  PDM3_CHECK(PDM::check_mesh_topology(m, problem));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  PDM3_CHECK(q.non_closed_cells == 0 && q.negative_volume_cells == 0 && q.wrongly_oriented_faces == 0);
  PDM3_CHECK(near(q.total_volume, volume));
}

void test_baffles(const fs::path& dir)
{
  const PDM::Polyhedral_mesh_3 block = make_two_region_block();
  check_valid(block, 4);
  const PDM::Polyhedral_mesh_3 b = PDM::make_baffles(block);
  check_valid(b, 4);
  // 3 internal faces, 2 of them in zones: 1 internal face left, 2 x 2 new boundary faces
  PDM3_CHECK(block.faces.size() == 21 && b.faces.size() == 23 && b.neighbour.size() == 1);
  PDM3_CHECK(b.owner[0] == 2 && b.neighbour[0] == 3);
  PDM3_CHECK(b.number_of_cells == 4 && b.points.size() == block.points.size() && b.points == block.points);
  PDM3_CHECK(b.face_zones.empty() && b.cell_region == block.cell_region && b.region_names == block.region_names);
  PDM3_CHECK(b.patches.size() == 8);
  for(std::size_t p = 0; p < 4; ++p)   // the old patches keep their faces
  {
    PDM3_CHECK(b.patches[p].name == block.patches[p].name && b.patches[p].size == block.patches[p].size);
    for(std::size_t k = 0; k < b.patches[p].size; ++k)
      PDM3_CHECK(b.faces[b.patches[p].start + k] == block.faces[block.patches[p].start + k]);
  }
  const std::size_t im = patch_index(b, "interface_master"), is = patch_index(b, "interface_slave");
  const std::size_t tm = patch_index(b, "thin_master"), ts = patch_index(b, "thin_slave");
  PDM3_CHECK(im == 4 && is == 5 && tm == 6 && ts == 7);
  for(std::size_t p = 4; p < 8; ++p) PDM3_CHECK(b.patches[p].size == 1 && b.patches[p].type == "wall");
  // master: oriented as the zone, out of the cell behind it; slave: reversed, the other cell
  PDM3_CHECK(b.faces[b.patches[im].start] == block.faces[1] && b.owner[b.patches[im].start] == 1);
  PDM3_CHECK(b.owner[b.patches[is].start] == 2);
  PDM3_CHECK(b.faces[b.patches[ts].start] == block.faces[0] && b.owner[b.patches[ts].start] == 0);
  PDM3_CHECK(b.owner[b.patches[tm].start] == 1);
  // patch areas equal the zone area on both sides
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(b);
  for(std::size_t p = 4; p < 8; ++p) PDM3_CHECK(near(q.patch_area[p], 1));
  PDM3_CHECK(near(q.patch_area[patch_index(b, "fixedWalls")], 12));
  // no zone: nothing to do
  const PDM::Polyhedral_mesh_3 plain = make_block(2), same = PDM::make_baffles(plain);
  PDM3_CHECK(same.faces == plain.faces && same.patches.size() == plain.patches.size());

  // a face listed twice is one baffle; two faces on the same points are refused otherwise
  PDM::Polyhedral_mesh_3 twice = make_two_region_block();
  twice.face_zones[1].faces = {1, 0};
  twice.face_zones[1].flip = {0, 1};
  const PDM::Polyhedral_mesh_3 bt = PDM::make_baffles(twice);
  check_valid(bt, 4);
  PDM3_CHECK(bt.faces.size() == 23 && bt.patches[patch_index(bt, "thin_master")].size == 1);
  PDM::Polyhedral_mesh_3 bad = b;
  bad.faces[bad.patches[is].start] = bad.faces[bad.patches[im].start];   // same order: not a baffle
  std::string problem;
  PDM3_CHECK(!PDM::check_mesh_topology(bad, problem));

  std::string error;
  const fs::path baffle_case = dir / "baffle_case";
  PDM3_CHECK(PDM::IO::write_openfoam(baffle_case.string(), b, false, error));
  const std::string boundary = read_text(baffle_case / "constant/polyMesh/boundary");
  PDM3_CHECK(boundary.find("interface_slave\n    {\n        type            wall;") != std::string::npos);
  PDM3_CHECK(boundary.find("inlet\n    {\n        type            patch;") != std::string::npos);
  PDM3_CHECK(!fs::exists(baffle_case / "constant/polyMesh/faceZones"));
  run_check_mesh(baffle_case, 4);
  std::cout << "baffles: " << b.faces.size() << " faces, " << b.neighbour.size() << " internal, "
            << b.patches.size() << " patches\n";
}

void test_split_regions(const fs::path& dir)
{
  const PDM::Polyhedral_mesh_3 block = make_two_region_block();
  const std::vector<PDM::Polyhedral_mesh_3> parts = PDM::split_regions(block);
  PDM3_CHECK(parts.size() == 2);
  PDM3_CHECK(parts[0].region_names == std::vector<std::string>{"left"});
  PDM3_CHECK(parts[1].region_names == std::vector<std::string>{"right"});
  std::size_t internal = 0;
  for(std::size_t r = 0; r < 2; ++r)
  {
    const PDM::Polyhedral_mesh_3& m = parts[r];
    check_valid(m, 2);   // the volume of each region is kept
    PDM3_CHECK(m.number_of_cells == 2 && m.cell_region == std::vector<int>(2, 0));
    PDM3_CHECK(m.points.size() == 12);   // compacted: the 2 hexes' points only
    PDM3_CHECK(m.faces.size() == 11 && m.neighbour.size() == 1);
    internal += m.neighbour.size();
    const std::string me = r == 0 ? "left" : "right", other = r == 0 ? "right" : "left";
    const PDM::Polyhedral_mesh_3::Patch& ip = m.patches.back();
    PDM3_CHECK(ip.name == me + "_to_" + other && ip.type == "mappedWall" && ip.size == 1);
    PDM3_CHECK(ip.entries.size() == 3 && ip.entries[1].second == other && ip.entries[2].second == other + "_to_" + me);
    PDM3_CHECK(face_points(m, ip.start) == face_points(block, 1));
    const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
    PDM3_CHECK(near(q.patch_area.back(), 1) && near(q.patch_area[patch_index(m, "fixedWalls")], 6));
    PDM3_CHECK(m.patches.size() == 4);   // inlet or outlet (the other is empty), lid, walls, interface
  }
  PDM3_CHECK(internal == block.neighbour.size() - 1);   // only the face between the regions left the inside
  PDM3_CHECK(parts[0].patches[0].name == "inlet" && parts[1].patches[0].name == "outlet");
  PDM3_CHECK(parts[0].owner[parts[0].patches.back().start] == 1 && parts[1].owner[parts[1].patches.back().start] == 0);
  // the zone inside "left" stays, the one between the regions goes
  PDM3_CHECK(parts[0].face_zones.size() == 1 && parts[0].face_zones[0].name == "thin");
  PDM3_CHECK(parts[0].face_zones[0].faces == std::vector<std::size_t>{0} && parts[0].face_zones[0].flip[0] == 1);
  PDM3_CHECK(parts[1].face_zones.empty());

  // interleaved regions: cells renumbered, internal faces still upper-triangular
  PDM::Polyhedral_mesh_3 striped = make_block(4);
  striped.region_names = {"even", "odd"};
  striped.cell_region = {0, 1, 0, 1};
  for(const PDM::Polyhedral_mesh_3& m : PDM::split_regions(striped))
  {
    check_valid(m, 2);
    PDM3_CHECK(m.neighbour.empty() && m.points.size() == 16);
  }
  // one region: one mesh named as the region; a region without cells: no mesh
  const std::vector<PDM::Polyhedral_mesh_3> one = PDM::split_regions(make_block(2));
  PDM3_CHECK(one.size() == 1 && one[0].region_names[0] == "fluid" && one[0].faces == make_block(2).faces);
  PDM::Polyhedral_mesh_3 unused = make_block(2);
  unused.region_names = {"fluid", "empty"};
  PDM3_CHECK(PDM::split_regions(unused).size() == 1);
  // split, then baffle inside a region
  const PDM::Polyhedral_mesh_3 left_baffled = PDM::make_baffles(parts[0]);
  check_valid(left_baffled, 2);
  PDM3_CHECK(left_baffled.neighbour.empty() && left_baffled.faces.size() == 12);

  std::string error;
  const fs::path regions_case = dir / "regions_case";
  PDM3_CHECK(PDM::IO::write_openfoam_regions(regions_case.string(), parts, false, error));
  for(const char* r : {"left", "right"})
  {
    PDM3_CHECK(fs::exists(regions_case / "constant" / r / "polyMesh/faces"));
    PDM3_CHECK(fs::exists(regions_case / "system" / r / "fvSchemes") && fs::exists(regions_case / "system" / r / "fvSolution"));
    PDM3_CHECK(!fs::exists(regions_case / "constant" / r / "polyMesh/cellZones"));
  }
  PDM3_CHECK(fs::exists(regions_case / "system/controlDict") && !fs::exists(regions_case / "constant/polyMesh"));
  PDM3_CHECK(read_text(regions_case / "constant/regionProperties").find("fluid       (left right)") != std::string::npos);
  const std::string boundary = read_text(regions_case / "constant/left/polyMesh/boundary");
  PDM3_CHECK(boundary.find("type            mappedWall;") != std::string::npos);
  PDM3_CHECK(boundary.find("samplePatch     right_to_left;") != std::string::npos);
  PDM3_CHECK(fs::exists(regions_case / "constant/left/polyMesh/faceZones"));
  run_check_mesh(regions_case, 2, "left");
  run_check_mesh(regions_case, 2, "right");
  // binary, replacing the previous case
  PDM3_CHECK(PDM::IO::write_openfoam_regions(regions_case.string(), parts, true, error));
  run_check_mesh(regions_case, 2, "right");
  // refused: bad or repeated names, no region; nothing is written
  std::vector<PDM::Polyhedral_mesh_3> twins = {parts[0], parts[0]};
  PDM3_CHECK(!PDM::IO::write_openfoam_regions((dir / "twins").string(), twins, false, error) && !fs::exists(dir / "twins"));
  twins.resize(1);
  twins[0].region_names[0] = "a b";
  PDM3_CHECK(!PDM::IO::write_openfoam_regions((dir / "blank").string(), twins, false, error) && !fs::exists(dir / "blank"));
  twins[0].region_names[0] = "region0";   // OpenFOAM's default region, read from constant/polyMesh
  PDM3_CHECK(!PDM::IO::write_openfoam_regions((dir / "default").string(), twins, false, error) && !fs::exists(dir / "default"));
  PDM3_CHECK(!PDM::IO::write_openfoam_regions((dir / "none").string(), {}, false, error));
  std::cout << "split regions: " << parts[0].faces.size() << " + " << parts[1].faces.size() << " faces\n";
}

// The big arrays' allocator: blocks below and above its 4 MB threshold hold what
// was written, keep it when they grow, and a copy is equal.
static void test_huge_page_allocator()
{
  using CGAL::Polyhedral_dual_meshes_3::internal::Big_vector;
  Big_vector<std::uint32_t> small(1000), big;
  for(std::uint32_t i = 0; i < 1000; ++i) small[i] = i * 7u;
  for(std::uint32_t i = 0; i < 3000000; ++i) big.push_back(i ^ 0x5a5a5au);    // grows through the threshold
  bool same = true;
  for(std::uint32_t i = 0; i < 1000; ++i) same = same && small[i] == i * 7u;
  for(std::uint32_t i = 0; i < 3000000; ++i) same = same && big[i] == (i ^ 0x5a5a5au);
  PDM3_CHECK(same);
  const Big_vector<std::uint32_t> copy = big;
  PDM3_CHECK(copy == big);
  big.resize(10);
  big.shrink_to_fit();
  PDM3_CHECK(big.size() == 10 && big[9] == (9u ^ 0x5a5a5au));
}

// OFF text of the given points and triangles.
std::string off_text(const std::vector<Point>& points, const std::vector<std::array<int, 3> >& triangles)
{
  std::ostringstream os;
  os.precision(17);
  os << "OFF\n" << points.size() << " " << triangles.size() << " 0\n";
  for(const Point& p : points) os << p[0] << " " << p[1] << " " << p[2] << "\n";
  for(const auto& t : triangles) os << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
  return os.str();
}

// The degenerate inputs of a real model's export: each read right or refused by name.
void test_degenerate_inputs(const fs::path& dir)
{
  std::vector<Point> P;
  for(int i = 0; i < 8; ++i) P.push_back({{double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1)}});
  const std::vector<std::array<int, 3> > T = {{{0, 2, 1}}, {{1, 2, 3}}, {{4, 5, 6}}, {{5, 7, 6}}, {{0, 1, 4}}, {{1, 5, 4}},
                                              {{2, 6, 3}}, {{3, 6, 7}}, {{0, 4, 2}}, {{2, 4, 6}}, {{1, 3, 5}}, {{3, 7, 5}}};
  auto shifted = [&](const Point& d) {     // the cube moved by d, its indices after the first 8
    std::vector<Point> Q = P;
    std::vector<std::array<int, 3> > U = T;
    for(const Point& p : P) Q.push_back({{p[0] + d[0], p[1] + d[1], p[2] + d[2]}});
    for(const auto& t : T) U.push_back({{t[0] + 8, t[1] + 8, t[2] + 8}});
    return std::make_pair(Q, U);
  };
  std::vector<std::array<int, 3> > dup = T;
  dup.push_back(T[4]);
  write_text(dir / "duplicated.off", off_text(P, dup));
  expect_failure(dir / "duplicated.off", "duplicated triangles");
  const auto vertex = shifted({{1, 1, 1}});
  write_text(dir / "touchVertex.off", off_text(vertex.first, vertex.second));
  expect_failure(dir / "touchVertex.off", "pinches");
  const auto edge = shifted({{1, 1, 0}});
  write_text(dir / "touchEdge.off", off_text(edge.first, edge.second));
  expect_failure(dir / "touchEdge.off", "non-manifold edges");
  {
    std::vector<Point> Q = P;
    Q.push_back({{0.5, 1, 1}});   // splits the top's edge (0,1,1)-(1,1,1), not the back's
    std::vector<std::array<int, 3> > U;
    for(const auto& t : T)
      if(t != std::array<int, 3>{{4, 5, 6}} && t != std::array<int, 3>{{5, 7, 6}}) U.push_back(t);
    U.push_back({{4, 5, 8}}); U.push_back({{4, 8, 6}}); U.push_back({{5, 7, 8}});
    write_text(dir / "tJunction.off", off_text(Q, U));
    expect_failure(dir / "tJunction.off", "open");
  }
  {
    // one facet writes the corner (1,1,1) one ulp off: welded, the cube is closed
    std::vector<Point> Q = P;
    Q.push_back({{std::nextafter(1., 2.), 1, std::nextafter(1., 0.)}});
    std::vector<std::array<int, 3> > U = T;
    U[3] = {{5, 8, 6}};
    write_text(dir / "lastBit.off", off_text(Q, U));
    PDM::Triangle_surface_3 s;
    std::string error;
    std::size_t welded = 0;
    PDM3_CHECK(PDM::IO::read_triangle_surface((dir / "lastBit.off").string(), s, error, nullptr, &welded));
    PDM3_CHECK(welded == 1 && s.points.size() == 8 && near(surface_volume(s), 1));
    // 1e-6 apart is a feature, not rounding: not welded (and the cube is open there)
    Q.back() = {{1 + 1e-6, 1, 1}};
    write_text(dir / "notWelded.off", off_text(Q, U));
    expect_failure(dir / "notWelded.off", "open");
  }
  std::cout << "degenerate inputs: duplicated, pinched, touching at an edge, T-junction refused by name; "
               "a vertex one ulp off welded\n";
}

// The local frame of a far model: the model's points move there and back exactly, and
// the frame is near the model (within its extent); models that reach within their size
// of the origin stay where they are. A unit cube at 1e5 keeps its volume in the frame.
void test_local_frame()
{
  using PDM::internal::local_origin;
  PDM3_CHECK(local_origin(0, 1) == 0 && local_origin(-1, 1) == 0 && local_origin(0.3, 1) == 0);
  PDM3_CHECK(local_origin(1e5, 1e5 + 1) == 1e5 && local_origin(-1e5 - 1, -1e5) == -1e5);
  PDM3_CHECK(local_origin(7, 7) == 7);
  std::mt19937_64 rng(7);
  for(double offset : {1.5, 1e3, 1e5, 1e7, -1e7, 1e15})
    for(double extent : {1e-6, 1., 1e3})
    {
      if(!(std::abs(offset) >= 2 * extent)) continue;
      std::uniform_real_distribution<double> u(offset, offset + extent);
      const double lo = offset, hi = offset + extent, o = local_origin(lo, hi);
      PDM3_CHECK(o >= lo && o <= hi);
      for(int i = 0; i < 1000; ++i) {
        const double p = u(rng), local = p - o;
        PDM3_CHECK(local + o == p && std::abs(local) <= extent);
      }
    }
  PDM::Triangle_surface_3 cube;
  for(int i = 0; i < 8; ++i) cube.points.push_back({{1e5 + (i & 1), 1e5 + ((i >> 1) & 1), 1e5 + ((i >> 2) & 1)}});
  cube.triangles = {{{0, 2, 1}}, {{1, 2, 3}}, {{4, 5, 6}}, {{5, 7, 6}}, {{0, 1, 4}}, {{1, 5, 4}},
                    {{2, 6, 3}}, {{3, 6, 7}}, {{0, 4, 2}}, {{2, 4, 6}}, {{1, 3, 5}}, {{3, 7, 5}}};
  cube.triangle_patch.assign(12, 0);
  cube.patch_names = {"walls"};
  const auto o = local_origin(cube);
  PDM3_CHECK(o[0] == 1e5 && o[1] == 1e5 && o[2] == 1e5);
  const PDM::Triangle_surface_3 local = PDM::internal::moved_to_local_frame(cube, o);
  PDM3_CHECK(local.points[7][0] == 1 && local.points[0][2] == 0);
  PDM3_CHECK(near(PDM::enclosed_volume(cube), 1, 1e-15) && near(PDM::enclosed_volume(local), 1, 1e-15));
  std::cout << "local frame: exact moves there and back, the unit cube at 1e5 encloses 1\n";
}

// Inputs the fuzzer (scripts/fuzz.sh) or a hostile file brought up, kept in
// fuzz/regressions: every reader refuses each with a message, allocating nothing for the
// counts they announce. Then a polygon of 300,000 nodes: refused for its repeats, quickly.
void test_fuzz_regressions(const fs::path& dir)
{
  const fs::path regressions = fs::path(__FILE__).parent_path() / "fuzz" / "regressions";
  std::size_t n = 0;
  for(const auto& entry : fs::directory_iterator(regressions)) {
    PDM::Triangle_surface_3 s;
    std::string error;
    PDM3_CHECK(!PDM::IO::read_triangle_surface(entry.path().string(), s, error) && !error.empty());
    std::cout << "  refused: " << entry.path().filename().string() << ": " << error << "\n";
    ++n;
  }
  PDM3_CHECK(n >= 8);
  const fs::path big = dir / "big_polygon.poly";
  {
    std::ofstream out(big);
    out << "4 3 0 0\n0 0 0 0\n1 1 0 0\n2 0 1 0\n3 0 0 1\n1 0\n1\n300000";
    for(int i = 0; i < 300000; ++i) out << ' ' << i % 4;
    out << "\n0\n0\n";
  }
  PDM::Triangle_surface_3 s;
  std::string error;
  PDM3_CHECK(!PDM::IO::read_triangle_surface(big.string(), s, error) && error.find("repeats node") != std::string::npos);
  std::cout << "fuzz regressions: " << n << " hostile inputs refused; a polygon of 300,000 nodes: " << error << "\n";
}

int main(int argc, char** argv)
{
  std::random_device device;
  const fs::path dir = fs::temp_directory_path() / ("pdm3_test_io_" + std::to_string(device()));
  fs::create_directories(dir);

  test_huge_page_allocator();
  test_unit_cube();
  test_two_hexes();
  test_warpage();
  test_wrong_orientation();
  test_topology_defects();
  test_local_frame();
  test_readers(dir);
  test_read_points(dir);
  test_fuzz_regressions(dir);
  test_degenerate_inputs(dir);
  test_tetgen_readers(dir);
  if(argc > 1) { test_shared_geometry(argv[1]); test_shared_tetgen(argv[1], dir); }
  else std::cout << "no geometry directory given: shared geometry tests skipped\n";
  test_writers(dir);
  test_baffles(dir);
  test_split_regions(dir);

  std::error_code ec;
  fs::remove_all(dir, ec);
  std::cout << "test_io_and_quality: all checks passed\n";
  return EXIT_SUCCESS;
}
