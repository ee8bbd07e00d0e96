// The polyhedral dual of make_mesh_3's output: a polyhedral domain with its sharp
// features protected, meshed by Mesh_3, then dualized by Polyhedral_dual_mesh_3 (the
// power diagram of Mesh_3's weighted vertices, where it fits) and written for OpenFOAM.
//
//   dual_of_mesh_3 model.off [size] [case_dir]
//
// size: Mesh_3's edge, facet and cell size, as a fraction of the bounding-box diagonal
// (default 0.05).
// Exit status 1 if the dual is not a valid mesh (closed, conforming cells).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/Polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_mesh_domain_with_features_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Random.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Surface;
typedef CGAL::Polyhedral_mesh_domain_with_features_3<K, Surface> Domain;
typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain::Corner_index, Domain::Curve_index> C3t3;
typedef CGAL::Mesh_criteria_3<Tr> Criteria;
namespace params = CGAL::parameters;
namespace PDM = CGAL::Polyhedral_dual_meshes_3;

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: " << argv[0] << " model.off [size] [case_dir]\n";
    return EXIT_FAILURE;
  }
  const std::string input = argv[1];
  Surface surface;
  if(!CGAL::IO::read_polygon_mesh(input, surface) || surface.is_empty() || !CGAL::is_closed(surface)) {
    std::cerr << "error: cannot read a closed surface from " << input << "\n";
    return EXIT_FAILURE;
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(surface);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin())
                                    + CGAL::square(box.zmax() - box.zmin()));
  const double size = (argc > 2 ? std::atof(argv[2]) : 0.05) * diagonal;
  if(!(size > 0)) {
    std::cerr << "error: the size must be a positive fraction of the diagonal\n";
    return EXIT_FAILURE;
  }

  CGAL::get_default_random() = CGAL::Random(0);   // Mesh_3's random choices: the same mesh every run
  Domain domain(surface);
  domain.detect_features(60);       // sharp edges: dihedral angle below 120 degrees
  const Criteria criteria(params::edge_size = size, params::facet_angle = 25, params::facet_size = size,
                          params::facet_distance = size / 10, params::cell_radius_edge_ratio = 3,
                          params::cell_size = size);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria);     // with sliver perturbation and exudation
  std::cout << "make_mesh_3: " << c3t3.number_of_cells_in_complex() << " tetrahedra, "
            << c3t3.number_of_facets_in_complex() << " surface triangles\n";

  PDM::Report report;
  const CGAL::Polyhedral_dual_mesh_3<K> dual(c3t3, CGAL::parameters::report(report));   // one cell per vertex
  std::string problem;
  if(!dual.is_valid(&problem, false)) {                  // closed and conforming (convexity not required)
    std::cerr << "error: the dual is not valid: " << problem << "\n";
    return EXIT_FAILURE;
  }
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(dual);
  std::cout << "dual: " << dual.number_of_cells() << " cells, " << dual.number_of_faces() << " faces, "
            << dual.number_of_patches() << " patches, volume " << q.total_volume << ", max non-orthogonality "
            << q.max_non_orthogonality << ", max skewness " << q.max_skewness << ", built in "
            << report.time_classify + report.time_cells << " s\n"
            << "power diagram: " << report.orthocentres << " of " << report.tetrahedra
            << " tetrahedra have their orthocentre as dual vertex, the others their centroid; "
            << report.flattened_faces << " faces flattened\n";
  if(argc > 3) {
    std::string error;
    if(!PDM::IO::write_openfoam(argv[3], dual, true, error)) {
      std::cerr << "error: " << error << "\n";
      return EXIT_FAILURE;
    }
    std::cout << "written to " << argv[3] << "\n";
  }
  return EXIT_SUCCESS;
}
