/*!
\ingroup PkgPolyhedralDualMesh3Concepts
\cgalConcept

The concept `PolyhedralDualMeshTraits_3` describes the geometric types and operations that
`CGAL::polyhedral_dual_mesh_3()` needs: the requirements of a Delaunay triangulation, plus
planes, exact plane-side tests and plane intersections for clipping the Voronoi cells.

Every combinatorial decision of the algorithm (which Voronoi vertices coincide, which side of
a cutting plane a vertex lies on) is taken with `Oriented_side_3` and equality of points. For
these decisions to be reliable on constructed points (circumcentres, cut points), the model
should have exact constructions, such as `CGAL::Exact_predicates_exact_constructions_kernel`.

\cgalRefines{DelaunayTriangulationTraits_3}

\cgalHasModelsBegin
\cgalHasModels{All models of the concept `Kernel`, e.g. `CGAL::Exact_predicates_exact_constructions_kernel`}
\cgalHasModelsEnd

\sa `CGAL::polyhedral_dual_mesh_3()`
*/
class PolyhedralDualMeshTraits_3
{
public:

/// \name Types
/// @{

/*!
The point type. It must be default constructible, copyable and comparable with `operator==`.
*/
typedef unspecified_type Point_3;

/*!
The vector type.
*/
typedef unspecified_type Vector_3;

/*!
The plane type. A plane is oriented: it has a positive and a negative side.
*/
typedef unspecified_type Plane_3;

/*!
A constructor object that must provide the operators:

`Plane_3 operator()(const Point_3& p, const Vector_3& n)`, which returns the plane through
`p` with normal `n` (`n` points to the positive side), and

`Plane_3 operator()(const Point_3& p, const Point_3& q, const Point_3& r)`, which returns the
plane through `p`, `q` and `r`, oriented so that `p`, `q`, `r` are counterclockwise when seen
from its positive side.
*/
typedef unspecified_type Construct_plane_3;

/*!
A predicate object that must provide the operator:

`Oriented_side operator()(const Plane_3& h, const Point_3& p)`, which returns
`CGAL::ON_POSITIVE_SIDE`, `CGAL::ON_NEGATIVE_SIDE` or `CGAL::ON_ORIENTED_BOUNDARY`,
according to the position of `p` with respect to `h`.
*/
typedef unspecified_type Oriented_side_3;

/*!
A constructor object that must provide the operator:

`operator()(const Plane_3& h, const Segment_3& s)`, which returns the intersection of `h` and
`s` (`Segment_3` is the segment type of `DelaunayTriangulationTraits_3`), as the
`Intersect_3` functor of the CGAL kernels does (an optional variant holding a `Point_3`
or a `Segment_3`). It is called only on segments whose endpoints lie strictly on opposite sides
of `h`, where the result is a single point.
*/
typedef unspecified_type Intersect_3;

/*!
A constructor object that must provide the operator:

`Point_3 operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s)`,
which returns the centre of the sphere through the four non-coplanar points `p`, `q`, `r`
and `s` (a Voronoi vertex).
*/
typedef unspecified_type Construct_circumcenter_3;

/// @}

/// \name Operations
/// @{

/*!
returns a `Construct_plane_3` object.
*/
Construct_plane_3 construct_plane_3_object() const;

/*!
returns an `Oriented_side_3` object.
*/
Oriented_side_3 oriented_side_3_object() const;

/*!
returns an `Intersect_3` object.
*/
Intersect_3 intersect_3_object() const;

/*!
returns a `Construct_circumcenter_3` object.
*/
Construct_circumcenter_3 construct_circumcenter_3_object() const;

/// @}

}; /* end PolyhedralDualMeshTraits_3 */
