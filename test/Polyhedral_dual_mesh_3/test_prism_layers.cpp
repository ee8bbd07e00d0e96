// Polygonal prism layers (the paper's Procedure I): the layers' inner surface, the layer
// cells as prisms over the walls' faces, the volume of the whole, the first layer's
// thickness, the coverage, the cellZone, checkMesh; the patches that get layers, and the
// models refused.
// Usage: test_prism_layers SHARED_GEOMETRY_DIR

#include <CGAL/Polyhedral_dual_mesh_3/mesh_with_prism_layers.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>

#include "test_utilities.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

namespace {

std::string geometry;

PDM::Triangle_surface_3 read_model(const std::string& name, const std::string& ext = "stl")
{
  PDM::Triangle_surface_3 s;
  std::string error;
  const std::string path = geometry + "/" + name + "/" + name + "." + ext;
  if(!PDM::IO::read_triangle_surface(path, s, error)) std::cerr << error << "\n";
  PDM3_CHECK(!s.triangles.empty());
  return s;
}

// Every layer cell is a prism over its polygon: as many faces as the polygon has sides, plus
// its two caps; its region is its core cell's. The layers' cells are the cellZone.
void check_prisms(const PDM::Polyhedral_mesh_3& m, std::size_t layer_cells)
{
  const PDM::internal::Faces_of_cells of(m);
  const std::size_t first = m.number_of_cells - layer_cells;
  PDM3_CHECK(m.cell_zones.size() == 1 && m.cell_zones[0].name == "layers");
  PDM3_CHECK(m.cell_zones[0].cells.size() == layer_cells && m.cell_zones[0].cells.front() == first);
  for(std::size_t c = first; c < m.number_of_cells; ++c) {
    std::size_t quads = 0, caps = 0, sides = 0;
    for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) {
      const std::size_t n = m.faces[of.face[k]].size();
      if(n == 4) ++quads;
      else { ++caps; sides = n; }
    }
    // a quadrilateral polygon makes a hexahedron: six quadrilaterals
    PDM3_CHECK((caps == 2 && quads == sides) || (caps == 0 && quads == 6));
  }
}

// The mesh with layers of a model: closed and conforming, no inverted cell or face, the
// volume of the surface, every layered wall covered, the first layer `first` thick where
// not shrunk; with checkMesh.
PDM::Polyhedral_mesh_3 check_layers(const std::string& name, std::size_t layers, double first, double volume_tolerance,
                                    bool planar_core, const std::string& case_name,
                                    PDM::Prism_layer_statistics* statistics = nullptr)
{
  const PDM::Triangle_surface_3 s = read_model(name);
  PDM::Prism_layer_parameters p;
  p.layers = layers;
  p.first_thickness = first;
  PDM::Prism_layer_statistics stats;
  PDM::Report report;
  const PDM::Polyhedral_mesh_3 m =
    PDM::polyhedral_dual_mesh_with_prism_layers_3(s, p, CGAL::parameters::report(report), &stats);
  std::string problem;
  PDM3_CHECK(PDM::check_mesh_topology(m, problem));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  const double volume = PDM::enclosed_volume(s);
  std::cout << name << ", " << layers << " layers: " << m.number_of_cells << " cells, " << stats.layer_cells
            << " in the layers on " << stats.wall_faces << " wall faces; volume error "
            << std::abs(q.total_volume - volume) / volume << "; first layer " << stats.min_first_thickness << " to "
            << stats.max_first_thickness << " (" << first << " asked), " << stats.shrunk_faces << " faces shrunk\n";
  PDM3_CHECK(stats.planar_core == planar_core);
  PDM3_CHECK(stats.layer_cells == layers * stats.wall_faces);
  PDM3_CHECK(q.negative_volume_cells == 0 && q.wrongly_oriented_faces == 0 && q.non_closed_cells == 0);
  PDM3_CHECK(std::abs(q.total_volume - volume) <= volume_tolerance * volume);
  PDM3_CHECK(std::abs(report.domain_volume - volume) <= 1e-12 * volume);
  for(double c : stats.coverage) PDM3_CHECK(std::abs(c - 1) < 1e-12);
  check_prisms(m, stats.layer_cells);
  // the first layer is as thick as asked on every face that did not have to shrink
  PDM3_CHECK(stats.max_first_thickness <= 1.05 * first);
  PDM3_CHECK(stats.min_first_thickness >= 0.95 * first || stats.shrunk_faces > 0);
  // planar: exact; curved: along sharp edges the layers follow the mean normal, thinner
  PDM3_CHECK(planar_core ? stats.shrunk_faces == 0 : stats.shrunk_faces <= stats.wall_faces / 6);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("pdm3_layers_" + case_name);
  std::string error;
  PDM3_CHECK(PDM::IO::write_openfoam(dir.string(), m, true, error));
  PDM3_CHECK(read_text(dir / "constant" / "polyMesh" / "cellZones").find("layers") != std::string::npos);
  run_check_mesh(dir, m.number_of_cells);
  std::filesystem::remove_all(dir);
  if(statistics) *statistics = stats;
  return m;
}

// The planar pipeline's core is exact: the layers' planes are the walls' moved by the
// thicknesses, so the first layer is exactly as thick everywhere and the volume is exact.
void test_planar_models()
{
  check_layers("box", 5, 0.003, 1e-12, true, "box5");
  const PDM::Polyhedral_mesh_3 m = check_layers("cavityClipped", 10, 0.001, 1e-12, true, "cavity10");
  PDM3_CHECK(PDM::compute_mesh_quality(m).concave_cells <= 5);   // where the layers turn round the concave edge

  // layers thicker than the walls' triangles (a first layer of 0.2 H, 1.5 H in all, on
  // walls of triangles about H / 2): mitred alone, the triangles next to the edges would
  // turn over; the move fans out, and the layers keep their thickness on every face
  const double h = PDM::internal::default_size(read_model("box"));
  for(const char* name : {"box", "cavityClipped"}) {
    PDM::Prism_layer_statistics stats;
    check_layers(name, 5, 0.2 * h, 1e-12, true, std::string(name) + "_thick", &stats);
    PDM3_CHECK(stats.fanned_points > 0 && stats.shrunk_points == 0);
  }
}

// A curved model: the walls remeshed, the core the dual of a TetGen mesh of the inner surface.
void test_curved_model()
{
  check_layers("octantCutSphere", 5, 0.004, 2e-3, false, "octant5");

  // mergedPipes at the default first layer: the TetGen core's faces that checkMesh would
  // reject, where flattening does not help, merge a cell into a neighbour (4 merges: from
  // 4 face pyramids and 3 skewed faces to 1 face pyramid); no point moves, so the volume
  // and the boundary stay
  PDM::Prism_layer_parameters p;
  p.layers = 5;
  PDM::Report report;
  PDM::Prism_layer_statistics stats;
  const PDM::Triangle_surface_3 pipes = read_model("mergedPipes");
  const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_with_prism_layers_3(pipes, p, CGAL::parameters::report(report), &stats);
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  const double volume = PDM::enclosed_volume(pipes);
  std::cout << "mergedPipes, 5 layers, default first layer: " << report.merged_cells << " core cells merged, "
            << q.wrongly_oriented_faces << " faces inside out, max skewness " << q.max_skewness << "\n";
  std::string problem;
  PDM3_CHECK(PDM::check_mesh_topology(m, problem));
  PDM3_CHECK(report.merged_cells > 0 && q.wrongly_oriented_faces <= 1 && q.max_skewness < 4);
  PDM3_CHECK(std::abs(q.total_volume - volume) <= 5e-3 * volume);
  for(double c : stats.coverage) PDM3_CHECK(std::abs(c - 1) < 1e-12);
}

// Which patches get layers, and the models and parameters refused.
void test_patches_and_refusals()
{
  const PDM::Triangle_surface_3 pipes = read_model("mergedPipes");
  PDM::Prism_layer_parameters p;
  const std::vector<char> layered = PDM::layered_patches(pipes, p);
  for(std::size_t i = 0; i < pipes.patch_names.size(); ++i) {
    const std::string& n = pipes.patch_names[i];
    PDM3_CHECK(bool(layered[i]) == (n != "inlet" && n != "outlet"));
  }
  p.patches = {"walls"};
  const std::vector<char> walls_only = PDM::layered_patches(pipes, p);
  for(std::size_t i = 0; i < pipes.patch_names.size(); ++i) PDM3_CHECK(bool(walls_only[i]) == (pipes.patch_names[i] == "walls"));
  p.patches = {"nowhere"};
  bool refused = false;
  try { PDM::layered_patches(pipes, p); } catch(const std::invalid_argument& e) { refused = std::string(e.what()).find("nowhere") != std::string::npos; }
  PDM3_CHECK(refused);

  // several regions: refused by name
  p.patches.clear();
  p.layers = 5;
  p.first_thickness = 0.01;
  refused = false;
  try { PDM::prism_layer_core_surface(read_model("mergedChecks"), p); }
  catch(const std::invalid_argument& e) { refused = std::string(e.what()).find("regions") != std::string::npos; }
  PDM3_CHECK(refused);

  // impossible parameters
  p.first_thickness = 0.01;
  p.growth = 0.5;
  refused = false;
  try { PDM::polyhedral_dual_mesh_with_prism_layers_3(read_model("box"), p); }
  catch(const std::invalid_argument& e) { refused = std::string(e.what()).find("growth") != std::string::npos; }
  PDM3_CHECK(refused);
}

} // namespace

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: test_prism_layers SHARED_GEOMETRY_DIR\n";
    return EXIT_FAILURE;
  }
  geometry = argv[1];
  test_patches_and_refusals();
  test_planar_models();
  test_curved_model();
  std::cout << "test_prism_layers: all checks passed\n";
  return EXIT_SUCCESS;
}
