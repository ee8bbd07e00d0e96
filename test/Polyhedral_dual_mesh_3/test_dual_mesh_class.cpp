// Tests of the class CGAL::Polyhedral_dual_mesh_3: its ranges and handles, exact
// convexity, clip() by a plane (Epick and Epeck), convexify().
//
// Usage: test_dual_mesh_class [path/to/shared/geometry]

#include <CGAL/Polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "test_utilities.h"

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
namespace fs = std::filesystem;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;

fs::path geometry = "../shared/geometry";

bool near(double a, double b, double tolerance) { return std::abs(a - b) <= tolerance; }

PDM::Triangle_surface_3 surface(const std::string& model)
{
  PDM::Triangle_surface_3 s;
  std::string error;
  PDM3_CHECK(PDM::IO::read_triangle_surface((geometry / model / (model + ".stl")).string(), s, error));
  return s;
}

PDM::Tetrahedral_mesh_3 tetrahedra(const std::string& model)
{
  PDM::Tetrahedral_mesh_3 t;
  std::string error;
  PDM3_CHECK(PDM::IO::read_tetrahedral_mesh((geometry / model / (model + ".mesh")).string(), t, error));
  return t;
}

// The handles and ranges agree with the OpenFOAM arrays.
template <class K>
void check_ranges(const CGAL::Polyhedral_dual_mesh_3<K>& m)
{
  typedef CGAL::Polyhedral_dual_mesh_3<K> Mesh;
  const PDM::Polyhedral_mesh_3& a = m.openfoam_arrays();
  std::size_t cell_faces = 0, cells = 0;
  for(typename Mesh::Cell_index c : m.cells()) {
    ++cells;
    for(typename Mesh::Face_index f : m.faces(c)) {
      ++cell_faces;
      PDM3_CHECK(m.owner(f) == c || m.neighbour(f) == c);
      PDM3_CHECK(m.opposite(f, m.opposite(f, c)) == c || m.is_boundary(f));
    }
  }
  PDM3_CHECK(cells == a.number_of_cells && cell_faces == 2 * a.neighbour.size() + (a.faces.size() - a.neighbour.size()));
  std::size_t faces = 0;
  for(typename Mesh::Face_index f : m.faces()) {
    ++faces;
    PDM3_CHECK(std::size_t(std::distance(m.vertices(f).begin(), m.vertices(f).end())) == a.faces[f].size());
    PDM3_CHECK(m.is_boundary(f) == !m.neighbour(f).is_valid());
    if(m.is_boundary(f)) {
      const PDM::Polyhedral_mesh_3::Patch& p = m.patch(m.patch_of(f));
      PDM3_CHECK(f.id() >= p.start && f.id() < p.start + p.size);
    }
  }
  PDM3_CHECK(faces == a.faces.size() && std::size_t(m.vertices().size()) == a.points.size());
  const typename Mesh::Vertex_index v(a.points.size() / 2);
  PDM3_CHECK(m.point(v).x() == a.points[v][0] && m.point(v).z() == a.points[v][2]);
}

std::size_t patch_named(const PDM::Polyhedral_mesh_3& a, const std::string& name)
{
  for(std::size_t p = 0; p < a.patches.size(); ++p)
    if(a.patches[p].name == name) return p;
  return a.patches.size();
}

// Every point of the patch on the plane, to `tolerance` (in a x + b y + c z + d).
// The faces of patch p with a point farther than `tolerance` from the plane h.
std::size_t faces_off_plane(const PDM::Polyhedral_mesh_3& a, std::size_t p, const std::array<double, 4>& h, double tolerance)
{
  std::size_t off = 0;
  for(std::size_t f = a.patches[p].start; f < a.patches[p].start + a.patches[p].size; ++f)
    for(std::size_t id : a.faces[f]) {
      const std::array<double, 3>& x = a.points[id];
      if(!(std::abs(h[0] * x[0] + h[1] * x[1] + h[2] * x[2] + h[3]) <= tolerance)) { ++off; break; }
    }
  return off;
}

bool patch_on_plane(const PDM::Polyhedral_mesh_3& a, std::size_t p, const std::array<double, 4>& h, double tolerance)
{
  return faces_off_plane(a, p, h, tolerance) == 0;
}

// The unit cube's dual (planar pipeline: exact convex cells), clipped by y = 0.3 and by
// x + y + z = 1.2: volumes and section areas known in closed form, cells still convex.
template <class K>
std::size_t test_box_clip(bool write)
{
  typedef CGAL::Polyhedral_dual_mesh_3<K> Mesh;
  Mesh m(surface("box"));
  std::string problem;
  PDM3_CHECK(m.is_valid(&problem));
  check_ranges(m);
  Mesh oblique = m;

  const PDM::Clip_statistics s = m.clip(typename K::Plane_3(0, 1, 0, -0.3));
  std::cout << "box y < 0.3: " << s.kept_cells << " cells kept (" << s.cut_cells << " cut), " << s.removed_cells
            << " removed, " << s.cap_faces << " new faces\n";
  PDM3_CHECK(s.cut_cells > 0 && s.cap_faces == s.cut_cells && s.kept_cells == m.number_of_cells());
  PDM3_CHECK(m.is_valid(&problem));
  check_ranges(m);
  PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  const std::size_t sym = patch_named(m.openfoam_arrays(), "symmetry");
  PDM3_CHECK(sym < m.number_of_patches() && m.patch(sym).type == "symmetryPlane");
  PDM3_CHECK(near(q.total_volume, 0.3, 1e-12) && near(q.patch_area[sym], 1.0, 1e-12));
  PDM3_CHECK(patch_on_plane(m.openfoam_arrays(), sym, {{0, 1, 0, -0.3}}, 1e-16));
  PDM3_CHECK(q.concave_cells == 0);
  if(write) {
    const fs::path dir = fs::temp_directory_path() / "pdm3_class_box_clip";
    std::string error;
    PDM3_CHECK(PDM::IO::write_openfoam(dir.string(), m, true, error));
    run_check_mesh(dir);
    fs::remove_all(dir);
  }

  oblique.clip(typename K::Plane_3(1, 1, 1, -1.2), "cut", "patch");
  PDM3_CHECK(oblique.is_valid(&problem));
  q = PDM::compute_mesh_quality(oblique);
  const std::size_t cut = patch_named(oblique.openfoam_arrays(), "cut");
  PDM3_CHECK(cut < oblique.number_of_patches());
  const double s3 = 1.2 * 1.2 * 1.2, t3 = 0.2 * 0.2 * 0.2;     // cube ∩ {x + y + z < 1.2}
  PDM3_CHECK(near(q.total_volume, (s3 - 3 * t3) / 6, 1e-12));
  PDM3_CHECK(near(q.patch_area[cut], (1.2 * 1.2 - 3 * 0.2 * 0.2) / 2 * std::sqrt(3.), 1e-12));
  PDM3_CHECK(patch_on_plane(oblique.openfoam_arrays(), cut, {{1, 1, 1, -1.2}}, 1e-15));
  return m.number_of_cells();
}

// The dual of a tetrahedral mesh (non-convex cells, warped faces), clipped: the volume
// is that of the tetrahedra on the kept side; the primal is clipped (whole cells, what
// checkMesh accepts), convexify() rebuilds from it. Its arrays clipped (cut cells) too.
void test_tetrahedral_clip(const std::string& model, const std::array<double, 4>& h, bool curved)
{
  typedef CGAL::Polyhedral_dual_mesh_3<Epick> Mesh;
  const PDM::Tetrahedral_mesh_3 t = tetrahedra(model);
  Mesh m(t);
  check_ranges(m);
  const std::size_t non_convex = m.number_of_non_convex_cells();
  const PDM::Clip_statistics s = m.clip(Epick::Plane_3(h[0], h[1], h[2], h[3]));
  std::string problem;
  PDM3_CHECK(m.is_valid(&problem, false));
  check_ranges(m);
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  const double expected = PDM::volume_on_negative_side(t, h);
  std::cout << model << " clipped: " << m.number_of_cells() << " cells (" << s.tetrahedra.cut_tetrahedra
            << " tetrahedra cut, " << s.tetrahedra.snapped_points << " points snapped), volume " << q.total_volume
            << " (tetrahedra: " << expected << "), max skewness " << q.max_skewness << ", " << q.wrongly_oriented_faces
            << " faces inside out; " << non_convex << " cells not convex before\n";
  // planar walls: the points near the plane slide in them, the volume is exact; curved
  // walls: points slide along the surface, the domain changes a little
  PDM3_CHECK(near(q.total_volume, expected, (curved ? 1e-3 : 1e-10) * expected));
  PDM3_CHECK(s.kept_cells == m.number_of_cells() && s.tetrahedra.cut_tetrahedra > 0 && s.tetrahedra.snapped_points > 0);
  PDM3_CHECK(curved == (s.tetrahedra.slid_points > 0));
  PDM3_CHECK(q.max_skewness < 4 && q.wrongly_oriented_faces == 0);    // whole cells: what checkMesh accepts
  // the cut is flat, but where a skewed face was flattened into it (mergedPipes: 4 faces)
  const std::size_t sym = patch_named(m.openfoam_arrays(), "symmetry");
  PDM3_CHECK(sym < m.number_of_patches());
  const std::size_t off = faces_off_plane(m.openfoam_arrays(), sym, h, 1e-12);
  std::cout << "  " << off << " faces of the cut off its plane\n";
  PDM3_CHECK(curved ? 100 * off <= m.patch(sym).size : off == 0);
  PDM3_CHECK(m.patch(sym).type == "symmetryPlane" && s.cap_faces == m.patch(sym).size);

  // the dual's arrays clipped (cells cut): the same volume; cut cells merged only where fewer faces fail
  const Mesh whole(t);
  PDM::Clip_statistics cs;
  const PDM::Polyhedral_mesh_3 merged = PDM::clip_mesh<Epick>(whole.openfoam_arrays(), Epick::Plane_3(h[0], h[1], h[2], h[3]),
                                                              "symmetry", "symmetryPlane", &cs);
  const PDM::Polyhedral_mesh_3 unmerged = PDM::clip_mesh<Epick>(whole.openfoam_arrays(), Epick::Plane_3(h[0], h[1], h[2], h[3]),
                                                                "symmetry", "symmetryPlane", nullptr, -1, false);
  const PDM::Mesh_quality qm = PDM::compute_mesh_quality(merged), qu = PDM::compute_mesh_quality(unmerged);
  std::cout << "  its cells clipped: " << merged.number_of_cells << " cells (" << cs.cut_cells << " cut, " << cs.split_cells
            << " added for separate pieces, " << cs.merged_cells << " merged), " << qm.wrongly_oriented_faces
            << " faces inside out (" << qu.wrongly_oriented_faces << " unmerged)\n";
  PDM3_CHECK(near(qm.total_volume, expected, 1e-10 * expected) && near(qu.total_volume, expected, 1e-10 * expected));
  PDM3_CHECK(cs.kept_cells + cs.split_cells == merged.number_of_cells + cs.merged_cells);
  PDM3_CHECK(qm.wrongly_oriented_faces <= qu.wrongly_oriented_faces);
  std::string why;
  PDM3_CHECK(PDM::check_mesh_topology(merged, why));

  Mesh raw(t, CGAL::parameters::concave_edge_method(PDM::Concave_method::NONE));
  raw.clip(Epick::Plane_3(h[0], h[1], h[2], h[3]));
  raw.convexify(PDM::Concave_method::CUT);
  PDM3_CHECK(raw.number_of_cells() == m.number_of_cells() && raw.number_of_faces() == m.number_of_faces());
}

// The half model: the surface clipped (PMP), its cut a model face; the mesh conforms to
// the plane, so every cell is whole and convex (to rounding).
void test_half_model(const std::string& model, const std::array<double, 4>& h, double volume, double section)
{
  const PDM::Triangle_surface_3 whole = surface(model);
  PDM::Triangle_surface_3 half;
  std::string error;
  PDM3_CHECK(PDM::clip_surface(whole, h, "symmetry", half, error));
  PDM3_CHECK(near(PDM::enclosed_volume(half), volume, 1e-12));
  CGAL::Polyhedral_dual_mesh_3<Epick> m(half);
  std::string problem;
  PDM3_CHECK(m.is_valid(&problem, false));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  PDM3_CHECK(q.concave_cells == 0);     // convex to rounding (the exact test sees the rounding of cut cells)
  const std::size_t sym = patch_named(m.openfoam_arrays(), "symmetry");
  std::cout << model << " half model: " << m.number_of_cells() << " cells, volume " << q.total_volume << ", section "
            << q.patch_area[sym] << ", max skewness " << q.max_skewness << "\n";
  PDM3_CHECK(near(q.total_volume, volume, 1e-12) && near(q.patch_area[sym], section, 1e-12));
  PDM3_CHECK(patch_on_plane(m.openfoam_arrays(), sym, h, 1e-15));
  // nothing left, and an open surface, are refused
  PDM3_CHECK(!PDM::clip_surface(whole, {{0, 1, 0, 10}}, "symmetry", half, error) && error.find("nothing") != std::string::npos);
  PDM::Triangle_surface_3 open = whole;
  open.triangles.pop_back();
  open.triangle_patch.pop_back();
  PDM3_CHECK(!PDM::clip_surface(open, h, "symmetry", half, error) && error.find("not closed") != std::string::npos);
}

void test_edge_cases()
{
  typedef CGAL::Polyhedral_dual_mesh_3<Epick> Mesh;
  Mesh m(surface("box"));
  const std::size_t n = m.number_of_cells();
  Mesh all = m, none = m;
  all.clip(Epick::Plane_3(0, 1, 0, -10));          // everything on the kept side
  PDM3_CHECK(all.number_of_cells() == n && patch_named(all.openfoam_arrays(), "symmetry") == all.number_of_patches());
  none.clip(Epick::Plane_3(0, 1, 0, 10));          // nothing
  PDM3_CHECK(none.number_of_cells() == 0 && none.number_of_faces() == 0);
  bool refused = false;
  try { m.clip(Epick::Plane_3(0, 0, 0, 1)); } catch(const std::invalid_argument&) { refused = true; }
  PDM3_CHECK(refused && m.number_of_cells() == n);
  Mesh arrays(m.openfoam_arrays());
  refused = false;
  try { arrays.convexify(); } catch(const std::invalid_argument&) { refused = true; }
  PDM3_CHECK(refused);
  m.clip(Epick::Plane_3(1, 0, 0, -0.5));           // twice into one patch: two planes make it `symmetry`
  m.clip(Epick::Plane_3(0, 0, 1, -0.5));
  const std::size_t sym = patch_named(m.openfoam_arrays(), "symmetry");
  PDM3_CHECK(m.patch(sym).type == "symmetry" && m.is_valid());
  PDM3_CHECK(near(PDM::compute_mesh_quality(m).total_volume, 0.25, 1e-12));
}

// A user's Delaunay triangulation (of either kernel) feeds the dual: its copy is the
// sites' triangulation, with the boundary sample inserted and the points too near the
// boundary removed; the mesh is the one its points give, triangulated anew.
template <class K>
void test_from_triangulation()
{
  typedef CGAL::Polyhedral_dual_mesh_3<Epick> Mesh;
  const PDM::Triangle_surface_3 box = surface("box");
  CGAL::Delaunay_triangulation_3<K> dt;
  std::uint32_t seed = 4321;
  auto next = [&seed]() { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24); };
  for(int i = 0; i < 2000; ++i) { const double x = next(), y = next(), z = next(); dt.insert(typename K::Point_3(x, y, z)); }
  PDM::Report r;
  Mesh m(box, dt, CGAL::parameters::target_cell_size(0.1).report(r));
  PDM3_CHECK(r.given_triangulation_used && r.sites_inserted == r.boundary_sites);
  PDM3_CHECK(r.vertices_removed == 2000 - (r.sites - r.boundary_sites));
  PDM3_CHECK(dt.number_of_vertices() == 2000);      // the user's triangulation is not changed
  std::string problem;
  PDM3_CHECK(m.is_valid(&problem) && m.number_of_cells() == r.sites);
  PDM3_CHECK(near(PDM::compute_mesh_quality(m).total_volume, 1.0, 1e-12));
  std::vector<typename K::Point_3> points;
  for(auto v = dt.finite_vertices_begin(); v != dt.finite_vertices_end(); ++v) points.push_back(v->point());
  const Mesh anew(box, CGAL::parameters::target_cell_size(0.1).interior_points(points));   // the same points, triangulated anew
  PDM3_CHECK(anew.number_of_cells() == m.number_of_cells() && anew.number_of_faces() == m.number_of_faces());
#ifdef CGAL_LINKED_WITH_TBB
  // numbered by the sites, not by the triangulation's storage order (canonical order)
  PDM3_CHECK(anew.openfoam_arrays().points == m.openfoam_arrays().points);
#endif
  m.convexify();                                    // the kept primal: the surface and the points
  PDM3_CHECK(m.number_of_faces() == anew.number_of_faces());
}

// make_mesh_3's output, two labeled subdomains (a ball of radius 0.3 in a ball of radius
// 1): regions by subdomain, the outer sphere a patch, the inner one a faceZone; the cells'
// volume is the tetrahedra's.
// The area vector of face f (by its loop) and the average of its points.
template <class Mesh>
std::pair<Epick::Vector_3, Epick::Vector_3> face_area_and_centre(const Mesh& m, typename Mesh::Face_index f)
{
  std::vector<typename Mesh::Point_3> loop;
  for(auto v : m.vertices(f)) loop.push_back(m.point(v));
  Epick::Vector_3 area = CGAL::NULL_VECTOR, centre = CGAL::NULL_VECTOR;
  for(std::size_t i = 0; i < loop.size(); ++i) {
    area = area + CGAL::cross_product(loop[i] - CGAL::ORIGIN, loop[(i + 1) % loop.size()] - CGAL::ORIGIN) / 2;
    centre = centre + (loop[i] - CGAL::ORIGIN) / double(loop.size());
  }
  return {area, centre};
}

// How far the points of cell c lie beyond the planes of its faces (a face's plane through
// its centre, normal its area vector), over the cell's diameter: <= 0 for a convex cell.
template <class Mesh>
double cell_protrusion(const Mesh& m, typename Mesh::Cell_index c)
{
  typedef typename Mesh::Point_3 Point;
  std::vector<Point> points;
  for(auto f : m.faces(c)) for(auto v : m.vertices(f)) points.push_back(m.point(v));
  double diameter = 0, worst = -1e300;
  for(const Point& p : points) for(const Point& q : points) diameter = std::max(diameter, std::sqrt(CGAL::squared_distance(p, q)));
  for(auto f : m.faces(c)) {
    auto [area, centre] = face_area_and_centre(m, f);
    if(m.owner(f) != c) area = -area;
    const double length = std::sqrt(area * area);
    for(const Point& p : points) worst = std::max(worst, ((p - CGAL::ORIGIN) - centre) * area / length);
  }
  return worst / diameter;
}

// The largest distance of a face's point from the face's plane, over the face's size,
// among the faces of cell c.
template <class Mesh>
double cell_warp(const Mesh& m, typename Mesh::Cell_index c)
{
  double worst = 0;
  for(auto f : m.faces(c)) {
    const auto [area, centre] = face_area_and_centre(m, f);
    double size = 0, off = 0;
    for(auto v : m.vertices(f)) {
      const auto p = m.point(v);
      off = std::max(off, std::abs(((p - CGAL::ORIGIN) - centre) * area) / std::sqrt(area * area));
      for(auto w : m.vertices(f)) size = std::max(size, std::sqrt(CGAL::squared_distance(p, m.point(w))));
    }
    worst = std::max(worst, off / size);
  }
  return worst;
}

void test_from_mesh_3()
{
  typedef CGAL::Labeled_mesh_domain_3<Epick> Domain;
  typedef CGAL::Mesh_triangulation_3<Domain>::type Tr;
  typedef CGAL::Mesh_complex_3_in_triangulation_3<Tr> C3t3;
  typedef CGAL::Mesh_criteria_3<Tr> Criteria;
  namespace params = CGAL::parameters;
  // the inner ball off the centre: Mesh_3's initial points, found on rays from the
  // bounding sphere's centre, then lie on both spheres
  auto label = [](const Epick::Point_3& p) {
    const double r2 = p.x() * p.x() + p.y() * p.y() + p.z() * p.z();
    const double i2 = (p.x() - 0.4) * (p.x() - 0.4) + p.y() * p.y() + p.z() * p.z();
    return i2 < 0.09 ? 1 : (r2 < 1 ? 2 : 0);
  };
  const Domain domain(label, Epick::Sphere_3(CGAL::ORIGIN, 2.0), params::relative_error_bound = 1e-6);
  const Criteria criteria(params::facet_angle = 25, params::facet_size = 0.2, params::facet_distance = 0.02,
                          params::cell_radius_edge_ratio = 3, params::cell_size = 0.2);
  const C3t3 c3t3 = CGAL::make_mesh_3<C3t3>(domain, criteria, params::no_perturb(), params::no_exude());
  std::size_t inside = 0;          // facets in the complex between two cells of one subdomain
  for(auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
    const auto c = f->first, n = c->neighbor(f->second);
    inside += c3t3.is_in_complex(c) && c3t3.is_in_complex(n) && c3t3.subdomain_index(c) == c3t3.subdomain_index(n);
  }
  std::size_t skipped = 0;
  const PDM::Tetrahedral_mesh_3 tets = PDM::tetrahedral_mesh_from_c3t3(c3t3, &skipped);
  PDM3_CHECK(skipped == 0 && tets.tetrahedra.size() == c3t3.number_of_cells_in_complex());
  PDM3_CHECK(tets.triangles.size() + skipped == c3t3.number_of_facets_in_complex() && tets.region_names.size() == 2);
  for(double bad : {-1.0, std::nan("")}) {   // a weight missing, or not a number: refused
    PDM::Tetrahedral_mesh_3 broken = tets;
    if(bad < 0) broken.point_weights.pop_back();
    else broken.point_weights[0] = bad;
    bool refused = false;
    try { PDM::polyhedral_dual_mesh_3(broken); } catch(const std::invalid_argument&) { refused = true; }
    PDM3_CHECK(refused);
  }
  PDM::Report report;
  const CGAL::Polyhedral_dual_mesh_3<Epick> m(c3t3, CGAL::parameters::report(report));
  typedef CGAL::Polyhedral_dual_mesh_3<Epick>::Face_index Face;
  // the power diagram (Mesh_3's weights, all 0 here: the Voronoi diagram) where it fits:
  // 80% of the tetrahedra; the others are those of cells cut along concave edges, on the
  // outer boundary and on each side of the interface, whose points are centroids
  std::cout << "mesh_3, two subdomains: " << report.orthocentres << " of " << tets.tetrahedra.size()
            << " tetrahedra with their orthocentre, " << report.cut_sites << " vertices cut\n";
  PDM3_CHECK(tets.point_weights.size() == tets.points.size() && report.orthocentres > tets.tetrahedra.size() * 3 / 4);
  std::string problem;
  PDM3_CHECK(m.is_valid(&problem, false));
  // the interface: the zone patch_1_2 (the complex's facets; those with one subdomain on
  // both sides are internal walls), and one the dual makes of the faces between cells of the
  // two subdomains that the complex leaves out
  PDM3_CHECK(m.openfoam_arrays().region_names.size() == 2 && !m.face_zones().empty()
             && m.face_zones()[0].name == "patch_1_2");
  std::vector<char> zoned(m.number_of_faces(), 0);
  std::size_t walls = 0;
  for(const auto& zone : m.face_zones())
    for(std::size_t f : zone.faces) {
      PDM3_CHECK(f < m.number_of_internal_faces());
      zoned[f] = 1;
      walls += m.region(m.owner(Face(f))) == m.region(m.neighbour(Face(f)));
    }
  PDM3_CHECK((walls > 0) == (inside > 0));
  std::size_t between = 0;                          // every face between the regions is zoned
  for(std::size_t f = 0; f < m.number_of_internal_faces(); ++f)
    if(m.region(m.owner(Face(f))) != m.region(m.neighbour(Face(f)))) {
      PDM3_CHECK(zoned[f]);
      ++between;
    }
  double volume = 0;
  for(const auto& t : tets.tetrahedra) {
    const auto &a = tets.points[t[0]], &b = tets.points[t[1]], &c = tets.points[t[2]], &d = tets.points[t[3]];
    volume += std::abs(CGAL::volume(Epick::Point_3(a[0], a[1], a[2]), Epick::Point_3(b[0], b[1], b[2]),
                                    Epick::Point_3(c[0], c[1], c[2]), Epick::Point_3(d[0], d[1], d[2])));
  }
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  PDM3_CHECK(near(q.total_volume, volume, 1e-10 * volume) && near(volume, 4 * CGAL_PI / 3, 0.05 * 4 * CGAL_PI / 3));
  PDM3_CHECK(patch_named(m.openfoam_arrays(), "patch_0_2") < m.number_of_patches());
  // the cells off the boundary and the interface whose faces are all planar are power
  // cells: convex, to rounding (near the surface, the cells whose tetrahedra gave their
  // orthocentres up for centroids are neither)
  std::vector<char> on_surface(m.number_of_cells(), 0);
  for(auto f : m.faces())
    if(m.is_boundary(f) || zoned[f]) {
      on_surface[m.owner(f)] = 1;
      if(!m.is_boundary(f)) on_surface[m.neighbour(f)] = 1;
    }
  std::size_t inner = 0, power_cells = 0, concave_power = 0;
  double worst = -1;
  for(auto c : m.cells())
    if(!on_surface[c]) {
      ++inner;
      if(cell_warp(m, c) > 1e-9) continue;
      ++power_cells;
      const double p = cell_protrusion(m, c);
      worst = std::max(worst, p);
      concave_power += p > 1e-9;
    }
  std::cout << "make_mesh_3 dual: " << tets.tetrahedra.size() << " tetrahedra in 2 subdomains, " << m.number_of_cells()
            << " cells, interface " << between << " faces, " << walls << " wall faces on " << inside
            << " facets of the complex inside one subdomain, volume " << q.total_volume
            << " (tetrahedra: " << volume << "), max skewness " << q.max_skewness << ", max non-orthogonality "
            << q.max_non_orthogonality << ", " << report.orthocentres << " orthocentres, " << inner
            << " cells off the surface, " << power_cells << " of them with planar faces, of which " << concave_power
            << " concave (worst protrusion " << worst << " of the cell's diameter)\n";
  PDM3_CHECK(power_cells > inner / 2 && concave_power == 0);
}

// A visitor that records the phases it is told of, as a model of PolyhedralDualMeshVisitor_3.
struct Phase_recorder
{
  std::vector<std::string> phases;
  void progress(const std::string& phase, double fraction)
  {
    PDM3_CHECK(fraction >= 0 && fraction <= 1);
    if(phases.empty() || phases.back() != phase) phases.push_back(phase);
  }
};

// Named parameters: the package's names chain with CGAL's in any order, each is read (the
// cell size changes the mesh, the method its cuts, the report is filled), the visitor
// is called, given by reference, and a chain of CGAL's names alone is taken too.
void test_named_parameters()
{
  const PDM::Triangle_surface_3 s = surface("cavityClipped");
  PDM::Report coarse, fine, uncut;
  Phase_recorder recorder;
  const PDM::Polyhedral_mesh_3 a =
      PDM::polyhedral_dual_mesh_3(s, CGAL::parameters::target_cell_size(0.2).visitor(std::ref(recorder)).report(coarse));
  const PDM::Polyhedral_mesh_3 b = PDM::polyhedral_dual_mesh_3(
      s, CGAL::parameters::report(fine).number_of_threads(2).feature_angle(30).target_cell_size(0.1));
  const PDM::Polyhedral_mesh_3 c = PDM::polyhedral_dual_mesh_3(
      s, CGAL::parameters::target_cell_size(0.2).concave_edge_method(PDM::Concave_method::NONE).report(uncut));
  PDM3_CHECK(coarse.cells == a.number_of_cells && fine.cells == b.number_of_cells && uncut.cells == c.number_of_cells);
  PDM3_CHECK(b.number_of_cells > 4 * a.number_of_cells);
  PDM3_CHECK(coarse.concave_edges == 1 && c.number_of_cells < a.number_of_cells);   // the cut adds cells
  PDM3_CHECK(!recorder.phases.empty() && recorder.phases.front() == "classify");
  std::cout << "named parameters: " << a.number_of_cells << " / " << b.number_of_cells << " / " << c.number_of_cells
            << " cells; the visitor saw " << recorder.phases.size() << " phases\n";

  Phase_recorder copied;     // a visitor given by value is the mesher's copy
  const PDM::Polyhedral_mesh_3 d = PDM::polyhedral_dual_mesh_3(s, CGAL::parameters::visitor(copied));
  PDM3_CHECK(copied.phases.empty() && d.number_of_cells > 0);
  std::vector<Epick::Point_3> points;    // interior points as CGAL points
  for(int i = 1; i < 4; ++i) points.emplace_back(0.25 * i, 0.25 * i, 0.5);
  PDM::Report given;
  const CGAL::Polyhedral_dual_mesh_3<Epick> m(surface("box"), CGAL::parameters::interior_points(points).target_cell_size(0.2).report(given));
  PDM3_CHECK(given.sites > given.boundary_sites && m.number_of_cells() == given.cells);
}

// The conical decomposition through the class, then a clip: the cellZone `cones` follows
// the cells (the cones along cavityClipped's concave edge x = 0.6, y = 0.4 below z = 0.5).
void test_clip_keeps_cell_zones()
{
  typedef CGAL::Polyhedral_dual_mesh_3<Epick> Mesh;
  Mesh m(surface("cavityClipped"), CGAL::parameters::concave_edge_method(PDM::Concave_method::CONE));
  const std::vector<PDM::Polyhedral_mesh_3::Cell_zone> before = m.openfoam_arrays().cell_zones;
  PDM3_CHECK(before.size() == 1 && before[0].name == "cones" && !before[0].cells.empty());
  m.clip(Epick::Plane_3(0, 0, 1, -0.5));
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m.openfoam_arrays());     // convex to rounding, closed
  PDM3_CHECK(q.concave_cells == 0 && q.non_closed_cells == 0 && q.negative_volume_cells == 0 && near(q.total_volume, 0.42, 1e-12));
  const PDM::Polyhedral_mesh_3& a = m.openfoam_arrays();
  PDM3_CHECK(a.cell_zones.size() == 1 && a.cell_zones[0].name == "cones");
  const std::vector<std::size_t>& kept = a.cell_zones[0].cells;
  PDM3_CHECK(!kept.empty() && kept.size() < before[0].cells.size() && kept.back() < a.number_of_cells);
  std::size_t near_edge = 0;     // a kept cone has a point on the concave edge or near it
  for(std::size_t c : kept) {
    bool close = false;
    for(std::size_t f = 0; f < a.faces.size() && !close; ++f) {
      if(a.owner[f] != c && (f >= a.neighbour.size() || a.neighbour[f] != c)) continue;
      for(std::size_t id : a.faces[f])
        close = close || std::hypot(a.points[id][0] - 0.6, a.points[id][1] - 0.4) < 0.1;
    }
    near_edge += close;
  }
  PDM3_CHECK(near_edge == kept.size());
  std::cout << "cavityClipped CONE clipped at z = 0.5: " << kept.size() << " of " << before[0].cells.size()
            << " cones kept in their zone\n";
}

int main(int argc, char** argv)
{
  if(argc > 1) geometry = argv[1];
  const std::size_t inexact = test_box_clip<Epick>(true);
  const std::size_t exact = test_box_clip<Epeck>(false);
  PDM3_CHECK(inexact == exact);     // the same decisions with either kernel
  test_tetrahedral_clip("box", {{0, 1, 0, -0.3}}, false);
  test_tetrahedral_clip("cavityClipped", {{0, 0, 1, -0.05}}, false);
  test_tetrahedral_clip("mergedPipes", {{0, 1, 0, 0}}, true);
  test_half_model("box", {{0, 1, 0, -0.3}}, 0.3, 1.0);
  test_half_model("cavityClipped", {{0, 0, 1, -0.05}}, 0.042, 0.84);
  test_edge_cases();
  test_from_triangulation<Epick>();
  test_from_triangulation<Epeck>();
  test_from_mesh_3();
  test_named_parameters();
  test_clip_keeps_cell_zones();
  std::cout << "test_dual_mesh_class: all checks passed\n";
  return EXIT_SUCCESS;
}
