// The dual of a model (a closed triangle surface, or a tetrahedral mesh: Medit .mesh,
// gmsh .msh, TetGen .ele) as a CGAL::Polyhedral_dual_mesh_3, clipped on a symmetry plane
// (a tetrahedral mesh's tetrahedra are clipped and their dual taken again) and written as
// an OpenFOAM case.
//
// Usage: half_model INPUT [A B C D [CASE_DIR]]
//   keeps A x + B y + C z + D < 0 (default: y < 0); the cut faces form the patch symmetry.

#include <CGAL/Polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Polyhedral_dual_mesh_3<K> Dual_mesh;

int main(int argc, char** argv)
{
  if(argc != 2 && argc != 6 && argc != 7) {
    std::cerr << "usage: half_model INPUT [A B C D [CASE_DIR]]\n";
    return EXIT_FAILURE;
  }
  const std::string input = argv[1], output = argc == 7 ? argv[6] : "half_model_case";
  const K::Plane_3 plane = argc >= 6 ? K::Plane_3(std::atof(argv[2]), std::atof(argv[3]), std::atof(argv[4]), std::atof(argv[5]))
                                     : K::Plane_3(0, 1, 0, 0);
  std::string error;
  Dual_mesh mesh;
  try {
    if(PDM::IO::is_tetrahedral_mesh_file(input)) {
      PDM::Tetrahedral_mesh_3 tets;
      if(!PDM::IO::read_tetrahedral_mesh(input, tets, error)) { std::cerr << error << "\n"; return EXIT_FAILURE; }
      mesh = Dual_mesh(tets);                 // Algorithm I: one cell per vertex
    } else {
      PDM::Triangle_surface_3 surface;
      if(!PDM::IO::read_triangle_surface(input, surface, error)) { std::cerr << error << "\n"; return EXIT_FAILURE; }
      mesh = Dual_mesh(surface);              // sampled, Delaunay, dual, cut along concave edges
    }
    const PDM::Clip_statistics cut = mesh.clip(plane, "symmetry");
    if(cut.tetrahedra.kept_tetrahedra > 0)   // a tetrahedral primal: its tetrahedra are clipped, the dual taken again
      std::cout << cut.tetrahedra.cut_tetrahedra << " tetrahedra cut by the plane, " << cut.tetrahedra.removed_tetrahedra
                << " removed, " << cut.tetrahedra.snapped_points << " points snapped onto it\n";
    else
      std::cout << cut.cut_cells << " cells cut by the plane, " << cut.removed_cells << " removed\n";
  } catch(const std::exception& e) {
    std::cerr << "half_model: " << e.what() << "\n";
    return EXIT_FAILURE;
  }

  std::size_t faces = 0;                      // the handles: the faces of every cell
  for(Dual_mesh::Cell_index c : mesh.cells()) faces += std::distance(mesh.faces(c).begin(), mesh.faces(c).end());
  std::string problem;
  const bool valid = mesh.is_valid(&problem, false);   // closed and conforming (convex: is_valid(&problem))
  std::cout << mesh.number_of_cells() << " cells, " << faces << " cell faces, " << mesh.number_of_non_convex_cells()
            << " not convex; " << (valid ? "valid" : "not valid: " + problem) << "\n";
  PDM::print_mesh_quality(std::cout, PDM::compute_mesh_quality(mesh), mesh.openfoam_arrays());
  if(!valid || !PDM::IO::write_openfoam(output, mesh, false, error)) {
    std::cerr << "half_model: " << (valid ? error : problem) << "\n";
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << "\n";
  return EXIT_SUCCESS;
}
