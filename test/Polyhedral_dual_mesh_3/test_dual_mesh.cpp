// Tests of polyhedral_dual_mesh_3(): validity of the meshes of the shared models and of
// surfaces built here (voxel solids, a rotated L, a prism with an oblique notch), the
// concave-edge cut, cospherical user points, the meaning of target_cell_size, bad input,
// and (when checkMesh is installed) OpenFOAM's verdict on the written cases.
//
// Usage: test_dual_mesh [path/to/shared/geometry]
// Cases reading the shared geometry are skipped when the directory is absent.
// Prints one line per case and "N passed, M failed" last; exits non-zero if M > 0.

#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;
namespace fs = std::filesystem;

typedef std::array<double, 3> Vec;

// ---------------------------------------------------------------------------
// Checks that survive NDEBUG. A failed check prints the condition and aborts the
// current case (the runner counts it as failed and goes on with the next case).
// ---------------------------------------------------------------------------

struct Check_failure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

#define PDM3_CHECK(c) PDM3_CHECK_MSG(c, "")
#define PDM3_CHECK_MSG(c, msg)                                                              \
  do {                                                                                      \
    if(!(c)) {                                                                              \
      std::ostringstream pdm3_os;                                                           \
      pdm3_os << "check failed: " #c " (line " << __LINE__ << ")";                          \
      const std::string pdm3_m = (msg);                                                     \
      if(!pdm3_m.empty()) pdm3_os << ": " << pdm3_m;                                        \
      throw Check_failure(pdm3_os.str());                                                   \
    }                                                                                       \
  } while(0)

std::string str(double x)
{
  std::ostringstream os;
  os << std::setprecision(6) << x;
  return os.str();
}

// ---------------------------------------------------------------------------
// Vector helpers
// ---------------------------------------------------------------------------

Vec add(const Vec& a, const Vec& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
Vec sub(const Vec& a, const Vec& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
Vec mul(double s, const Vec& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec cross(const Vec& a, const Vec& b)
{ return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

double bbox_diagonal(const std::vector<Vec>& pts)
{
  if(pts.empty()) return 0;
  Vec lo = pts.front(), hi = pts.front();
  for(const Vec& p : pts)
    for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], p[i]); hi[i] = std::max(hi[i], p[i]); }
  return norm(sub(hi, lo));
}

// ---------------------------------------------------------------------------
// Input surfaces: volume and patch areas from the triangles
// ---------------------------------------------------------------------------

double input_volume(const PDM::Triangle_surface_3& s)
{
  Vec c = {{0, 0, 0}};
  for(const Vec& p : s.points) c = add(c, p);
  c = mul(1.0 / double(s.points.size()), c);
  double v = 0;
  for(const auto& t : s.triangles)
    v += dot(sub(s.points[t[0]], c), cross(sub(s.points[t[1]], c), sub(s.points[t[2]], c)));
  return v / 6;
}

std::map<std::string, double> input_patch_areas(const PDM::Triangle_surface_3& s)
{
  std::map<std::string, double> a;
  for(std::size_t t = 0; t < s.triangles.size(); ++t)
  {
    const auto& tr = s.triangles[t];
    a[s.patch_names[s.triangle_patch[t]]] +=
      0.5 * norm(cross(sub(s.points[tr[1]], s.points[tr[0]]), sub(s.points[tr[2]], s.points[tr[0]])));
  }
  return a;
}

/// Builds a Triangle_surface_3 with points merged by exact coordinates.
struct Surface_builder
{
  PDM::Triangle_surface_3 s;
  std::map<Vec, std::size_t> index;

  std::size_t point(const Vec& p)
  {
    auto it = index.find(p);
    if(it != index.end()) return it->second;
    index.emplace(p, s.points.size());
    s.points.push_back(p);
    return s.points.size() - 1;
  }
  std::size_t patch(const std::string& name)
  {
    for(std::size_t i = 0; i < s.patch_names.size(); ++i)
      if(s.patch_names[i] == name) return i;
    s.patch_names.push_back(name);
    return s.patch_names.size() - 1;
  }
  void triangle(const Vec& a, const Vec& b, const Vec& c, const std::string& patch_name)
  {
    s.triangles.push_back({{point(a), point(b), point(c)}});
    s.triangle_patch.push_back(patch(patch_name));
  }
  /// Planar convex quad a b c d (counterclockwise seen from outside) as 2 triangles.
  void quad(const Vec& a, const Vec& b, const Vec& c, const Vec& d, const std::string& patch_name)
  {
    triangle(a, b, c, patch_name);
    triangle(a, c, d, patch_name);
  }
};

/// Union of voxels [i,i+1]x[j,j+1]x[k,k+1] * h; faces between a filled and an empty voxel
/// are split into 2 triangles, outward oriented. Faces with normal +z form patch "top",
/// the others "walls".
PDM::Triangle_surface_3 voxel_solid(const std::vector<std::array<int, 3> >& voxels, double h)
{
  auto filled = [&voxels](std::array<int, 3> v) {
    return std::find(voxels.begin(), voxels.end(), v) != voxels.end();
  };
  Surface_builder b;
  for(const auto& v : voxels)
    for(int axis = 0; axis < 3; ++axis)
      for(int side = 0; side < 2; ++side)
      {
        std::array<int, 3> n = v;
        n[axis] += side ? 1 : -1;
        if(filled(n)) continue;
        const int u = (axis + 1) % 3, w = (axis + 2) % 3;
        std::array<int, 3> base = v;
        base[axis] += side;
        auto corner = [&](int du, int dw) {
          std::array<int, 3> c = base;
          c[u] += du;
          c[w] += dw;
          return Vec{{h * c[0], h * c[1], h * c[2]}};
        };
        const std::string name = (axis == 2 && side == 1) ? "top" : "walls";
        if(side) b.quad(corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1), name);
        else b.quad(corner(0, 0), corner(0, 1), corner(1, 1), corner(1, 0), name);
      }
  return b.s;
}

/// A cube of side `side` (patch "walls", centred at the origin) with a cavity: a ball of
/// radius `radius` (patch "ball"), an octahedron subdivided `levels` times, its triangles
/// facing into the ball.
PDM::Triangle_surface_3 box_with_ball_cavity(double side, double radius, int levels)
{
  Surface_builder b;
  const double a = side / 2;
  for(int axis = 0; axis < 3; ++axis)
    for(int sgn = -1; sgn <= 1; sgn += 2) {
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      auto corner = [&](double du, double dw) { Vec c{{0, 0, 0}}; c[axis] = sgn * a; c[u] = du * a; c[w] = dw * a; return c; };
      if(sgn > 0) b.quad(corner(-1, -1), corner(1, -1), corner(1, 1), corner(-1, 1), "walls");
      else b.quad(corner(-1, -1), corner(-1, 1), corner(1, 1), corner(1, -1), "walls");
    }
  std::vector<std::array<Vec, 3> > tris;
  for(int k = 0; k < 8; ++k) {
    const Vec x{{k & 1 ? -1. : 1., 0, 0}}, y{{0, k & 2 ? -1. : 1., 0}}, z{{0, 0, k & 4 ? -1. : 1.}};
    const bool odd = ((k & 1) + ((k >> 1) & 1) + ((k >> 2) & 1)) % 2 == 1;
    tris.push_back(odd ? std::array<Vec, 3>{{x, z, y}} : std::array<Vec, 3>{{x, y, z}});
  }
  auto on_ball = [&](const Vec& p) { return mul(radius / norm(p), p); };
  for(int l = 0; l < levels; ++l) {
    std::vector<std::array<Vec, 3> > finer;
    for(const auto& t : tris) {
      const Vec m01 = mul(0.5, add(t[0], t[1])), m12 = mul(0.5, add(t[1], t[2])), m20 = mul(0.5, add(t[2], t[0]));
      finer.push_back({{t[0], m01, m20}}); finer.push_back({{m01, t[1], m12}});
      finer.push_back({{m20, m12, t[2]}}); finer.push_back({{m01, m12, m20}});
    }
    tris.swap(finer);
  }
  for(const auto& t : tris) b.triangle(on_ball(t[0]), on_ball(t[2]), on_ball(t[1]), "ball");   // reversed: into the ball
  return b.s;
}

/// Applies p -> scale * R p + t, R = Rz(c) Ry(b) Rx(a)./// Applies p -> scale * R p + t, R = Rz(c) Ry(b) Rx(a).
void transform(PDM::Triangle_surface_3& s, double a, double b, double c, double scale, const Vec& t)
{
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b), cc = std::cos(c),
               sc = std::sin(c);
  const double R[3][3] = {{cc * cb, cc * sb * sa - sc * ca, cc * sb * ca + sc * sa},
                          {sc * cb, sc * sb * sa + cc * ca, sc * sb * ca - cc * sa},
                          {-sb, cb * sa, cb * ca}};
  for(Vec& p : s.points)
  {
    Vec q;
    for(int i = 0; i < 3; ++i) q[i] = scale * (R[i][0] * p[0] + R[i][1] * p[1] + R[i][2] * p[2]) + t[i];
    p = q;
  }
}

/// The bottom and the four sides of the box [0,a]x[0,b]x[0,c] (patch "walls"); returns its
/// top's corners (0,0,c), (a,0,c), (a,b,c), (0,b,c), counter-clockwise seen from above.
std::array<Vec, 4> open_box(Surface_builder& sb, double a, double b, double c)
{
  const Vec p000{{0, 0, 0}}, p100{{a, 0, 0}}, p110{{a, b, 0}}, p010{{0, b, 0}};
  const Vec p001{{0, 0, c}}, p101{{a, 0, c}}, p111{{a, b, c}}, p011{{0, b, c}};
  sb.quad(p000, p010, p110, p100, "walls");
  sb.quad(p000, p100, p101, p001, "walls");
  sb.quad(p100, p110, p111, p101, "walls");
  sb.quad(p110, p010, p011, p111, "walls");
  sb.quad(p010, p000, p001, p011, "walls");
  return {{p001, p101, p111, p011}};
}

/// A box [0,a]x[0,b]x[0,c] whose top is a fan of four triangles around `apex` (on or
/// near the top): nearly coplanar triangles, or a needle when the apex is near an edge.
PDM::Triangle_surface_3 box_with_top_apex(double a, double b, double c, const Vec& apex)
{
  Surface_builder sb;
  const std::array<Vec, 4> t = open_box(sb, a, b, c);
  const Vec &p001 = t[0], &p101 = t[1], &p111 = t[2], &p011 = t[3];
  sb.triangle(p001, p101, apex, "top");
  sb.triangle(p101, p111, apex, "top");
  sb.triangle(p111, p011, apex, "top");
  sb.triangle(p011, p001, apex, "top");
  return sb.s;
}

/// The unit cube with an inverted square pyramid in its top: the square [0.3, 0.7]^2 of the
/// top down to `apex`.
PDM::Triangle_surface_3 box_with_top_dent(const Vec& apex)
{
  Surface_builder sb;
  const std::array<Vec, 4> t = open_box(sb, 1, 1, 1);
  const Vec &p001 = t[0], &p101 = t[1], &p111 = t[2], &p011 = t[3];
  const Vec q00{{0.3, 0.3, 1}}, q10{{0.7, 0.3, 1}}, q11{{0.7, 0.7, 1}}, q01{{0.3, 0.7, 1}};
  sb.quad(p001, p101, q10, q00, "top");
  sb.quad(p101, p111, q11, q10, "top");
  sb.quad(p111, p011, q01, q11, "top");
  sb.quad(p011, p001, q00, q01, "top");
  sb.triangle(q00, q10, apex, "dent");
  sb.triangle(q10, q11, apex, "dent");
  sb.triangle(q11, q01, apex, "dent");
  sb.triangle(q01, q00, apex, "dent");
  return sb.s;
}

/// The unit cube whose top is a pocket: four sloped quads from the top's edges down to a
/// floor square of side `floor` at height `bottom`. Each top corner is a vertex of four
/// faces, with the concave edge between two sloped faces at an acute angle to both walls.
PDM::Triangle_surface_3 box_with_top_pocket(double floor, double bottom)
{
  Surface_builder sb;
  const double lo = 0.5 - floor / 2, hi = 0.5 + floor / 2;
  const std::array<Vec, 4> t = open_box(sb, 1, 1, 1);
  const Vec &p001 = t[0], &p101 = t[1], &p111 = t[2], &p011 = t[3];
  const Vec f00{{lo, lo, bottom}}, f10{{hi, lo, bottom}}, f11{{hi, hi, bottom}}, f01{{lo, hi, bottom}};
  sb.quad(p001, p101, f10, f00, "pocket");
  sb.quad(p101, p111, f11, f10, "pocket");
  sb.quad(p111, p011, f01, f11, "pocket");
  sb.quad(p011, p001, f00, f01, "pocket");
  sb.quad(f00, f10, f11, f01, "pocket");
  return sb.s;
}

/// Prism of height `height` over the counterclockwise polygon `poly`; the caps are fans
/// from vertex `apex` (which must see the whole polygon). Patches "walls" (sides and
/// bottom) and "top".
PDM::Triangle_surface_3 prism(const std::vector<std::array<double, 2> >& poly, std::size_t apex, double height)
{
  Surface_builder b;
  const std::size_t n = poly.size();
  auto P = [&](std::size_t i, double z) { return Vec{{poly[i % n][0], poly[i % n][1], z}}; };
  for(std::size_t k = 1; k + 1 < n; ++k)
  {
    const std::size_t i = apex + k, j = apex + k + 1;
    b.triangle(P(apex, height), P(i, height), P(j, height), "top");
    b.triangle(P(apex, 0), P(j, 0), P(i, 0), "walls");
  }
  for(std::size_t i = 0; i < n; ++i) b.quad(P(i, 0), P(i + 1, 0), P(i + 1, height), P(i, height), "walls");
  return b.s;
}

/// The reader's validation of a surface built here (closed, manifold, outward, no
/// self-intersection): written as ASCII STL, one solid per patch, and read back.
void validate_surface(const PDM::Triangle_surface_3& s, const std::string& name)
{
  const fs::path path = fs::temp_directory_path() / ("pdm3_test_dual_mesh_" + std::to_string(getpid()) + "_" + name + ".stl");
  {
    std::ofstream out(path);
    out << std::setprecision(17);
    for(std::size_t p = 0; p < s.patch_names.size(); ++p)
    {
      out << "solid " << s.patch_names[p] << "\n";
      for(std::size_t t = 0; t < s.triangles.size(); ++t)
      {
        if(s.triangle_patch[t] != p) continue;
        out << " facet normal 0 0 0\n  outer loop\n";
        for(std::size_t v : s.triangles[t])
          out << "   vertex " << s.points[v][0] << " " << s.points[v][1] << " " << s.points[v][2] << "\n";
        out << "  endloop\n endfacet\n";
      }
      out << "endsolid " << s.patch_names[p] << "\n";
    }
  }
  PDM::Triangle_surface_3 back;
  std::string error;
  bool flipped = true;
  const bool ok = PDM::IO::read_triangle_surface(path.string(), back, error, &flipped);
  std::error_code ec;
  fs::remove(path, ec);
  PDM3_CHECK_MSG(ok, "input surface " + name + " rejected: " + error);
  PDM3_CHECK_MSG(!flipped, "input surface " + name + " is not outward oriented");
  PDM3_CHECK(back.triangles.size() == s.triangles.size() && back.points.size() == s.points.size());
}

// ---------------------------------------------------------------------------
// Mesh checks
// ---------------------------------------------------------------------------

struct Mesh_stats
{
  std::size_t cells = 0, faces = 0, concave_cells = 0, box_cells = 0;
  double volume = 0, volume_error = 0, max_patch_area_error = 0, max_closedness = 0, max_convexity = 0;
  double min_cell_volume = std::numeric_limits<double>::max();
  std::size_t wrongly_oriented_faces = 0, concave_negative_pyramids = 0;
  std::vector<std::string> errors;   ///< failed conditions, reported by require()
};

/// Fails the case if any condition recorded in `st` failed; else returns `line`.
std::string require(const Mesh_stats& st, const std::string& line)
{
  std::string all;
  for(const std::string& e : st.errors) all += (all.empty() ? "" : "; ") + e;
  PDM3_CHECK_MSG(st.errors.empty(), line + " -- " + all);
  return line;
}

/// Runs `f` (which may throw Check_failure) and records its failure in `st`.
template <class F>
void also(Mesh_stats& st, F f)
{
  try { f(); }
  catch(const Check_failure& e) { st.errors.push_back(e.what()); }
}

/// Area vector of a polygon by the fan around its average point, and that point.
void face_geometry(const PDM::Polyhedral_mesh_3& m, const std::vector<std::size_t>& f, Vec& centre, Vec& area)
{
  centre = {{0, 0, 0}};
  for(std::size_t id : f) centre = add(centre, m.points[id]);
  centre = mul(1.0 / double(f.size()), centre);
  area = {{0, 0, 0}};
  for(std::size_t i = 0; i < f.size(); ++i)
    area = add(area, cross(sub(m.points[f[i]], centre), sub(m.points[f[(i + 1) % f.size()]], centre)));
  area = mul(0.5, area);
}

/// Checks everything required of every mesh (`require_convex`: also every cell convex); the
/// failed conditions are collected in the result's `errors`.
Mesh_stats check_mesh(const PDM::Polyhedral_mesh_3& m, const PDM::Triangle_surface_3& surface, bool require_convex,
                      double tolerance = 1e-9, double area_tolerance = -1)
{
  if(area_tolerance < 0) area_tolerance = tolerance;
  Mesh_stats st;
  // Structural conditions abort at once; the others are all evaluated, then reported together.
  std::vector<std::string> errors;
#define PDM3_EXPECT_MSG(c, msg) do { if(!(c)) errors.push_back(std::string(#c " (line ") + std::to_string(__LINE__) + "): " + (msg)); } while(0)
  PDM3_CHECK(m.number_of_cells > 0);
  PDM3_CHECK(m.owner.size() == m.faces.size() && m.neighbour.size() <= m.faces.size());
  PDM3_CHECK(m.cell_region.size() == m.number_of_cells);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
  {
    PDM3_CHECK(m.faces[f].size() >= 3 && m.owner[f] < m.number_of_cells);
    PDM3_CHECK(f >= m.neighbour.size() || m.neighbour[f] < m.number_of_cells);
    for(std::size_t id : m.faces[f]) PDM3_CHECK(id < m.points.size());
  }
  std::string problem;
  PDM3_EXPECT_MSG(PDM::check_mesh_topology(m, problem), problem);
  st.cells = m.number_of_cells;
  st.faces = m.faces.size();

  const double diag = bbox_diagonal(m.points);
  const double eps = 1e-12 * diag;

  // points unique (sweep over x-sorted points)
  {
    std::vector<std::size_t> order(m.points.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&m](std::size_t a, std::size_t b) { return m.points[a] < m.points[b]; });
    std::size_t close_pairs = 0;
    for(std::size_t i = 0; i < order.size(); ++i)
      for(std::size_t j = i + 1; j < order.size() && m.points[order[j]][0] - m.points[order[i]][0] <= eps; ++j)
        if(norm(sub(m.points[order[j]], m.points[order[i]])) <= eps) ++close_pairs;
    PDM3_EXPECT_MSG(close_pairs == 0, std::to_string(close_pairs) + " pairs of points closer than 1e-12 bbox");
  }

  // faces: no repeated point, no zero-length edge, no zero area
  const std::size_t nf = m.faces.size(), ni = m.neighbour.size();
  std::vector<Vec> fc(nf), fa(nf);
  std::size_t short_edges = 0, zero_area = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& F = m.faces[f];
    for(std::size_t i = 0; i < F.size(); ++i)
      if(norm(sub(m.points[F[i]], m.points[F[(i + 1) % F.size()]])) <= eps) ++short_edges;
    face_geometry(m, F, fc[f], fa[f]);
    if(norm(fa[f]) <= eps * eps) ++zero_area;
  }
  PDM3_EXPECT_MSG(short_edges == 0, std::to_string(short_edges) + " zero-length face edges");
  PDM3_EXPECT_MSG(zero_area == 0, std::to_string(zero_area) + " zero-area faces");

  // cells
  std::vector<std::vector<std::size_t> > faces_of(m.number_of_cells);
  for(std::size_t f = 0; f < nf; ++f)
  {
    faces_of[m.owner[f]].push_back(f);
    if(f < ni) faces_of[m.neighbour[f]].push_back(f);
  }
  std::vector<Vec> cell_centre(m.number_of_cells);
  std::vector<bool> cell_convex(m.number_of_cells, true);
  std::size_t non_closed = 0, non_positive = 0, worst_closed_cell = 0, worst_convex_cell = 0;
  std::vector<std::size_t> pts;
  for(std::size_t c = 0; c < m.number_of_cells; ++c)
  {
    pts.clear();
    for(std::size_t f : faces_of[c]) pts.insert(pts.end(), m.faces[f].begin(), m.faces[f].end());
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::vector<Vec> cp;
    Vec centre = {{0, 0, 0}};
    for(std::size_t id : pts) { cp.push_back(m.points[id]); centre = add(centre, m.points[id]); }
    centre = mul(1.0 / double(pts.size()), centre);
    cell_centre[c] = centre;
    const double size = bbox_diagonal(cp);
    if(faces_of[c].size() == 6 && pts.size() == 8) ++st.box_cells;

    Vec sum = {{0, 0, 0}};
    double sum_mag = 0, volume = 0;
    const Vec origin = cp.front();
    for(std::size_t f : faces_of[c])
    {
      const double sign = (m.owner[f] == c) ? 1.0 : -1.0;
      sum = add(sum, mul(sign, fa[f]));
      sum_mag += norm(fa[f]);
      volume += sign * dot(sub(fc[f], origin), fa[f]) / 3;   // exact for the fan-triangulated faces
    }
    const double closedness = norm(sum) / sum_mag;
    if(closedness > st.max_closedness) { st.max_closedness = closedness; worst_closed_cell = c; }
    if(closedness > 1e-9) ++non_closed;
    if(!(volume > 0)) ++non_positive;
    st.min_cell_volume = std::min(st.min_cell_volume, volume);
    st.volume += volume;

    // convexity: every point of the cell on the inner side of every face plane (but the
    // planes of faces below 1e-9 of the cell's area, which their points' rounding decides)
    double worst = 0;
    for(std::size_t f : faces_of[c])
    {
      if(!(norm(fa[f]) > 1e-9 * sum_mag)) continue;
      const Vec n = mul(((m.owner[f] == c) ? 1.0 : -1.0) / norm(fa[f]), fa[f]);
      for(const Vec& p : cp) worst = std::max(worst, dot(n, sub(p, fc[f])) / size);
    }
    if(worst > 1e-9) { cell_convex[c] = false; ++st.concave_cells; }
    if(worst > st.max_convexity) { st.max_convexity = worst; worst_convex_cell = c; }
  }
  PDM3_EXPECT_MSG(non_closed == 0, std::to_string(non_closed) + " cells not closed, worst |sum A|/sum|A| = "
                                    + str(st.max_closedness) + " (cell " + std::to_string(worst_closed_cell) + ")");
  PDM3_EXPECT_MSG(non_positive == 0, std::to_string(non_positive) + " cells with volume <= 0, min " + str(st.min_cell_volume));
  if(require_convex)
    PDM3_EXPECT_MSG(st.concave_cells == 0, std::to_string(st.concave_cells) + " concave cells, worst distance / size "
                                            + str(st.max_convexity) + " (cell " + std::to_string(worst_convex_cell) + ")");

  // orientation. Inside one cell the faces are consistently oriented (each edge used once
  // in each direction: check_mesh_topology) and outward (positive volume). Between cells:
  // the normal of an internal face points from the owner centre to the neighbour centre
  // side, and a boundary face points away from its owner's centre (face pyramids as in
  // checkMesh, around the centroid of the cell). A concave cell may have a negative face
  // pyramid without being wrongly oriented: required only where both cells are convex.
  std::vector<Vec> centroid(m.number_of_cells, Vec{{0, 0, 0}});
  std::vector<double> six_volume(m.number_of_cells, 0.);
  for(std::size_t f = 0; f < nf; ++f)
  {
    const auto& F = m.faces[f];
    for(int side = 0; side < (f < ni ? 2 : 1); ++side)
    {
      const std::size_t c = side == 0 ? m.owner[f] : m.neighbour[f];
      const double sign = side == 0 ? 1.0 : -1.0;
      const Vec& o = cell_centre[c];
      for(std::size_t i = 0; i < F.size(); ++i)
      {
        const Vec& p = m.points[F[i]];
        const Vec& r = m.points[F[(i + 1) % F.size()]];
        const double v = sign * dot(sub(fc[f], o), cross(sub(p, o), sub(r, o)));
        six_volume[c] += v;
        centroid[c] = add(centroid[c], mul(v / 4, add(add(o, fc[f]), add(p, r))));
      }
    }
  }
  for(std::size_t c = 0; c < m.number_of_cells; ++c) centroid[c] = mul(1.0 / six_volume[c], centroid[c]);
  std::size_t bad_orientation = 0, concave_negative_pyramids = 0;
  for(std::size_t f = 0; f < nf; ++f)
  {
    const bool internal = f < ni;
    const bool convex = cell_convex[m.owner[f]] && (!internal || cell_convex[m.neighbour[f]]);
    const bool ok = dot(fa[f], sub(fc[f], centroid[m.owner[f]])) > 0
                 && (!internal || dot(fa[f], sub(centroid[m.neighbour[f]], fc[f])) > 0);
    if(!ok) ++(convex ? bad_orientation : concave_negative_pyramids);
  }
  st.concave_negative_pyramids = concave_negative_pyramids;
  PDM3_EXPECT_MSG(bad_orientation == 0, std::to_string(bad_orientation) + " faces of convex cells not pointing from owner to neighbour");
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
  {     // on two threads: the same figures, the same verdict
    const PDM::Mesh_quality q2 = PDM::compute_mesh_quality(m, 2);
    PDM3_EXPECT_MSG(q2.max_skewness == q.max_skewness && q2.max_non_orthogonality == q.max_non_orthogonality
                && q2.average_non_orthogonality == q.average_non_orthogonality && q2.total_volume == q.total_volume
                && q2.max_volume_ratio == q.max_volume_ratio && q2.max_warpage == q.max_warpage
                && q2.concave_cells == q.concave_cells && q2.non_closed_cells == q.non_closed_cells
                && q2.wrongly_oriented_faces == q.wrongly_oriented_faces && q2.patch_area == q.patch_area,
                "compute_mesh_quality differs on two threads");
    std::string problem2;
    PDM3_EXPECT_MSG(PDM::check_mesh_topology(m, problem2, 2), problem2);
  }
  st.wrongly_oriented_faces = q.wrongly_oriented_faces;
  if(require_convex)
    PDM3_EXPECT_MSG(q.wrongly_oriented_faces == 0, std::to_string(q.wrongly_oriented_faces) + " wrongly oriented faces (compute_mesh_quality)");
  else   // only faces of concave cells may fail the pyramid test
    PDM3_EXPECT_MSG(q.wrongly_oriented_faces <= concave_negative_pyramids,
                    std::to_string(q.wrongly_oriented_faces) + " wrongly oriented faces (compute_mesh_quality), only "
                    + std::to_string(concave_negative_pyramids) + " negative pyramids at concave cells");
  PDM3_EXPECT_MSG(q.negative_volume_cells == 0, std::to_string(q.negative_volume_cells) + " negative volume cells (quality)");

  // volume
  const double v_in = input_volume(surface);
  st.volume_error = std::abs(st.volume - v_in) / v_in;
  PDM3_EXPECT_MSG(st.volume_error <= tolerance, "mesh volume " + str(st.volume) + " vs surface " + str(v_in)
                                            + ", relative error " + str(st.volume_error));
  PDM3_EXPECT_MSG(std::abs(q.total_volume - v_in) <= tolerance * v_in, "quality total volume " + str(q.total_volume));

  // patch areas
  const std::map<std::string, double> areas = input_patch_areas(surface);
  std::map<std::string, double> mesh_areas;
  for(const auto& p : m.patches)
  {
    PDM3_EXPECT_MSG(areas.count(p.name) == 1, "mesh patch '" + p.name + "' is not an input patch");
    for(std::size_t f = p.start; f < p.start + p.size; ++f) mesh_areas[p.name] += norm(fa[f]);
  }
  for(const auto& a : areas)
  {
    const double e = std::abs(mesh_areas[a.first] - a.second) / a.second;
    st.max_patch_area_error = std::max(st.max_patch_area_error, e);
    PDM3_EXPECT_MSG(e <= area_tolerance, "patch '" + a.first + "' area " + str(mesh_areas[a.first]) + " vs input "
                                + str(a.second) + ", relative error " + str(e));
  }
#undef PDM3_EXPECT_MSG
  st.errors = errors;
  return st;
}

/// mergedChecks: two L-blocks of volume 3 (one per region) and an interface faceZone of
/// internal faces between them of the input's area, to `tolerance` (relative).
void check_two_l_blocks(const PDM::Polyhedral_mesh_3& m, const PDM::Triangle_surface_3& s, double tolerance)
{
  PDM3_CHECK_MSG(m.region_names.size() == 2, std::to_string(m.region_names.size()) + " regions");
  std::vector<double> region_volume(2, 0);
  std::vector<Vec> centre(m.faces.size()), area(m.faces.size());
  for(std::size_t f = 0; f < m.faces.size(); ++f) face_geometry(m, m.faces[f], centre[f], area[f]);
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const double v = dot(centre[f], area[f]) / 3;
    region_volume[std::size_t(m.cell_region[m.owner[f]])] += v;
    if(f < m.neighbour.size()) region_volume[std::size_t(m.cell_region[m.neighbour[f]])] -= v;
  }
  for(double v : region_volume) PDM3_CHECK_MSG(std::abs(v - 3) < tolerance * 3, "region volume " + str(v) + ", expected 3");
  PDM3_CHECK_MSG(m.face_zones.size() == 1 && m.face_zones[0].name == "interface", "no interface faceZone");
  double zone_area = 0;
  for(std::size_t f : m.face_zones[0].faces) {
    PDM3_CHECK(f < m.neighbour.size());
    PDM3_CHECK(m.cell_region[m.owner[f]] != m.cell_region[m.neighbour[f]]);
    zone_area += norm(area[f]);
  }
  const double input_area = input_patch_areas(s).at("interface");
  PDM3_CHECK_MSG(std::abs(zone_area - input_area) < tolerance * input_area,
                 "interface area " + str(zone_area) + " vs " + str(input_area));
}

// ---------------------------------------------------------------------------
// OpenFOAM
// ---------------------------------------------------------------------------

bool have_check_mesh() { return fs::exists("/usr/bin/checkMesh"); }

/// In CI (CI=true) nothing may be skipped: a missing checkMesh or model fails.
bool in_ci()
{
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

/// Writes `m` as an OpenFOAM case, runs checkMesh on it and requires "Mesh OK".
/// Internal faces of `m` that lie on a strip triangle (every point within 1e-9 of the
/// diagonal of its plane, the face's centre inside it): their area, the strips' area, and
/// how many of them have both cells' centres on one side of it.
struct Strip_faces { double area = 0, strip_area = 0; std::size_t wrong_sides = 0; };

Strip_faces faces_on_strips(const PDM::Polyhedral_mesh_3& m, const PDM::Triangle_surface_3& s,
                            const PDM::internal::Concave_strips_3& strips)
{
  auto point = [&](std::size_t i) { return i < s.points.size() ? s.points[i] : strips.tips[i - s.points.size()]; };
  const double tol = 1e-9 * bbox_diagonal(m.points);
  std::vector<Vec> centre(m.number_of_cells, Vec{{0, 0, 0}});
  std::vector<double> count(m.number_of_cells, 0);
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    for(std::size_t c : {m.owner[f], f < m.neighbour.size() ? m.neighbour[f] : m.owner[f]})
      for(std::size_t p : m.faces[f]) { centre[c] = add(centre[c], m.points[p]); ++count[c]; }
  for(std::size_t c = 0; c < m.number_of_cells; ++c) centre[c] = mul(1.0 / count[c], centre[c]);
  Strip_faces out;
  struct Plane { Vec a, n; std::array<Vec, 3> corner; };
  std::vector<Plane> planes;
  for(const auto& t : strips.triangles) {
    const Vec a = point(t[0]), b = point(t[1]), c = point(t[2]);
    const Vec n = cross(sub(b, a), sub(c, a));
    out.strip_area += 0.5 * norm(n);
    planes.push_back({a, mul(1.0 / norm(n), n), {{a, b, c}}});
  }
  for(std::size_t f = 0; f < m.neighbour.size(); ++f) {
    Vec fc, fa;
    face_geometry(m, m.faces[f], fc, fa);
    for(const Plane& P : planes) {
      bool on = true;
      for(std::size_t p : m.faces[f]) on = on && std::abs(dot(P.n, sub(m.points[p], P.a))) <= tol;
      for(int k = 0; k < 3 && on; ++k)   // the centre on the inner side of each edge
        on = dot(cross(sub(P.corner[std::size_t((k + 1) % 3)], P.corner[std::size_t(k)]), sub(fc, P.corner[std::size_t(k)])), P.n) >= -tol * tol;
      if(!on) continue;
      out.area += norm(fa);
      if(dot(P.n, sub(centre[m.owner[f]], P.a)) * dot(P.n, sub(centre[m.neighbour[f]], P.a)) >= 0) ++out.wrong_sides;
      break;
    }
  }
  return out;
}

void check_with_openfoam(const PDM::Polyhedral_mesh_3& m, const std::string& name)
{
  if(!have_check_mesh()) {
    PDM3_CHECK_MSG(!in_ci(), "checkMesh is not installed (CI=true: the OpenFOAM check of " + name + " may not be skipped)");
    std::cout << "    (checkMesh not installed: OpenFOAM check of " << name << " skipped)\n";
    return;
  }
  const fs::path dir = fs::temp_directory_path() / ("pdm3_test_dual_mesh_" + std::to_string(getpid()) + "_" + name);
  std::error_code ec;
  fs::remove_all(dir, ec);
  std::string error;
  PDM3_CHECK_MSG(PDM::IO::write_openfoam(dir.string(), m, false, error), error);
  const std::string log = (dir / "log").string();
  const std::string cmd = "WM_PROJECT_DIR=/usr/share/openfoam checkMesh -case '" + dir.string() + "' > '" + log + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const bool ok = text.str().find("Mesh OK") != std::string::npos;
  if(!ok)
  {
    std::cout << "    checkMesh log of " << name << " (kept in " << dir << "):\n";
    std::istringstream lines(text.str());
    std::string line;
    while(std::getline(lines, line))
      if(line.find("***") != std::string::npos || line.find("Failed") != std::string::npos) std::cout << "    | " << line << "\n";
  }
  PDM3_CHECK_MSG(ok, "checkMesh of " + name + " (exit " + std::to_string(rc) + ") does not say Mesh OK");
  std::cout << "    checkMesh " << name << ": Mesh OK\n";
  fs::remove_all(dir, ec);
}

// ---------------------------------------------------------------------------
// Runner
// ---------------------------------------------------------------------------

int passed = 0, failed = 0, skipped = 0;
std::vector<std::string> failures;

void run_case(const std::string& name, const std::function<std::string()>& body)
{
  const char* only = std::getenv("PDM3_ONLY");   // developers: run the cases whose name contains it
  if(only && name.find(only) == std::string::npos) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::string line;
  bool ok = false;
  try { line = body(); ok = true; }
  catch(const Check_failure& e) { line = e.what(); }
  catch(const std::exception& e) { line = std::string("exception: ") + e.what(); }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(ok) ++passed; else { ++failed; failures.push_back(name); }
  std::cout << (ok ? "PASS " : "FAIL ") << name << ": " << line << "  [" << std::fixed << std::setprecision(1) << s
            << " s]" << std::defaultfloat << std::endl;
}

/// The sanitizer run (scripts/sanitize.sh) sets PDM3_SMALL=1: the cases that take
/// more than a few seconds in Release are left out there, and counted.
int left_out = 0;
void run_large_case(const std::string& name, const std::function<std::string()>& body)
{
  const char* small = std::getenv("PDM3_SMALL");
  if(small && std::string(small) == "1") {
    ++left_out;
    std::cout << "LEFT OUT " << name << " (PDM3_SMALL=1: small sizes only)" << std::endl;
    return;
  }
  run_case(name, body);
}

void skip_case(const std::string& name, const std::string& why)
{
  if(in_ci()) {
    ++failed;
    failures.push_back(name);
    std::cout << "FAIL " << name << ": " << why << " (CI=true: no case may be skipped)" << std::endl;
    return;
  }
  ++skipped;
  std::cout << "SKIP " << name << ": " << why << std::endl;
}

std::string describe(const Mesh_stats& st)
{
  std::ostringstream os;
  os << "cells " << st.cells << ", volume error " << std::setprecision(3) << st.volume_error << ", patch area error "
     << st.max_patch_area_error;
  return os.str();
}

PDM::Polyhedral_mesh_3 mesh(const PDM::Triangle_surface_3& s, double size,
                            PDM::Concave_method method = PDM::Concave_method::CUT, PDM::Report* report = nullptr,
                            const std::vector<std::array<double, 3> >& points = {},
                            PDM::Pipeline pipeline = PDM::Pipeline::AUTOMATIC)
{
  PDM::Report r;
  PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(s, CGAL::parameters::meshing_pipeline(pipeline).target_cell_size(size)
                                                             .concave_edge_method(method).interior_points(points).report(r));
  if(report) *report = r;
  return m;
}

// ---------------------------------------------------------------------------
// Far from the origin, scaled: the same mesh wherever the model lies
// ---------------------------------------------------------------------------

PDM::Triangle_surface_3 moved(PDM::Triangle_surface_3 s, double offset, double scale)
{
  transform(s, 0, 0, 0, scale, {{offset, offset, offset}});
  return s;
}

/// Closed, conforming cells, none concave (by compute_mesh_quality(), which allows for
/// the written coordinates' rounding), filling `volume`: what a moved mesh must be.
std::string check_moved_mesh(const PDM::Polyhedral_mesh_3& m, double volume, double volume_tolerance)
{
  std::string problem;
  PDM3_CHECK_MSG(PDM::check_mesh_topology(m, problem), problem);
  const PDM::Mesh_quality q = PDM::compute_mesh_quality(m, 2);
  PDM3_CHECK_MSG(q.concave_cells == 0 && q.non_closed_cells == 0 && q.negative_volume_cells == 0
                   && q.wrongly_oriented_faces == 0,
                 std::to_string(q.concave_cells) + " concave, " + std::to_string(q.non_closed_cells) + " open, "
                   + std::to_string(q.negative_volume_cells) + " negative cells, " + std::to_string(q.wrongly_oriented_faces)
                   + " wrongly oriented faces");
  const double error = std::abs(q.total_volume - volume) / volume;
  PDM3_CHECK_MSG(error <= volume_tolerance, "volume " + str(q.total_volume) + " instead of " + str(volume));
  std::ostringstream os;
  os << m.number_of_cells << " cells, " << m.faces.size() << " faces, " << m.points.size() << " points, volume error "
     << std::setprecision(3) << error;
  return os.str();
}

// The user's lattice 7^3 of spacing 1/6, boundary included, in the unit cube at 1e5:
// exactly its boxes (halves, quarters, eighths on the boundary), as at the origin.
void far_lattice_case(const PDM::Triangle_surface_3& box)
{
  run_case("placement: lattice 7^3 in the box at 1e5", [&box]() {
    const double offset = 1e5;
    std::vector<std::array<double, 3> > pts;
    for(int i = 0; i <= 6; ++i)
      for(int j = 0; j <= 6; ++j)
        for(int k = 0; k <= 6; ++k) pts.push_back({{offset + i / 6.0, offset + j / 6.0, offset + k / 6.0}});
    const PDM::Polyhedral_mesh_3 m = mesh(moved(box, offset, 1), 1.0 / 6, PDM::Concave_method::CUT, nullptr, pts);
    const std::string line = check_moved_mesh(m, 1.0, 1e-9);
    PDM3_CHECK_MSG(m.number_of_cells == 343 && m.points.size() == 512 && m.faces.size() == 1176, line);
    std::vector<int> faces_of(m.number_of_cells, 0);
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      ++faces_of[m.owner[f]];
      if(f < m.neighbour.size()) ++faces_of[m.neighbour[f]];
    }
    for(std::size_t c = 0; c < m.number_of_cells; ++c)
      PDM3_CHECK_MSG(faces_of[c] == 6, "cell " + std::to_string(c) + " has " + std::to_string(faces_of[c]) + " faces");
    return line + "; every cell a box";
  });
}

// Planar models: the same counts moved by 1e5 and 1e7 and scaled by 1e-6 and 1e4; curved
// (crust) models: a valid mesh, the counts within 2% (the rounding of the moved input
// vertices, up to 1e-9, flips a few of the sampler's greedy choices on symmetric models).
void moved_model_cases(const std::string& name, const PDM::Triangle_surface_3& s, double size, bool planar)
{
  PDM::Polyhedral_mesh_3 reference;
  const double volume = input_volume(s);
  run_case("placement: " + name + " at the origin, size " + str(size), [&]() {
    reference = mesh(s, size);
    return check_moved_mesh(reference, volume, planar ? 1e-9 : 1e-2);
  });
  const std::array<std::pair<double, double>, 4> moves{{{1e5, 1}, {1e7, 1}, {0, 1e-6}, {0, 1e4}}};
  for(const auto& move : moves)
    run_case("placement: " + name + (move.first != 0 ? " moved by " + str(move.first) : " scaled by " + str(move.second)), [&, move]() {
      PDM3_CHECK_MSG(reference.number_of_cells > 0, "no mesh at the origin");
      const double scale = move.second;
      const PDM::Polyhedral_mesh_3 m = mesh(moved(s, move.first, scale), size * scale);
      const std::string line = check_moved_mesh(m, volume * scale * scale * scale, planar ? 1e-8 : 1e-2);
      const auto counts = [](const PDM::Polyhedral_mesh_3& x) {
        return std::array<double, 3>{{double(x.number_of_cells), double(x.faces.size()), double(x.points.size())}};
      };
      const std::array<double, 3> a = counts(m), b = counts(reference);
      for(int k = 0; k < 3; ++k)
        PDM3_CHECK_MSG(planar ? a[k] == b[k] : std::abs(a[k] - b[k]) <= 0.02 * b[k],
                       line + "; at the origin " + std::to_string(reference.number_of_cells) + " cells, "
                         + std::to_string(reference.faces.size()) + " faces, " + std::to_string(reference.points.size())
                         + " points");
      return line + (planar ? ", the counts at the origin" : "");
    });
}

int main(int argc, char** argv)
{
  const std::string geometry = argc > 1 ? argv[1] : "";
  const bool have_geometry = !geometry.empty() && fs::is_directory(geometry);
  // a model case whose file is missing is skipped, or failed in CI: it never vanishes
  auto have_model = [&](const std::string& file) {
    if(have_geometry && fs::exists(geometry + "/" + file)) return true;
    skip_case(file, "no " + geometry + "/" + file);
    return false;
  };
  const auto t_start = std::chrono::steady_clock::now();

  auto read = [&geometry](const std::string& model) {
    PDM::Triangle_surface_3 s;
    std::string error;
    const std::string path = geometry + "/" + model + "/" + model + ".stl";
    PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(path, s, error), error);
    return s;
  };

  // cell counts at size 0.1, for the size-meaning cases (5)
  std::map<std::string, std::size_t> cells_at_0_1;
  auto size_meaning = [&cells_at_0_1](const std::string& model, const PDM::Triangle_surface_3& s) {
    run_case("size meaning " + model + " 0.1", [&]() {
      PDM3_CHECK_MSG(cells_at_0_1.count(model) == 1, "no mesh of " + model + " at size 0.1");
      const double expected = input_volume(s) / (0.1 * 0.1 * 0.1);
      const std::size_t n = cells_at_0_1[model];
      const std::string line = std::to_string(n) + " cells, volume / size^3 = " + str(expected) + ", ratio "
                             + str(double(n) / expected);
      PDM3_CHECK_MSG(n >= expected / 3 && n <= 3 * expected, line);
      return line;
    });
  };

  // (1) box
  if(have_model("box/box.stl"))
  {
    const PDM::Triangle_surface_3 box = read("box");
    for(double size : {0.1, 0.2})
      run_case("box size " + str(size), [&, size]() {
        const PDM::Polyhedral_mesh_3 m = mesh(box, size);
        const Mesh_stats st = check_mesh(m, box, true);
        if(size == 0.1) cells_at_0_1["box"] = st.cells;
        return require(st, describe(st));
      });
    size_meaning("box", box);

    // (4) cospherical user points: interior lattice of spacing 1/4 in the unit box
    run_case("box size 0.25 + lattice points", [&box]() {
      std::vector<std::array<double, 3> > pts;
      for(int i = 1; i <= 3; ++i)
        for(int j = 1; j <= 3; ++j)
          for(int k = 1; k <= 3; ++k) pts.push_back({{i / 4.0, j / 4.0, k / 4.0}});
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(box, 0.25, PDM::Concave_method::CUT, &r, pts);
      Mesh_stats st = check_mesh(m, box, true);   // includes: no zero-area face, no duplicate point
      std::size_t repeated = 0;
      for(const auto& f : m.faces)
      {
        std::vector<std::size_t> sorted = f;
        std::sort(sorted.begin(), sorted.end());
        if(std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) ++repeated;
      }
      if(repeated) st.errors.push_back(std::to_string(repeated) + " faces repeat a point");
      std::ostringstream os;
      os << describe(st) << "; " << r.sites << " sites (" << r.boundary_sites << " boundary, "
         << r.sites - r.boundary_sites << " of the 27 lattice points kept), " << st.box_cells << " of " << st.cells
         << " cells are hexahedra (6 faces, 8 points)"
         << (st.box_cells == st.cells ? ": all cells are boxes" : ": not all cells are boxes (not required)");
      return require(st, os.str());
    });

    // the same at scale: interior lattice of spacing 0.1 (729 points, 8 cospherical per lattice cube)
    run_case("box size 0.1 + lattice points", [&box]() {
      std::vector<std::array<double, 3> > pts;
      for(int i = 1; i <= 9; ++i)
        for(int j = 1; j <= 9; ++j)
          for(int k = 1; k <= 9; ++k) pts.push_back({{i / 10.0, j / 10.0, k / 10.0}});
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(box, 0.1, PDM::Concave_method::CUT, &r, pts);
      const Mesh_stats st = check_mesh(m, box, true);
      std::ostringstream os;
      os << describe(st) << "; " << r.sites - r.boundary_sites << " of the 729 lattice points kept, " << st.box_cells
         << " of " << st.cells << " cells are hexahedra";
      return require(st, os.str());
    });
    // the user's lattice, boundary included: exactly the lattice's boxes
    for(int n : {4, 10})
      run_case("box lattice " + std::to_string(n) + "^3 with boundary points", [&box, n]() {
        std::vector<std::array<double, 3> > pts;
        for(int i = 0; i <= n; ++i)
          for(int j = 0; j <= n; ++j)
            for(int k = 0; k <= n; ++k) pts.push_back({{double(i) / n, double(j) / n, double(k) / n}});
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = mesh(box, 1.0 / n, PDM::Concave_method::CUT, &r, pts);
        Mesh_stats st = check_mesh(m, box, true);
        const std::size_t expected = std::size_t((n + 1) * (n + 1) * (n + 1));
        if(st.cells != expected) st.errors.push_back(std::to_string(st.cells) + " cells, expected " + std::to_string(expected));
        if(st.box_cells != st.cells) st.errors.push_back(std::to_string(st.cells - st.box_cells) + " cells are not boxes");
        return require(st, describe(st) + "; " + std::to_string(st.box_cells) + " of " + std::to_string(st.cells)
                             + " cells are boxes (6 faces, 8 points)");
      });
    // the API that takes the user's triangulation: its vertices are the sites
    run_case("box lattice 4^3 from a Delaunay_triangulation_3", [&box]() {
      CGAL::Delaunay_triangulation_3<CGAL::Epick> dt;
      for(int i = 0; i <= 4; ++i)
        for(int j = 0; j <= 4; ++j)
          for(int k = 0; k <= 4; ++k) dt.insert(CGAL::Epick::Point_3(i / 4.0, j / 4.0, k / 4.0));
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(box, dt, CGAL::parameters::target_cell_size(0.25).report(r));
      Mesh_stats st = check_mesh(m, box, true);
      if(st.cells != 125 || st.box_cells != 125) st.errors.push_back(std::to_string(st.box_cells) + " of " + std::to_string(st.cells) + " cells are boxes, expected 125 of 125");
      // the lattice is a whole sample, corners included: its triangulation is the sites' one
      if(!r.given_triangulation_used || r.sites_inserted != 0 || r.vertices_removed != 0)
        st.errors.push_back("the given triangulation was not adopted as it is: used " + std::to_string(r.given_triangulation_used)
                            + ", " + std::to_string(r.sites_inserted) + " inserted, " + std::to_string(r.vertices_removed) + " removed");
      return require(st, describe(st) + "; " + std::to_string(st.box_cells) + " of " + std::to_string(st.cells) + " cells are boxes");
    });
    // the same lattice, moved by 1e5 (the model is meshed in a local frame: the copy's
    // points move with it), and as a plain Triangulation_3, which is not Delaunay: it is
    // triangulated anew, with the same cells
    run_case("box lattice 4^3 from triangulations at 1e5: Delaunay adopted, plain Triangulation_3 not", [&box]() {
      PDM::Triangle_surface_3 far = box;
      for(auto& p : far.points) for(double& x : p) x += 1e5;
      CGAL::Delaunay_triangulation_3<CGAL::Epick> dt;
      CGAL::Triangulation_3<CGAL::Epick> plain;
      for(int i = 0; i <= 4; ++i)
        for(int j = 0; j <= 4; ++j)
          for(int k = 0; k <= 4; ++k) {
            const CGAL::Epick::Point_3 p(1e5 + i / 4.0, 1e5 + j / 4.0, 1e5 + k / 4.0);
            dt.insert(p);
            plain.insert(p);
          }
      PDM::Report rd, rp;
      const PDM::Polyhedral_mesh_3 md = PDM::polyhedral_dual_mesh_3(far, dt, CGAL::parameters::target_cell_size(0.25).report(rd));
      const PDM::Polyhedral_mesh_3 mp = PDM::polyhedral_dual_mesh_3(far, plain, CGAL::parameters::target_cell_size(0.25).report(rp));
      PDM3_CHECK_MSG(rd.given_triangulation_used && rd.sites_inserted == 0, "the Delaunay triangulation at 1e5 was not adopted");
      PDM3_CHECK_MSG(!rp.given_triangulation_used, "a plain Triangulation_3 (not Delaunay) was adopted");
      Mesh_stats st = check_mesh(md, far, true);
      PDM3_CHECK_MSG(st.cells == 125 && st.box_cells == 125, std::to_string(st.box_cells) + " boxes of " + std::to_string(st.cells));
      PDM3_CHECK_MSG(mp.number_of_cells == 125 && mp.faces.size() == md.faces.size(), "the plain triangulation gives another mesh");
      return require(st, describe(st) + "; plain Triangulation_3 triangulated anew, same " + std::to_string(mp.faces.size()) + " faces");
    });
    run_case("box size 0.1 from a Delaunay_triangulation_3 of interior points", [&box]() {
      CGAL::Delaunay_triangulation_3<CGAL::Epick> dt;
      std::uint32_t seed = 12345;
      auto next = [&seed]() { seed = seed * 1664525u + 1013904223u; return (seed >> 8) / double(1 << 24); };
      for(int i = 0; i < 1000; ++i) { const double x = next(), y = next(), z = next(); dt.insert(CGAL::Epick::Point_3(x, y, z)); }
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(box, dt, CGAL::parameters::target_cell_size(0.1).report(r));
      Mesh_stats st = check_mesh(m, box, true);
      const std::size_t kept = r.sites - r.boundary_sites;
      if(kept == 0 || kept > 1000) st.errors.push_back(std::to_string(kept) + " of the 1000 points kept");
      // the copy of dt lost the points the protecting balls drop and got the boundary sample
      if(!r.given_triangulation_used || r.vertices_removed != 1000 - kept || r.sites_inserted != r.boundary_sites)
        st.errors.push_back("adoption: used " + std::to_string(r.given_triangulation_used) + ", " + std::to_string(r.vertices_removed)
                            + " removed (expected " + std::to_string(1000 - kept) + "), " + std::to_string(r.sites_inserted)
                            + " inserted (expected " + std::to_string(r.boundary_sites) + ")");
      return require(st, describe(st) + "; " + std::to_string(kept) + " of the 1000 points kept, "
                           + std::to_string(r.sites_inserted) + " boundary sites inserted into the copy");
    });
  }

  // (2) cavityClipped: CUT convex, NONE concave, same volume; OpenFOAM at 0.1
  if(have_model("cavityClipped/cavityClipped.stl"))
  {
    const PDM::Triangle_surface_3 cavity = read("cavityClipped");
    for(double size : {0.1, 0.08})
    {
      run_case("cavityClipped size " + str(size) + " CUT", [&, size]() {
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = mesh(cavity, size, PDM::Concave_method::CUT, &r);
        Mesh_stats st = check_mesh(m, cavity, true);
        if(size == 0.1)
        {
          cells_at_0_1["cavityClipped"] = st.cells;
          also(st, [&]() { check_with_openfoam(m, "cavityClipped"); });
        }
        return require(st, describe(st) + ", concave model edges " + std::to_string(r.concave_edges));
      });
      run_case("cavityClipped size " + str(size) + " NONE", [&, size]() {
        const PDM::Polyhedral_mesh_3 m = mesh(cavity, size, PDM::Concave_method::NONE);
        Mesh_stats st = check_mesh(m, cavity, false);
        if(st.concave_cells == 0) st.errors.push_back("no concave cell without the cut");
        return require(st, describe(st) + ", concave cells " + std::to_string(st.concave_cells)
                             + " (expected > 0), negative face pyramids at concave cells "
                             + std::to_string(st.concave_negative_pyramids) + " (checkMesh-style wrongly oriented faces "
                             + std::to_string(st.wrongly_oriented_faces) + ")");
      });
    }
    size_meaning("cavityClipped", cavity);
  }

  // (2a) far from the origin, scaled: the same mesh
  if(have_model("box/box.stl")) {
    far_lattice_case(read("box"));
    moved_model_cases("box", read("box"), 0.1, true);
  }
  if(have_model("cavityClipped/cavityClipped.stl"))
    moved_model_cases("cavityClipped", read("cavityClipped"), 0.1, true);
  if(have_model("mergedPipes/mergedPipes.stl"))
    moved_model_cases("mergedPipes", read("mergedPipes"), 0.2, false);

  // (2b) the general pipeline (TetGen pieces): exact on planar models, valid on curved ones
  if(have_model("cavityClipped/cavityClipped.stl"))
  {
    const PDM::Triangle_surface_3 cavity = read("cavityClipped");
    run_case("cavityClipped size 0.1 general pipeline", [&]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(cavity, 0.1, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::GENERAL);
      PDM3_CHECK(r.general_pipeline);
      Mesh_stats st = check_mesh(m, cavity, false);   // exact pieces: volume and areas to rounding
      also(st, [&]() { check_with_openfoam(m, "cavityClippedGeneral"); });
      return require(st, describe(st) + ", " + std::to_string(r.cut_sites) + " sites cut at the concave edge");
    });
  }
  if(have_model("octantCutSphere/octantCutSphere.stl"))
  {
    const PDM::Triangle_surface_3 sphere = read("octantCutSphere");
    run_case("octantCutSphere default size (curved)", [&]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(sphere, 0, PDM::Concave_method::CUT, nullptr, {}, PDM::Pipeline::GENERAL);
      PDM3_CHECK(m.number_of_cells > 500);
      // glued curved boundary faces are not planar: volume and areas to the faceting of the cells' faces
      Mesh_stats st = check_mesh(m, sphere, false, 2e-2);
      also(st, [&]() { check_with_openfoam(m, "octantCutSphere"); });
      return require(st, describe(st));
    });
  }
  if(have_model("mergedChecks/mergedChecks.stl"))
  {
    PDM::Triangle_surface_3 checks = read("mergedChecks");
    checks.region_seeds = {{"check1", {{0.5, 0.5, 0.5}}}, {"check2", {{2.5, 1.5, 0.5}}}};   // as --region does
    // at 0.089 two tiny interface faces are flattened: in the interface's plane, so the
    // region volumes and the interface's area stay exact
    for(const double size : {0.25, 0.089})
    (size < 0.1 ? run_large_case : run_case)("mergedChecks size " + str(size) + " (two regions)", [&]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(checks, size, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::GENERAL);
      if(size < 0.1) PDM3_CHECK_MSG(r.flattened_faces > 0, "nothing flattened: the case no longer exercises it");
      PDM3_CHECK_MSG(std::find(m.region_names.begin(), m.region_names.end(), "check1") != m.region_names.end()
                     && std::find(m.region_names.begin(), m.region_names.end(), "check2") != m.region_names.end(),
                     "regions not named by their seeds");
      const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
      PDM3_CHECK_MSG(m.region_names.size() == 2, std::to_string(m.region_names.size()) + " regions");
      PDM3_CHECK_MSG(q.non_closed_cells == 0 && q.negative_volume_cells == 0,
                     std::to_string(q.non_closed_cells) + " open cells, " + std::to_string(q.negative_volume_cells) + " negative");
      check_two_l_blocks(m, checks, 1e-9);     // region volumes and interface area exact
      check_with_openfoam(m, "mergedChecks_" + str(size));
      std::ostringstream os;
      os << m.number_of_cells << " cells, interface " << m.face_zones[0].faces.size() << " faces, max non-orthogonality " << str(q.max_non_orthogonality) << ", max skewness " << str(q.max_skewness) << ", "
         << r.flattened_faces << " faces flattened";
      return os.str();
    });
  }

  if(have_model("octantCutSphereBlockMerge/octantCutSphereBlockMerge.stl"))
  {
    const PDM::Triangle_surface_3 merge = read("octantCutSphereBlockMerge");
    run_large_case("octantCutSphereBlockMerge size 0.087 (curved, two regions)", [&]() {
      const PDM::Polyhedral_mesh_3 m = mesh(merge, 0.087, PDM::Concave_method::CUT, nullptr, {}, PDM::Pipeline::GENERAL);
      std::string problem;
      PDM3_CHECK_MSG(PDM::check_mesh_topology(m, problem), problem);   // closed cells, conforming faces
      const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
      PDM3_CHECK(q.non_closed_cells == 0 && q.negative_volume_cells == 0);
      PDM3_CHECK_MSG(m.region_names.size() == 2, std::to_string(m.region_names.size()) + " regions");
      PDM3_CHECK(m.face_zones.size() == 1);
      for(std::size_t f : m.face_zones[0].faces)
        PDM3_CHECK(f < m.neighbour.size() && m.cell_region[m.owner[f]] != m.cell_region[m.neighbour[f]]);
      check_with_openfoam(m, "octantCutSphereBlockMerge");
      std::ostringstream os;
      os << m.number_of_cells << " cells, interface " << m.face_zones[0].faces.size() << " faces, max non-orthogonality "
         << str(q.max_non_orthogonality) << ", max skewness " << str(q.max_skewness);
      return os.str();
    });
  }
  if(have_model("mergedPipes/mergedPipes.stl"))
  {
    const PDM::Triangle_surface_3 pipes = read("mergedPipes");
    run_large_case("mergedPipes size 0.1 (fillet saddle, fluid-concave walls)", [&]() {
      const PDM::Polyhedral_mesh_3 m = mesh(pipes, 0.1, PDM::Concave_method::CUT, nullptr, {}, PDM::Pipeline::GENERAL);
      PDM3_CHECK(m.number_of_cells > 1000);
      Mesh_stats st = check_mesh(m, pipes, false, 2e-2);   // curved: to the faceting of the glued boundary faces
      const std::map<std::string, double> input = input_patch_areas(pipes);
      for(const PDM::Polyhedral_mesh_3::Patch& p : m.patches) {   // the flat ends: exact pieces, exact areas
        if(p.name == "walls") continue;
        double a = 0;
        for(std::size_t f = p.start; f < p.start + p.size; ++f) { Vec c, s; face_geometry(m, m.faces[f], c, s); a += norm(s); }
        PDM3_CHECK_MSG(std::abs(a - input.at(p.name)) < 1e-9 * input.at(p.name),
                       "flat patch " + p.name + " area " + str(a) + " vs input " + str(input.at(p.name)));
      }
      also(st, [&]() { check_with_openfoam(m, "mergedPipes"); });
      return require(st, describe(st));
    });
    // At the default size H the fillet is smaller than H: the sizing field refines it;
    // with uniform spacing (min_size = H) two cells there touch in tiny faces only, which
    // get flattened.
    for(const bool uniform : {true, false}) {
      const std::string name = uniform ? "mergedPipes default size, uniform spacing (rejected faces flattened)"
                                       : "mergedPipes default size, curvature-aware spacing";
      run_large_case(name, [&]() {
        const double size = PDM::internal::default_size(pipes);
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(
            pipes, CGAL::parameters::target_cell_size(size).minimum_cell_size(uniform ? size : 0)
                       .meshing_pipeline(PDM::Pipeline::GENERAL).report(r));
        Mesh_stats st = check_mesh(m, pipes, false, 3e-2);   // faceting of glued faces as large as H
        also(st, [&]() {
          if(uniform) PDM3_CHECK_MSG(r.flattened_faces > 0, "nothing flattened: the case no longer exercises it");
          else PDM3_CHECK_MSG(r.finest_size < 0.75 * size, "finest spacing " + str(r.finest_size) + " vs H " + str(size));
          const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
          PDM3_CHECK_MSG(q.max_skewness < 4 && q.wrongly_oriented_faces == 0,
                         "max skewness " + str(q.max_skewness) + ", " + std::to_string(q.wrongly_oriented_faces) + " inverted");
          check_with_openfoam(m, uniform ? "mergedPipes_uniform" : "mergedPipes_graded");
        });
        return require(st, describe(st) + ", finest spacing " + str(r.finest_size) + ", " + std::to_string(r.flattened_faces)
                             + " faces flattened");
      });
    }
  }

  if(have_model("external/decimated-knight.off"))
  {
    PDM::Triangle_surface_3 knight;
    std::string error;
    PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(geometry + "/external/decimated-knight.off", knight, error), error);
    run_case("decimated-knight default size (organic, detail finer than H)", [&]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(knight, 0, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::GENERAL);
      Mesh_stats st = check_mesh(m, knight, false, 3e-2);
      also(st, [&]() {
        const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
        PDM3_CHECK_MSG(q.max_skewness < 4 && q.wrongly_oriented_faces == 0,
                       "max skewness " + str(q.max_skewness) + ", " + std::to_string(q.wrongly_oriented_faces) + " inverted");
        check_with_openfoam(m, "decimated_knight");
      });
      return require(st, describe(st) + ", " + std::to_string(r.flattened_faces) + " faces flattened");
    });
  }

  // (2c) the crust pipeline: whole Voronoi cells of seeds in pairs across the surface. Every
  // cell convex to 1e-9 of its size and every face planar (warpage below 1e-6 degrees), on
  // flat, curved and two-region models; the volume within 0.5% (the boundary's chords, moved
  // out by their mean sag, balance the surface) and patch areas within the faceting of the
  // feature curves that bound them (2%); checkMesh says Mesh OK.
  {
    struct Crust_case { std::string file; double tolerance; std::vector<PDM::Triangle_surface_3::Region_seed> seeds; };
    const std::vector<Crust_case> crust_cases = {
      {"box/box.stl", 3e-3, {}},
      {"cavityClipped/cavityClipped.stl", 3e-3, {}},
      {"mergedChecks/mergedChecks.stl", 6e-3, {{"check1", {{0.5, 0.5, 0.5}}}, {"check2", {{2.5, 1.5, 0.5}}}}},
      {"octantCutSphere/octantCutSphere.stl", 5e-3, {}},
      {"mergedPipes/mergedPipes.stl", 5e-3, {}},
      {"external/fandisk.off", 5e-3, {}},
    };
    for(const Crust_case& cc : crust_cases) {
      const std::string path = geometry + "/" + cc.file;
      if(!have_geometry || !fs::exists(path)) { skip_case("crust " + cc.file, "no model file"); continue; }
      PDM::Triangle_surface_3 s;
      std::string error;
      PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(path, s, error), error);
      s.region_seeds = cc.seeds;
      run_case("crust pipeline " + cc.file + " default size", [&]() {
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = mesh(s, 0, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::CRUST);
        const bool regions = !cc.seeds.empty();     // volume and areas per region below
        Mesh_stats st = check_mesh(m, s, true, regions ? 1.0 : cc.tolerance, regions ? 1.0 : std::max(cc.tolerance, 2e-2));
        const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
        if(regions) also(st, [&]() { check_two_l_blocks(m, s, cc.tolerance); });
        also(st, [&]() {
          PDM3_CHECK_MSG(q.max_warpage < 1e-6, "face warpage " + str(q.max_warpage) + " degrees");
          PDM3_CHECK_MSG(q.concave_cells == 0, std::to_string(q.concave_cells) + " concave cells (quality)");
          PDM3_CHECK_MSG(m.region_names.size() == std::max<std::size_t>(1, cc.seeds.size()), "regions");
          check_with_openfoam(m, "crust_" + fs::path(cc.file).stem().string());
        });
        if(cc.file == "mergedPipes/mergedPipes.stl")
          also(st, [&]() {     // the same mesh again, on two threads (vertices removed while mending)
            // the mending removed sites: the mesh checked above is a second build, of
            // the changed cells only (the others' faces kept from the first)
            PDM3_CHECK_MSG(r.removed_sites > 0, "no site removed: the partial build is not exercised");
            const PDM::Polyhedral_mesh_3 m2 = PDM::polyhedral_dual_mesh_3(
                s, CGAL::parameters::meshing_pipeline(PDM::Pipeline::CRUST).number_of_threads(2));
            PDM3_CHECK_MSG(m2.points == m.points && m2.faces == m.faces && m2.owner == m.owner && m2.neighbour == m.neighbour,
                           "another mesh on two threads");
          });
        return require(st, describe(st) + ", " + std::to_string(r.balls) + " balls, " + std::to_string(r.removed_sites)
                               + " sites removed, max skewness " + str(q.max_skewness));
      });
    }
  }

  // (3a) degenerate but valid input geometry: the right mesh (convex cells, the volume)
  struct Degenerate_case { std::string name; PDM::Triangle_surface_3 surface; double size; };
  const std::vector<Degenerate_case> degenerate = {
    {"top bent by 1e-12 (nearly coplanar triangles)", box_with_top_apex(1, 1, 1, {{0.5, 0.5, 1 + 1e-12}}), 0.1},
    {"needle triangle (apex 1e-9 from an edge)", box_with_top_apex(1, 1, 1, {{0.5, 1e-9, 1}}), 0.1},
    {"wall thinner than H (1 x 1 x 0.01 at H = 0.1)", box_with_top_apex(1, 1, 0.01, {{0.5, 0.5, 0.01}}), 0.1},
  };
  for(const Degenerate_case& d : degenerate)
    run_case("degenerate input: " + d.name, [&d]() {
      validate_surface(d.surface, "degenerate");
      const PDM::Polyhedral_mesh_3 m = mesh(d.surface, d.size);
      Mesh_stats st = check_mesh(m, d.surface, true);
      also(st, [&]() { check_with_openfoam(m, "degenerate"); });
      return require(st, describe(st));
    });

  // A concave edge at an acute angle to a face of its corner: the edge sites near the
  // corner take the corner's cone (their Voronoi cells reached the walls' planes and left
  // the model through them: cells not closed).
  run_case("box with a sloped pocket to its top corners (planar pipeline, three sizes)", [&]() {
    const PDM::Triangle_surface_3 pocket = box_with_top_pocket(0.3, 0.6);
    validate_surface(pocket, "pocket");
    std::string line;
    Mesh_stats last;
    for(double h : {0.1, 0.07, 0.035}) {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(pocket, h, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::PLANAR);
      last = check_mesh(m, pocket, true);
      PDM3_CHECK_MSG(r.planar_pipeline && r.concave_edges == 8, std::to_string(r.concave_edges) + " concave edges");
      if(h == 0.07) also(last, [&]() { check_with_openfoam(m, "pocket"); });
      line += (line.empty() ? "" : "; ") + describe(last);
      if(!last.errors.empty()) break;
    }
    return require(last, line);
  });

  // A vertex of four concave edges: the apex of an inverted pyramid in a box's top, whose
  // rim is either the box's top edges (acute convex edges, 48 to 53 degrees: the face sites
  // near them take the edge's wedge, their cells reached the walls' planes) or a square
  // inside the top. Symmetric, the opposite concave edges' cut planes are one plane (one
  // pair of labels: the pieces' faces on it found no piece across) and, turned, one plane
  // but for rounding (joined into one exact plane: two cut planes apart by rounding left
  // slivers and duplicate faces).
  run_case("box with an inverted pyramid in its top (4 concave edges at a vertex; planar pipeline, turned)", [&]() {
    struct Dent { const char* name; PDM::Triangle_surface_3 s; };
    std::vector<Dent> dents{{"apex", box_with_top_apex(1, 1, 1, {{0.5, 0.5, 0.6}})},
                            {"offCentreApex", box_with_top_apex(1, 1, 1, {{0.4, 0.55, 0.6}})},
                            {"dent", box_with_top_dent({{0.5, 0.5, 0.6}})},
                            {"offCentreDent", box_with_top_dent({{0.42, 0.55, 0.65}})}};
    for(std::size_t k = 0; k < 4; ++k) {
      dents.push_back({"turned", dents[k].s});
      transform(dents.back().s, 0.3, 0.7, 1.1, 1.0, {{0, 0, 0}});
    }
    std::string line;
    Mesh_stats last;
    for(const Dent& d : dents) {
      validate_surface(d.s, d.name);
      for(double h : {0.1, 0.05}) {
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = mesh(d.s, h, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::PLANAR);
        last = check_mesh(m, d.s, true);
        PDM3_CHECK_MSG(r.planar_pipeline && r.concave_edges == 4, std::to_string(r.concave_edges) + " concave edges");
        if(h == 0.1 && &d == &dents[0]) also(last, [&]() { check_with_openfoam(m, "pyramidDent"); });
        line += (line.empty() ? "" : "; ") + std::string(d.name) + " " + describe(last);
        if(!last.errors.empty()) return require(last, line);
      }
    }
    return require(last, line);
  });

  // (3) surfaces built here
  const PDM::Triangle_surface_3 octant =
    voxel_solid({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{1, 1, 0}}, {{0, 0, 1}}, {{1, 0, 1}}, {{0, 1, 1}}}, 0.5);
  PDM::Triangle_surface_3 rotated_l = voxel_solid({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}}, 1.0);
  transform(rotated_l, 0.3, 0.5, 0.7, 0.8, {{0.1, -0.2, 0.3}});
  const PDM::Triangle_surface_3 notch = prism({{{0, 0}}, {{3, 0}}, {{3, 2}}, {{1.5, 0.8}}, {{0, 2}}}, 3, 1.0);

  // A cube of 12 triangles through the general pipeline: TetGen's few tets have facets on
  // the planes y = z etc., which are also bisectors of mirror edge sites: the cells end on
  // background facets there (the faces between them were missing before).
  run_case("cube of 12 triangles, general pipeline (cells ending on background facets)", [&]() {
    const PDM::Triangle_surface_3 cube = voxel_solid({{{0, 0, 0}}}, 5.0);
    PDM3_CHECK(cube.triangles.size() == 12);
    const PDM::Polyhedral_mesh_3 m = mesh(cube, 0, PDM::Concave_method::CUT, nullptr, {}, PDM::Pipeline::GENERAL);
    Mesh_stats st = check_mesh(m, cube, false);
    also(st, [&]() { check_with_openfoam(m, "cube12_general"); });
    return require(st, describe(st));
  });

  // Cavities: TetGen fills every enclosed component; a component that every triangle
  // around it faces into is outside the model. The cube cavity's concave edges are cut,
  // on planes that TetGen's facets also lie on.
  run_case("box with a cube cavity, both pipelines (a hole, not a region; cuts on background facets)", [&]() {
    std::vector<std::array<int, 3> > shell;
    for(int i = 0; i < 27; ++i) if(i != 13) shell.push_back({{i % 3, (i / 3) % 3, i / 9}});
    const PDM::Triangle_surface_3 box = voxel_solid(shell, 1.0);
    validate_surface(box, "box_cube_cavity");
    std::string line;
    for(double h : {0.5, 0.3})
      for(PDM::Pipeline p : {PDM::Pipeline::AUTOMATIC, PDM::Pipeline::GENERAL}) {
        PDM::Report r;
        const PDM::Polyhedral_mesh_3 m = mesh(box, h, PDM::Concave_method::CUT, &r, {}, p);
        Mesh_stats st = check_mesh(m, box, false);
        PDM3_CHECK_MSG(m.region_names.size() == 1 && m.face_zones.empty() && std::abs(r.domain_volume - 26) < 1e-12,
                       std::to_string(m.region_names.size()) + " regions, domain volume " + str(r.domain_volume));
        if(h == 0.3 && p == PDM::Pipeline::GENERAL) also(st, [&]() { check_with_openfoam(m, "box_cube_cavity"); });
        line += (line.empty() ? "" : "; ") + std::string(r.general_pipeline ? "general " : "planar ") + str(h) + ": " + require(st, describe(st));
      }
    return line;
  });

  run_large_case("box with a ball cavity (flow around a ball: one region, the ball a wall)", [&]() {
    const PDM::Triangle_surface_3 s = box_with_ball_cavity(5.0, 1.0, 4);
    validate_surface(s, "box_ball_cavity");
    PDM::Report r;
    const PDM::Polyhedral_mesh_3 m = mesh(s, 0.4, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::GENERAL);
    // planar boundary faces chord the ball (sagitta ~ L^2 / 8R at spacing L): volume
    // 0.2% and the ball's area 1.7% below the input's at H = 0.4 R
    Mesh_stats st = check_mesh(m, s, false, 2.5e-2);
    PDM3_CHECK_MSG(m.region_names.size() == 1 && m.face_zones.empty() && m.patches.size() == 2,
                   std::to_string(m.region_names.size()) + " regions, " + std::to_string(m.face_zones.size()) + " face zones");
    PDM3_CHECK_MSG(std::abs(r.domain_volume - input_volume(s)) < 1e-9 * input_volume(s), "domain volume " + str(r.domain_volume));
    also(st, [&]() { check_with_openfoam(m, "box_ball_cavity"); });
    return require(st, describe(st));
  });

  run_case("sizing field of a 64-sided cylinder of radius 1 at H = 1 (curvature-aware spacing)", [&]() {
    std::vector<std::array<double, 2> > circle;
    for(int k = 0; k < 64; ++k) circle.push_back({{std::cos(k * 3.14159265358979323846 / 32), std::sin(k * 3.14159265358979323846 / 32)}});
    const PDM::Triangle_surface_3 cylinder = prism(circle, 0, 3);   // side quads 3 long: no vertex at mid-height
    PDM::internal::Background_mesh_3 bg(cylinder);
    bg.build();
    PDM::internal::Surface_features_3 features(cylinder, bg, 30);
    features.build();
    const PDM::internal::Sizing_field_3 size(cylinder, features, 1.0, 0.25);
    double lo = 1e300, hi = 0;
    for(std::size_t v = 0; v < cylinder.points.size(); ++v) { lo = std::min(lo, size.at_vertex(v)); hi = std::max(hi, size.at_vertex(v)); }
    // radius 1, a cell spans 0.5 radians: spacing 0.5 on the side and along the rims
    PDM3_CHECK_MSG(lo > 0.49 && hi < 0.51, "vertex spacing in [" + str(lo) + ", " + str(hi) + "]");
    const double side = size({{0.95, 0, 1.5}}), axis = size({{0, 0, 1.5}}), far = size({{0, 0, 10}});
    PDM3_CHECK_MSG(side < 0.6, "spacing beside the wall at mid-height " + str(side));   // fine along the long triangles
    PDM3_CHECK_MSG(axis > 0.95 && axis <= 1.0, "spacing on the axis " + str(axis));     // graded: 0.5 + 0.5 * 1
    PDM3_CHECK(far == 1.0 && !size.uniform() && std::abs(size.finest() - 0.5) < 0.01);
    return "vertices " + str(lo) + " to " + str(hi) + ", beside the wall " + str(side) + ", on the axis " + str(axis);
  });

  // A single solid's region without tets (Solid_shell_3): the same answer as TetGen's
  // tetrahedralization for every point, on it, near it and far from it, at several grid
  // spacings, also with a cavity; surfaces that bound more than one solid are not taken.
  run_case("solid shell: inside exactly where TetGen's tets are, single solids only", [&]() {
    std::vector<std::pair<std::string, PDM::Triangle_surface_3> > solids = {
      {"L of voxels", voxel_solid({{{0, 0, 0}}, {{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}}, 0.25)},
      {"box with a ball cavity", box_with_ball_cavity(2, 0.5, 2)},
      {"cylinder", prism([] { std::vector<std::array<double, 2> > c;
                              for(int k = 0; k < 40; ++k) c.push_back({{std::cos(k * 0.15707963267948966), std::sin(k * 0.15707963267948966)}});
                              return c; }(), 0, 2)}};
    for(const std::string f : {"mergedPipes/mergedPipes.stl", "external/fandisk.off"})
      if(have_geometry && fs::exists(geometry + "/" + f)) {
        PDM::Triangle_surface_3 s;
        std::string error;
        PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(geometry + "/" + f, s, error), error);
        solids.emplace_back(f, s);
      }
    std::size_t points = 0, inside = 0;
    for(const auto& solid : solids) {
      const PDM::Triangle_surface_3& s = solid.second;
      PDM::internal::Background_mesh_3 bg(s);
      bg.build();
      CGAL::Bbox_3 box;
      for(const Vec& p : s.points) box += CGAL::Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
      std::vector<Vec> probes = s.points;      // on the surface: inside the closed solid
      for(const auto& t : s.triangles) {
        const Vec &a = s.points[t[0]], &b = s.points[t[1]], &c = s.points[t[2]];
        Vec m, g;
        for(int k = 0; k < 3; ++k) { m[k] = (a[k] + b[k]) / 2; g[k] = (a[k] + b[k] + c[k]) / 3; }
        probes.push_back(m);
        probes.push_back(g);
      }
      const double side = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
      for(int i = -2; i <= 42; ++i) for(int j = -2; j <= 42; ++j) for(int k = -2; k <= 42; ++k)   // on the grid planes too
        probes.push_back({{box.xmin() + i * side / 40, box.ymin() + j * side / 40, box.zmin() + k * side / 40}});
      for(double spacing : {side / 50, side / 7, 0.0}) {
        const auto shell = PDM::internal::Solid_shell_3::of(s, spacing);
        PDM3_CHECK_MSG(shell != nullptr, solid.first + " not taken for one solid");
        PDM3_CHECK_MSG(shell->boxes_on_surface() > 0 && shell->boxes_on_surface() < shell->boxes(), solid.first + " grid");
        for(const Vec& p : probes) {
          const bool in = bg.locate(p) >= 0;
          PDM3_CHECK_MSG(shell->contains(p) == in, solid.first + ": point (" + str(p[0]) + ", " + str(p[1]) + ", " + str(p[2])
                                                     + ") is " + (in ? "in" : "out") + " for TetGen, not for the shell");
          inside += in;
        }
        points += probes.size();
      }
    }
    // not one solid: two solids apart, an inward shell, a named region, two regions
    PDM::Triangle_surface_3 inward = solids[0].second, seeded = solids[0].second;
    for(auto& t : inward.triangles) std::swap(t[1], t[2]);
    seeded.region_seeds.push_back({"fluid", {{0.1, 0.1, 0.1}}});
    PDM3_CHECK(!PDM::internal::Solid_shell_3::of(voxel_solid({{{0, 0, 0}}, {{2, 0, 0}}}, 0.5), 0.1));
    PDM3_CHECK(!PDM::internal::Solid_shell_3::of(inward, 0.1));
    PDM3_CHECK(!PDM::internal::Solid_shell_3::of(seeded, 0.1));
    if(have_geometry && fs::exists(geometry + "/mergedChecks/mergedChecks.stl")) {
      PDM::Triangle_surface_3 checks;
      std::string error;
      PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(geometry + "/mergedChecks/mergedChecks.stl", checks, error), error);
      PDM3_CHECK(!PDM::internal::Solid_shell_3::of(checks, 0.1));
    }
    return std::to_string(points) + " points on " + std::to_string(solids.size()) + " solids, " + std::to_string(inside) + " inside";
  });

  // A plate 2 x 2 x 0.1 at H = 0.5: the spacing follows its thickness (0.4 of it), and the
  // crust's cells of the two faces do not meet: the volume is the plate's.
  run_case("thin plate at H = 5 thicknesses (spacing by thickness, crust pipeline)", [&]() {
    const PDM::Triangle_surface_3 plate = prism({{{-1, -1}}, {{1, -1}}, {{1, 1}}, {{-1, 1}}}, 0, 0.1);
    PDM::internal::Background_mesh_3 bg(plate);
    bg.build();
    PDM::internal::Surface_features_3 features(plate, bg, 30);
    features.build();
    const PDM::internal::Sizing_field_3 size(plate, features, 0.5, 0.25, 0.5 / 16);
    double hi = 0;     // on both faces, away from the vertices: 0.04, plus the grading between sources
    for(double x : {-0.7, 0.1, 0.45}) for(double z : {0.0, 0.1}) hi = std::max(hi, size({{x, 0.3 * x + 0.05, z}}));
    PDM3_CHECK_MSG(hi <= 0.06, "spacing on the faces up to " + str(hi));
    PDM::Report r;
    const PDM::Polyhedral_mesh_3 m = mesh(plate, 0.5, PDM::Concave_method::CUT, &r, {}, PDM::Pipeline::CRUST);
    Mesh_stats st = check_mesh(m, plate, true, 5e-3, 2e-2);
    return require(st, describe(st) + ", spacing on the faces " + str(hi));
  });

  struct Built
  {
    std::string name;
    const PDM::Triangle_surface_3* surface;
    double size;
    std::size_t concave_edges;   // of the model
  };
  for(const Built& b : {Built{"octantRemovedCube", &octant, 0.1, 3}, Built{"rotatedL", &rotated_l, 0.12, 1},
                        Built{"notchPrism", &notch, 0.17, 1}, Built{"octantRemovedCube", &octant, 0.065, 3},
                        Built{"rotatedL", &rotated_l, 0.08, 1}, Built{"notchPrism", &notch, 0.11, 1}})
    run_case(b.name + " size " + str(b.size), [&b]() {
      PDM3_CHECK(input_volume(*b.surface) > 0);
      validate_surface(*b.surface, b.name);
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(*b.surface, b.size, PDM::Concave_method::CUT, &r);
      Mesh_stats st = check_mesh(m, *b.surface, true);
      if(r.concave_edges != b.concave_edges)
        st.errors.push_back("report: " + std::to_string(r.concave_edges) + " concave model edges, expected "
                            + std::to_string(b.concave_edges));
      also(st, [&]() { check_with_openfoam(m, b.name + "_" + str(b.size)); });
      return require(st, describe(st) + ", concave model edges " + std::to_string(r.concave_edges));
    });

  // Planar only to rounding: a model turned (its faces' points coplanar to rounding, their
  // planes fitted), and then rounded to floats as a binary STL holds it. The planar pipeline
  // takes them (the model's edges and corners where the fitted planes meet, exactly): closed,
  // convex cells, the volume the model's. cavityClipped has an L-shaped face and a concave
  // edge; the octant removed from a cube, three concave edges at a corner.
  auto to_floats = [](PDM::Triangle_surface_3 s) {
    for(Vec& p : s.points)
      for(double& x : p) {
        volatile float f = float(x);   // GCC 12 at -O2 -frounding-math leaves some of x unrounded otherwise
        x = f;
      }
    return s;
  };
  std::vector<std::pair<std::string, PDM::Triangle_surface_3> > turned;
  if(have_model("cavityClipped/cavityClipped.stl")) {
    PDM::Triangle_surface_3 t = read("cavityClipped");
    transform(t, 1.13, 0, 0, 1.0, {{0, 0, 0}});
    turned.emplace_back("cavityClipped turned about x", t);
    turned.emplace_back("cavityClipped turned about x, in floats", to_floats(t));
    transform(t, 0, 0.4, 0.9, 1.0, {{0, 0, 0}});
    turned.emplace_back("cavityClipped turned about x, y and z, in floats", to_floats(t));
    transform(t, 0, 0, 0, 1.0, {{1000.25, -500.5, 250.125}});   // floats there are 6e-5 apart
    turned.emplace_back("cavityClipped turned, moved by 1000, in floats", to_floats(t));
  }
  PDM::Triangle_surface_3 octant_turned = octant;
  transform(octant_turned, 0.3, 0.5, 0.7, 1.0, {{0, 0, 0}});
  turned.emplace_back("octantRemovedCube turned, in floats", to_floats(octant_turned));
  for(const auto& t : turned)
    run_case(t.first + ": planar pipeline", [&t]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(t.second, 0.1, PDM::Concave_method::CUT, &r);
      // the patches lie on the fitted planes, the input's triangles within rounding of them
      const double rounding = PDM::internal::Domain_3<CGAL::Epeck>::float_rounding_of(t.second);
      Mesh_stats st = check_mesh(m, t.second, true, 1e-9, std::max(1e-9, 10 * rounding));
      if(!r.planar_pipeline) st.errors.push_back("not meshed by the planar pipeline");
      if(r.concave_edges == 0) st.errors.push_back("no concave model edge found");
      return require(st, describe(st) + ", concave model edges " + std::to_string(r.concave_edges));
    });

  // (5a) the conical decomposition (Algorithm III): every cut cell split into cones from
  // its concave vertex; the cones convex, the mesh closed and conforming, its volume the
  // model's; cells with one concave edge (rotatedL, notchPrism, cavityClipped), a vertex
  // of two concave edges and a convex one (barOnWall) and of three (octantRemovedCube)
  const PDM::Triangle_surface_3 bar_on_wall = voxel_solid({{{0, 0, 0}}, {{0, 1, 0}}, {{0, 0, 1}}, {{0, 1, 1}}, {{1, 0, 0}}}, 0.5);
  std::vector<Built> cone_models = {Built{"octantRemovedCube", &octant, 0.1, 3}, Built{"barOnWall", &bar_on_wall, 0.1, 2},
                                    Built{"rotatedL", &rotated_l, 0.12, 1}, Built{"notchPrism", &notch, 0.17, 1}};
  const PDM::Triangle_surface_3 cavity_for_cones = have_model("cavityClipped/cavityClipped.stl") ? read("cavityClipped")
                                                                                                 : PDM::Triangle_surface_3();
  if(!cavity_for_cones.points.empty()) cone_models.push_back(Built{"cavityClipped", &cavity_for_cones, 0.1, 1});
  // The paper's Algorithm IV at a vertex of two concave edges (its Fig. 8): the cuts along
  // the edges to their meeting line, then a third cut through the meeting line along the
  // bisector of the edges' directions; barOnWall's vertex (0.5, 0.5, 0.5) has the concave
  // edges towards -y and -z and a convex one towards +x: the cuts x = z and x = y meet in
  // x = y = z, the third cut is y = z, and the three cells are where x, y or z is the largest
  run_case("Algorithm IV at two concave edges: barOnWall's vertex in three pieces, the third cut y = z", [&bar_on_wall]() {
    typedef CGAL::Epeck EK;
    PDM::internal::Domain_3<EK> d(bar_on_wall);
    d.classify();
    std::size_t v = bar_on_wall.points.size();
    for(std::size_t c : d.corners)
      if(bar_on_wall.points[c] == std::array<double, 3>{{0.5, 0.5, 0.5}}) v = c;
    PDM3_CHECK(v < bar_on_wall.points.size());
    auto inside = [](const std::array<double, 3>&) { return true; };
    PDM::internal::Corner_decomposition_3<EK, decltype(inside)> corner(d, inside);
    const std::vector<PDM::internal::Cone<EK> > pieces = corner(v);
    PDM3_CHECK_MSG(pieces.size() == 3, std::to_string(pieces.size()) + " pieces");
    const EK::Point_3 p(0.5, 0.5, 0.5);
    std::size_t third = 0;
    for(const auto& cone : pieces)
      for(const auto& c : cone)
        if(c.label.kind == PDM::internal::Plane_label::CUT && (c.label.id >> 1) == std::int64_t(d.edges.size() + v)) {
          ++third;
          PDM3_CHECK(c.plane.has_on(p) && c.plane.has_on(p + EK::Vector_3(1, 1, 1)) && c.plane.has_on(p + EK::Vector_3(0, 1, 1)));
        }
    PDM3_CHECK_MSG(third == 2, "the third cut bounds " + std::to_string(third) + " pieces");
    // each piece is where one coordinate is the largest: its direction inside, the others out
    const EK::Vector_3 axes[3] = {EK::Vector_3(1, -0.1, -0.2), EK::Vector_3(-0.2, 1, 0.1), EK::Vector_3(-0.2, 0.1, 1)};   // in the fluid
    for(const EK::Vector_3& a : axes) {
      std::size_t holding = 0;
      for(const auto& cone : pieces) {
        bool in = true;
        for(const auto& c : cone) in = in && c.plane.oriented_side(p + a) != CGAL::ON_POSITIVE_SIDE;
        holding += in;
      }
      PDM3_CHECK_MSG(holding == 1, std::to_string(holding) + " pieces hold a direction");
    }
    return std::string("3 pieces: x, y or z the largest, the third cut y = z");
  });

  for(const Built& b : cone_models)
    run_case(b.name + " size " + str(b.size) + " CONE", [&b]() {
      PDM::Report cut, cone;
      const PDM::Polyhedral_mesh_3 mc = mesh(*b.surface, b.size, PDM::Concave_method::CUT, &cut);
      const PDM::Polyhedral_mesh_3 m = mesh(*b.surface, b.size, PDM::Concave_method::CONE, &cone);
      Mesh_stats st = check_mesh(m, *b.surface, true);
      also(st, [&]() {
        PDM3_CHECK_MSG(cone.concave_edges == b.concave_edges, std::to_string(cone.concave_edges) + " concave model edges");
        PDM3_CHECK_MSG(cone.undecomposed_sites == 0, std::to_string(cone.undecomposed_sites) + " cut sites not decomposed");
        PDM3_CHECK_MSG(cone.decomposed_cells > 0 && cone.cone_cells > 2 * cone.decomposed_cells,
                       std::to_string(cone.decomposed_cells) + " cells into " + std::to_string(cone.cone_cells) + " cones");
        PDM3_CHECK_MSG(m.number_of_cells == mc.number_of_cells - cone.decomposed_cells + cone.cone_cells,
                       std::to_string(m.number_of_cells) + " cells, " + std::to_string(mc.number_of_cells) + " cut");
        PDM3_CHECK_MSG(m.cell_zones.size() == 1 && m.cell_zones[0].name == "cones"
                       && m.cell_zones[0].cells.size() == cone.cone_cells, "no cellZone cones of every cone");
        // no new point but the concave edge sites themselves (two cut cells each)
        PDM3_CHECK_MSG(m.points.size() > mc.points.size() && m.points.size() - mc.points.size() <= cone.decomposed_cells / 2,
                       std::to_string(m.points.size()) + " points, " + std::to_string(mc.points.size()) + " cut");
      });
      also(st, [&]() { check_with_openfoam(m, b.name + "_cone"); });
      const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
      return require(st, describe(st) + ", " + std::to_string(cone.decomposed_cells) + " cut cells into "
                           + std::to_string(cone.cone_cells) + " cones, smallest cell over its neighbours' median "
                           + str(q.min_relative_volume));
    });

  // (5a') non-manifold surface insertion and healing (Algorithm II): the strips along the
  // concave edges inserted into TetGen's tetrahedralization, the dual cut along them and
  // healed at their free edges. The mesh closed and conforming, the model's volume and
  // patch areas (the tetrahedral dual's cells need not be convex); internal faces on the
  // strips separate cells on their two sides and cover much of them; Mesh OK.
  std::vector<Built> insert_models = cone_models;
  const PDM::Triangle_surface_3 sphere_for_strips = have_model("octantCutSphere/octantCutSphere.stl") ? read("octantCutSphere")
                                                                                                     : PDM::Triangle_surface_3();
  if(!sphere_for_strips.points.empty()) insert_models.push_back(Built{"octantCutSphere", &sphere_for_strips, 0.1, 3});
  for(const Built& b : insert_models)
    run_case(b.name + " size " + str(b.size) + " INSERT", [&b]() {
      PDM::Report r;
      const PDM::Polyhedral_mesh_3 m = mesh(*b.surface, b.size, PDM::Concave_method::INSERT, &r);
      Mesh_stats st = check_mesh(m, *b.surface, false);
      const PDM::internal::Concave_strips_3 strips = PDM::internal::concave_strips(*b.surface, 30, b.size);
      const Strip_faces on = faces_on_strips(m, *b.surface, strips);
      also(st, [&]() {
        PDM3_CHECK_MSG(r.strip_triangles == strips.triangles.size() && r.strip_triangles > 0 && r.dropped_strip_triangles == 0,
                       std::to_string(r.strip_triangles) + " strip triangles, " + std::to_string(r.dropped_strip_triangles) + " left out");
        PDM3_CHECK_MSG(r.cut_sites > 0 && r.healed_sites > 0,
                       std::to_string(r.cut_sites) + " vertices cut, " + std::to_string(r.healed_sites) + " healed");
        PDM3_CHECK_MSG(on.wrong_sides == 0, std::to_string(on.wrong_sides) + " faces on a strip with both cells on one side");
        PDM3_CHECK_MSG(on.area > 0.3 * on.strip_area, "faces on the strips: " + str(on.area) + " of " + str(on.strip_area));
      });
      also(st, [&]() { check_with_openfoam(m, b.name + "_insert"); });
      const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
      return require(st, describe(st) + ", " + std::to_string(r.strip_triangles) + " strip triangles, "
                           + std::to_string(r.cut_sites) + " vertices cut, " + std::to_string(r.healed_sites)
                           + " healed, faces on the strips " + str(on.area / on.strip_area) + " of their area, max non-orthogonality "
                           + str(q.max_non_orthogonality));
    });

  // (5a'') a user's own internal fin: a square floating in the unit cube, read from one OFF
  // file with the cube (an open piece inside a closed one), cut along and healed by the
  // tetrahedral pipeline; refused by the others, and where it is not inside the solid
  run_case("internal fin read from the input, INSERT", []() {
    const PDM::Triangle_surface_3 cube = voxel_solid({{{0, 0, 0}}}, 1.0);
    auto with_fin = [&](double x, double y0, double y1, const std::string& name) {
      const fs::path path = fs::temp_directory_path() / ("pdm3_test_dual_mesh_" + std::to_string(getpid()) + "_" + name + ".off");
      std::ofstream out(path);
      out << std::setprecision(17) << "OFF\n" << cube.points.size() + 4 << " " << cube.triangles.size() + 2 << " 0\n";
      for(const auto& p : cube.points) out << p[0] << " " << p[1] << " " << p[2] << "\n";
      out << x << " " << y0 << " 0.25\n" << x << " " << y1 << " 0.25\n" << x << " " << y1 << " 0.75\n" << x << " " << y0 << " 0.75\n";
      for(const auto& t : cube.triangles) out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
      const std::size_t n = cube.points.size();
      out << "3 " << n << " " << n + 1 << " " << n + 2 << "\n3 " << n << " " << n + 2 << " " << n + 3 << "\n";
      return path.string();
    };
    PDM::Triangle_surface_3 s;
    std::string error;
    PDM3_CHECK_MSG(PDM::IO::read_triangle_surface(with_fin(0.5, 0.25, 0.75, "fin"), s, error), error);
    PDM3_CHECK(s.fin_triangles.size() == 2 && s.triangles.size() == cube.triangles.size());
    PDM::Report r;
    const PDM::Polyhedral_mesh_3 m = mesh(s, 0.1, PDM::Concave_method::INSERT, &r);
    Mesh_stats st = check_mesh(m, s, false);
    PDM::internal::Concave_strips_3 fin;
    fin.triangles = s.fin_triangles;
    const Strip_faces on = faces_on_strips(m, s, fin);
    also(st, [&]() {
      PDM3_CHECK_MSG(r.fin_triangles == 2 && r.strip_triangles == 0 && r.cut_sites > 0 && r.healed_sites >= 4,
                     std::to_string(r.cut_sites) + " vertices cut, " + std::to_string(r.healed_sites) + " healed");
      PDM3_CHECK_MSG(on.wrong_sides == 0 && on.area > 0.3 * on.strip_area && on.area < on.strip_area,
                     "faces on the fin: " + str(on.area) + " of " + str(on.strip_area));
    });
    also(st, [&]() { check_with_openfoam(m, "internal_fin"); });
    bool refused = false;
    try { mesh(s, 0.1, PDM::Concave_method::CUT); }
    catch(const std::invalid_argument& e) { refused = std::string(e.what()).find("internal fins") != std::string::npos; }
    also(st, [&]() { PDM3_CHECK_MSG(refused, "the planar pipeline did not refuse the fin by name"); });
    refused = false;   // TetGen makes the points: given ones are refused, not dropped
    try { mesh(s, 0.1, PDM::Concave_method::INSERT, nullptr, {{{0.5, 0.5, 0.4}}}); }
    catch(const std::invalid_argument& e) { refused = std::string(e.what()).find("interior points") != std::string::npos; }
    also(st, [&]() { PDM3_CHECK_MSG(refused, "INSERT with interior points not refused"); });
    PDM::Triangle_surface_3 bad;
    also(st, [&]() {
      PDM3_CHECK(!PDM::IO::read_triangle_surface(with_fin(0.5, 0.25, 1.25, "fin_through"), bad, error));
      PDM3_CHECK_MSG(error.find("crosses the surface") != std::string::npos, error);
      PDM3_CHECK(!PDM::IO::read_triangle_surface(with_fin(2.0, 0.25, 0.75, "fin_outside"), bad, error));
      PDM3_CHECK_MSG(error.find("not inside the solid") != std::string::npos, error);
    });
    return require(st, describe(st) + ", " + std::to_string(r.cut_sites) + " vertices cut, " + std::to_string(r.healed_sites)
                         + " healed, faces on the fin " + str(on.area / on.strip_area) + " of its area");
  });

  // (5b) above 20,000 sites the sites are inserted on threads (CGAL's parallel
  // triangulation, stored in another order run after run): the same mesh as on one
  // thread, and a right one (cut pieces at three concave edges, sites on model planes)
  run_large_case("parallel insertion: octantRemovedCube size 0.03 on 1 and 2 threads", [&octant]() {
    PDM::Report r;
    const PDM::Polyhedral_mesh_3 m = PDM::polyhedral_dual_mesh_3(octant, CGAL::parameters::target_cell_size(0.03).report(r));
    Mesh_stats st = check_mesh(m, octant, true);
    also(st, [&]() { PDM3_CHECK_MSG(r.sites > 20000, std::to_string(r.sites) + " sites: not a parallel insertion"); });
    for(int run = 0; run < 2; ++run)
      also(st, [&]() {
        const PDM::Polyhedral_mesh_3 m2 =
            PDM::polyhedral_dual_mesh_3(octant, CGAL::parameters::target_cell_size(0.03).number_of_threads(2));
        PDM3_CHECK_MSG(m2.points == m.points && m2.faces == m.faces && m2.owner == m.owner && m2.neighbour == m.neighbour,
                       "another mesh on two threads");
      });
    also(st, [&]() { check_with_openfoam(m, "octantRemovedCube_0.03"); });
    return require(st, describe(st) + ", " + std::to_string(r.sites) + " sites, the same on two threads twice");
  });

  // (6) bad sizes
  for(double size : {-1.0, std::numeric_limits<double>::quiet_NaN()})
    run_case("bad size " + str(size), [&octant, size]() {
      bool thrown = false;
      std::string other;
      try { mesh(octant, size); }
      catch(const std::invalid_argument&) { thrown = true; }
      catch(const std::exception& e) { other = e.what(); }
      PDM3_CHECK_MSG(thrown, other.empty() ? "no exception (the mesher ran with some default size)"
                                           : "not std::invalid_argument: " + other);
      return std::string("std::invalid_argument thrown");
    });

  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  std::cout << "total time " << std::fixed << std::setprecision(1) << total << " s" << std::defaultfloat << "\n";
  if(!failures.empty())
  {
    std::cout << "failed cases:";
    for(const std::string& f : failures) std::cout << " [" << f << "]";
    std::cout << "\n";
  }
  if(skipped) std::cout << skipped << " skipped\n";
  if(left_out) std::cout << left_out << " large cases left out (PDM3_SMALL=1)\n";
  std::cout << passed << " passed, " << failed << " failed" << std::endl;
  return failed > 0 ? EXIT_FAILURE : EXIT_SUCCESS;
}
