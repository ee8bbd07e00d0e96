/*!
\ingroup PkgPolyhedralDualMesh3Concepts
\cgalConcept

The concept `PolyhedralDualMeshTraits_3` lists what the class
`CGAL::Polyhedral_dual_mesh_3<GeomTraits>` calls: points and planes made from `double`
coordinates, the side of a plane a point lies on (`clip()`), and the orientation of four
points (`is_convex()`, `is_valid()`). Both decide combinatorics, so the model's predicates
must be exact on `double` input; `clip()` constructs its crossing points with
`CGAL::Exact_predicates_exact_constructions_kernel`, converting the plane with
`CGAL::Cartesian_converter`, so the model is a Cartesian kernel.

The meshing pipelines behind the constructors (sampling, Delaunay, dual) use
`CGAL::Exact_predicates_inexact_constructions_kernel` and exact constructions of their own,
whatever the model.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Exact_predicates_inexact_constructions_kernel` (the default)}
\cgalHasModels{`CGAL::Exact_predicates_exact_constructions_kernel`}
\cgalHasModelsEnd

\sa `CGAL::Polyhedral_dual_mesh_3<GeomTraits>`
*/
class PolyhedralDualMeshTraits_3
{
public:

/// \name Types
/// @{

/*!
The point type, constructible from three `double` coordinates.
*/
typedef unspecified_type Point_3;

/*!
The plane type, constructible from the four coefficients `a, b, c, d` of
a x + b y + c z + d = 0, with `a()`, `b()`, `c()`, `d()` convertible by `CGAL::to_double()`,
and `Oriented_side oriented_side(const Point_3& p) const`: `ON_NEGATIVE_SIDE` where
a x + b y + c z + d < 0 (the side `clip()` keeps), decided exactly.
*/
typedef unspecified_type Plane_3;

/*!
A predicate object with `Orientation operator()(const Point_3& p, const Point_3& q,
const Point_3& r, const Point_3& s)`: the sign of the determinant of (q - p, r - p, s - p),
decided exactly.
*/
typedef unspecified_type Orientation_3;

/// @}

/// \name Operations
/// @{

/*!
returns the `Orientation_3` predicate object.
*/
Orientation_3 orientation_3_object() const;

/// @}
};
