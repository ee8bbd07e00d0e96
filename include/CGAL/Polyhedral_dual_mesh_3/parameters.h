// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_PARAMETERS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_PARAMETERS_H

// The named parameters of `polyhedral_dual_mesh_3()` and of the class
// `Polyhedral_dual_mesh_3`: CGAL's `Named_function_parameters`, with the package's own
// names (`CGAL::parameters::target_cell_size(0.05).feature_angle(40)`), which CGAL 5.5's fixed
// list lacks, chained before or after CGAL's own (`visitor`).

#include <CGAL/Named_function_parameters.h>

#include <array>
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Polyhedral_dual_meshes_3 {

/// \ingroup PkgPolyhedralDualMesh3Functions
/// How concave cells are treated.
enum class Concave_method
{
  CUT,   ///< cut-along-concave-edge (Algorithm IV): every cell convex (default)
  NONE,  ///< keep the concave cells at concave model edges (to show the problem)
  CONE,  ///< conical decomposition and bisection (Algorithm III): every cut cell split into
         ///< the cones from its concave vertex over its faces (planar pipeline)
  INSERT ///< non-manifold surface insertion and healing (Algorithm II): a strip bisecting each
         ///< concave edge's fluid angle, one cell wide, inserted into a TetGen tetrahedralization
         ///< of the model; its dual cut along the strips and healed at their free edges
         ///< (Pipeline::TETRAHEDRAL)
};

/// \ingroup PkgPolyhedralDualMesh3Functions
/// Which pipeline meshes the model.
enum class Pipeline
{
  AUTOMATIC,   ///< planar faces and one region: PLANAR, else CRUST
  PLANAR,      ///< model faces are planes: cells cut from the local cone at each site, corners merged
  GENERAL,     ///< any triangle surface, curved or with several regions: cells glued from exact
               ///< pieces (Voronoi cell ∩ tetrahedron of a TetGen tetrahedralization of the surface)
  CRUST,       ///< any triangle surface: whole Voronoi cells of seeds in pairs across the surface
               ///< (VoroCrust): every cell convex, every face planar
  TETRAHEDRAL  ///< a closed single-region surface: the dual (Algorithm I) of TetGen's quality
               ///< tetrahedralization of it, as polyDualMesh of tetgenToFoam's mesh; faces through
               ///< centroids, cells not always convex
};

struct Report;

/// \ingroup PkgPolyhedralDualMesh3Functions
/// The visitor used when none is given (a model of `PolyhedralDualMeshVisitor_3`): does nothing.
struct Default_visitor
{
  /// called as each phase starts (`fraction` 0), as it goes and as it ends (1)
  void progress(const std::string& /* phase */, double /* fraction */) {}
};

namespace internal {

// What the named parameters say, as the meshing code reads it.
struct Options
{
  double size = 0;              // target cell size H; 0: bounding-box diagonal / 20
  double min_size = 0;          // the smallest spacing where the boundary bends; 0: H / 2
  double feature_angle = 30;    // degrees: where the surface bends more, there is a model edge
  Concave_method concave = Concave_method::CUT;
  std::vector<std::array<double, 3> > points;  // user interior points (replace the lattice if not empty)
  std::function<void(const std::string&, double)> progress;  // phase name, fraction done
  Pipeline pipeline = Pipeline::AUTOMATIC;
  int threads = 1;              // 0: all cores
  bool report_sites = false;    // fill Report::site_points
  double float_rounding = 0;    // set by mesh_in_local_frame(): the input's float rounding (Domain_3), before the move
};

} // namespace internal
} // namespace Polyhedral_dual_meshes_3

namespace internal_np {

enum pdm3_target_cell_size_t { pdm3_target_cell_size };
enum pdm3_minimum_cell_size_t { pdm3_minimum_cell_size };
enum pdm3_feature_angle_t { pdm3_feature_angle };
enum pdm3_concave_edge_method_t { pdm3_concave_edge_method };
enum pdm3_meshing_pipeline_t { pdm3_meshing_pipeline };
enum pdm3_interior_points_t { pdm3_interior_points };
enum pdm3_number_of_threads_t { pdm3_number_of_threads };
enum pdm3_report_site_points_t { pdm3_report_site_points };
enum pdm3_report_t { pdm3_report };

} // namespace internal_np

namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Functions
\brief A chain of named parameters that has the package's names besides CGAL's: what
`CGAL::parameters::target_cell_size()` and the package's other parameter functions return. It is
a `CGAL::Named_function_parameters`, so functions taking CGAL's named parameters take it.
CGAL's own names chain after the package's (`target_cell_size(0.05).visitor(v)`); a chain that
starts with one of CGAL's names (`CGAL::parameters::visitor(v)`) has only CGAL's.
*/
template <typename T, typename Tag, typename Base = internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  /// \cond SKIP_IN_MANUAL
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_parameters;
  typedef Named_parameters<T, Tag, Base> self;

  explicit Named_parameters(const T& v) : Cgal_parameters(v) {}
  Named_parameters(const T& v, const Base& b) : Cgal_parameters(v, b) {}
  /// \endcond

  /// see `CGAL::parameters::target_cell_size()`
  Named_parameters<double, internal_np::pdm3_target_cell_size_t, self> target_cell_size(double h) const { return {h, *this}; }
  /// see `CGAL::parameters::minimum_cell_size()`
  Named_parameters<double, internal_np::pdm3_minimum_cell_size_t, self> minimum_cell_size(double h) const
  { return {h, *this}; }
  /// see `CGAL::parameters::feature_angle()`
  Named_parameters<double, internal_np::pdm3_feature_angle_t, self> feature_angle(double degrees) const
  { return {degrees, *this}; }
  /// see `CGAL::parameters::concave_edge_method()`
  Named_parameters<Concave_method, internal_np::pdm3_concave_edge_method_t, self> concave_edge_method(Concave_method m) const
  { return {m, *this}; }
  /// see `CGAL::parameters::meshing_pipeline()`
  Named_parameters<Pipeline, internal_np::pdm3_meshing_pipeline_t, self> meshing_pipeline(Pipeline p) const
  { return {p, *this}; }
  /// see `CGAL::parameters::interior_points()`
  template <class PointRange>
  Named_parameters<std::reference_wrapper<const PointRange>, internal_np::pdm3_interior_points_t, self>
  interior_points(const PointRange& points) const { return {std::cref(points), *this}; }
  /// see `CGAL::parameters::number_of_threads()`
  Named_parameters<int, internal_np::pdm3_number_of_threads_t, self> number_of_threads(int n) const { return {n, *this}; }
  /// see `CGAL::parameters::report_site_points()`
  Named_parameters<bool, internal_np::pdm3_report_site_points_t, self> report_site_points(bool b) const
  { return {b, *this}; }
  /// see `CGAL::parameters::report()`
  Named_parameters<Report*, internal_np::pdm3_report_t, self> report(Report& r) const { return {&r, *this}; }

  /// \cond SKIP_IN_MANUAL
#define CGAL_add_named_parameter(X, Y, Z)                                  \
  template <typename K>                                                    \
  Named_parameters<K, internal_np::X, self> Z(const K& k) const            \
  {                                                                        \
    return Named_parameters<K, internal_np::X, self>(k, *this);            \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
  /// \endcond
};

} // namespace Polyhedral_dual_meshes_3

namespace parameters {

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the target cell size H (default: the bounding-box diagonal / 20)
inline Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_target_cell_size_t> target_cell_size(double h)
{
  return Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_target_cell_size_t>(h);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the smallest spacing where the surface or a feature edge bends faster than H allows (a
/// boundary cell spans at most about 30 degrees of it), in the crust and general pipelines.
/// Default 0: H / 2; H or more: uniform spacing H; below H / 16: H / 16. The crust pipeline
/// also keeps the spacing below 0.4 times the thickness of the solid and of its gaps, down
/// to this (0: down to H / 16).
inline Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_minimum_cell_size_t>
minimum_cell_size(double h)
{
  return Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_minimum_cell_size_t>(h);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// in degrees: where the surface bends more, there is a model (feature) edge (default 30)
inline Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_feature_angle_t> feature_angle(double degrees)
{
  return Polyhedral_dual_meshes_3::Named_parameters<double, internal_np::pdm3_feature_angle_t>(degrees);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the treatment of the cells at concave model edges (default `Concave_method::CUT`)
inline Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Concave_method, internal_np::pdm3_concave_edge_method_t>
concave_edge_method(Polyhedral_dual_meshes_3::Concave_method m)
{
  return Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Concave_method,
                                                    internal_np::pdm3_concave_edge_method_t>(m);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the pipeline that meshes a triangle surface (default `Pipeline::AUTOMATIC`)
inline Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Pipeline, internal_np::pdm3_meshing_pipeline_t>
meshing_pipeline(Polyhedral_dual_meshes_3::Pipeline p)
{
  return Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Pipeline, internal_np::pdm3_meshing_pipeline_t>(p);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the user's interior sites, which replace the lattice: a range of `std::array<double, 3>`
/// or of points with `x()`, `y()`, `z()`, held by reference until the call returns
template <class PointRange>
Polyhedral_dual_meshes_3::Named_parameters<std::reference_wrapper<const PointRange>, internal_np::pdm3_interior_points_t>
interior_points(const PointRange& points)
{
  return Polyhedral_dual_meshes_3::Named_parameters<std::reference_wrapper<const PointRange>,
                                                    internal_np::pdm3_interior_points_t>(std::cref(points));
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// the threads sampling (crust pipeline), building the cells, their cospherical classes
/// and the assembled mesh (with TBB; without it, one): 1 (default) sequential, 0 all
/// cores. The mesh is the same for any number.
inline Polyhedral_dual_meshes_3::Named_parameters<int, internal_np::pdm3_number_of_threads_t> number_of_threads(int n)
{
  return Polyhedral_dual_meshes_3::Named_parameters<int, internal_np::pdm3_number_of_threads_t>(n);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// if true, `Report::site_points` gets the Delaunay sites of the mesh, the vertices of its
/// triangulation (after the crust pipeline's mending), in site order (default false)
inline Polyhedral_dual_meshes_3::Named_parameters<bool, internal_np::pdm3_report_site_points_t> report_site_points(bool b)
{
  return Polyhedral_dual_meshes_3::Named_parameters<bool, internal_np::pdm3_report_site_points_t>(b);
}

/// \ingroup PkgPolyhedralDualMesh3Parameters
/// `r` gets what the run did (`Polyhedral_dual_meshes_3::Report`)
inline Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Report*, internal_np::pdm3_report_t>
report(Polyhedral_dual_meshes_3::Report& r)
{
  return Polyhedral_dual_meshes_3::Named_parameters<Polyhedral_dual_meshes_3::Report*, internal_np::pdm3_report_t>(&r);
}

} // namespace parameters

namespace Polyhedral_dual_meshes_3 {
namespace internal {

inline std::array<double, 3> as_array(const std::array<double, 3>& p) { return p; }

template <class Point>
std::array<double, 3> as_array(const Point& p)
{
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

template <class NP>
void interior_points_into(const NP& np, std::vector<std::array<double, 3> >& points)
{
  const auto range = parameters::get_parameter(np, internal_np::pdm3_interior_points);
  if constexpr(!std::is_same<typename std::decay<decltype(range)>::type, internal_np::Param_not_found>::value) {
    points.clear();
    for(const auto& p : range.get()) points.push_back(as_array(p));
  }
}

template <class T> T& unwrapped(T& t) { return t; }
template <class T> T& unwrapped(std::reference_wrapper<T> t) { return t.get(); }

// The visitor of `np` (a copy, or the user's own if given as `std::ref(v)`), or none
// (`Default_visitor`): its progress as the meshing code calls it.
template <class NP>
std::function<void(const std::string&, double)> progress_of(const NP& np)
{
  auto visitor = parameters::get_parameter(np, internal_np::visitor);
  if constexpr(std::is_same<decltype(visitor), internal_np::Param_not_found>::value)
    return nullptr;
  else
    return [visitor](const std::string& phase, double fraction) mutable { unwrapped(visitor).progress(phase, fraction); };
}

template <class NP>
Options options_from(const NP& np)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  Options o;
  o.size = choose_parameter(get_parameter(np, internal_np::pdm3_target_cell_size), o.size);
  o.min_size = choose_parameter(get_parameter(np, internal_np::pdm3_minimum_cell_size), o.min_size);
  o.feature_angle = choose_parameter(get_parameter(np, internal_np::pdm3_feature_angle), o.feature_angle);
  o.concave = choose_parameter(get_parameter(np, internal_np::pdm3_concave_edge_method), o.concave);
  o.pipeline = choose_parameter(get_parameter(np, internal_np::pdm3_meshing_pipeline), o.pipeline);
  o.threads = choose_parameter(get_parameter(np, internal_np::pdm3_number_of_threads), o.threads);
  o.report_sites = choose_parameter(get_parameter(np, internal_np::pdm3_report_site_points), o.report_sites);
  interior_points_into(np, o.points);
  o.progress = progress_of(np);
  return o;
}

template <class NP>
Report* report_of(const NP& np)
{
  return parameters::choose_parameter(parameters::get_parameter(np, internal_np::pdm3_report), static_cast<Report*>(nullptr));
}

} // namespace internal
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_PARAMETERS_H
