// Benchmark baseline for bench/large_surface.sh: how the crust pipeline finds the regions of
// a surface that bounds one solid, timed both ways on the same surface, same run:
//   - TetGen's tetrahedralization of the surface (Background_mesh_3::build(), what the crust
//     pipeline did for every model before, and still does for several regions);
//   - Solid_shell_3 (Background_mesh_3::build(false, H)), the grid of boxes.
// Then both locate the same N^3 lattice points of the bounding box, and the answers must agree.
// usage: bench_regions SURFACE H [N]
// prints: triangles T tetgen S shell S points P inside I agree yes|no   (seconds)
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>

#include <CGAL/Real_timer.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

int main(int argc, char** argv)
{
  if(argc < 3) { std::cerr << "usage: bench_regions SURFACE H [N]\n"; return 2; }
  PDM::Triangle_surface_3 s;
  std::string error;
  if(!PDM::IO::read_triangle_surface(argv[1], s, error)) { std::cerr << error << "\n"; return 1; }
  const double h = std::atof(argv[2]);
  const int n = argc > 3 ? std::atoi(argv[3]) : 100;
  CGAL::Real_timer t;
  t.start();
  PDM::internal::Background_mesh_3 tets(s);
  tets.build();
  const double t_tetgen = t.time();
  t.reset();
  PDM::internal::Background_mesh_3 shell(s);
  shell.build(false, h);
  const double t_shell = t.time();
  if(!shell.without_tetrahedra()) { std::cerr << "the surface does not bound one solid\n"; return 1; }
  CGAL::Bbox_3 box;
  for(const auto& p : s.points) box += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
  std::size_t inside = 0, disagree = 0;
  for(int i = 0; i < n; ++i) for(int j = 0; j < n; ++j) for(int k = 0; k < n; ++k) {
    const std::array<double, 3> p{{box.xmin() + (i + 0.5) * (box.xmax() - box.xmin()) / n,
                                   box.ymin() + (j + 0.5) * (box.ymax() - box.ymin()) / n,
                                   box.zmin() + (k + 0.5) * (box.zmax() - box.zmin()) / n}};
    const int r = tets.region_of(p);
    inside += (r >= 0);
    disagree += (r != shell.region_of(p));
  }
  std::cout << "triangles " << s.triangles.size() << " tetgen " << t_tetgen << " shell " << t_shell
            << " points " << std::size_t(n) * n * n << " inside " << inside << " agree " << (disagree == 0 ? "yes" : "no") << "\n";
  return disagree == 0 ? 0 : 1;
}
