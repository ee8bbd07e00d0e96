// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_QUALITY_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_QUALITY_H

#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/huge_page_allocator.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief Quality measures of a `Polyhedral_mesh_3`, computed as OpenFOAM's `checkMesh` does.
Angles are in degrees.
*/
struct Mesh_quality
{
  std::size_t cells = 0, faces = 0, internal_faces = 0, points = 0;
  double min_volume = 0, max_volume = 0, total_volume = 0;
  double max_volume_ratio = 1;           ///< max over internal faces of larger / smaller neighbour volume
  /// min over cells with a neighbour of the cell's volume over the median volume of the
  /// cells it shares a face with (1: a cell as large as its neighbours)
  double min_relative_volume = 1;
  double max_non_orthogonality = 0;      ///< degrees
  double average_non_orthogonality = 0;  ///< degrees, over internal faces
  double max_skewness = 0;
  double max_warpage = 0;                ///< degrees: the largest angle under which a face's points leave its plane
  std::size_t concave_cells = 0, non_closed_cells = 0, negative_volume_cells = 0, wrongly_oriented_faces = 0;
  std::vector<double> patch_area;        ///< one per patch, same order as `Polyhedral_mesh_3::patches`
};

namespace internal {

typedef std::array<double, 3> Vec3;

inline Vec3 operator+(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
inline Vec3 operator-(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
inline Vec3 operator*(double s, const Vec3& a) { return {{s * a[0], s * a[1], s * a[2]}}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b)
{ return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}}; }
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

inline double angle_degrees(const Vec3& a, const Vec3& b)
{
  return std::atan2(norm(cross(a, b)), dot(a, b)) * 180.0 / 3.14159265358979323846;
}

inline Vec3 face_average_point(const Polyhedral_mesh_3& mesh, const std::vector<std::size_t>& f)
{
  Vec3 c = {{0, 0, 0}};
  for(std::size_t id : f) c = c + mesh.points[id];
  return (1.0 / double(f.size())) * c;
}

/// Face centre and area vector as in primitiveMeshFaceCentresAndAreas.C.
inline void face_centre_and_area(const Polyhedral_mesh_3& mesh, const std::vector<std::size_t>& f,
                                 Vec3& centre, Vec3& area)
{
  const Foam_face_geometry g = foam_face_geometry(mesh.points, f);
  centre = g.centre;
  area = g.area;
}

/// The angle under which the face's points leave its plane (through its average point,
/// normal to its area vector): the largest distance to the plane over the largest
/// distance from the average point, as an angle. Unlike the fan triangles' normals, this
/// does not turn with the rounding of a very short edge.
inline double face_warpage(const Polyhedral_mesh_3& mesh, const std::vector<std::size_t>& f, const Vec3& area)
{
  const double a = norm(area);
  if(f.size() == 3 || a == 0) return 0;
  const Vec3 average = face_average_point(mesh, f), n = (1.0 / a) * area;
  double off = 0, radius = 0;
  for(std::size_t id : f)
  {
    const Vec3 d = mesh.points[id] - average;
    off = std::max(off, std::abs(dot(d, n)));
    radius = std::max(radius, norm(d));
  }
  return radius > 0 ? std::atan2(off, radius) * 180.0 / 3.14159265358979323846 : 0.0;
}

struct Mesh_geometry
{
  Big_vector<Vec3> face_centres, face_areas, cell_centres;
  Big_vector<double> cell_volumes;
};

/// The faces of each cell in face order (a counting sort of the owners and
/// neighbours): those of cell c are `face[start[c]]`, ..., `face[start[c + 1] - 1]`.
struct Faces_of_cells
{
  Big_vector<std::size_t> start, face;

  explicit Faces_of_cells(const Polyhedral_mesh_3& mesh) : start(mesh.number_of_cells + 1, 0)
  {
    const std::size_t ni = mesh.neighbour.size();
    for(std::size_t f = 0; f < mesh.faces.size(); ++f) {
      ++start[mesh.owner[f] + 1];
      if(f < ni) ++start[mesh.neighbour[f] + 1];
    }
    for(std::size_t c = 0; c < mesh.number_of_cells; ++c) start[c + 1] += start[c];
    face.resize(start.back());
    Big_vector<std::size_t> next(start.begin(), start.end() - 1);
    for(std::size_t f = 0; f < mesh.faces.size(); ++f) {
      face[next[mesh.owner[f]]++] = f;
      if(f < ni) face[next[mesh.neighbour[f]]++] = f;
    }
  }
  std::size_t size(std::size_t c) const { return start[c + 1] - start[c]; }
};

/// Cell centres and volumes as in primitiveMeshCellCentresAndVols.C, cell by cell on
/// `threads` threads (each cell's faces in face order: the sums are those of OpenFOAM's
/// loop over the faces).
inline void compute_cells(const Polyhedral_mesh_3& mesh, const Faces_of_cells& of, Mesh_geometry& g, int threads = 1)
{
  const std::size_t nc = mesh.number_of_cells;
  g.cell_centres.assign(nc, Vec3{{0, 0, 0}});
  g.cell_volumes.assign(nc, 0.);
  for_each_index(threads, nc, [&](std::size_t c) {
    Vec3 estimate = {{0, 0, 0}};
    for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) estimate = estimate + g.face_centres[of.face[k]];
    if(of.size(c) > 0) estimate = (1.0 / double(of.size(c))) * estimate;
    Vec3 centre = {{0, 0, 0}};
    double volume = 0;
    for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) {
      const std::size_t f = of.face[k];
      const double v = mesh.owner[f] == c ? dot(g.face_areas[f], g.face_centres[f] - estimate)
                                          : dot(g.face_areas[f], estimate - g.face_centres[f]);
      centre = centre + v * (0.75 * g.face_centres[f] + 0.25 * estimate);
      volume += v;
    }
    g.cell_centres[c] = std::abs(volume) > foam_v_small ? (1.0 / volume) * centre : estimate;
    g.cell_volumes[c] = volume / 3.0;
  }, 1024);
}

inline Mesh_geometry compute_geometry(const Polyhedral_mesh_3& mesh, const Faces_of_cells& of, int threads = 1)
{
  Mesh_geometry g;
  g.face_centres.resize(mesh.faces.size());
  g.face_areas.resize(mesh.faces.size());
  for_each_index(threads, mesh.faces.size(), [&](std::size_t f) {
    face_centre_and_area(mesh, mesh.faces[f], g.face_centres[f], g.face_areas[f]);
  }, 4096);
  compute_cells(mesh, of, g, threads);
  return g;
}

inline Mesh_geometry compute_geometry(const Polyhedral_mesh_3& mesh, int threads = 1)
{
  return compute_geometry(mesh, Faces_of_cells(mesh), threads);
}

/// Normalised skewness (primitiveMeshTools::faceSkewness, internal, and
/// boundaryFaceSkewness) of a face of centre `fc`, area vector `area` and `n` points
/// `point(0)`, ..., `point(n - 1)`, between the cells of centres `own_cc` and
/// `*nei_cc` (null on the boundary).
template <class PointOf>
double skewness(const Vec3& fc, const Vec3& area, const Vec3& own_cc, const Vec3* nei_cc, std::size_t n,
                const PointOf& point)
{
  const Vec3 cpf = fc - own_cc;
  Vec3 d;
  double scale;
  if(nei_cc != nullptr) { d = *nei_cc - own_cc; scale = 0.2; }
  else
  {
    const double mag_area = norm(area);
    const Vec3 normal = mag_area > foam_v_small ? (1.0 / mag_area) * area : Vec3{{0, 0, 0}};
    d = dot(normal, cpf) * normal;
    scale = 0.4;
  }
  const Vec3 sv = cpf - (dot(area, cpf) / (dot(area, d) + foam_root_v_small)) * d;
  const Vec3 sv_hat = (1.0 / (norm(sv) + foam_root_v_small)) * sv;
  double fd = scale * norm(d) + foam_root_v_small;
  for(std::size_t i = 0; i < n; ++i) fd = std::max(fd, std::abs(dot(sv_hat, point(i) - fc)));
  return norm(sv) / fd;
}

/// The skewness of face f of `mesh`.
inline double face_skewness(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, std::size_t f)
{
  const std::vector<std::size_t>& face = mesh.faces[f];
  const Vec3* nei = f < mesh.neighbour.size() ? &g.cell_centres[mesh.neighbour[f]] : nullptr;
  return skewness(g.face_centres[f], g.face_areas[f], g.cell_centres[mesh.owner[f]], nei, face.size(),
                  [&](std::size_t i) -> const Vec3& { return mesh.points[face[i]]; });
}

/// Cosine between the owner->neighbour vector and the face area (primitiveMeshTools::faceOrthogonality).
inline double orthogonality(const Vec3& own_cc, const Vec3& nei_cc, const Vec3& area)
{
  const Vec3 d = nei_cc - own_cc;
  return dot(d, area) / (norm(d) * norm(area) + foam_root_v_small);
}

inline double face_orthogonality(const Mesh_geometry& g, std::size_t f, std::size_t own, std::size_t nei)
{
  return orthogonality(g.cell_centres[own], g.cell_centres[nei], g.face_areas[f]);
}

/// Scratch space of `is_concave()`, one per thread.
struct Cell_scratch
{
  std::vector<std::size_t> points;
  std::vector<Vec3> coordinates;
  std::vector<std::size_t> table;     // open addressing: point index + 1, 0 for a free slot
  std::vector<double> volumes;        // the neighbours' volumes
};

// The distinct points of cell c's faces, in the order first met, into `scratch.points`.
inline void distinct_cell_points(const Polyhedral_mesh_3& mesh, const Faces_of_cells& of, std::size_t c,
                                 Cell_scratch& scratch)
{
  std::size_t n = 0;
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) n += mesh.faces[of.face[k]].size();
  std::size_t size = 16;
  while(size < 2 * n) size *= 2;
  if(scratch.table.size() < size) scratch.table.assign(size, 0);
  const std::size_t mask = size - 1;
  scratch.points.clear();
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k)
    for(std::size_t id : mesh.faces[of.face[k]]) {
      std::size_t slot = std::size_t((std::uint64_t(id) * 0x9e3779b97f4a7c15ull) >> 40) & mask;
      while(scratch.table[slot] != 0 && scratch.table[slot] != id + 1) slot = (slot + 1) & mask;
      if(scratch.table[slot] == 0) { scratch.table[slot] = id + 1; scratch.points.push_back(id); }
    }
  for(std::size_t id : scratch.points) {      // free the slots again
    std::size_t slot = std::size_t((std::uint64_t(id) * 0x9e3779b97f4a7c15ull) >> 40) & mask;
    while(scratch.table[slot] != id + 1) slot = (slot + 1) & mask;
    scratch.table[slot] = 0;
  }
}

/// Whether the cell holds a point outside the plane of one of its faces (not holding
/// that point) by more than 1e-9 of its bounding-box diagonal, plus what the rounding
/// of coordinates far from the origin explains; faces below 1e-9 of its surface area
/// `sum_mag` are not tested against.
inline bool is_concave(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, const Faces_of_cells& of, std::size_t c,
                       double sum_mag, Cell_scratch& scratch)
{
  std::vector<std::size_t>& cell_points = scratch.points;
  std::vector<Vec3>& xyz = scratch.coordinates;
  distinct_cell_points(mesh, of, c, scratch);
  xyz.clear();
  Vec3 lo = {{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}};
  Vec3 hi = (-1.0) * lo;
  for(std::size_t id : cell_points) {
    xyz.push_back(mesh.points[id]);
    for(int i = 0; i < 3; ++i) { lo[i] = std::min(lo[i], xyz.back()[i]); hi[i] = std::max(hi[i], xyz.back()[i]); }
  }
  const double size = cell_points.empty() ? 0. : norm(hi - lo);
  // the points' own rounding, far from the origin: a coordinate's ulp, in the point and
  // in the face's centre, and turning the face's normal by up to that over its size
  const double magnitude = std::max({std::abs(lo[0]), std::abs(lo[1]), std::abs(lo[2]),
                                     std::abs(hi[0]), std::abs(hi[1]), std::abs(hi[2])});
  const double rounding = 16 * std::numeric_limits<double>::epsilon() * magnitude;
  const double tiny_face = 1e-9;     // of the cell's surface area
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k)
  {
    const std::size_t f = of.face[k];
    const double mag_area = norm(g.face_areas[f]);
    if(!(mag_area > tiny_face * sum_mag)) continue;     // its points' rounding decides its plane
    const double tolerance = 1e-9 * size + rounding * (1 + size / std::sqrt(mag_area));
    const Vec3 normal = ((mesh.owner[f] == c) ? 1.0 : -1.0) / mag_area * g.face_areas[f];
    const Vec3& centre = g.face_centres[f];
    double highest = -std::numeric_limits<double>::max();     // over all the cell's points first
    for(const Vec3& x : xyz) highest = std::max(highest, dot(normal, x - centre));
    if(!(highest > tolerance)) continue;
    const std::vector<std::size_t>& own_points = mesh.faces[f];     // then without the face's own (warped) points
    for(std::size_t i = 0; i < cell_points.size(); ++i)
      if(dot(normal, xyz[i] - centre) > tolerance
         && std::find(own_points.begin(), own_points.end(), cell_points[i]) == own_points.end())
        return true;
  }
  return false;
}

/// Per-cell closedness and concavity, cell by cell on `threads` threads: outward area
/// sums and point-vs-face-plane tests.
// Cell c's volume over the median volume of its face neighbours (1 without any).
inline double volume_over_neighbours_median(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g,
                                            const Faces_of_cells& of, std::size_t c, std::vector<double>& volumes)
{
  volumes.clear();
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) {
    const std::size_t f = of.face[k];
    if(f < mesh.neighbour.size()) volumes.push_back(std::abs(g.cell_volumes[mesh.owner[f] == c ? mesh.neighbour[f] : mesh.owner[f]]));
  }
  if(volumes.empty()) return 1;
  const auto mid = volumes.begin() + std::ptrdiff_t(volumes.size() / 2);
  std::nth_element(volumes.begin(), mid, volumes.end());
  return *mid > 0 ? std::abs(g.cell_volumes[c]) / *mid : 1;
}

inline void check_cells(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, const Faces_of_cells& of, Mesh_quality& q,
                        int threads = 1)
{
  const std::size_t nc = mesh.number_of_cells;
  Big_vector<unsigned char> flags(nc, 0);     // 1: not closed, 2: concave
  std::atomic<double> smallest_relative(1.0);     // a min: the same for any order
  for_each_index(threads, nc, [&](std::size_t c) {
    thread_local Cell_scratch scratch;
    const double relative = volume_over_neighbours_median(mesh, g, of, c, scratch.volumes);
    for(double now = smallest_relative.load(); relative < now && !smallest_relative.compare_exchange_weak(now, relative);) {}
    Vec3 sum_area = {{0, 0, 0}};
    double sum_mag = 0;
    for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k)
    {
      const std::size_t f = of.face[k];
      sum_area = mesh.owner[f] == c ? sum_area + g.face_areas[f] : sum_area - g.face_areas[f];
      sum_mag += norm(g.face_areas[f]);
    }
    // closedness tolerance: |sum of outward area vectors| > 1e-6 * total face area
    flags[c] = (norm(sum_area) > 1e-6 * sum_mag ? 1 : 0) | (is_concave(mesh, g, of, c, sum_mag, scratch) ? 2 : 0);
  }, 1024);
  for(unsigned char x : flags) { q.non_closed_cells += (x & 1); q.concave_cells += (x >> 1); }
  q.min_relative_volume = smallest_relative.load();
}

/// Face pyramid check (primitiveMeshCheck checkFacePyramids, minPyrVol = -small).
inline bool is_wrongly_oriented(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, std::size_t f)
{
  const double own_pyramid = dot(g.face_areas[f], g.face_centres[f] - g.cell_centres[mesh.owner[f]]) / 3.0;
  if(own_pyramid < -foam_small) return true;
  if(f < mesh.neighbour.size())
  {
    const double nei_pyramid = dot(g.face_areas[f], g.cell_centres[mesh.neighbour[f]] - g.face_centres[f]) / 3.0;
    if(nei_pyramid < -foam_small) return true;
  }
  return false;
}

// The face measures of a block of faces, reduced.
struct Face_measures
{
  double max_skewness = 0, max_warpage = 0, max_angle = 0, sum_angle = 0, max_ratio = 1;
  std::size_t wrong = 0;
};

inline void measure_face(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, std::size_t f, Face_measures& x)
{
  x.max_skewness = std::max(x.max_skewness, face_skewness(mesh, g, f));
  x.max_warpage = std::max(x.max_warpage, face_warpage(mesh, mesh.faces[f], g.face_areas[f]));
  x.wrong += is_wrongly_oriented(mesh, g, f);
  if(f >= mesh.neighbour.size()) return;
  const double cosine = face_orthogonality(g, f, mesh.owner[f], mesh.neighbour[f]);
  const double angle = std::acos(std::max(-1.0, std::min(1.0, cosine))) * 180.0 / 3.14159265358979323846;
  x.max_angle = std::max(x.max_angle, angle);
  x.sum_angle += angle;
  const double v1 = std::abs(g.cell_volumes[mesh.owner[f]]), v2 = std::abs(g.cell_volumes[mesh.neighbour[f]]);
  const double smaller = std::min(v1, v2), larger = std::max(v1, v2);
  x.max_ratio = std::max(x.max_ratio, smaller > 0 ? larger / smaller : std::numeric_limits<double>::infinity());
}

// Skewness, warpage, orientation, non-orthogonality and volume ratio of every face:
// in fixed blocks of faces on the threads, the blocks reduced in order (the same
// average for any number of threads).
inline void check_faces(const Polyhedral_mesh_3& mesh, const Mesh_geometry& g, Mesh_quality& q, int threads = 1)
{
  const std::size_t ni = mesh.neighbour.size(), nf = mesh.faces.size(), block = 4096;
  std::vector<Face_measures> blocks((nf + block - 1) / block);
  for_each_index(threads, blocks.size(), [&](std::size_t b) {
    for(std::size_t f = b * block; f < std::min(nf, (b + 1) * block); ++f) measure_face(mesh, g, f, blocks[b]);
  });
  double sum_angle = 0;
  for(const Face_measures& x : blocks)
  {
    q.max_skewness = std::max(q.max_skewness, x.max_skewness);
    q.max_warpage = std::max(q.max_warpage, x.max_warpage);
    q.wrongly_oriented_faces += x.wrong;
    q.max_non_orthogonality = std::max(q.max_non_orthogonality, x.max_angle);
    sum_angle += x.sum_angle;
    q.max_volume_ratio = std::max(q.max_volume_ratio, x.max_ratio);
  }
  q.average_non_orthogonality = ni > 0 ? sum_angle / double(ni) : 0.;
}

inline bool fail(std::string& problem, const std::string& what) { problem = what; return false; }

// Whether a point is twice in `face`: pair by pair for a small face (no copy), else
// sorted in `scratch`.
inline bool has_repeated_point(const std::vector<std::size_t>& face, std::vector<std::size_t>& scratch)
{
  const std::size_t n = face.size();
  if(n <= 16) {
    for(std::size_t i = 1; i < n; ++i)
      for(std::size_t j = 0; j < i; ++j)
        if(face[i] == face[j]) return true;
    return false;
  }
  scratch.assign(face.begin(), face.end());
  std::sort(scratch.begin(), scratch.end());
  return std::adjacent_find(scratch.begin(), scratch.end()) != scratch.end();
}

// Whether face f has a point out of range, a repeated point or fewer than 3 points,
// or an owner or neighbour out of range or out of order; the problem if so.
inline bool face_is_valid(const Polyhedral_mesh_3& mesh, std::size_t f, std::vector<std::size_t>& sorted,
                          std::string* problem)
{
  auto bad = [&](const std::string& what) {
    if(problem != nullptr) *problem = "face " + std::to_string(f) + ": " + what;
    return false;
  };
  const std::vector<std::size_t>& face = mesh.faces[f];
  for(std::size_t id : face)
    if(id >= mesh.points.size()) return bad("point index out of range");
  if(face.size() < 3 || has_repeated_point(face, sorted)) return bad("fewer than 3 distinct points or a repeated point");
  if(mesh.owner[f] >= mesh.number_of_cells) return bad("owner out of range");
  if(f < mesh.neighbour.size())
  {
    if(mesh.neighbour[f] >= mesh.number_of_cells) return bad("neighbour out of range");
    if(mesh.owner[f] >= mesh.neighbour[f]) return bad("owner >= neighbour (internal face)");
  }
  return true;
}

// Every face valid (on `threads` threads; the first invalid face is reported).
inline bool check_face_indices(const Polyhedral_mesh_3& mesh, std::string& problem, int threads = 1)
{
  if(mesh.owner.size() != mesh.faces.size())
    return fail(problem, "owner has " + std::to_string(mesh.owner.size()) + " entries for "
                         + std::to_string(mesh.faces.size()) + " faces");
  if(mesh.neighbour.size() > mesh.faces.size()) return fail(problem, "more neighbours than faces");
  const std::size_t nf = mesh.faces.size(), block = 4096;
  std::vector<std::size_t> first_invalid((nf + block - 1) / block, nf);
  for_each_index(threads, first_invalid.size(), [&](std::size_t b) {
    thread_local std::vector<std::size_t> sorted;
    for(std::size_t f = b * block; f < std::min(nf, (b + 1) * block) && first_invalid[b] == nf; ++f)
      if(!face_is_valid(mesh, f, sorted, nullptr)) first_invalid[b] = f;
  });
  for(std::size_t f : first_invalid)
    if(f < nf) {
      std::vector<std::size_t> sorted;
      return face_is_valid(mesh, f, sorted, &problem);
    }
  return true;
}

inline bool check_face_order_and_patches(const Polyhedral_mesh_3& mesh, std::string& problem)
{
  for(std::size_t f = 1; f < mesh.neighbour.size(); ++f)
    if(std::make_pair(mesh.owner[f], mesh.neighbour[f]) < std::make_pair(mesh.owner[f - 1], mesh.neighbour[f - 1]))
      return fail(problem, "internal faces are not in upper-triangular order at face " + std::to_string(f));
  std::size_t next = mesh.neighbour.size();
  for(const Polyhedral_mesh_3::Patch& p : mesh.patches)
  {
    if(p.start != next) return fail(problem, "patch " + p.name + " does not start right after the previous faces");
    next += p.size;
  }
  if(next != mesh.faces.size()) return fail(problem, "patches do not cover the boundary faces exactly");
  if(!mesh.cell_region.empty() && mesh.cell_region.size() != mesh.number_of_cells)
    return fail(problem, "cell_region size differs from the number of cells");
  return true;
}

// Whether cell c's edges, oriented outward, pair up; else the problem. `edges` is scratch.
inline bool cell_is_closed(const Polyhedral_mesh_3& mesh, const Faces_of_cells& of, std::size_t c,
                           std::vector<std::pair<std::size_t, std::size_t> >& edges, std::string& problem)
{
  edges.clear();
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k)
  {
    const std::size_t f = of.face[k];
    const std::vector<std::size_t>& face = mesh.faces[f];
    const bool out = mesh.owner[f] == c;
    for(std::size_t i = 0; i < face.size(); ++i)
    {
      const std::size_t a = face[i], b = face[(i + 1) % face.size()];
      edges.emplace_back(out ? a : b, out ? b : a);
    }
  }
  std::sort(edges.begin(), edges.end());
  for(std::size_t i = 0; i < edges.size(); ++i)
  {
    if(i + 1 < edges.size() && edges[i] == edges[i + 1])
      return fail(problem, "cell " + std::to_string(c) + ": an edge is used twice in the same "
                           "direction (wrongly oriented face or non-manifold cell)");
    if(!std::binary_search(edges.begin(), edges.end(), std::make_pair(edges[i].second, edges[i].first)))
      return fail(problem, "cell " + std::to_string(c) + " is not closed: edge " + std::to_string(edges[i].first)
                           + "-" + std::to_string(edges[i].second) + " has no opposite edge in the cell");
  }
  return true;
}

// Scratch space of `cell_is_closed_fast()`: an open-addressing table of the cell's
// undirected edges (smaller point << 32 | larger point), each with the directions seen.
struct Edge_table
{
  std::vector<std::uint64_t> key;
  std::vector<unsigned char> seen;     // bit 0: smaller -> larger, bit 1: larger -> smaller
  std::vector<std::size_t> used;
};

// Whether cell c's edges, oriented outward, pair up (point indices below 2^32): every
// undirected edge once in each direction, in a hash table of the cell's edges.
inline bool cell_is_closed_fast(const Polyhedral_mesh_3& mesh, const Faces_of_cells& of, std::size_t c, Edge_table& t)
{
  std::size_t n = 0;
  for(std::size_t k = of.start[c]; k < of.start[c + 1]; ++k) n += mesh.faces[of.face[k]].size();
  std::size_t size = 16;
  while(size < 2 * n) size *= 2;
  if(t.key.size() < size) { t.key.assign(size, 0); t.seen.assign(size, 0); }
  const std::size_t mask = size - 1;
  t.used.clear();
  bool closed = true;
  for(std::size_t k = of.start[c]; k < of.start[c + 1] && closed; ++k)
  {
    const std::size_t f = of.face[k];
    const std::vector<std::size_t>& face = mesh.faces[f];
    const bool out = mesh.owner[f] == c;
    for(std::size_t i = 0; i < face.size() && closed; ++i)
    {
      const std::uint64_t a = face[i], b = face[i + 1 < face.size() ? i + 1 : 0];
      const std::uint64_t key = (std::min(a, b) << 32) | std::max(a, b);
      const unsigned char direction = ((a < b) == out) ? 1 : 2;
      std::size_t slot = std::size_t((key * 0x9e3779b97f4a7c15ull) >> 40) & mask;
      while(t.seen[slot] != 0 && t.key[slot] != key) slot = (slot + 1) & mask;
      if(t.seen[slot] == 0) { t.key[slot] = key; t.used.push_back(slot); }
      closed = (t.seen[slot] & direction) == 0 && a != b;     // not twice in one direction
      t.seen[slot] |= direction;
    }
  }
  for(std::size_t slot : t.used) { closed = closed && t.seen[slot] == 3; t.seen[slot] = 0; }
  return closed;
}

/// Each cell's edges, oriented outward, must pair up: a->b once and b->a once (cell by
/// cell on `threads` threads; the first cell that fails is reported).
inline bool check_cells_closed(const Polyhedral_mesh_3& mesh, std::string& problem, int threads = 1)
{
  const Faces_of_cells of(mesh);
  for(std::size_t c = 0; c < mesh.number_of_cells; ++c)
    if(of.size(c) == 0) return fail(problem, "cell " + std::to_string(c) + " has no face");
  const bool small = mesh.points.size() <= (std::size_t(1) << 32);     // the fast keys' range
  Big_vector<char> closed(mesh.number_of_cells, 1);
  for_each_index(threads, mesh.number_of_cells, [&](std::size_t c) {
    if(small) {
      thread_local Edge_table table;
      closed[c] = cell_is_closed_fast(mesh, of, c, table);
      return;
    }
    thread_local std::vector<std::pair<std::size_t, std::size_t> > edges;
    std::string ignored;
    closed[c] = cell_is_closed(mesh, of, c, edges, ignored);
  }, 1024);
  const std::size_t c = std::size_t(std::find(closed.begin(), closed.end(), 0) - closed.begin());
  if(c == closed.size()) return true;
  std::vector<std::pair<std::size_t, std::size_t> > edges;
  return cell_is_closed(mesh, of, c, edges, problem);
}

/// Whether boundary faces `a` and `b` are a baffle: the same points in opposite cyclic
/// orders, owned by two different cells.
inline bool is_baffle_pair(const Polyhedral_mesh_3& mesh, std::size_t a, std::size_t b)
{
  const std::size_t ni = mesh.neighbour.size();
  if(a < ni || b < ni || mesh.owner[a] == mesh.owner[b]) return false;
  const std::vector<std::size_t> &fa = mesh.faces[a], &fb = mesh.faces[b];
  const std::size_t n = fa.size();
  if(fb.size() != n) return false;
  const std::size_t shift = std::size_t(std::find(fb.begin(), fb.end(), fa[0]) - fb.begin());
  if(shift == n) return false;
  for(std::size_t i = 0; i < n; ++i)
    if(fb[(shift + n - i) % n] != fa[i]) return false;
  return true;
}

inline bool same_point_set(const std::vector<std::size_t>& a, const std::vector<std::size_t>& b)
{
  if(a.size() != b.size()) return false;
  std::vector<std::size_t> x(a), y(b);
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

/// No two faces on the same points (but the two sides of a baffle), no unused point.
/// Two faces on the same points have the same smallest point: the faces are bucketed
/// by it (a counting sort), and only the faces of a bucket compared, on the threads.
inline bool check_duplicates_and_unused(const Polyhedral_mesh_3& mesh, std::string& problem, int threads = 1)
{
  const std::size_t nf = mesh.faces.size(), np = mesh.points.size();
  if(np == 0) return nf == 0 || fail(problem, "faces but no points");   // an empty mesh is valid
  Big_vector<std::size_t> smallest(nf), start(np + 1, 0);
  for_each_index(threads, nf, [&](std::size_t f) {
    smallest[f] = mesh.faces[f].empty() ? 0 : *std::min_element(mesh.faces[f].begin(), mesh.faces[f].end());
  }, 4096);
  for(std::size_t f = 0; f < nf; ++f) ++start[smallest[f] + 1];
  for(std::size_t p = 0; p < np; ++p) start[p + 1] += start[p];
  Big_vector<std::size_t> bucket(nf);      // the faces by smallest point, in face order within each
  {
    Big_vector<std::size_t> next(start.begin(), start.end() - 1);
    for(std::size_t f = 0; f < nf; ++f) bucket[next[smallest[f]]++] = f;
  }
  Big_vector<char> paired(nf, 0);
  const std::size_t block = 4096, blocks = (np + block - 1) / block;
  std::vector<std::pair<std::size_t, std::size_t> > clash(blocks, std::make_pair(nf, nf));    // (f, g), first f
  for_each_index(threads, blocks, [&](std::size_t b) {
    for(std::size_t p = b * block; p < std::min(np, (b + 1) * block); ++p)
      for(std::size_t k = start[p] + 1; k < start[p + 1]; ++k)       // each face against the first earlier one on its points
        for(std::size_t l = start[p]; l < k; ++l)
        {
          const std::size_t g = bucket[l], f = bucket[k];
          if(mesh.faces[g].size() != mesh.faces[f].size() || !same_point_set(mesh.faces[g], mesh.faces[f])) continue;
          if(!paired[g] && is_baffle_pair(mesh, g, f)) paired[g] = paired[f] = 1;
          else if(f < clash[b].first) clash[b] = std::make_pair(f, g);
          break;
        }
  });
  const auto first = *std::min_element(clash.begin(), clash.end());
  if(first.first < nf)
    return fail(problem, "faces " + std::to_string(first.second) + " and " + std::to_string(first.first) + " have the same points");
  Big_vector<char> used(np, 0);
  for(const std::vector<std::size_t>& face : mesh.faces) for(std::size_t id : face) used[id] = 1;
  for(std::size_t p = 0; p < np; ++p)
    if(!used[p]) return fail(problem, "point " + std::to_string(p) + " is not used by any face");
  return true;
}

} // namespace internal

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief Computes the quality of `mesh` the way OpenFOAM's `checkMesh` does (face centres and
areas by triangle decomposition around the face's average point, cell centres and volumes
by pyramids around the average of the face centres, non-orthogonality, skewness and face
pyramids as in `primitiveMeshCheck`). A cell is not closed if the norm of the sum of its
outward face area vectors exceeds 1e-6 times the sum of their norms; it is concave if a
point of the cell lies outside the plane of one of its faces (not holding that point) by
more than 1e-9 of its bounding-box diagonal, plus 16 ulps of its largest coordinate
(1 + its diagonal over the face's square-root area) times: far from the origin, the
points' own rounding. The measures are those of the written coordinates, as OpenFOAM
computes them. Faces of less than 1e-9 of the cell's surface
area are not tested against: the rounding of their points decides their plane (a Voronoi
edge of length 1e-10 turns a face's normal by degrees); a reflex edge is still found from
the larger of its two faces. Expects `check_mesh_topology()` to pass. Runs on `threads`
threads (with TBB; 0 all cores), with the same result for any number.
*/
inline Mesh_quality compute_mesh_quality(const Polyhedral_mesh_3& mesh, int threads = 1)
{
  Mesh_quality q;
  q.cells = mesh.number_of_cells;
  q.faces = mesh.faces.size();
  q.internal_faces = mesh.neighbour.size();
  q.points = mesh.points.size();
  const internal::Faces_of_cells of(mesh);
  const internal::Mesh_geometry g = internal::compute_geometry(mesh, of, threads);
  if(!g.cell_volumes.empty())
  {
    q.min_volume = *std::min_element(g.cell_volumes.begin(), g.cell_volumes.end());
    q.max_volume = *std::max_element(g.cell_volumes.begin(), g.cell_volumes.end());
  }
  for(double v : g.cell_volumes)
  {
    q.total_volume += v;
    if(v < internal::foam_v_small) ++q.negative_volume_cells;
  }
  internal::check_faces(mesh, g, q, threads);
  internal::check_cells(mesh, g, of, q, threads);
  q.patch_area.assign(mesh.patches.size(), 0.);
  for(std::size_t p = 0; p < mesh.patches.size(); ++p)
    for(std::size_t f = mesh.patches[p].start; f < mesh.patches[p].start + mesh.patches[p].size && f < mesh.faces.size(); ++f)
      q.patch_area[p] += internal::norm(g.face_areas[f]);
  return q;
}

/*!
\brief Prints a short multi-line summary of `q`; patch areas are named after `mesh`'s
patches if `mesh` is given.
*/
inline void print_mesh_quality(std::ostream& os, const Mesh_quality& q, const Polyhedral_mesh_3* mesh = nullptr)
{
  os << "cells: " << q.cells << "  faces: " << q.faces << " (internal " << q.internal_faces << ")  points: "
     << q.points << "\n"
     << "cell volume: min " << q.min_volume << "  max " << q.max_volume << "  total " << q.total_volume << "\n"
     << "max neighbour volume ratio: " << q.max_volume_ratio << "\n"
     << "smallest cell over the median of its neighbours: " << q.min_relative_volume << "\n"
     << "non-orthogonality: max " << q.max_non_orthogonality << "  average " << q.average_non_orthogonality << " deg\n"
     << "max skewness: " << q.max_skewness << "\n"
     << "max face warpage: " << q.max_warpage << " deg\n"
     << "concave cells: " << q.concave_cells << "  non-closed cells: " << q.non_closed_cells
     << "  negative-volume cells: " << q.negative_volume_cells << "  wrongly oriented faces: "
     << q.wrongly_oriented_faces << "\n";
  for(std::size_t p = 0; p < q.patch_area.size(); ++p)
    os << "patch " << ((mesh != nullptr && p < mesh->patches.size()) ? mesh->patches[p].name : std::to_string(p))
       << " area: " << q.patch_area[p] << "\n";
}

inline void print_mesh_quality(std::ostream& os, const Mesh_quality& q, const Polyhedral_mesh_3& mesh)
{
  print_mesh_quality(os, q, &mesh);
}

/*!
\brief Checks the topology of `mesh`: point indices in range, at least 3 distinct points
per face, owner < neighbour, upper-triangular internal face order, contiguous patches,
every cell closed (each of its edges used once in each direction by its outward
oriented faces), no two faces with the same point set (except the two boundary faces of a
baffle, see `make_baffles()`: reversed, owned by different cells), no unused point.
Returns false with `problem` describing the first failure. Runs on `threads` threads (with
TBB; 0 all cores), with the same answer for any number.
*/
inline bool check_mesh_topology(const Polyhedral_mesh_3& mesh, std::string& problem, int threads = 1)
{
  problem.clear();
  return internal::check_face_indices(mesh, problem, threads)
      && internal::check_face_order_and_patches(mesh, problem)
      && internal::check_cells_closed(mesh, problem, threads)
      && internal::check_duplicates_and_unused(mesh, problem, threads);
}

} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_MESH_QUALITY_H
