// Benchmark: the box meshed at growing sizes; time and peak memory per phase and,
// in the same run, CGAL's Delaunay_triangulation_3 of the sites (the baseline: the
// pipeline's own "delaunay" phase is exactly that triangulation).
// usage: bench_box SURFACE [--threads N] H [H...]
#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Real_timer.h>

#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

// Peak resident memory of the process so far (MB), from /proc/self/status.
static double peak_mb()
{
  std::ifstream in("/proc/self/status");
  std::string line;
  while(std::getline(in, line))
    if(line.compare(0, 6, "VmHWM:") == 0) return std::atof(line.c_str() + 6) / 1024;
  return 0;
}

// the peak memory when each phase starts (a PolyhedralDualMeshVisitor_3)
struct Peak_memory_visitor
{
  std::map<std::string, double> peak;
  void progress(const std::string& phase, double f) { if(f == 0 && !peak.count(phase)) peak[phase] = peak_mb(); }
};

int main(int argc, char** argv)
{
  if(argc < 3) { std::cerr << "usage: bench_box SURFACE [--threads N] H [H...]\n"; return 2; }
  PDM::Triangle_surface_3 s;
  std::string err;
  if(!PDM::IO::read_triangle_surface(argv[1], s, err)) { std::cerr << err << "\n"; return 1; }
  int threads = 1;
  int first = 2;
  if(std::string(argv[2]) == "--threads" && argc > 4) { threads = std::atoi(argv[3]); first = 4; }
  std::cout << "threads " << threads << "\n"
            << "H cells sites classify sample delaunay cospherical cells+cuts assemble total "
               "ratio(cospherical+cells+assemble)/delaunay | peak MB after: sample delaunay cells assemble\n";
  for(int i = first; i < argc; ++i) {
    const double size = std::atof(argv[i]);
    Peak_memory_visitor visitor;      // peak memory when each phase starts
    PDM::Report r;
    CGAL::Real_timer total;
    total.start();
    PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(
        s, CGAL::parameters::target_cell_size(size).number_of_threads(threads).visitor(std::ref(visitor)).report(r));
    std::map<std::string, double>& peak = visitor.peak;
    total.stop();
    const double end = peak_mb();
    std::cout << std::setprecision(6) << size << " " << r.cells << " " << r.sites << std::fixed << std::setprecision(2) << " " << r.time_classify
              << " " << r.time_sample << " " << r.time_delaunay << " " << r.time_cospherical << " " << r.time_cells << " "
              << r.time_assemble << " " << total.time() << " "
              << (r.time_cospherical + r.time_cells + r.time_assemble) / r.time_delaunay << " | " << std::setprecision(0)
              << peak["delaunay"] << " " << peak["cells"] << " " << peak["assemble"] << " " << end << "\n" << std::defaultfloat;
    (void)m;
  }
  return 0;
}
