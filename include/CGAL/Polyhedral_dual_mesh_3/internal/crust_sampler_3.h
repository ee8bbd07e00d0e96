// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_SAMPLER_3_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_SAMPLER_3_H

#include <CGAL/Polyhedral_dual_mesh_3/internal/background_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/ball_grid_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/graded_lattice_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/parallel_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sampling_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/sizing_field_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/surface_features_3.h>

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {
namespace internal {

/// A ball of the surface sample: its centre on the surface, its radius, and the
/// smooth patch it lies in (-1 for the balls on corners and feature chains).
struct Crust_ball
{
  std::array<double, 3> c;
  double r;
  int patch;
  std::array<double, 3> n;    // unit normal of the triangle a patch ball lies on; 0 on features
};

/// The sites of the crust construction (VoroCrust, Abdelkader et al. 2018/2020):
/// the surface is covered by overlapping balls centred on it (corners, then the
/// feature chains, then each smooth patch by Poisson-disk sampling; radii from the
/// sizing field, smaller than the distance to the feature edges, and balls of
/// different smooth patches do not overlap, so that sharp edges stay sharp). The
/// corners of the union of the balls -- points on three spheres inside no other
/// ball -- come in pairs on both sides of the surface: they are the seeds. The
/// interior is the graded lattice, outside the balls. A seed's region is where it
/// lies (the background tetrahedralization says), -1 outside: the Voronoi faces
/// between seeds of different regions then pass through the ball centres, on the
/// surface.
class Crust_sampler_3
{
public:
  typedef Exact_predicates_inexact_constructions_kernel IK;
  typedef std::array<double, 3> Vec;

  double overlap = 0.7;            // a new ball's centre is at least this times the radii from the others (at most 1)
  double feature_clearance = 0.9;  // a patch ball's radius is at most this times its distance to the features
  double smallest_ball = 0.15;     // patch balls below this times the local spacing are not made
  double lattice_margin = 0.35;    // lattice points are this times the local spacing outside every ball
  int max_feature_overlaps = 2;    // a patch ball overlaps at most this many feature balls
  double feature_ball = 1.0;       // corner and feature-chain balls: this times the local spacing
  double seed_merge = 1e-9;        // seeds nearer than this times the finest spacing are one (rounding)
  double sag_threshold = 1e-6;     // a ball does not move for a chord sag below this times its radius (a plane's rounding)
  int threads = 1;                 // with TBB: 1 sequential, 0 all cores; the sample is the same for any number

  Crust_sampler_3(const Triangle_surface_3& s, const Surface_features_3& f, const Background_mesh_3& bg,
                  const Sizing_field_3& size)
    : s_(s), f_(f), bg_(bg), size_(size), grid_(size.size())
  {
    for(const auto& chain : f.chains)
      for(std::size_t k = 0; k + 1 < chain.size(); ++k)
        segments_.emplace_back(P(std::size_t(chain[k])), P(std::size_t(chain[k + 1])));
    if(!segments_.empty()) {
      features_.insert(segments_.begin(), segments_.end());
      features_.build();
      features_.accelerate_distance_queries();
    }
  }

  const std::vector<Crust_ball>& balls() const { return balls_; }

  void sample_balls()
  {
    for(int c : f_.corners) sample_corner(c);
    for(std::size_t c = 0; c < f_.chains.size(); ++c) sample_chain(f_.chains[c]);
    sample_patches();
    balance_chord_sag();
  }

  /// A corner of the union of the balls: its region (-1 outside) and the balls
  /// whose spheres it lies on (sorted; three, or more where spheres meet in a point).
  struct Seed
  {
    Vec point;
    int region;
    std::vector<int> balls;
  };

  /// The seeds: the corners of the union of the balls, each once. The corners of the
  /// triples of each ball are found in parallel, and merged in the order of the balls.
  std::vector<Seed> seeds() const
  {
    std::vector<Seed> out = balls_moved_ ? corners_of_union() : corners_before_sag_;   // where no ball moved, the same
    for_each_index(threads, out.size(), [&](std::size_t k) { out[k].region = region_at(out[k].point); }, 256);
    return out;
  }

  /// The same without their regions.
  std::vector<Seed> corners_of_union() const
  {
    struct Corner { Vec q; std::array<int, 3> on; };
    std::vector<Corner> corners;
    const Ball_neighbours nb = ball_neighbours();
    // Ball i's triples (i, a, b), i < a < b, all three overlapping: the b of each a
    // among a's neighbours marked as i's, in the order of the sorted lists. A ball
    // that covers a point of i's sphere overlaps i: the corners are tested against
    // i's neighbours only.
    collect_in_order(threads, balls_.size(), 256, [&](std::size_t i, std::vector<Corner>& out) {
      thread_local std::vector<char> is_near;
      if(is_near.size() < balls_.size()) is_near.assign(balls_.size(), 0);
      const int *first = nb.begin(i), *last = nb.end(i);
      for(const int* j = first; j != last; ++j) is_near[std::size_t(*j)] = 1;
      std::ptrdiff_t hint = 0;
      for(const int* a = std::upper_bound(first, last, int(i)); a != last; ++a)
        for(const int* b = std::upper_bound(nb.begin(std::size_t(*a)), nb.end(std::size_t(*a)), *a);
            b != nb.end(std::size_t(*a)); ++b) {
          if(!is_near[std::size_t(*b)]) continue;
          Vec p[2];
          if(!sphere_triple(balls_[i], balls_[std::size_t(*a)], balls_[std::size_t(*b)], p)) continue;
          const std::array<int, 3> on{{int(i), *a, *b}};
          for(const Vec& q : p)
            if(!covered(q, on, first, last, hint)) out.push_back({q, on});
        }
      for(const int* j = first; j != last; ++j) is_near[std::size_t(*j)] = 0;
    }, corners);
    Seed_set set(seed_merge * size_.finest());
    for(const Corner& c : corners) set.insert(c.q, c.on);
    return std::move(set.seeds);
  }

  /// One site under each patch ball, on both sides of the surface where a region
  /// is there, `lattice_margin` spacings beyond its sphere along the normal: the
  /// seeds' cells end on them, in a layer, as prisms would; then the lattice
  /// points of the regions, `lattice_margin` spacings outside every ball and half a
  /// spacing from the anchors.
  void sample_interior(std::vector<Site>& out)
  {
    // the anchors' places and regions in parallel, their spacing in sequence
    struct Anchor { Vec p; int region; };
    std::vector<Anchor> candidates;
    collect_in_order(threads, balls_.size(), 256, [&](std::size_t i, std::vector<Anchor>& cand) {
      const Crust_ball& b = balls_[i];
      if(b.patch < 0) return;
      for(double side : {-1.0, 1.0}) {
        const double d = b.r + anchor_depth * size_(b.c);
        const Vec p{{b.c[0] + side * d * b.n[0], b.c[1] + side * d * b.n[1], b.c[2] + side * d * b.n[2]}};
        cand.push_back({p, admissible_region(p)});
      }
    }, candidates);
    Ball_grid anchors(size_.size());
    std::vector<Vec> anchor_points;
    for(const Anchor& a : candidates) {
      if(a.region < 0 || too_near(anchors, anchor_points, a.p, anchor_spacing * size_(a.p))) continue;
      anchors.insert(int(anchor_points.size()), a.p, anchor_spacing * size_(a.p));   // found by the queries below
      anchor_points.push_back(a.p);
      out.push_back({a.p, Site::INTERIOR, a.region});
    }
    Bbox_3 bb;
    for(const auto& p : s_.points) bb += Bbox_3(p[0], p[1], p[2], p[0], p[1], p[2]);
    std::vector<Vec> lattice;
    for_each_graded_lattice_point(bb, size_, [&](const Vec& p) { lattice.push_back(p); }, threads);
    collect_in_order(threads, lattice.size(), 4096, [&](std::size_t i, std::vector<Site>& sites) {
      const Vec& p = lattice[i];
      double local = 0;
      const int region = admissible_region(p, &local);
      if(region >= 0 && !too_near(anchors, anchor_points, p, anchor_clearance * local))
        sites.push_back({p, Site::INTERIOR, region});
    }, out);
  }

  double anchor_depth = 0.4;      // anchors lie this times the local spacing beyond their ball's sphere
  double anchor_spacing = 0.5;    // anchors nearer than this times the local spacing to another are not made
  double anchor_clearance = 0.6;  // lattice points this near to an anchor are not made

  void filter_user_points(const std::vector<Vec>& pts, std::vector<Site>& out) const
  { collect_in_order(threads, pts.size(), 4096, [&](std::size_t i, std::vector<Site>& sites) { add_interior(pts[i], sites); }, out); }

  /// Candidate patch points that no ball covers (they were too near the
  /// features or another patch for a ball of their own).
  std::size_t uncovered_points() const { return uncovered_; }

private:
  typedef std::vector<IK::Segment_3>::const_iterator Seg_it;
  typedef AABB_tree<AABB_traits<IK, AABB_segment_primitive<IK, Seg_it> > > Segment_tree;
  typedef std::vector<IK::Triangle_3>::const_iterator Tri_it;
  typedef AABB_tree<AABB_traits<IK, AABB_triangle_primitive<IK, Tri_it> > > Triangle_tree;

  const Triangle_surface_3& s_;
  const Surface_features_3& f_;
  const Background_mesh_3& bg_;
  const Sizing_field_3& size_;
  std::vector<IK::Segment_3> segments_;
  Segment_tree features_;
  std::vector<Crust_ball> balls_;
  Ball_grid grid_;
  Ball_grid feature_grid_{0};                // the features' balls, made before the patches' (for their bounds)
  std::size_t uncovered_ = 0;
  std::vector<Seed> corners_before_sag_;     // the corners of the union that balance_chord_sag() found
  bool balls_moved_ = true;                  // by balance_chord_sag()

  // Seeds merged below a tolerance (a corner of the union on four spheres is
  // found once per triple, up to rounding): one seed, on all their balls.
  struct Seed_set
  {
    explicit Seed_set(double tol) : tol(tol), grid(2 * tol) {}
    double tol;
    Point_grid grid;
    std::vector<Seed> seeds;
    void insert(const Vec& q, const std::array<int, 3>& on)
    {
      int found = -1;
      grid.any_near(q, tol, [&](int k) { found = squared_distance_between(q, seeds[std::size_t(k)].point) < tol * tol ? k : -1; return found >= 0; });
      if(found < 0) {
        found = int(seeds.size());
        grid.insert(found, q);
        seeds.push_back({q, -1, {}});
      }
      std::vector<int>& b = seeds[std::size_t(found)].balls;
      b.insert(b.end(), on.begin(), on.end());
      std::sort(b.begin(), b.end());
      b.erase(std::unique(b.begin(), b.end()), b.end());
    }
  };

  IK::Point_3 P(std::size_t v) const { return IK::Point_3(s_.points[v][0], s_.points[v][1], s_.points[v][2]); }

  int region_at(const Vec& p) const { return bg_.region_of(p); }

  double feature_distance(const Vec& p) const
  {
    if(segments_.empty()) return 1e300;
    return std::sqrt(features_.squared_distance(IK::Point_3(p[0], p[1], p[2])));
  }

  void add_ball(const Vec& c, double r, int patch, const Vec& n = Vec{{0, 0, 0}})
  {
    grid_.insert(int(balls_.size()), c, r);
    balls_.push_back({c, r, patch, n});
  }


  bool overlaps(int i, int j) const
  {
    const Crust_ball &a = balls_[std::size_t(i)], &b = balls_[std::size_t(j)];
    return squared_distance_between(a.c, b.c) < (a.r + b.r) * (a.r + b.r);
  }

  static bool too_near(const Ball_grid& grid, const std::vector<Vec>& pts, const Vec& p, double d)
  {
    return grid.any_near(p, d, [&](int k) { return squared_distance_between(p, pts[std::size_t(k)]) < d * d; });
  }

  // Is q strictly inside a ball other than the three it lies on (up to rounding)?
  // `[first, last)`: the balls that may cover it (those overlapping one of the three).
  // Where balls overlap heavily most corners are covered, and by the ball that covered
  // the corner before: `hint`, its position in the range, is tried first and updated.
  bool covered(const Vec& q, const std::array<int, 3>& on, const int* first, const int* last, std::ptrdiff_t& hint) const
  {
    auto inside = [&](const int* it) {
      const int m = *it;
      if(m == on[0] || m == on[1] || m == on[2]) return false;
      const Crust_ball& b = balls_[std::size_t(m)];
      return squared_distance_between(q, b.c) < b.r * b.r * (1 - 1e-10);
    };
    if(hint < last - first && inside(first + hint)) return true;
    for(const int* it = first; it != last; ++it)
      if(inside(it)) { hint = it - first; return true; }
    return false;
  }

  // Per ball, the other balls that overlap it, sorted (the lists one after another).
  struct Ball_neighbours
  {
    std::vector<std::size_t> start;
    std::vector<int> ids;
    const int* begin(std::size_t i) const { return ids.data() + start[i]; }
    const int* end(std::size_t i) const { return ids.data() + start[i + 1]; }
  };

  Ball_neighbours ball_neighbours() const
  {
    std::vector<std::vector<int> > lists(balls_.size());
    for_each_index(threads, balls_.size(), [&](std::size_t i) {
      std::vector<int>& l = lists[i];
      grid_.for_each_near(balls_[i].c, balls_[i].r, [&](int j) { if(std::size_t(j) != i && overlaps(int(i), j)) l.push_back(j); });
      std::sort(l.begin(), l.end());
    }, 256);
    Ball_neighbours nb;
    nb.start.assign(1, 0);
    for(std::vector<int>& l : lists) {
      nb.ids.insert(nb.ids.end(), l.begin(), l.end());
      nb.start.push_back(nb.ids.size());
      std::vector<int>().swap(l);
    }
    return nb;
  }

  // The two points on the three spheres, false if they do not meet.
  static bool sphere_triple(const Crust_ball& A, const Crust_ball& B, const Crust_ball& C, Vec p[2])
  {
    Vec ex, ey, ez, ac;
    for(int k = 0; k < 3; ++k) { ex[k] = B.c[k] - A.c[k]; ac[k] = C.c[k] - A.c[k]; }
    const double d = std::sqrt(ex[0] * ex[0] + ex[1] * ex[1] + ex[2] * ex[2]);
    if(!(d > 0)) return false;
    for(double& x : ex) x /= d;
    const double i = ex[0] * ac[0] + ex[1] * ac[1] + ex[2] * ac[2];
    for(int k = 0; k < 3; ++k) ey[k] = ac[k] - i * ex[k];
    const double j = std::sqrt(ey[0] * ey[0] + ey[1] * ey[1] + ey[2] * ey[2]);
    if(!(j > 1e-12 * d)) return false;     // collinear centres: no corner of the union
    for(double& x : ey) x /= j;
    ez = {{ex[1] * ey[2] - ex[2] * ey[1], ex[2] * ey[0] - ex[0] * ey[2], ex[0] * ey[1] - ex[1] * ey[0]}};
    const double x = (A.r * A.r - B.r * B.r + d * d) / (2 * d);
    const double y = (A.r * A.r - C.r * C.r + i * i + j * j) / (2 * j) - (i / j) * x;
    const double z2 = A.r * A.r - x * x - y * y;
    if(!(z2 > 0)) return false;
    const double z = std::sqrt(z2);
    for(int s = 0; s < 2; ++s)
      for(int k = 0; k < 3; ++k) p[s][k] = A.c[k] + x * ex[k] + y * ey[k] + (s ? -z : z) * ez[k];
    return true;
  }

  // The mesh's boundary is the fan of triangles through the ball centres: on a
  // curved patch it lies inside the surface where the surface is convex (outside
  // where concave), by 1/3 of its edges' sags on average over a triangle (for a
  // quadratic surface, the error of the linear interpolant is 4 l_i l_j s_ij
  // summed over the edges, l the barycentric coordinates, s_ij the edge's sag at
  // its midpoint). Moving each patch ball's centre along its normal by the mean
  // sag of its edges to balls of its patch (the edges of the seeds' triples)
  // cancels that on average: the enclosed volume is then right to the next order
  // and the distance to the surface falls by a quarter. Feature balls stay on the
  // feature edges; planar patches (exactly coplanar points) have no sag and do not
  // move: where no ball moves, the corners of the union found here are the seeds. A
  // chord whose midpoint is nearest to another patch (across a feature edge) tells
  // nothing of this one.
  void balance_chord_sag()
  {
    corners_before_sag_ = corners_of_union();
    const std::vector<char> planar = planar_patches();
    balls_moved_ = false;
    if(std::find(planar.begin(), planar.end(), 0) == planar.end()) return;     // no sag anywhere
    std::vector<IK::Triangle_3> tris;
    for(const auto& T : s_.triangles) tris.emplace_back(P(T[0]), P(T[1]), P(T[2]));
    Triangle_tree surface(tris.begin(), tris.end());
    surface.build();      // now: threads query it
    surface.accelerate_distance_queries();
    std::vector<double> sum(balls_.size(), 0.0);
    std::vector<int> count(balls_.size(), 0);
    std::vector<std::pair<int, int> > edges;
    for(const Seed& seed : corners_before_sag_)
      for(std::size_t a = 0; a < seed.balls.size(); ++a)
        for(std::size_t b = a + 1; b < seed.balls.size(); ++b) {
          const int pa = balls_[std::size_t(seed.balls[a])].patch;
          if(pa >= 0 && !planar[std::size_t(pa)]) edges.emplace_back(seed.balls[a], seed.balls[b]);
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    std::vector<Vec> sag_vector(edges.size());      // midpoint to surface, found in parallel, summed in order
    std::vector<char> found(edges.size(), 0);
    for_each_index(threads, edges.size(), [&](std::size_t k) {
      const Crust_ball &A = balls_[std::size_t(edges[k].first)], &B = balls_[std::size_t(edges[k].second)];
      if(A.patch < 0 || A.patch != B.patch) return;
      const Vec m = lerp(A.c, B.c, 0.5);
      const auto hit = surface.closest_point_and_primitive(IK::Point_3(m[0], m[1], m[2]));
      if(f_.triangle_patch[std::size_t(hit.second - tris.cbegin())] != A.patch) return;     // near a feature: not its sag
      const IK::Point_3& q = hit.first;
      found[k] = 1;
      sag_vector[k] = Vec{{q.x() - m[0], q.y() - m[1], q.z() - m[2]}};
    }, 256);
    for(std::size_t k = 0; k < edges.size(); ++k) {
      if(!found[k]) continue;
      const Vec& d = sag_vector[k];
      for(int i : {edges[k].first, edges[k].second}) {
        const Vec& n = balls_[std::size_t(i)].n;
        sum[std::size_t(i)] += d[0] * n[0] + d[1] * n[1] + d[2] * n[2];
        ++count[std::size_t(i)];
      }
    }
    for(std::size_t i = 0; i < balls_.size(); ++i) {
      Crust_ball& b = balls_[i];
      const double shift = count[i] > 0 ? sum[i] / count[i] : 0.0;
      if(!(std::abs(shift) > sag_threshold * b.r)) continue;      // rounding on a plane: no shift
      for(int k = 0; k < 3; ++k) b.c[k] += shift * b.n[k];
      balls_moved_ = true;
    }
    if(!balls_moved_) return;
    std::vector<Seed>().swap(corners_before_sag_);
    grid_ = Ball_grid(size_.size());
    for(std::size_t i = 0; i < balls_.size(); ++i) grid_.insert(int(i), balls_[i].c, balls_[i].r);
  }

  // Per patch, whether all its points lie in one plane (exact orientation tests against
  // its first triangle that is not flat).
  std::vector<char> planar_patches() const
  {
    std::vector<int> plane(std::size_t(f_.number_of_patches), -1);
    for(std::size_t t = 0; t < s_.triangles.size(); ++t) {
      const int patch = f_.triangle_patch[t];
      const auto& T = s_.triangles[t];
      if(patch >= 0 && plane[std::size_t(patch)] < 0 && !CGAL::collinear(P(T[0]), P(T[1]), P(T[2])))
        plane[std::size_t(patch)] = int(t);
    }
    std::vector<char> planar(plane.size());
    for(std::size_t p = 0; p < plane.size(); ++p) planar[p] = plane[p] >= 0;
    for(std::size_t t = 0; t < s_.triangles.size(); ++t) {
      const int patch = f_.triangle_patch[t];
      if(patch < 0 || !planar[std::size_t(patch)]) continue;
      const auto& F = s_.triangles[std::size_t(plane[std::size_t(patch)])];
      for(std::size_t v : s_.triangles[t])
        if(!CGAL::coplanar(P(F[0]), P(F[1]), P(F[2]), P(v))) planar[std::size_t(patch)] = 0;
    }
    return planar;
  }

  void sample_corner(int v)
  {
    const Vec& c = s_.points[std::size_t(v)];
    double r = feature_ball * size_(c);
    for(int w : f_.corners)      // corner balls keep clear of the other corners
      if(w != v) r = std::min(r, 0.5 * std::sqrt(squared_distance_between(c, s_.points[std::size_t(w)])));
    add_ball(c, r, -1);
  }

  // Balls along the chain, consecutive centres at most `overlap` times the
  // local spacing apart (arc length measured in local spacings).
  void sample_chain(const std::vector<int>& chain)
  {
    std::vector<double> arc(1, 0.0);
    for(std::size_t k = 0; k + 1 < chain.size(); ++k) {
      const Vec &a = s_.points[std::size_t(chain[k])], &b = s_.points[std::size_t(chain[k + 1])];
      const double l = std::sqrt(squared_distance_between(a, b));
      const int m = std::max(1, int(std::ceil(8 * l / std::min(size_(a), size_(b)))));
      double local = 0;      // the segment in local spacings, by the midpoint rule on m pieces
      for(int i = 0; i < m; ++i) {
        const double t = (i + 0.5) / m;
        local += (l / m) / (feature_ball * size_(lerp(a, b, t)));
      }
      arc.push_back(arc.back() + local);
    }
    const bool closed = chain.front() == chain.back();
    const double L = arc.back();
    const int n = std::max(closed ? 4 : 2, int(std::ceil(L / overlap)));
    std::size_t seg = 0;
    for(int k = closed ? 0 : 1; k < n; ++k) {
      const double t_arc = L * k / n;
      while(seg + 2 < arc.size() && arc[seg + 1] < t_arc) ++seg;
      const double t = (t_arc - arc[seg]) / (arc[seg + 1] - arc[seg]);
      const Vec p = lerp(s_.points[std::size_t(chain[seg])], s_.points[std::size_t(chain[seg + 1])], t);
      add_ball(p, feature_ball * size_(p), -1);
    }
  }

  static Vec lerp(const Vec& a, const Vec& b, double t)
  { return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}}; }

  // The spacing at a corner of a candidate piece: known, or only bounded (lo <= spacing
  // <= hi) through the grading from the corners of the piece it splits.
  struct Corner_spacing
  {
    double lo, hi;
    bool known;
    static Corner_spacing exact(double h) { return {h, h, true}; }
  };

  // The spacing at the midpoint m of the corners a and b (d = |ab| / 2), bounded.
  Corner_spacing midpoint_spacing(const Corner_spacing& a, const Corner_spacing& b, double d) const
  {
    const double g = size_.grading() * d;
    return {std::max({size_.finest(), a.lo - g, b.lo - g}), std::min({size_.size(), a.hi + g, b.hi + g}), false};
  }

  // The corners of the pieces of a triangle's split, each with its spacing (a midpoint
  // shared by pieces is one corner: its spacing is computed once, if ever); a piece is
  // three of them.
  struct Split_corners
  {
    std::vector<Vec> p;
    std::vector<Corner_spacing> size;
    int add(const Vec& q, const Corner_spacing& s) { p.push_back(q); size.push_back(s); return int(p.size()) - 1; }
  };
  typedef std::array<int, 3> Piece;

  // Whether `piece`, whose longest edge is `longest`, is longer than 2/5 of the smallest
  // spacing at its corners. The bounds decide where they can (with a margin far above
  // the field's rounding); else the unknown spacings are computed, and the test is the
  // same on them.
  bool too_long(const Piece& piece, Split_corners& sc, double longest) const
  {
    double lo = sc.size[std::size_t(piece[0])].lo, hi = sc.size[std::size_t(piece[0])].hi;
    for(int k = 1; k < 3; ++k) { lo = std::min(lo, sc.size[std::size_t(piece[k])].lo); hi = std::min(hi, sc.size[std::size_t(piece[k])].hi); }
    if(longest > 0.4 * hi * (1 + 1e-9)) return true;
    if(longest <= 0.4 * lo * (1 - 1e-9)) return false;
    double smallest = std::numeric_limits<double>::infinity();
    for(int v : piece) {
      Corner_spacing& s = sc.size[std::size_t(v)];
      if(!s.known) s = Corner_spacing::exact(size_(sc.p[std::size_t(v)]));
      smallest = std::min(smallest, s.lo);
    }
    return longest > 0.4 * smallest;
  }

  // Candidates at the centroids of a split of every triangle into pieces at most 2/5
  // of the local spacing long (split in four while longer: fine only where the field
  // is), in a fixed pseudo-random order; each becomes a ball where no ball is near.
  void sample_patches()
  {
    struct Candidate { Vec p; int patch; std::size_t triangle; };
    feature_grid_ = Ball_grid(size_.size());     // the features' balls alone, in the cells grid_ has them in
    for(std::size_t i = 0; i < balls_.size(); ++i)
      if(balls_[i].patch < 0) feature_grid_.insert(int(i), balls_[i].c, balls_[i].r);
    std::vector<double> vertex_size(s_.points.size());
    for_each_index(threads, s_.points.size(), [&](std::size_t v) { vertex_size[v] = size_(s_.points[v]); }, 1024);
    std::vector<Candidate> cand;
    collect_in_order(threads, s_.triangles.size(), 64, [&](std::size_t t, std::vector<Candidate>& out) {
      const auto& T = s_.triangles[t];
      thread_local Split_corners sc;
      thread_local std::vector<Piece> stack;
      sc.p.clear();
      sc.size.clear();
      for(std::size_t v : T) sc.add(s_.points[v], Corner_spacing::exact(vertex_size[v]));
      stack.assign(1, Piece{{0, 1, 2}});
      while(!stack.empty()) {
        const Piece piece = stack.back();
        stack.pop_back();
        const Vec a = sc.p[std::size_t(piece[0])], b = sc.p[std::size_t(piece[1])], c = sc.p[std::size_t(piece[2])];
        const double ab2 = squared_distance_between(a, b), bc2 = squared_distance_between(b, c), ca2 = squared_distance_between(c, a);
        if(too_long(piece, sc, std::sqrt(std::max({ab2, bc2, ca2})))) {
          const Corner_spacing sa = sc.size[std::size_t(piece[0])], sb = sc.size[std::size_t(piece[1])], sC = sc.size[std::size_t(piece[2])];
          const int ab = sc.add(lerp(a, b, 0.5), midpoint_spacing(sa, sb, 0.5 * std::sqrt(ab2)));
          const int bc = sc.add(lerp(b, c, 0.5), midpoint_spacing(sb, sC, 0.5 * std::sqrt(bc2)));
          const int ca = sc.add(lerp(c, a, 0.5), midpoint_spacing(sC, sa, 0.5 * std::sqrt(ca2)));
          stack.push_back({{piece[0], ab, ca}});
          stack.push_back({{ab, piece[1], bc}});
          stack.push_back({{ca, bc, piece[2]}});
          stack.push_back({{ab, bc, ca}});
          continue;
        }
        out.push_back({{{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3}}, f_.triangle_patch[t], t});
      }
    }, cand);
    std::mt19937 rng(12345u);
    std::shuffle(cand.begin(), cand.end(), rng);
    // In that order, on threads: the balls only grow in number, and each test of a
    // candidate only fails more as they do. A candidate inside a ball made before its
    // batch is out; the others' bounds from the features (made before) are found on
    // threads, and they are tried in order against the balls made since. A candidate
    // found in a ball, or given one, is covered; the others are looked at last.
    const std::size_t batch = threads == 1 ? 1 : 8192;
    std::vector<char> inside, covered(cand.size(), 0);
    std::vector<double> local, bound;
    for(std::size_t first = 0; first < cand.size(); first += batch) {
      const std::size_t n = std::min(batch, cand.size() - first), balls_before = balls_.size();
      inside.assign(n, 0);
      local.resize(n);
      bound.resize(n);
      for_each_index(threads, n, [&](std::size_t k) {
        const Vec& p = cand[first + k].p;
        inside[k] = in_a_ball(p, overlap);
        if(!inside[k]) bound[k] = feature_bound(p, local[k] = size_(p));
      }, 64);
      for(std::size_t k = 0; k < n; ++k) {
        const Candidate& q = cand[first + k];
        const std::size_t made = balls_.size();
        if(inside[k] || (balls_.size() > balls_before && in_a_ball(q.p, overlap))) covered[first + k] = 1;
        else try_patch_ball(q.p, q.patch, q.triangle, local[k], bound[k]);
        covered[first + k] |= char(balls_.size() > made);
      }
    }
    for_each_index(threads, cand.size(), [&](std::size_t k) { if(!covered[k]) covered[k] = in_a_ball(cand[k].p, 1.0); }, 4096);
    uncovered_ = std::size_t(std::count(covered.begin(), covered.end(), 0));
  }

  // Whether p is within `scale` (at most 1) times the radius of a ball's centre.
  bool in_a_ball(const Vec& p, double scale) const
  {
    return grid_.any_containing(p, [&](int m) {
      const Crust_ball& b = balls_[std::size_t(m)];
      return squared_distance_between(p, b.c) < scale * scale * b.r * b.r;
    });
  }

  // The largest radius of a patch ball at p that the features allow (the balls
  // there are all made before the patches'), `local` the spacing at p.
  double feature_bound(const Vec& p, double local) const
  {
    double r = std::min(local, feature_clearance * feature_distance(p));
    thread_local std::vector<double> feature_gaps;
    feature_gaps.clear();
    feature_grid_.for_each_near(p, local, [&](int m) {
      const Crust_ball& b = balls_[std::size_t(m)];
      feature_gaps.push_back(std::sqrt(squared_distance_between(p, b.c)) - b.r);
    });
    if(feature_gaps.size() > std::size_t(max_feature_overlaps)) {     // overlapping two consecutive feature balls at most
      std::nth_element(feature_gaps.begin(), feature_gaps.begin() + max_feature_overlaps, feature_gaps.end());
      r = std::min(r, feature_gaps[std::size_t(max_feature_overlaps)]);
    }
    return r;
  }

  // A ball at p (not in a ball), of the radius the features allow (`bound`) and no
  // overlap with the balls of other patches, unless that is too small or another
  // centre is too near.
  void try_patch_ball(const Vec& p, int patch, std::size_t triangle, double local, double bound)
  {
    double r = bound;
    grid_.for_each_near(p, local, [&](int m) {
      const Crust_ball& b = balls_[std::size_t(m)];
      if(b.patch >= 0 && b.patch != patch) r = std::min(r, std::sqrt(squared_distance_between(p, b.c)) - b.r);
    });
    if(r < smallest_ball * local) return;
    const bool conflict = grid_.any_near(p, overlap * r, [&](int m) {     // nor centres within `overlap` times its own radius
      return squared_distance_between(p, balls_[std::size_t(m)].c) < overlap * overlap * r * r;
    });
    if(!conflict) add_ball(p, r, patch, f_.unit_normal(int(triangle)));
  }

  void add_interior(const Vec& p, std::vector<Site>& out) const
  {
    const int region = admissible_region(p);
    if(region >= 0) out.push_back({p, Site::INTERIOR, region});
  }

  // The region of an interior site at p, or -1 where p may not be one: outside
  // the regions, or within `lattice_margin` local spacings of a ball (it would
  // take part of the surface from the seeds). The region is found first: most
  // lattice points are outside, and it is the cheaper test; then the spacing at
  // p, given in `local` (if not null) where p is in a region.
  int admissible_region(const Vec& p, double* local = nullptr) const
  {
    const int region = region_at(p);
    if(region < 0) return -1;
    const double spacing = size_(p);
    if(local) *local = spacing;
    const double margin = lattice_margin * spacing;
    const bool near = grid_.any_near(p, margin, [&](int m) {
      const Crust_ball& b = balls_[std::size_t(m)];
      return squared_distance_between(p, b.c) < (b.r + margin) * (b.r + margin);
    });
    return near ? -1 : region;
  }
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_INTERNAL_CRUST_SAMPLER_3_H
