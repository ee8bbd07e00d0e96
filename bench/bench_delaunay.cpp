// Benchmark baseline: CGAL's Delaunay_triangulation_3 of the points of a file, timed
// alone, as a CGAL user would triangulate them (Epick, insertion of the whole range,
// which spatially sorts it), once sequentially and, with TBB, once with the parallel
// triangulation (Parallel_tag, a lock grid over the bounding box) on N threads.
// usage: bench_delaunay FILE.xyz [THREADS]
// prints: points P tetrahedra T sequential S [parallel N S]   (seconds)
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_points.h>

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#endif

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main(int argc, char** argv)
{
  if(argc < 2) { std::cerr << "usage: bench_delaunay FILE.xyz [THREADS]\n"; return 2; }
  std::vector<std::array<double, 3> > xyz;
  std::string error;
  if(!CGAL::Polyhedral_dual_meshes_3::IO::read_points(argv[1], xyz, error)) { std::cerr << error << "\n"; return 1; }
  std::vector<K::Point_3> points;
  points.reserve(xyz.size());
  for(const auto& p : xyz) points.emplace_back(p[0], p[1], p[2]);
  CGAL::Bbox_3 box;
  for(const auto& p : points) box += p.bbox();
  std::cout << "points " << points.size();
  {
    CGAL::Real_timer t;
    t.start();
    CGAL::Delaunay_triangulation_3<K> dt(points.begin(), points.end());
    t.stop();
    std::cout << " tetrahedra " << dt.number_of_finite_cells() << " sequential " << t.time();
  }
#ifdef CGAL_LINKED_WITH_TBB
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  if(threads > 1) {
    tbb::global_control control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
    typedef CGAL::Triangulation_data_structure_3<CGAL::Triangulation_vertex_base_3<K>,
                                                 CGAL::Delaunay_triangulation_cell_base_3<K>, CGAL::Parallel_tag> Tds;
    typedef CGAL::Delaunay_triangulation_3<K, Tds> Parallel_dt;
    CGAL::Real_timer t;
    t.start();
    Parallel_dt::Lock_data_structure locks(box, 50);
    Parallel_dt dt(points.begin(), points.end(), &locks);
    t.stop();
    std::cout << " parallel " << threads << " " << t.time();
  }
#endif
  std::cout << "\n";
  return 0;
}
