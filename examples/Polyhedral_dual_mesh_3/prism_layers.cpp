// Polygonal prism layers on the walls of a model (the paper's Procedure I), written as an
// OpenFOAM case: the core meshed on the walls moved inward, its boundary polygons extruded
// down to the walls in N layers growing by R from a first layer of thickness T.
// Usage: prism_layers [surface] [layers] [first_thickness] [growth] [case_dir]
#include <CGAL/Polyhedral_dual_mesh_3/mesh_with_prism_layers.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "../shared/geometry/cavityClipped/cavityClipped.stl";
  PDM::Triangle_surface_3 surface;
  std::string error;
  if(!PDM::IO::read_triangle_surface(input, surface, error)) { std::cerr << error << "\n"; return 1; }

  PDM::Prism_layer_parameters layers;
  layers.layers = argc > 2 ? std::size_t(std::atoi(argv[2])) : 5;
  layers.first_thickness = argc > 3 ? std::atof(argv[3]) : 0.002;
  layers.growth = argc > 4 ? std::atof(argv[4]) : 1.2;
  // layers.patches = {"walls"};   // else every patch but inlets, outlets, far fields and symmetry planes

  PDM::Prism_layer_statistics stats;
  const PDM::Polyhedral_mesh_3 mesh = PDM::polyhedral_dual_mesh_with_prism_layers_3(
      surface, layers, CGAL::parameters::target_cell_size(0.1), &stats);

  const PDM::Mesh_quality q = PDM::compute_mesh_quality(mesh);
  std::cout << mesh.number_of_cells << " cells, " << stats.layer_cells << " in " << layers.layers << " layers over "
            << stats.wall_faces << " wall faces; first layer " << stats.min_first_thickness << " to "
            << stats.max_first_thickness << " thick; max non-orthogonality " << q.max_non_orthogonality
            << " deg; volume " << q.total_volume << " of " << PDM::enclosed_volume(surface) << "\n";
  if(argc > 5 && !PDM::IO::write_openfoam(argv[5], mesh, false, error)) { std::cerr << error << "\n"; return 1; }
  return 0;
}
