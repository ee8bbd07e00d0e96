// The polyhedral dual mesh of a closed triangle surface, written as an OpenFOAM case.
// Usage: dual_of_surface [surface.stl|.off|.obj|.smesh] [size] [case_dir]
#include <CGAL/polyhedral_dual_mesh_3.h>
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

  const double size = argc > 2 ? std::atof(argv[2]) : 0.1;     // target cell size H
  PDM::Report report;
  const PDM::Polyhedral_mesh_3 mesh =
      PDM::polyhedral_dual_mesh_3(surface, CGAL::parameters::target_cell_size(size).report(report));

  const PDM::Mesh_quality q = PDM::compute_mesh_quality(mesh);
  std::cout << mesh.number_of_cells << " cells (" << report.concave_edges << " concave model edges, "
            << (report.general_pipeline ? "general" : "planar") << " pipeline), max non-orthogonality "
            << q.max_non_orthogonality << " deg, " << q.concave_cells << " concave cells\n";
  if(argc > 3 && !PDM::IO::write_openfoam(argv[3], mesh, false, error)) { std::cerr << error << "\n"; return 1; }
  return 0;
}
