// Benchmark: the box meshed at growing sizes; time per phase and, in the same run,
// CGAL's Delaunay_triangulation_3 alone on the same sites (the baseline).
#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Real_timer.h>

#include <iomanip>
#include <iostream>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

int main(int argc, char** argv)
{
  if(argc < 3) { std::cerr << "usage: bench_box SURFACE H [H...]\n"; return 2; }
  PDM::Triangle_surface_3 s;
  std::string err;
  if(!PDM::IO::read_triangle_surface(argv[1], s, err)) { std::cerr << err << "\n"; return 1; }
  std::cout << "H cells sites classify sample delaunay cospherical cells+cuts assemble total ratio(cospherical+cells+assemble)/delaunay\n";
  for(int i = 2; i < argc; ++i) {
    PDM::Options o;
    o.size = std::atof(argv[i]);
    PDM::Report r;
    CGAL::Real_timer total;
    total.start();
    PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(s, o, &r);
    total.stop();
    std::cout << o.size << " " << r.cells << " " << r.sites << std::fixed << std::setprecision(2) << " " << r.time_classify
              << " " << r.time_sample << " " << r.time_delaunay << " " << r.time_cospherical << " " << r.time_cells << " "
              << r.time_assemble << " " << total.time() << " "
              << (r.time_cospherical + r.time_cells + r.time_assemble) / r.time_delaunay << "\n" << std::defaultfloat;
    (void)m;
  }
  return 0;
}
