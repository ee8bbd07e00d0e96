// Curved surfaces and several regions (the crust pipeline, chosen automatically): the
// mesh of a model whose internal surface separates two regions, with the volume of each
// region (cellZone) and the area of each internal surface (faceZone).
// Usage: curved_and_regions [surface] [size]
#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
typedef std::array<double, 3> Vec;

// Area vector and centre of a polygon (fan from its first point).
static void face_geometry(const PDM::Polyhedral_mesh_3& m, const std::vector<std::size_t>& f, Vec& c, Vec& a)
{
  a = {{0, 0, 0}};
  c = {{0, 0, 0}};
  const Vec& o = m.points[f[0]];
  for(std::size_t k = 1; k + 1 < f.size(); ++k) {
    const Vec &p = m.points[f[k]], &q = m.points[f[k + 1]];
    const Vec u{{p[0] - o[0], p[1] - o[1], p[2] - o[2]}}, w{{q[0] - o[0], q[1] - o[1], q[2] - o[2]}};
    const Vec t{{0.5 * (u[1] * w[2] - u[2] * w[1]), 0.5 * (u[2] * w[0] - u[0] * w[2]), 0.5 * (u[0] * w[1] - u[1] * w[0])}};
    for(int i = 0; i < 3; ++i) { a[i] += t[i]; c[i] += (o[i] + p[i] + q[i]) / 3 * std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]); }
  }
  const double l = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for(double& x : c) x = l > 0 ? x / l : x;
}

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : "../shared/geometry/octantCutSphereBlockMerge/octantCutSphereBlockMerge.stl";
  PDM::Triangle_surface_3 surface;
  std::string error;
  if(!PDM::IO::read_triangle_surface(input, surface, error)) { std::cerr << error << "\n"; return 1; }
  const double size = argc > 2 ? std::atof(argv[2]) : 0.15;
  const PDM::Polyhedral_mesh_3 mesh = PDM::polyhedral_dual_mesh_3(surface, CGAL::parameters::target_cell_size(size));

  std::vector<double> volume(mesh.region_names.size(), 0);
  for(std::size_t f = 0; f < mesh.faces.size(); ++f) {   // divergence theorem per region
    Vec c, a;
    face_geometry(mesh, mesh.faces[f], c, a);
    const double v = (c[0] * a[0] + c[1] * a[1] + c[2] * a[2]) / 3;
    volume[std::size_t(mesh.cell_region[mesh.owner[f]])] += v;
    if(f < mesh.neighbour.size()) volume[std::size_t(mesh.cell_region[mesh.neighbour[f]])] -= v;
  }
  std::cout << mesh.number_of_cells << " cells\n";
  for(std::size_t r = 0; r < volume.size(); ++r) std::cout << "  region " << mesh.region_names[r] << ": volume " << volume[r] << "\n";
  for(const auto& z : mesh.face_zones) {
    double area = 0;
    for(std::size_t f : z.faces) {
      Vec c, a;
      face_geometry(mesh, mesh.faces[f], c, a);
      area += std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    }
    std::cout << "  internal surface " << z.name << ": " << z.faces.size() << " faces, area " << area << "\n";
  }
  return 0;
}
