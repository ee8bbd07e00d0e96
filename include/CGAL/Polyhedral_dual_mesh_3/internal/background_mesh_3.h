// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BACKGROUND_MESH_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BACKGROUND_MESH_3_H

#include <CGAL/Polyhedral_dual_mesh_3/Triangle_surface_3.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Polyhedral_dual_mesh_3/internal/solid_shell_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetgen_surface_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// A constrained tetrahedralization of the input surface (TetGen, the surface
/// kept as it is): it cuts every region into convex pieces, so that a
/// restricted Voronoi cell is the union of (Voronoi cell ∩ tetrahedron). Tets
/// are grouped into regions (components not separated by input triangles); components
/// that every triangle around them faces into are cavities, and their tets are removed.
///
/// Where only the regions are asked for (`build(false, spacing)`) and the surface bounds
/// one solid (`Solid_shell_3`: one outward shell, and cavities in it), there are no tets:
/// one region, points located by the shell. TetGen's time grows faster than the triangles
/// (a sphere of 10^6 triangles: over a minute); the shell's does not.
class Background_mesh_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef std::array<double, 3> Vec;

  std::vector<Vec> points;                         // input points first, then TetGen's Steiner points
  std::vector<std::array<int, 4> > tets;           // positively oriented
  std::vector<std::array<int, 4> > neighbour;      // across the facet opposite vertex k, -1 outside
  std::vector<std::array<int, 4> > facet_triangle; // input triangle of that facet, or -1
  std::vector<int> region;                         // per tet
  std::vector<std::array<int, 2> > triangle_regions;  // per input triangle: region on its negative side (inside of
                                                      // its own orientation), region on its positive side; -1 outside
  int number_of_regions = 0;

  explicit Background_mesh_3(const Triangle_surface_3& s) : surface_(s) {}

  /// With `tetrahedra` false, a surface that bounds one solid gets no tets (see above);
  /// `spacing` is about the distance between the points that will be located.
  void build(bool tetrahedra = true, double spacing = 0)
  {
    if(!tetrahedra && (shell_ = Solid_shell_3::of(surface_, spacing))) {
      number_of_regions = 1;
      triangle_regions.assign(surface_.triangles.size(), {{0, -1}});   // the solid on the negative side (cavities too)
      for(const Vec& p : surface_.points) box_ += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
      return;
    }
    tetrahedralize_surface();
    classify_facets();
    flood_regions();
    remove_holes();
    build_locator();
  }

  /// The facet of tet t opposite vertex k, counterclockwise seen from outside t
  /// (so that t lies on the negative side of its plane).
  std::array<int, 3> facet(int t, int k) const
  {
    static const int F[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
    return {{tets[t][F[k][0]], tets[t][F[k][1]], tets[t][F[k][2]]}};
  }

  Bbox_3 tet_bbox(int t) const
  {
    Bbox_3 b;
    for(int v : tets[t]) b += Bbox_3(points[v][0], points[v][1], points[v][2], points[v][0], points[v][1], points[v][2]);
    return b;
  }

  /// Tets whose bounding box meets `b`.
  template <class Fn>
  void for_each_tet_in(const Bbox_3& b, const Fn& fn) const
  {
    std::vector<int> seen;
    ++stamp_counter_;
    const long lo[3] = {cell(b.xmin(), 0), cell(b.ymin(), 1), cell(b.zmin(), 2)};
    const long hi[3] = {cell(b.xmax(), 0), cell(b.ymax(), 1), cell(b.zmax(), 2)};
    for(long x = lo[0]; x <= hi[0]; ++x) for(long y = lo[1]; y <= hi[1]; ++y) for(long z = lo[2]; z <= hi[2]; ++z)
      for(int t : grid_[std::size_t((x * n_[1] + y) * n_[2] + z)]) {
        if(stamp_[std::size_t(t)] == stamp_counter_) continue;
        stamp_[std::size_t(t)] = stamp_counter_;
        if(CGAL::do_overlap(tet_bbox(t), b)) seen.push_back(t);
      }
    std::sort(seen.begin(), seen.end());
    for(int t : seen) fn(t);
  }

  /// The tet containing p (closed), -1 if p is outside every region (exact orientation
  /// tests): the first, in tet order, of those of p's grid cell. Read only: threads
  /// may call it at once. Only where there are tets.
  int locate(const Vec& p) const
  {
    CGAL_precondition(!shell_);
    const IK::Point_3 q(p[0], p[1], p[2]);
    const Bbox_3 b(p[0], p[1], p[2], p[0], p[1], p[2]);
    for(int t : grid_[std::size_t((cell(p[0], 0) * n_[1] + cell(p[1], 1)) * n_[2] + cell(p[2], 2))])
      if(CGAL::do_overlap(tet_bbox(t), b) && contains(t, q)) return t;
    return -1;
  }

  /// Whether tet t contains q (closed; exact orientation tests).
  bool contains(int t, const IK::Point_3& q) const
  {
    for(int k = 0; k < 4; ++k) {
      const auto f = facet(t, k);
      if(CGAL::orientation(P(f[0]), P(f[1]), P(f[2]), q) == POSITIVE) return false;
    }
    return true;
  }

  /// The region of the closed regions that contains p, -1 if none (exact). Read only.
  int region_of(const Vec& p) const
  {
    if(shell_) return shell_->contains(p) ? 0 : -1;
    const int t = locate(p);
    return t < 0 ? -1 : region[std::size_t(t)];
  }

  /// Whether the regions were found without tets (one solid).
  bool without_tetrahedra() const { return shell_ != nullptr; }

  /// One id per facet, the same from both of its tets.
  std::int64_t canonical_facet(int t, int k) const
  {
    const int n = neighbour[std::size_t(t)][std::size_t(k)];
    if(n < 0) return 4 * std::int64_t(t) + k;
    int kn = 0;
    for(int j = 0; j < 4; ++j) if(neighbour[std::size_t(n)][std::size_t(j)] == t) kn = j;
    return std::min(4 * std::int64_t(t) + k, 4 * std::int64_t(n) + kn);
  }

  /// The bounding box of the tets' points.
  const Bbox_3& bbox() const { return box_; }

  IK::Point_3 P(int v) const { return IK::Point_3(points[v][0], points[v][1], points[v][2]); }

private:
  const Triangle_surface_3& surface_;
  std::unique_ptr<Solid_shell_3> shell_;
  Bbox_3 box_;
  long n_[3] = {1, 1, 1};
  double cell_size_ = 1;
  std::vector<std::vector<int> > grid_;
  mutable std::vector<std::uint64_t> stamp_;   // per tet: last query that saw it (not thread-safe)
  mutable std::uint64_t stamp_counter_ = 0;

  void tetrahedralize_surface()
  {
    tetgenio in;
    tetgen_input(surface_, in);
    // quality tets (radius-edge ratio 2, Steiner points inside only) keep the pieces
    // few and the tets' boxes tight; without quality if TetGen cannot (into a fresh
    // output: a failed run may have filled part of the first one)
    char quality[] = "pYq2.0Qnz", plain[] = "pYQnz";
    tetgenio first, second;
    tetgenio* out = &first;
    try {
      tetrahedralize(quality, &in, &first);
    } catch(...) {
      try {
        tetrahedralize(plain, &in, &second);
        out = &second;
      } catch(...) {
        throw std::runtime_error("TetGen could not tetrahedralize the surface (it may self-intersect or be too thin)");
      }
    }
    read_tetgen_output(*out);
  }

  void read_tetgen_output(const tetgenio& out)
  {
    for(int i = 0; i < out.numberofpoints; ++i)
      points.push_back({{out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]}});
    if(points.size() < surface_.points.size())
      throw std::runtime_error("TetGen dropped input points (duplicate or degenerate input)");
    for(std::size_t i = 0; i < surface_.points.size(); ++i)
      if(points[i] != surface_.points[i]) throw std::runtime_error("TetGen moved an input point");
    for(int t = 0; t < out.numberoftetrahedra; ++t) {
      std::array<int, 4> T, N;
      for(int k = 0; k < 4; ++k) { T[k] = out.tetrahedronlist[4 * t + k]; N[k] = out.neighborlist[4 * t + k]; }
      if(CGAL::orientation(P(T[0]), P(T[1]), P(T[2]), P(T[3])) == NEGATIVE) { std::swap(T[0], T[1]); std::swap(N[0], N[1]); }
      tets.push_back(T);
      neighbour.push_back(N);
    }
    if(tets.empty()) throw std::runtime_error("TetGen produced no tetrahedra: the surface encloses no volume");
  }

  static std::uint64_t key(int a, int b, int c)
  {
    int v[3] = {a, b, c};
    std::sort(v, v + 3);
    return (std::uint64_t(v[0]) << 42) ^ (std::uint64_t(v[1]) << 21) ^ std::uint64_t(v[2]);
  }

  void classify_facets()
  {
    std::unordered_map<std::uint64_t, int> tri;
    for(std::size_t t = 0; t < surface_.triangles.size(); ++t) {
      const auto& T = surface_.triangles[t];
      tri[key(int(T[0]), int(T[1]), int(T[2]))] = int(t);
    }
    facet_triangle.assign(tets.size(), {{-1, -1, -1, -1}});
    std::vector<int> seen(surface_.triangles.size(), 0);
    for(std::size_t t = 0; t < tets.size(); ++t)
      for(int k = 0; k < 4; ++k) {
        const auto f = facet(int(t), k);
        auto it = tri.find(key(f[0], f[1], f[2]));
        if(it != tri.end()) { facet_triangle[t][k] = it->second; ++seen[std::size_t(it->second)]; }
        else if(neighbour[t][k] < 0) throw std::runtime_error("TetGen changed the surface (a boundary facet is not an input triangle)");
      }
    for(std::size_t t = 0; t < seen.size(); ++t)
      if(seen[t] == 0) throw std::runtime_error("TetGen changed the surface (an input triangle is not a facet)");
  }

  void flood_regions()
  {
    region.assign(tets.size(), -1);
    for(std::size_t seed = 0; seed < tets.size(); ++seed) {
      if(region[seed] >= 0) continue;
      std::vector<int> stack(1, int(seed));
      region[seed] = number_of_regions;
      while(!stack.empty()) {
        const int t = stack.back(); stack.pop_back();
        for(int k = 0; k < 4; ++k) {
          const int n = neighbour[t][k];
          if(n < 0 || facet_triangle[t][k] >= 0 || region[n] >= 0) continue;
          region[n] = number_of_regions;
          stack.push_back(n);
        }
      }
      ++number_of_regions;
    }
    assign_triangle_regions();
  }

  void assign_triangle_regions()
  {
    triangle_regions.assign(surface_.triangles.size(), {{-1, -1}});
    for(std::size_t t = 0; t < tets.size(); ++t)
      for(int k = 0; k < 4; ++k) {
        const int tri = facet_triangle[t][k];
        if(tri < 0) continue;
        const auto& T = surface_.triangles[std::size_t(tri)];
        // the tet lies on the negative side of the triangle's plane iff its opposite vertex does
        const bool negative = CGAL::orientation(P(int(T[0])), P(int(T[1])), P(int(T[2])), P(tets[t][k])) == NEGATIVE;
        triangle_regions[std::size_t(tri)][negative ? 0 : 1] = region[t];
      }
  }

  // A region is a hole (a cavity of the model, outside it) when every input
  // triangle around it faces into it, unless a region seed lies in it.
  std::vector<bool> hole_regions() const
  {
    std::vector<bool> hole(std::size_t(number_of_regions), true);
    for(const auto& r : triangle_regions)
      if(r[0] >= 0) hole[std::size_t(r[0])] = false;
    for(const auto& seed : surface_.region_seeds) {
      const IK::Point_3 q(seed.point[0], seed.point[1], seed.point[2]);
      for(std::size_t t = 0; t < tets.size(); ++t)   // the locator is built after the holes go
        if(contains(int(t), q)) hole[std::size_t(region[t])] = false;
    }
    return hole;
  }

  // TetGen fills every enclosed component, cavities too: their tets go.
  void remove_holes()
  {
    const std::vector<bool> hole = hole_regions();
    if(std::find(hole.begin(), hole.end(), true) == hole.end()) return;
    std::vector<int> new_region(hole.size(), -1), new_tet(tets.size(), -1);
    int regions = 0;
    for(std::size_t r = 0; r < hole.size(); ++r) if(!hole[r]) new_region[r] = regions++;
    std::size_t kept = 0;
    for(std::size_t t = 0; t < tets.size(); ++t)
      if(!hole[std::size_t(region[t])]) new_tet[t] = int(kept++);
    if(kept == 0) throw std::runtime_error("the surface encloses no volume: every component faces inward");
    for(std::size_t t = 0; t < tets.size(); ++t) {
      if(new_tet[t] < 0) continue;
      const std::size_t n = std::size_t(new_tet[t]);
      tets[n] = tets[t];
      facet_triangle[n] = facet_triangle[t];
      region[n] = new_region[std::size_t(region[t])];
      for(int k = 0; k < 4; ++k) neighbour[n][k] = neighbour[t][k] < 0 ? -1 : new_tet[std::size_t(neighbour[t][k])];
    }
    tets.resize(kept);
    facet_triangle.resize(kept);
    region.resize(kept);
    neighbour.resize(kept);
    number_of_regions = regions;
    assign_triangle_regions();
  }

  long cell(double x, int a) const
  {
    const double lo = a == 0 ? box_.xmin() : a == 1 ? box_.ymin() : box_.zmin();
    return std::max(0L, std::min(n_[a] - 1, long(std::floor((x - lo) / cell_size_))));
  }

  void build_locator()
  {
    for(const Vec& p : points) box_ += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    const double ext[3] = {box_.xmax() - box_.xmin(), box_.ymax() - box_.ymin(), box_.zmax() - box_.zmin()};
    const double vol = std::max(1e-300, std::max(ext[0], 1e-9) * std::max(ext[1], 1e-9) * std::max(ext[2], 1e-9));
    cell_size_ = std::max(1e-300, std::cbrt(vol / std::max<double>(1.0, double(tets.size()))));
    for(int a = 0; a < 3; ++a) n_[a] = std::max(1L, std::min(400L, long(std::ceil(ext[a] / cell_size_))));
    cell_size_ = std::max({ext[0] / double(n_[0]), ext[1] / double(n_[1]), ext[2] / double(n_[2]), 1e-300});
    for(int a = 0; a < 3; ++a) n_[a] = std::max(1L, long(std::ceil(ext[a] / cell_size_)) + 1);
    grid_.assign(std::size_t(n_[0] * n_[1] * n_[2]), {});
    stamp_.assign(tets.size(), 0);
    for(std::size_t t = 0; t < tets.size(); ++t) {
      const Bbox_3 b = tet_bbox(int(t));
      for(long x = cell(b.xmin(), 0); x <= cell(b.xmax(), 0); ++x)
        for(long y = cell(b.ymin(), 1); y <= cell(b.ymax(), 1); ++y)
          for(long z = cell(b.zmin(), 2); z <= cell(b.zmax(), 2); ++z)
            grid_[std::size_t((x * n_[1] + y) * n_[2] + z)].push_back(int(t));
    }
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_BACKGROUND_MESH_3_H
