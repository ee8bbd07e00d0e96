// Copyright (c) 2026 Polyhedral_dual_mesh_3 contributors.
// This file is part of CGAL (www.cgal.org)
//
// $URL$
// $Id$
// SPDX-License-Identifier: GPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s)     : Polyhedral_dual_mesh_3 contributors

#ifndef CGAL_POLYHEDRAL_DUAL_MESH_3_CLASS_H
#define CGAL_POLYHEDRAL_DUAL_MESH_3_CLASS_H

#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/Polyhedral_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/tetrahedral_mesh_from_c3t3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/vtu.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/assertions.h>

#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/transform_iterator.hpp>

#include <algorithm>
#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {

namespace Polyhedral_dual_meshes_3 {

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief The index of a vertex, face or cell of a `Polyhedral_dual_mesh_3` (`Tag` tells
which): a number from 0, with `null()` for none (the neighbour of a boundary face).
*/
template <class Tag>
class Dual_mesh_index
{
public:
  typedef std::size_t size_type;
  Dual_mesh_index() : i_(size_type(-1)) {}
  explicit Dual_mesh_index(size_type i) : i_(i) {}
  /// the index as a number, the position of the entity in the OpenFOAM arrays
  size_type id() const { return i_; }
  operator size_type() const { return i_; }
  bool is_valid() const { return i_ != size_type(-1); }
  static Dual_mesh_index null() { return Dual_mesh_index(); }
  Dual_mesh_index& operator++() { ++i_; return *this; }
  Dual_mesh_index& operator--() { --i_; return *this; }
  Dual_mesh_index& operator+=(std::ptrdiff_t n) { i_ = size_type(std::ptrdiff_t(i_) + n); return *this; }
  friend std::ptrdiff_t operator-(Dual_mesh_index a, Dual_mesh_index b) { return std::ptrdiff_t(a.i_) - std::ptrdiff_t(b.i_); }
  friend bool operator==(Dual_mesh_index a, Dual_mesh_index b) { return a.i_ == b.i_; }
  friend bool operator!=(Dual_mesh_index a, Dual_mesh_index b) { return a.i_ != b.i_; }
  friend bool operator<(Dual_mesh_index a, Dual_mesh_index b) { return a.i_ < b.i_; }

private:
  size_type i_;
};

struct Vertex_tag {};
struct Face_tag {};
struct Cell_tag {};

} // namespace Polyhedral_dual_meshes_3

/*!
\ingroup PkgPolyhedralDualMesh3Classes
\brief A polyhedral mesh for CFD: cells, faces and vertices, with regions, boundary
patches and face zones, built as the dual of a model's tetrahedralization.

The mesh is held in OpenFOAM's face-based layout (`openfoam_arrays()`, a
`Polyhedral_dual_meshes_3::Polyhedral_mesh_3`): each face is a loop of vertices whose
right-hand normal points out of its owner cell and into its neighbour; internal faces
come first, then the boundary faces by patch. Handles (`Vertex_index`, `Face_index`,
`Cell_index`) are positions in those arrays; the ranges `vertices()`, `faces()` and
`cells()` run over them, `faces(c)` over the faces of a cell.

It is built from a closed triangle surface (`Polyhedral_dual_meshes_3::Triangle_surface_3`,
by `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3()`, with its sampling and its
pipelines), from a classified tetrahedral mesh (`Polyhedral_dual_meshes_3::Tetrahedral_mesh_3`,
Algorithm I: one cell per vertex), or from OpenFOAM arrays. The input (the primal) is kept,
so that `convexify()` can take the dual again with another concave-edge method.

\tparam GeomTraits a model of `PolyhedralDualMeshTraits_3` (a CGAL kernel): its
`Point_3`, `Plane_3`, `Orientation_3` (convexity, `is_valid()`) and plane side test
(`clip()`) are used; with `Exact_predicates_inexact_constructions_kernel` (the default) and
`Exact_predicates_exact_constructions_kernel` the decisions are exact.
*/
template <class GeomTraits = Exact_predicates_inexact_constructions_kernel>
class Polyhedral_dual_mesh_3
{
public:
  /// \name Types
  /// @{

  /// the geometric traits, a model of `PolyhedralDualMeshTraits_3`
  typedef GeomTraits Geom_traits;
  /// the traits' point type, which `point()` returns
  typedef typename GeomTraits::Point_3 Point_3;
  /// the traits' plane type, which `clip()` takes
  typedef typename GeomTraits::Plane_3 Plane_3;
  /// the OpenFOAM arrays the mesh is held in (`openfoam_arrays()`)
  typedef Polyhedral_dual_meshes_3::Polyhedral_mesh_3 Foam_arrays;
  /// what a construction did (counts, phase times), which the constructors fill if given
  /// one by `CGAL::parameters::report()`, and `convexify()`
  typedef Polyhedral_dual_meshes_3::Report Report;
  /// the concave-edge method that `convexify()` takes
  typedef Polyhedral_dual_meshes_3::Concave_method Concave_method;
  /// the handle of a vertex, its position in `Foam_arrays::points`
  typedef Polyhedral_dual_meshes_3::Dual_mesh_index<Polyhedral_dual_meshes_3::Vertex_tag> Vertex_index;
  /// the handle of a face, its position in `Foam_arrays::faces`
  typedef Polyhedral_dual_meshes_3::Dual_mesh_index<Polyhedral_dual_meshes_3::Face_tag> Face_index;
  /// the handle of a cell, its number as `Foam_arrays::owner` and `Foam_arrays::neighbour` give it
  typedef Polyhedral_dual_meshes_3::Dual_mesh_index<Polyhedral_dual_meshes_3::Cell_tag> Cell_index;
  /// the type of the numbers of vertices, faces and cells
  typedef std::size_t size_type;
  /// the index of a boundary patch, a region, a face zone
  typedef std::size_t Patch_index;

private:
  template <class Index>
  using Counting = boost::counting_iterator<Index, std::random_access_iterator_tag, std::ptrdiff_t>;
  struct To_vertex { Vertex_index operator()(std::size_t i) const { return Vertex_index(i); } };
  struct To_face { Face_index operator()(std::size_t i) const { return Face_index(i); } };

public:
  /// the range of all vertices, by index
  typedef Iterator_range<Counting<Vertex_index> > Vertex_range;
  /// the range of all faces, by index: the internal faces, then the boundary faces by patch
  typedef Iterator_range<Counting<Face_index> > Face_range;
  /// the range of all cells, by index
  typedef Iterator_range<Counting<Cell_index> > Cell_range;
  /// the vertices of a face, in its order (right-hand normal out of its owner)
  typedef Iterator_range<boost::transform_iterator<To_vertex, std::vector<std::size_t>::const_iterator> > Face_vertex_range;
  /// the faces of a cell
  typedef Iterator_range<boost::transform_iterator<To_face, const std::size_t*> > Cell_face_range;
  /// @}

  /// \name Creation
  /// @{

  /// an empty mesh
  Polyhedral_dual_mesh_3() { index_cells(); }

  /// the mesh held in `arrays` (not checked: see `is_valid()`); `convexify()` needs a primal
  explicit Polyhedral_dual_mesh_3(Foam_arrays arrays) : mesh_(std::move(arrays)) { index_cells(); }

  /// the dual mesh of the solid bounded by `surface`, as `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3()`
  /// makes it (sampling, Delaunay, dual, cut along concave edges).
  /// \throws std::invalid_argument if the model cannot be meshed (the message says why)
  /// \param surface the closed triangle surface of the model
  /// \param np the named parameters of `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3()`
  template <class T, class Tag, class Base>
  Polyhedral_dual_mesh_3(const Polyhedral_dual_meshes_3::Triangle_surface_3& surface,
                         const Named_function_parameters<T, Tag, Base>& np)
    : surface_(std::make_shared<const Polyhedral_dual_meshes_3::Triangle_surface_3>(surface)),
      options_(Polyhedral_dual_meshes_3::internal::options_from(np))
  {
    build(Polyhedral_dual_meshes_3::internal::report_of(np));
  }

  /// the same with the default parameters
  explicit Polyhedral_dual_mesh_3(const Polyhedral_dual_meshes_3::Triangle_surface_3& surface)
    : Polyhedral_dual_mesh_3(surface, parameters::default_values())
  {}

  /// the dual mesh of the solid bounded by `surface` whose sites are the vertices of
  /// `triangulation`, as `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3(const Triangle_surface_3&, const Triangulation&, const NamedParameters&)`
  /// makes it: on a model with planar faces the dual is read off a copy of `triangulation`,
  /// with only the sites conformity needs inserted (`Report::sites_inserted`). The primal
  /// kept is `surface` with the vertices as `interior_points`: `convexify()` triangulates
  /// them anew.
  /// \tparam Triangulation a CGAL 3D triangulation whose points have Cartesian coordinates
  /// \throws std::invalid_argument if the model cannot be meshed (the message says why)
  template <class Triangulation, class NamedParameters = parameters::Default_named_parameters,
            class = typename Triangulation::Finite_vertices_iterator>
  Polyhedral_dual_mesh_3(const Polyhedral_dual_meshes_3::Triangle_surface_3& surface, const Triangulation& triangulation,
                         const NamedParameters& np = parameters::default_values())
    : surface_(std::make_shared<const Polyhedral_dual_meshes_3::Triangle_surface_3>(surface)),
      options_(Polyhedral_dual_meshes_3::internal::options_from(np))
  {
    mesh_ = Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3(surface, triangulation, np);
    index_cells();
    options_.points = Polyhedral_dual_meshes_3::internal::vertex_points(triangulation);
    options_.progress = nullptr;
  }

  /// the dual of the classified tetrahedral mesh `tets` (Algorithm I: one cell per vertex
  /// and connected set of its tetrahedra in one region), as
  /// `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3(const Tetrahedral_mesh_3&, const NamedParameters&)` makes it,
  /// with the same named parameters.
  /// \throws std::invalid_argument if `tets` is not a valid classified mesh (the message says why)
  template <class NamedParameters = parameters::Default_named_parameters>
  explicit Polyhedral_dual_mesh_3(const Polyhedral_dual_meshes_3::Tetrahedral_mesh_3& tets,
                                  const NamedParameters& np = parameters::default_values())
    : tets_(std::make_shared<const Polyhedral_dual_meshes_3::Tetrahedral_mesh_3>(tets)),
      options_(Polyhedral_dual_meshes_3::internal::options_from(np))
  {
    build(Polyhedral_dual_meshes_3::internal::report_of(np));
  }

  /// the dual of the tetrahedra of `c3t3`, the output of `make_mesh_3()`, read by
  /// `Polyhedral_dual_meshes_3::tetrahedral_mesh_from_c3t3()`: subdomains become regions
  /// (cells never cross between two), surface patches become patches (faceZones between
  /// two subdomains). The vertices keep their weights, and the dual is the power diagram
  /// of the weighted vertices where it fits (orthocentres; convex cells with planar faces
  /// off the surface), Algorithm I's elsewhere (centroids), so that every cell stays in its
  /// subdomain, closed, with its boundary faces on the complex's facets: see
  /// `Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3(const Tetrahedral_mesh_3&, const NamedParameters&)`,
  /// with the same named parameters.
  /// Cells at the surface need not be convex.
  /// \tparam C3T3 a `Mesh_complex_3_in_triangulation_3`
  template <class C3T3, class NamedParameters = parameters::Default_named_parameters,
            class = typename C3T3::Cells_in_complex_iterator>
  explicit Polyhedral_dual_mesh_3(const C3T3& c3t3, const NamedParameters& np = parameters::default_values())
    : tets_(std::make_shared<const Polyhedral_dual_meshes_3::Tetrahedral_mesh_3>(
              Polyhedral_dual_meshes_3::tetrahedral_mesh_from_c3t3(c3t3))),
      options_(Polyhedral_dual_meshes_3::internal::options_from(np))
  {
    build(Polyhedral_dual_meshes_3::internal::report_of(np));
  }
  /// @}

  /// \name Ranges and handles
  /// @{

  /// the number of vertices
  size_type number_of_vertices() const { return mesh_.points.size(); }
  /// the number of faces, internal and boundary
  size_type number_of_faces() const { return mesh_.faces.size(); }
  /// the number of internal faces (between two cells), which come first among the faces
  size_type number_of_internal_faces() const { return mesh_.neighbour.size(); }
  /// the number of cells
  size_type number_of_cells() const { return mesh_.number_of_cells; }

  /// all vertices
  Vertex_range vertices() const { return range<Vertex_index>(number_of_vertices()); }
  /// all faces, internal ones first
  Face_range faces() const { return range<Face_index>(number_of_faces()); }
  /// all cells
  Cell_range cells() const { return range<Cell_index>(number_of_cells()); }

  /// the vertices of `f`, in order
  Face_vertex_range vertices(Face_index f) const
  {
    const std::vector<std::size_t>& v = mesh_.faces[f];
    return Face_vertex_range(boost::make_transform_iterator(v.begin(), To_vertex()),
                             boost::make_transform_iterator(v.end(), To_vertex()));
  }
  /// the faces of `c`
  Cell_face_range faces(Cell_index c) const
  {
    const std::size_t* first = cell_faces_.face.data();
    return Cell_face_range(boost::make_transform_iterator(first + cell_faces_.start[c], To_face()),
                           boost::make_transform_iterator(first + cell_faces_.start[c + 1], To_face()));
  }
  /// the point of `v`, made from its (rounded) `double` coordinates
  Point_3 point(Vertex_index v) const
  {
    const std::array<double, 3>& p = mesh_.points[v];
    return Point_3(p[0], p[1], p[2]);
  }
  /// the cell that `f`'s normal points out of
  Cell_index owner(Face_index f) const { return Cell_index(mesh_.owner[f]); }
  /// the cell that `f`'s normal points into, `Cell_index::null()` for a boundary face
  Cell_index neighbour(Face_index f) const
  {
    return is_boundary(f) ? Cell_index::null() : Cell_index(mesh_.neighbour[f]);
  }
  /// whether `f` is a boundary face (it has no neighbour)
  bool is_boundary(Face_index f) const { return f.id() >= mesh_.neighbour.size(); }
  /// the cell on the other side of `f` from `c`
  Cell_index opposite(Face_index f, Cell_index c) const { return owner(f) == c ? neighbour(f) : owner(f); }
  /// @}

  /// \name Regions, patches and zones
  /// @{

  /// the number of regions (named by `region_name()`)
  size_type number_of_regions() const { return mesh_.region_names.size(); }
  /// the name of region `r`
  const std::string& region_name(Patch_index r) const { return mesh_.region_names[r]; }
  /// the region of cell `c` (0 if the mesh has no cell regions)
  Patch_index region(Cell_index c) const { return mesh_.cell_region.empty() ? 0 : Patch_index(mesh_.cell_region[c]); }
  /// the number of boundary patches
  size_type number_of_patches() const { return mesh_.patches.size(); }
  /// boundary patch `p`: its name, type and range of boundary faces
  const Foam_arrays::Patch& patch(Patch_index p) const { return mesh_.patches[p]; }
  /// the patch of boundary face `f`
  Patch_index patch_of(Face_index f) const
  {
    CGAL_precondition(is_boundary(f));
    const auto after = std::upper_bound(mesh_.patches.begin(), mesh_.patches.end(), f.id(),
                                        [](std::size_t x, const Foam_arrays::Patch& p) { return x < p.start; });
    return Patch_index(after - mesh_.patches.begin()) - 1;
  }
  /// the face zones (internal surfaces of the model)
  const std::vector<Foam_arrays::Face_zone>& face_zones() const { return mesh_.face_zones; }
  /// @}

  /// \name Operations
  /// @{

  /// Keeps the part of the mesh on the negative side of `plane` (a x + b y + c z + d < 0)
  /// and puts the cut faces in the patch `patch_name`, of type `patch_type`.
  ///
  /// A mesh with a tetrahedral primal (made from a `Tetrahedral_mesh_3` or a C3T3) clips its
  /// primal, as `Polyhedral_dual_meshes_3::clip_tetrahedral_mesh()` does, and takes its dual
  /// again: the cells at the plane are whole, the new patch is flat, and the volume is the
  /// tetrahedra's on the kept side (`Clip_statistics::tetrahedra` tells what the cut did;
  /// `snap` is not used: points inside the domain near the plane are moved onto it).
  ///
  /// Any other mesh is clipped as `Polyhedral_dual_meshes_3::clip_mesh()` does: sides by
  /// exact predicates, crossing points by exact constructions; points nearer the plane than
  /// `snap` count as on it (`snap < 0`: 1e-12 of the bounding-box diagonal). Cut cells with a
  /// face `checkMesh` would reject are merged into a neighbour where fewer faces then fail
  /// (`Clip_statistics::merged_cells`; none where convex cells are cut cleanly).
  /// `convexify()` clips its new mesh the same way.
  /// \throws std::runtime_error if the plane cuts a non-convex cell in a section with a hole
  Polyhedral_dual_meshes_3::Clip_statistics clip(const Plane_3& plane, const std::string& patch_name = "symmetry",
                                                 const std::string& patch_type = "symmetryPlane", double snap = -1)
  {
    Polyhedral_dual_meshes_3::Clip_statistics stats;
    if(tets_ != nullptr) {
      const std::size_t before = number_of_cells();
      tets_ = std::make_shared<const Polyhedral_dual_meshes_3::Tetrahedral_mesh_3>(
          Polyhedral_dual_meshes_3::clip_tetrahedral_mesh<GeomTraits>(*tets_, plane, patch_name, &stats.tetrahedra));
      build(nullptr);
      stats.kept_cells = number_of_cells();
      stats.removed_cells = before > stats.kept_cells ? before - stats.kept_cells : 0;
      for(Patch_index p = 0; p < number_of_patches(); ++p)
        if(mesh_.patches[p].name == patch_name) {
          mesh_.patches[p].type = patch_type;
          stats.cap_faces = mesh_.patches[p].size;
        }
      return stats;
    }
    mesh_ = Polyhedral_dual_meshes_3::clip_mesh<GeomTraits>(mesh_, plane, patch_name, patch_type, &stats, snap);
    index_cells();
    clips_.push_back(Clip{plane, patch_name, patch_type, snap});
    return stats;
  }

  /// Takes the dual of the primal again with the concave-edge method `method`
  /// (`Concave_method::CUT`: every cell at a concave model edge is cut along it; `CONE`:
  /// the cut cells further split into cones from their concave vertex, planar pipeline;
  /// `NONE`: the raw dual), then applies the clips made so far. The concave-edge treatment is part
  /// of the construction of the dual (its cuts are decided on the primal), so a mesh made
  /// from OpenFOAM arrays has no primal to take it from.
  /// \throws std::invalid_argument if the mesh was made from arrays
  void convexify(Concave_method method = Concave_method::CUT, Report* report = nullptr)
  {
    if(surface_ == nullptr && tets_ == nullptr)
      throw std::invalid_argument("convexify(): this mesh was made from arrays, it has no primal");
    options_.concave = method;
    const std::vector<Clip> clips = clips_;
    build(report);
    clips_.clear();
    for(const Clip& c : clips) clip(c.plane, c.patch_name, c.patch_type, c.snap);
  }

  /// Whether cell `c` is convex, by exact orientation tests: no point of the cell lies
  /// strictly outside the plane of a triangle (v0, vi, vi+1) of one of its faces, other than
  /// that face's own points. Faces with planar convex loops are their triangles' plane;
  /// the triangles of a warped face are those OpenFOAM-like fans from its first vertex.
  /// The test is on the rounded coordinates: a cell convex in exact arithmetic may fail it
  /// by their rounding (the planar pipeline's cavityClipped: 17 of 1,372 cells, all convex
  /// to `compute_mesh_quality()`'s rounding allowance).
  bool is_convex(Cell_index c) const
  {
    typename GeomTraits::Orientation_3 orientation = GeomTraits().orientation_3_object();
    std::vector<std::size_t> points;
    for(Face_index f : faces(c)) for(Vertex_index v : vertices(f)) points.push_back(v);
    std::sort(points.begin(), points.end());
    points.erase(std::unique(points.begin(), points.end()), points.end());
    for(Face_index f : faces(c)) {
      const std::vector<std::size_t>& loop = mesh_.faces[f];
      const Orientation outside = owner(f) == c ? POSITIVE : NEGATIVE;
      const Point_3 a = point(Vertex_index(loop[0]));
      for(std::size_t i = 1; i + 1 < loop.size(); ++i) {
        const Point_3 b = point(Vertex_index(loop[i])), d = point(Vertex_index(loop[i + 1]));
        for(std::size_t q : points)
          if(std::find(loop.begin(), loop.end(), q) == loop.end() && orientation(a, b, d, point(Vertex_index(q))) == outside)
            return false;
      }
    }
    return true;
  }

  /// The number of cells that are not convex by `is_convex()`.
  size_type number_of_non_convex_cells() const
  {
    size_type n = 0;
    for(Cell_index c : cells()) n += is_convex(c) ? 0 : 1;
    return n;
  }

  /// Whether the mesh is valid: its arrays pass `Polyhedral_dual_meshes_3::check_mesh_topology()`
  /// (faces conforming, every cell closed: each of its edges used once in each direction
  /// by its outward faces, upper-triangular order, no duplicate face), and, if
  /// `require_convex`, every cell is convex by `is_convex()`. `problem` gets the first failure.
  bool is_valid(std::string* problem = nullptr, bool require_convex = true) const
  {
    std::string what;
    bool ok = Polyhedral_dual_meshes_3::check_mesh_topology(mesh_, what);
    for(std::size_t c = 0; ok && require_convex && c < number_of_cells(); ++c)
      if(!is_convex(Cell_index(c))) { ok = false; what = "cell " + std::to_string(c) + " is not convex"; }
    if(problem != nullptr) *problem = what;
    return ok;
  }
  /// @}

  /// \name OpenFOAM arrays
  /// @{

  /// the mesh in OpenFOAM's layout, as the writers take it
  const Foam_arrays& openfoam_arrays() const { return mesh_; }
  /// gives the arrays away (the mesh is empty after)
  Foam_arrays release_openfoam_arrays()
  {
    Foam_arrays m = std::move(mesh_);
    mesh_ = Foam_arrays();
    index_cells();
    return m;
  }
  /// @}

private:
  struct Clip { Plane_3 plane; std::string patch_name, patch_type; double snap; };

  template <class Index>
  static Iterator_range<Counting<Index> > range(std::size_t n)
  {
    return Iterator_range<Counting<Index> >(Counting<Index>(Index(0)), Counting<Index>(Index(n)));
  }

  // the dual of the primal, with the options given; the visitor only while constructing
  void build(Report* report)
  {
    namespace I = Polyhedral_dual_meshes_3::internal;
    mesh_ = surface_ != nullptr ? I::mesh_in_local_frame<Exact_predicates_exact_constructions_kernel>(*surface_, options_, report, nullptr)
                                : I::tetrahedral_dual_mesh(*tets_, options_, report);
    index_cells();
    options_.progress = nullptr;
  }

  void index_cells() { cell_faces_ = Polyhedral_dual_meshes_3::internal::Faces_of_cells(mesh_); }

  Foam_arrays mesh_;
  Polyhedral_dual_meshes_3::internal::Faces_of_cells cell_faces_{Foam_arrays()};
  std::shared_ptr<const Polyhedral_dual_meshes_3::Triangle_surface_3> surface_;
  std::shared_ptr<const Polyhedral_dual_meshes_3::Tetrahedral_mesh_3> tets_;
  Polyhedral_dual_meshes_3::internal::Options options_;
  std::vector<Clip> clips_;
};

namespace Polyhedral_dual_meshes_3 {

/// \ingroup PkgPolyhedralDualMesh3Functions
/// `compute_mesh_quality()` of the mesh's OpenFOAM arrays.
template <class GeomTraits>
Mesh_quality compute_mesh_quality(const CGAL::Polyhedral_dual_mesh_3<GeomTraits>& mesh, int threads = 1)
{
  return compute_mesh_quality(mesh.openfoam_arrays(), threads);
}

namespace IO {

/// \ingroup PkgPolyhedralDualMesh3IO
/// `write_openfoam()` of the mesh's OpenFOAM arrays.
template <class GeomTraits>
bool write_openfoam(const std::string& case_dir, const CGAL::Polyhedral_dual_mesh_3<GeomTraits>& mesh, bool binary,
                    std::string& error)
{
  return write_openfoam(case_dir, mesh.openfoam_arrays(), binary, error);
}

/// \ingroup PkgPolyhedralDualMesh3IO
/// `write_vtu()` of the mesh's OpenFOAM arrays.
template <class GeomTraits>
bool write_vtu(const std::string& path, const CGAL::Polyhedral_dual_mesh_3<GeomTraits>& mesh, std::string& error)
{
  return write_vtu(path, mesh.openfoam_arrays(), error);
}

} // namespace IO
} // namespace Polyhedral_dual_meshes_3
} // namespace CGAL

#endif // CGAL_POLYHEDRAL_DUAL_MESH_3_CLASS_H
