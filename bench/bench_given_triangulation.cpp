// Benchmark: a user's Delaunay triangulation of N random points in a planar model, meshed
// by polyhedral_dual_mesh_3(surface, dt): the copy adopted (only the boundary sample
// inserted, the points too near the boundary removed), against the same points given as
// CGAL::parameters::interior_points() (triangulated anew), in the same run. The dual must be the same.
// usage: bench_given_triangulation SURFACE [--threads T] N [N...]
#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/point_generators_3.h>

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
typedef CGAL::Epick K;

int main(int argc, char** argv)
{
  if(argc < 3) { std::cerr << "usage: bench_given_triangulation SURFACE [--threads T] N [N...]\n"; return 2; }
  PDM::Triangle_surface_3 s;
  std::string err;
  if(!PDM::IO::read_triangle_surface(argv[1], s, err)) { std::cerr << err << "\n"; return 1; }
  CGAL::Bbox_3 box;
  for(const auto& p : s.points) box += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
  int threads = 1, first = 2;
  if(std::string(argv[2]) == "--threads" && argc > 4) { threads = std::atoi(argv[3]); first = 4; }
  std::cout << "threads " << threads << "\nN sites cells | user's Delaunay s | adopted: total s, delaunay phase s, inserted, removed | "
               "anew: total s, delaunay phase s | ratio adopted/anew (total, delaunay phase)\n";
  for(int i = first; i < argc; ++i) {
    const std::size_t n = std::strtoul(argv[i], nullptr, 10);
    CGAL::Random random(42);
    std::vector<K::Point_3> points;
    points.reserve(n);
    for(std::size_t k = 0; k < n; ++k)
      points.emplace_back(random.get_double(box.xmin(), box.xmax()), random.get_double(box.ymin(), box.ymax()),
                          random.get_double(box.zmin(), box.zmax()));
    CGAL::Real_timer t;
    t.start();
    const CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
    const double t_user = t.time();
    const double volume = (box.xmax() - box.xmin()) * (box.ymax() - box.ymin()) * (box.zmax() - box.zmin());
    const double size = std::cbrt(volume / double(n));      // the boundary sample as dense as the points
    PDM::Report ra, rn;
    t.reset();
    const PDM::Polyhedral_mesh_3 adopted =
        PDM::polyhedral_dual_mesh_3(s, dt, CGAL::parameters::target_cell_size(size).number_of_threads(threads).report(ra));
    const double t_adopted = t.time();
    t.reset();
    const PDM::Polyhedral_mesh_3 anew = PDM::polyhedral_dual_mesh_3(
        s, CGAL::parameters::target_cell_size(size).number_of_threads(threads).interior_points(points).report(rn));
    const double t_anew = t.time();
    if(!ra.given_triangulation_used || adopted.number_of_cells != anew.number_of_cells
       || adopted.faces.size() != anew.faces.size()) {
      std::cerr << "error: the adopted triangulation gives another mesh (or was not adopted)\n";
      return 1;
    }
    std::cout << std::fixed << std::setprecision(2) << n << " " << ra.sites << " " << ra.cells << " | " << t_user << " | "
              << t_adopted << " " << ra.time_delaunay << " " << ra.sites_inserted << " " << ra.vertices_removed << " | "
              << t_anew << " " << rn.time_delaunay << " | " << t_adopted / t_anew << " "
              << ra.time_delaunay / rn.time_delaunay << "\n" << std::defaultfloat;
  }
  return 0;
}
