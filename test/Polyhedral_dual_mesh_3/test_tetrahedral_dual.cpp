// Tests of the dual of a classified tetrahedral mesh (Algorithm I) and of its readers:
// Medit .mesh, gmsh .msh 2.2, TetGen .ele/.node/.face.
// Usage: test_tetrahedral_dual [path/to/shared/geometry]

#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_utilities.h"

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
namespace fs = std::filesystem;

void write_text(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

/// key=value lines of NAME.stats
std::map<std::string, std::string> read_stats(const fs::path& p)
{
  std::map<std::string, std::string> stats;
  std::istringstream in(read_text(p));
  std::string line;
  while(std::getline(in, line)) {
    const std::size_t eq = line.find('=');
    if(eq != std::string::npos) stats[line.substr(0, eq)] = line.substr(eq + 1);
  }
  return stats;
}

/// The area of each named patch of the input triangles.
std::map<std::string, double> input_patch_areas(const PDM::Tetrahedral_mesh_3& t)
{
  std::map<std::string, double> area;
  for(std::size_t i = 0; i < t.triangles.size(); ++i) {
    const auto& a = t.points[t.triangles[i][0]], &b = t.points[t.triangles[i][1]], &c = t.points[t.triangles[i][2]];
    const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    area[t.patch_names[t.triangle_patch[i]]] += 0.5 * std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return area;
}

/// The dual of `t`: closed and conforming cells, the tetrahedra's volume, the input's
/// patch areas, one cell per vertex and region side.
PDM::Polyhedral_mesh_3 check_dual(const PDM::Tetrahedral_mesh_3& t, double volume, PDM::Report& report)
{
  const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(t, CGAL::parameters::report(report));
  std::string problem;
  const bool valid = PDM::check_mesh_topology(m, problem);
  if(!valid) std::cerr << problem << "\n";
  PDM3_CHECK(valid);
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  PDM3_CHECK(q.non_closed_cells == 0 && q.negative_volume_cells == 0);
  PDM3_CHECK(std::abs(q.total_volume - report.domain_volume) <= 1e-12 * volume);   // the tetrahedra's
  PDM3_CHECK(std::abs(report.domain_volume - volume) <= 1e-9 * volume);             // .stats: 10 digits
  PDM3_CHECK(m.number_of_cells >= t.points.size() && m.number_of_cells == report.cells);
  const std::map<std::string, double> input = input_patch_areas(t);
  for(std::size_t p = 0; p < m.patches.size(); ++p) {
    auto it = input.find(m.patches[p].name);
    if(it == input.end()) continue;   // faces the input does not list
    PDM3_CHECK(std::abs(q.patch_area[p] - it->second) <= 1e-12 * it->second);
  }
  return m;
}

// The shared models' .mesh and .msh: the same dual, named as the files name it, cut
// along the concave edges (on both sides of an interface between regions, each side's
// cells for its own concave edges); checkMesh says Mesh OK on all six.
void test_shared_meshes(const fs::path& geometry, const fs::path& dir)
{
  const char* models[] = {"box", "cavityClipped", "mergedChecks", "mergedPipes", "octantCutSphere", "octantCutSphereBlockMerge"};
  for(const char* name : models) {
    const fs::path model = geometry / name;
    std::map<std::string, std::string> stats = read_stats(model / (std::string(name) + ".stats"));
    const double volume = std::stod(stats["volume"]);
    PDM::Tetrahedral_mesh_3 medit, gmsh;
    std::string error;
    PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((model / (std::string(name) + ".mesh")).string(), medit, error));
    PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((model / (std::string(name) + ".msh")).string(), gmsh, error));
    PDM3_CHECK(medit.tetrahedra.size() == std::stoul(stats["tets"]) && gmsh.tetrahedra.size() == medit.tetrahedra.size());
    PDM3_CHECK(gmsh.points.size() == std::stoul(stats["nodes"]));
    for(const std::string& region : gmsh.region_names) PDM3_CHECK(stats.count("region_" + region));
    for(const std::string& patch : gmsh.patch_names) PDM3_CHECK(stats.count("patch_" + patch));
    PDM::Report r1, r2;
    const PDM::Polyhedral_mesh_3 a = check_dual(medit, volume, r1), b = check_dual(gmsh, volume, r2);
    PDM3_CHECK(a.number_of_cells == b.number_of_cells && a.faces.size() == b.faces.size() && a.points.size() == b.points.size());
    PDM3_CHECK(b.region_names == gmsh.region_names);
    // a cell per vertex, one more per piece at a vertex cut along concave edges, one per
    // side of an interface
    if(gmsh.region_names.size() > 1) PDM3_CHECK(b.number_of_cells > gmsh.points.size() && !b.face_zones.empty());
    else PDM3_CHECK((b.number_of_cells > gmsh.points.size()) == (r2.cut_sites > 0));
    const bool concave_edges = std::string(name) != "box" && std::string(name) != "mergedPipes";
    PDM3_CHECK((r2.cut_sites > 0) == concave_edges);
    std::cout << name << ": " << b.number_of_cells << " cells, " << r2.model_edges << " model edges, "
              << r2.cut_sites << " vertices cut along concave edges, " << r2.face_centroids << " dual edges bent\n";
    // the same mesh without the cuts: one cell per vertex and region side
    const PDM::Polyhedral_mesh_3 uncut =
        PDM::polyhedral_dual_mesh_3(gmsh, CGAL::parameters::concave_edge_method(PDM::Concave_method::NONE));
    std::string why;
    PDM3_CHECK(PDM::check_mesh_topology(uncut, why));
    if(gmsh.region_names.size() == 1) PDM3_CHECK(uncut.number_of_cells == gmsh.points.size());
    PDM3_CHECK(!concave_edges || uncut.number_of_cells < b.number_of_cells);
    std::string problem;
    const fs::path case_dir = dir / name;
    PDM3_CHECK(PDM::IO::write_openfoam(case_dir.string(), b, true, problem));
    run_check_mesh(case_dir, b.number_of_cells);
  }
}

// A Delaunay mesh of the box's points, no triangle listed: one patch, defaultFaces, of
// the box's area; no face turned backwards.
void test_delaunay_mesh(const fs::path& geometry)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  typedef CGAL::Triangulation_vertex_base_with_info_3<std::size_t, K> Vb;
  typedef CGAL::Delaunay_triangulation_3<K, CGAL::Triangulation_data_structure_3<Vb> > DT;
  PDM::Tetrahedral_mesh_3 box;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((geometry / "box" / "box.mesh").string(), box, error));
  std::vector<std::pair<K::Point_3, std::size_t> > points;
  for(std::size_t i = 0; i < box.points.size(); ++i)
    points.push_back({K::Point_3(box.points[i][0], box.points[i][1], box.points[i][2]), i});
  const DT dt(points.begin(), points.end());
  PDM::Tetrahedral_mesh_3 t;
  t.points = box.points;
  t.region_names = {"fluid"};
  for(auto c : dt.finite_cell_handles()) {
    t.tetrahedra.push_back({{c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()}});
    t.tetrahedron_region.push_back(0);
  }
  PDM::Report report;
  const PDM::Polyhedral_mesh_3 m = check_dual(t, 1.0, report);
  PDM3_CHECK(m.patches.size() == 1 && m.patches[0].name == "defaultFaces");   // no triangle listed
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  PDM3_CHECK(q.wrongly_oriented_faces == 0);
  PDM3_CHECK(std::abs(q.patch_area[0] - 6.0) <= 1e-12);
}

// The box as TetGen writes it (.node, .ele with region attributes, .face with markers,
// marker 0 not classified) and named by a .names file: the same dual as from .mesh.
void test_tetgen_files(const fs::path& geometry, const fs::path& dir)
{
  PDM::Tetrahedral_mesh_3 box;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((geometry / "box" / "box.mesh").string(), box, error));
  std::ostringstream node, ele, face;
  node.precision(17);
  node << box.points.size() << " 3 0 0\n";
  for(std::size_t i = 0; i < box.points.size(); ++i)
    node << i + 1 << " " << box.points[i][0] << " " << box.points[i][1] << " " << box.points[i][2] << "\n";
  ele << box.tetrahedra.size() << " 4 1\n";
  for(std::size_t i = 0; i < box.tetrahedra.size(); ++i) {
    const auto& v = box.tetrahedra[i];
    ele << i + 1 << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << v[3] + 1 << " 7\n";
  }
  face << box.triangles.size() + 1 << " 1\n";
  for(std::size_t i = 0; i < box.triangles.size(); ++i) {
    const auto& v = box.triangles[i];
    face << i + 1 << " " << v[0] + 1 << " " << v[1] + 1 << " " << v[2] + 1 << " " << box.triangle_patch[i] + 1 << "\n";
  }
  const auto& t0 = box.tetrahedra[0];
  face << box.triangles.size() + 1 << " " << t0[0] + 1 << " " << t0[1] + 1 << " " << t0[2] + 1 << " 0\n";   // not classified
  write_text(dir / "box.node", node.str());
  write_text(dir / "box.ele", ele.str());
  write_text(dir / "box.face", face.str());
  write_text(dir / "box.names", "1 lid\n2 walls\nregion 7 fluid\n");
  PDM::Tetrahedral_mesh_3 t;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((dir / "box.ele").string(), t, error));
  PDM3_CHECK(t.tetrahedra.size() == box.tetrahedra.size() && t.triangles.size() == box.triangles.size());
  PDM3_CHECK(t.region_names == std::vector<std::string>({"fluid"}));
  PDM3_CHECK((t.patch_names == std::vector<std::string>({"lid", "walls"})));
  PDM::Report r1, r2;
  const PDM::Polyhedral_mesh_3 a = check_dual(t, 1.0, r1), b = check_dual(box, 1.0, r2);
  PDM3_CHECK(a.number_of_cells == b.number_of_cells && a.faces == b.faces && a.owner == b.owner);
}

/// `t` as gmsh 4.1 writes it: a volume entity per region and a surface entity per
/// patch, each with a physical group of its name; node tags 5, 7, 9, ... in one block.
void write_gmsh41(const PDM::Tetrahedral_mesh_3& t, const fs::path& path)
{
  std::ofstream out(path);
  out.precision(17);
  const std::size_t R = t.region_names.size(), P = t.patch_names.size();
  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n" << R + P << "\n";
  for(std::size_t p = 0; p < P; ++p) out << "2 " << p + 1 << " \"" << t.patch_names[p] << "\"\n";
  for(std::size_t r = 0; r < R; ++r) out << "3 " << r + 100 << " \"" << t.region_names[r] << "\"\n";
  out << "$EndPhysicalNames\n$Entities\n0 0 " << P << " " << R << "\n";
  for(std::size_t p = 0; p < P; ++p) out << p + 1 << " 0 0 0 1 1 1 1 " << p + 1 << " 0\n";
  for(std::size_t r = 0; r < R; ++r) out << r + 1 << " 0 0 0 1 1 1 1 " << r + 100 << " 0\n";
  const std::size_t n = t.points.size();
  out << "$EndEntities\n$Nodes\n1 " << n << " 5 " << 2 * n + 3 << "\n3 1 0 " << n << "\n";
  for(std::size_t i = 0; i < n; ++i) out << 2 * i + 5 << "\n";
  for(const auto& q : t.points) out << q[0] << " " << q[1] << " " << q[2] << "\n";
  out << "$EndNodes\n$Elements\n" << P + R << " " << t.triangles.size() + t.tetrahedra.size() << " 1 "
      << t.triangles.size() + t.tetrahedra.size() << "\n";
  std::size_t id = 1;
  for(std::size_t p = 0; p < P; ++p) {
    std::vector<std::size_t> mine;
    for(std::size_t k = 0; k < t.triangles.size(); ++k) if(t.triangle_patch[k] == p) mine.push_back(k);
    out << "2 " << p + 1 << " 2 " << mine.size() << "\n";
    for(std::size_t k : mine) out << id++ << " " << 2 * t.triangles[k][0] + 5 << " " << 2 * t.triangles[k][1] + 5 << " " << 2 * t.triangles[k][2] + 5 << "\n";
  }
  for(std::size_t r = 0; r < R; ++r) {
    std::vector<std::size_t> mine;
    for(std::size_t k = 0; k < t.tetrahedra.size(); ++k) if(t.tetrahedron_region[k] == r) mine.push_back(k);
    out << "3 " << r + 1 << " 4 " << mine.size() << "\n";
    for(std::size_t k : mine) {
      out << id++;
      for(std::size_t v : t.tetrahedra[k]) out << " " << 2 * v + 5;
      out << "\n";
    }
  }
  out << "$EndElements\n";
}

// gmsh 4.1: the shared two-region mesh written in 4.1 reads back to the same dual.
void test_gmsh41(const fs::path& geometry, const fs::path& dir)
{
  PDM::Tetrahedral_mesh_3 v2, v4;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((geometry / "mergedChecks" / "mergedChecks.msh").string(), v2, error));
  write_gmsh41(v2, dir / "mergedChecks41.msh");
  const bool ok = PDM::IO::read_tetrahedral_mesh((dir / "mergedChecks41.msh").string(), v4, error);
  if(!ok) std::cerr << error << "\n";
  PDM3_CHECK(ok);
  PDM3_CHECK(v4.region_names == v2.region_names && v4.patch_names == v2.patch_names);
  PDM3_CHECK(v4.points == v2.points && v4.tetrahedron_region == v2.tetrahedron_region);
  PDM::Report r2, r4;
  const PDM::Polyhedral_mesh_3 a = check_dual(v2, 6.0, r2), b = check_dual(v4, 6.0, r4);
  PDM3_CHECK(a.number_of_cells == b.number_of_cells && a.faces.size() == b.faces.size());
  std::cout << "gmsh 4.1: " << b.number_of_cells << " cells, as from 2.2\n";
}

// A region of one tetrahedron inside another region, touching the boundary along an edge
// (found by fuzzing): the cell around it would pinch there; refused, not given out.
void test_pinched_cell(const fs::path& geometry)
{
  PDM::Tetrahedral_mesh_3 t;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((geometry / "octantCutSphereBlockMerge" / "octantCutSphereBlockMerge.msh").string(), t, error));
  const std::array<std::size_t, 4> tet = {{1148, 799, 1844, 2460}};
  auto it = std::find(t.tetrahedra.begin(), t.tetrahedra.end(), tet);
  PDM3_CHECK(it != t.tetrahedra.end());
  t.region_names.push_back("lonely");
  t.tetrahedron_region[std::size_t(it - t.tetrahedra.begin())] = t.region_names.size() - 1;
  try {
    PDM::polyhedral_dual_mesh_3(t);
    PDM3_CHECK(false);
  } catch(const std::runtime_error& e) {
    PDM3_CHECK(std::string(e.what()).find("not valid") != std::string::npos);
    std::cout << "pinched cell refused: " << e.what() << "\n";
  }
}

void expect_failure(const fs::path& path, const std::string& expected)
{
  PDM::Tetrahedral_mesh_3 t;
  std::string error;
  const bool ok = PDM::IO::read_tetrahedral_mesh(path.string(), t, error);
  if(ok || error.find(expected) == std::string::npos)
    std::cerr << path << ": expected an error with '" << expected << "', got " << (ok ? "success" : error) << "\n";
  PDM3_CHECK(!ok && error.find(expected) != std::string::npos);
  PDM3_CHECK(t.points.empty() && t.tetrahedra.empty());
}

void expect_dual_failure(const PDM::Tetrahedral_mesh_3& t, const std::string& expected)
{
  try {
    PDM::polyhedral_dual_mesh_3(t);
  } catch(const std::invalid_argument& e) {
    if(std::string(e.what()).find(expected) == std::string::npos) std::cerr << "got: " << e.what() << "\n";
    PDM3_CHECK(std::string(e.what()).find(expected) != std::string::npos);
    return;
  }
  std::cerr << "expected a failure with '" << expected << "'\n";
  PDM3_CHECK(false);
}

/// `content` written to dir/name is refused with a message containing `expected`.
void refused(const fs::path& dir, const std::string& name, const std::string& content, const std::string& expected)
{
  write_text(dir / name, content);
  expect_failure(dir / name, expected);
}

const char* one_tet_medit =
  "MeshVersionFormatted 2\nDimension 3\nVertices\n4\n0 0 0 1\n1 0 0 1\n0 1 0 1\n0 0 1 1\n"
  "Triangles\n1\n1 3 2 4\n";

// Broken files and meshes: a message naming the problem, nothing half read.
void test_bad_input(const fs::path& dir)
{
  refused(dir, "empty.mesh", "", "file is empty");
  refused(dir, "empty.msh", "", "file is empty");
  refused(dir, "points.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0 0 0 1\nEnd\n", "no tetrahedra");
  refused(dir, "text.msh", "hello\n", "not a gmsh mesh");
  expect_failure(dir / "missing.mesh", "cannot open");
  expect_failure(dir / "box.vtk", "unknown tetrahedral mesh extension");
  refused(dir, "range.mesh", std::string(one_tet_medit) + "Tetrahedra\n1\n1 2 3 5 1\nEnd\n", "refers to vertex 5");
  refused(dir, "nan.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\nnan 0 0 1\nEnd\n", "non-finite");
  refused(dir, "hex.mesh", std::string(one_tet_medit) + "Hexahedra\n0\nEnd\n", "only tetrahedral meshes");
  refused(dir, "huge.mesh", "MeshVersionFormatted 2\nDimension 3\nVertices\n99999999999\n", "cannot hold them");
  refused(dir, "word.mesh", std::string(one_tet_medit) + "Spheres\n1\n", "unknown section 'Spheres'");
  refused(dir, "bin.msh", "$MeshFormat\n2.2 1 8\n$EndMeshFormat\n", "binary gmsh");
  refused(dir, "v4.msh", "$MeshFormat\n4.0 0 8\n$EndMeshFormat\n", "2.2 and 4.1 are read");
  refused(dir, "param.msh", "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 1 1 1\n3 1 1 1\n1\n0 0 0 0.5\n$EndNodes\n",
          "parametric");
  refused(dir, "hexa.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n"
                               "1 5 2 1 1 1 1 1 1 1 1 1 1\n$EndElements\n", "element type 5");
  refused(dir, "unknown.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n1\n1 0 0 0\n$EndNodes\n$Elements\n1\n"
                                  "1 4 2 1 1 1 1 1 9\n$EndElements\n", "unknown node");
  refused(dir, "lonely.ele", "1 4 0\n1 1 2 3 4\n", "lonely.node");

  PDM::Tetrahedral_mesh_3 t;
  t.points = {{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{1, 1, 0}}, {{1, 1, 1}}};
  t.region_names = {"fluid"};
  expect_dual_failure(t, "no tetrahedra");
  t.tetrahedra = {{{0, 1, 2, 4}}};   // all four in z = 0
  t.tetrahedron_region = {0};
  expect_dual_failure(t, "flat");
  t.tetrahedra = {{{0, 1, 2, 3}}, {{0, 2, 1, 3}}};
  t.tetrahedron_region = {0, 0};
  expect_dual_failure(t, "are the same");
  t.points.push_back({{0.1, 0.1, 0.5}});
  t.points.push_back({{0, 0, -1}});
  t.tetrahedra = {{{0, 1, 2, 3}}, {{0, 1, 2, 6}}, {{0, 1, 2, 7}}};
  t.tetrahedron_region = {0, 0, 0};
  expect_dual_failure(t, "more than two tetrahedra");
  t.points.push_back({{-1, 0, 0}});
  t.points.push_back({{0, -1, 0}});
  t.points.push_back({{0, 0, -1}});
  t.tetrahedra = {{{0, 1, 2, 3}}, {{0, 8, 9, 10}}};   // touching at point 0 only
  t.tetrahedron_region = {0, 0};
  expect_dual_failure(t, "not a manifold");
  t.tetrahedra = {{{0, 1, 2, 3}}, {{0, 1, 2, 6}}};   // 3 and 6 on the same side of 0 1 2
  t.tetrahedron_region = {0, 0};
  expect_dual_failure(t, "overlap");
  t.tetrahedra = {{{0, 1, 2, 3}}};
  t.tetrahedron_region = {0};
  t.triangles = {{{1, 2, 5}}};
  t.triangle_patch = {0};
  t.patch_names = {"wall"};
  expect_dual_failure(t, "is not a face of any tetrahedron");
  // a listed triangle inside the region with a free edge: the cut of the cube seed
  PDM::Tetrahedral_mesh_3 cube;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((fs::path(__FILE__).parent_path() / "fuzz" / "seeds" / "cube.msh").string(), cube, error));
  PDM::Report report;
  check_dual(cube, 1.0, report);
  PDM3_CHECK(report.cells == 8);
  cube.triangles.push_back({{0, 1, 7}});   // the diagonal face (0,0,0) (1,0,0) (1,1,1)
  cube.triangle_patch.push_back(0);
  expect_dual_failure(cube, "does not separate it");
  t.triangles.clear();
  t.triangle_patch.clear();
  t.points[5][0] = std::nan("");
  expect_dual_failure(t, "not a finite number");
}

// A fin floating in the box (the square x = 0.5, 0.25 <= y, z <= 0.75), inserted into
// TetGen's tetrahedralization as an internal facet: the cells of the vertices inside it
// are cut in two along it, those of its free edges healed (whole). The faces on the plane
// x = 0.5 separate cells on its two sides and cover at most the fin; a fin triangle that is
// no face of two tetrahedra of one region is refused by name.
void test_floating_fin(const fs::path& geometry, const fs::path& dir)
{
  PDM::Triangle_surface_3 box;
  std::string error;
  PDM3_CHECK(PDM::IO::read_triangle_surface((geometry / "box" / "box.off").string(), box, error));
  const std::size_t S = box.points.size();
  PDM::internal::Concave_strips_3 fin;
  fin.tips = {{{0.5, 0.25, 0.25}}, {{0.5, 0.75, 0.25}}, {{0.5, 0.75, 0.75}}, {{0.5, 0.25, 0.75}}};
  fin.triangles = {{{S, S + 1, S + 2}}, {{S, S + 2, S + 3}}};
  const PDM::Tetrahedral_mesh_3 t = PDM::internal::tetrahedralize_with_strips(box, fin, 0.08, "fluid");
  PDM3_CHECK(t.fin_triangles.size() > 2);   // refined by TetGen
  PDM::Report r;
  const PDM::Polyhedral_mesh_3 m = check_dual(t, 1.0, r);
  PDM3_CHECK(r.cut_sites > 0 && r.healed_sites >= 4);
  PDM3_CHECK(m.number_of_cells == t.points.size() + r.cut_sites);   // two cells per vertex inside the fin
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  std::vector<std::array<double, 3> > centre(m.number_of_cells, {{0, 0, 0}});
  std::vector<double> count(m.number_of_cells, 0);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(std::size_t c : {m.owner[f], f < m.neighbour.size() ? m.neighbour[f] : m.owner[f]})
      for(std::size_t p : m.faces[f]) {
        for(int k = 0; k < 3; ++k) centre[c][std::size_t(k)] += m.points[p][std::size_t(k)];
        ++count[c];
      }
  double on_fin = 0;
  for(std::size_t f = 0; f < m.neighbour.size(); ++f) {
    bool in_plane = true;
    for(std::size_t p : m.faces[f]) in_plane = in_plane && m.points[p][0] == 0.5;
    if(!in_plane) continue;
    const double xo = centre[m.owner[f]][0] / count[m.owner[f]], xn = centre[m.neighbour[f]][0] / count[m.neighbour[f]];
    PDM3_CHECK((xo - 0.5) * (xn - 0.5) < 0);
    double a[3] = {0, 0, 0};   // area vector of the polygon
    const auto& F = m.faces[f];
    for(std::size_t i = 0; i < F.size(); ++i) {
      const auto& u = m.points[F[i]], &w = m.points[F[(i + 1) % F.size()]];
      a[0] += u[1] * w[2] - u[2] * w[1];
    }
    on_fin += 0.5 * std::abs(a[0]);
  }
  std::cout << "floating fin: " << m.number_of_cells << " cells, " << r.cut_sites << " vertices cut, " << r.healed_sites
            << " healed, faces on the fin " << on_fin << " of its 0.25, max non-orthogonality " << q.max_non_orthogonality << "\n";
  PDM3_CHECK(on_fin > 0.05 && on_fin < 0.25);
  std::string problem;
  PDM3_CHECK(PDM::IO::write_openfoam((dir / "floatingFin").string(), m, true, problem));
  run_check_mesh(dir / "floatingFin", m.number_of_cells);
  PDM::Tetrahedral_mesh_3 bad = t;
  bad.fin_triangles.push_back(bad.triangles[0]);   // on the boundary
  expect_dual_failure(bad, "is not a face between two tetrahedra of one region");
  bad.fin_triangles.back() = {{0, 0, 1}};
  expect_dual_failure(bad, "is not a face of any tetrahedron");
}

int main(int argc, char** argv)
{
  std::random_device device;
  const fs::path dir = fs::temp_directory_path() / ("pdm3_test_tets_" + std::to_string(device()));
  fs::create_directories(dir);
  test_bad_input(dir);
  if(argc > 1) {
    test_shared_meshes(argv[1], dir);
    test_delaunay_mesh(argv[1]);
    test_tetgen_files(argv[1], dir);
    test_gmsh41(argv[1], dir);
    test_pinched_cell(argv[1]);
    test_floating_fin(argv[1], dir);
  }
  else std::cout << "no geometry directory given: shared geometry tests skipped\n";
  std::error_code ec;
  fs::remove_all(dir, ec);
  std::cout << "test_tetrahedral_dual: all checks passed\n";
  return EXIT_SUCCESS;
}
