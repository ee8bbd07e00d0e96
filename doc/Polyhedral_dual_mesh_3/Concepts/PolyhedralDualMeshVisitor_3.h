/*!
\ingroup PkgPolyhedralDualMesh3Concepts
\cgalConcept

The concept `PolyhedralDualMeshVisitor_3` is what the named parameter `visitor` of
`CGAL::Polyhedral_dual_meshes_3::polyhedral_dual_mesh_3()` and of the constructors of
`CGAL::Polyhedral_dual_mesh_3<GeomTraits>` takes: it is told the progress of each phase
of the meshing (`classify`, `sample`, `delaunay`, `cells`, `assemble`, ... as the pipeline
has them), for a progress bar or to time the phases. The visitor is copied into the named
parameters; pass `std::ref(v)` to have the calls made on `v` itself.

\cgalHasModelsBegin
\cgalHasModels{`CGAL::Polyhedral_dual_meshes_3::Default_visitor` (does nothing)}
\cgalHasModelsEnd
*/
class PolyhedralDualMeshVisitor_3
{
public:
  /// called as the phase `phase` starts (`fraction` 0), as it goes (0 to 1), and as it
  /// ends (1); from the calling thread only
  void progress(const std::string& phase, double fraction);
};
