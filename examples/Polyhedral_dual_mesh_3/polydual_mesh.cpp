// polydual_mesh: polyhedral (dual) mesh of a solid for OpenFOAM and VTK.
#include <CGAL/polyhedral_dual_mesh_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/clip_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/foam_face_checks_3.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/openfoam.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_points.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/vtu.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/make_baffles.h>
#include <CGAL/Polyhedral_dual_mesh_3/mesh_with_prism_layers.h>
#include <CGAL/Polyhedral_dual_mesh_3/split_regions.h>
#include <CGAL/Real_timer.h>

#include <charconv>
#include <cmath>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <csignal>
#if defined(__linux__)
#include <unistd.h>
#endif
#include <new>
#include <string>
#include <vector>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

namespace {

const char* usage =
  "usage: polydual_mesh INPUT... -o CASE_DIR [options]\n"
  "\n"
  "Meshes the solid bounded by the closed triangle surface(s) INPUT (.stl ASCII with one\n"
  "'solid NAME' per patch or binary, .off, .obj, TetGen .smesh/.poly with facet markers\n"
  "and region seeds) with polyhedral cells: restricted Voronoi cells of a sample of the\n"
  "model, made convex by exact plane cuts along concave model edges. Planar single-region\n"
  "models take the planar pipeline (every cell convex); curved surfaces and several regions\n"
  "(internal surfaces -> faceZones, regions -> cellZones) take the crust pipeline (whole\n"
  "Voronoi cells of seeds in pairs across the surface: every cell convex, faces planar).\n"
  "\n"
  "A tetrahedral mesh INPUT (Medit .mesh, gmsh .msh 2.2 or 4.1 ASCII, TetGen .ele with .node\n"
  "and .face) is dualized instead (the paper's Algorithm I, as polyDualMesh): one cell per\n"
  "vertex and side of an interface, cut along concave model edges; triangle references\n"
  "name the patches, tetrahedron references the regions (--size, --points, --region and\n"
  "--pipeline do not apply).\n"
  "\n"
  "  -o, --output CASE_DIR   output OpenFOAM case directory (written atomically)\n"
  "  --size H                target cell size (default: bounding-box diagonal / 20)\n"
  "  --min-size HMIN         crust and general pipelines: where the surface or a feature\n"
  "                          edge bends faster (a cell would span more than 30 degrees),\n"
  "                          the spacing shrinks down to HMIN, graded into the interior\n"
  "                          (default H/2, at least H/16; HMIN >= H: uniform spacing H);\n"
  "                          crust: also at most 0.4 times the thickness of the solid or\n"
  "                          of a gap, down to HMIN (default H/16)\n"
  "  --feature-angle DEG     where the surface bends by more than DEG (default 30), or where\n"
  "                          patches or regions meet, there is a model edge\n"
  "  --pipeline auto|planar|crust|general|tetrahedral   force a pipeline (default auto:\n"
  "                          planar, else crust). crust: seeds in pairs across the surface\n"
  "                          at the corners of a union of balls on it (VoroCrust); general:\n"
  "                          cells glued from exact pieces Voronoi cell x tetrahedron of a\n"
  "                          TetGen tetrahedralization (exact volumes on flat multi-region\n"
  "                          models); tetrahedral (one region): the dual of TetGen's quality\n"
  "                          tetrahedralization of the surface (tetrahedra of edge about H),\n"
  "                          as polyDualMesh of tetgenToFoam's mesh\n"
  "  --region NAME=x,y,z     name the region containing the point (repeatable; else .smesh\n"
  "                          region attributes, else region0, region1, ...)\n"
  "  --concave cut|cone|insert|none   cut: cut-along-concave-edge, every cell convex\n"
  "                          (default); cone: conical decomposition, every cut cell split\n"
  "                          into cones from its concave vertex (planar pipeline); insert:\n"
  "                          a strip bisecting each concave edge's fluid angle, one cell (H)\n"
  "                          wide, inserted into TetGen's tetrahedralization, the dual cut\n"
  "                          along it and healed at its free edge (tetrahedral pipeline);\n"
  "                          none: keep the concave cells at concave edges\n"
  "  --layers N              N polygonal prism layers on the walls (default 0): the core is\n"
  "                          meshed on the walls moved inward by the layers' thickness, its\n"
  "                          boundary polygons extruded down to the walls (cellZone layers)\n"
  "  --first-layer T         thickness of the layer on the wall (default: all the layers\n"
  "                          together H/4)\n"
  "  --growth R              each layer R times as thick as the one below (default 1.2)\n"
  "  --layer-patches A,B,... the patches with layers (default: all but those named like\n"
  "                          inlet, outlet, farfield or symmetry; the layers end against them)\n"
  "  --points FILE.xyz       points to use instead of the interior lattice (x y z per line);\n"
  "                          if some lie exactly on model faces or edges, those are the\n"
  "                          boundary sample too (planar pipeline; a lattice on a box gives\n"
  "                          its boxes), else the boundary is sampled as conformity needs\n"
  "  --format LIST           openfoam, vtu or openfoam,vtu (default openfoam); VTU goes to\n"
  "                          CASE_DIR/VTK/mesh.vtu (+ boundary.vtp; with --split-regions\n"
  "                          CASE_DIR/VTK/REGION/mesh.vtu + boundary.vtp per region)\n"
  "  --baffles               internal surfaces become baffles: each face of the faceZone Z\n"
  "                          becomes two boundary faces, in the wall patches Z_master\n"
  "                          (oriented as the input triangles, owned by the cells behind\n"
  "                          them) and Z_slave (reversed, the cells in front); the faceZone\n"
  "                          goes (default: internal faces in a faceZone)\n"
  "  --split-regions         one mesh per region, as splitMeshRegions: constant/REGION/\n"
  "                          polyMesh, system/REGION/fvSchemes+fvSolution, constant/\n"
  "                          regionProperties (all regions listed as fluid); faces between\n"
  "                          regions R and S become mappedWall patches R_to_S and S_to_R\n"
  "                          (default: one mesh, regions as cellZones). Regions called\n"
  "                          regionN (the default names) become domainN: OpenFOAM reads\n"
  "                          region0 from constant/polyMesh. With --baffles, the internal\n"
  "                          surfaces inside a region become baffles\n"
  "  --clip A,B,C,D          keep the part where A x + B y + C z + D < 0, e.g. --clip 0,1,0,0\n"
  "                          keeps y < 0; the cut forms the patch symmetry (type\n"
  "                          symmetryPlane; several planes: symmetry). Repeatable. A\n"
  "                          surface (one region) is clipped first and the half model meshed:\n"
  "                          its cells conform to the plane. A tetrahedral mesh, a model\n"
  "                          with several regions or --points: the mesh is clipped (exact\n"
  "                          sides, exact crossing points); where the plane grazes a cell it\n"
  "                          leaves a sliver, which checkMesh may find too skewed\n"
  "  --clip-snap D           clipping the mesh: points within D of the plane count as on it\n"
  "                          (default 1e-12 of the diagonal): the cells they would leave a\n"
  "                          sliver of stay whole, the volume kept is off by up to D times\n"
  "                          the section's area, the cut not quite flat (patch type symmetry)\n"
  "  --clip-patch NAME       name of the patch of the cut faces (default symmetry)\n"
  "  --binary                binary OpenFOAM files\n"
  "  --write-sites FILE.xyz  also write the Delaunay sites of the mesh (x y z per line, in\n"
  "                          site order), e.g. to time a triangulation of them\n"
  "  --threads N             threads sampling (crust pipeline), building the cells, their\n"
  "                          cospherical classes and the mesh (planar and crust pipelines;\n"
  "                          0: all cores, the default). The mesh is the same for any N\n"
  "  --quiet                 no progress, only errors and the one-line summary\n"
  "  -h, --help              this text\n"
  "\n"
  "Exit status: 0 success, 1 bad input, 2 bad usage, 3 meshing failed. Nothing is left\n"
  "behind on failure.\n";

// The meshing settings of the command line, given to the mesher as named parameters.
struct Meshing
{
  double size = 0, min_size = 0, feature_angle = 30;
  PDM::Concave_method concave = PDM::Concave_method::CUT;
  PDM::Pipeline pipeline = PDM::Pipeline::AUTOMATIC;
  std::vector<std::array<double, 3> > points;
  int threads = 0;               // all cores: the mesh is the same for any number
  bool report_sites = false;
};

struct Arguments
{
  std::vector<std::string> inputs;
  std::string output, points, sites, format = "openfoam", clip_patch = "symmetry";
  std::vector<std::array<double, 4> > clips;
  double clip_snap = -1;         // --clip-snap: points this near the plane count as on it (-1: 1e-12 of the diagonal)
  bool clip_the_mesh = true;     // false once the surface is clipped (the half model meshed)
  std::vector<PDM::Triangle_surface_3::Region_seed> regions;
  Meshing options;
  PDM::Prism_layer_parameters layers;   // --layers, --first-layer, --growth, --layer-patches
  PDM::Prism_layer_statistics layer_statistics;
  bool binary = false, quiet = false, baffles = false, split_regions = false;
};

[[noreturn]] void usage_error(const std::string& what)
{
  std::cerr << "polydual_mesh: " << what << "\n(see polydual_mesh --help)\n";
  std::exit(2);
}

double number(const std::string& flag, const char* text)
{
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  if(end == text || *end != '\0' || !std::isfinite(v)) usage_error(flag + " needs a number, got '" + text + "'");
  return v;
}

// NAME=x,y,z: the region containing the point is called NAME.
PDM::Triangle_surface_3::Region_seed region_seed(const std::string& text)
{
  const std::size_t eq = text.find('=');
  if(eq == std::string::npos || eq == 0) usage_error("--region takes NAME=x,y,z, got '" + text + "'");
  PDM::Triangle_surface_3::Region_seed seed;
  seed.name = text.substr(0, eq);
  std::string rest = text.substr(eq + 1);
  for(int k = 0; k < 3; ++k) {
    const std::size_t comma = rest.find(',');
    if((k < 2) == (comma == std::string::npos)) usage_error("--region takes NAME=x,y,z, got '" + text + "'");
    seed.point[std::size_t(k)] = number("--region", (k < 2 ? rest.substr(0, comma) : rest).c_str());
    if(k < 2) rest = rest.substr(comma + 1);
  }
  return seed;
}

// A, B, C, D of --clip: four numbers, a normal that is not zero.
std::array<double, 4> clip_plane(const std::string& text)
{
  std::array<double, 4> h{{0, 0, 0, 0}};
  std::stringstream in(text);
  std::string item;
  int k = 0;
  for(; std::getline(in, item, ','); ++k) {
    if(k >= 4) usage_error("--clip takes A,B,C,D (four numbers), got '" + text + "'");
    h[std::size_t(k)] = number("--clip", item.c_str());
  }
  if(k != 4) usage_error("--clip takes A,B,C,D (four numbers), got '" + text + "'");
  if(h[0] == 0 && h[1] == 0 && h[2] == 0) usage_error("--clip: the plane's normal (A, B, C) is zero");
  return h;
}

Arguments parse(int argc, char** argv)
{
  Arguments a;
  a.options.threads = 0;     // all cores: the mesh is the same for any number
  for(int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    auto value = [&]() -> const char* { if(i + 1 >= argc) usage_error(s + " needs a value"); return argv[++i]; };
    if(s == "-h" || s == "--help") { std::cout << usage; std::exit(0); }
    else if(s == "-o" || s == "--output") a.output = value();
    else if(s == "--size") a.options.size = number(s, value());
    else if(s == "--min-size") a.options.min_size = number(s, value());
    else if(s == "--feature-angle") a.options.feature_angle = number(s, value());
    else if(s == "--threads") {
      const double n = number(s, value());
      if(!(n >= 0) || n != std::floor(n) || n > 1024) usage_error("--threads takes a whole number >= 0 (0: all cores)");
      a.options.threads = int(n);
    }
    else if(s == "--concave") {
      const std::string m = value();
      if(m == "cut") a.options.concave = PDM::Concave_method::CUT;
      else if(m == "none") a.options.concave = PDM::Concave_method::NONE;
      else if(m == "cone") a.options.concave = PDM::Concave_method::CONE;
      else if(m == "insert") a.options.concave = PDM::Concave_method::INSERT;
      else usage_error("--concave takes cut, cone, insert or none, got '" + m + "'");
    }
    else if(s == "--pipeline") {
      const std::string m = value();
      if(m == "auto") a.options.pipeline = PDM::Pipeline::AUTOMATIC;
      else if(m == "planar") a.options.pipeline = PDM::Pipeline::PLANAR;
      else if(m == "general") a.options.pipeline = PDM::Pipeline::GENERAL;
      else if(m == "crust") a.options.pipeline = PDM::Pipeline::CRUST;
      else if(m == "tetrahedral") a.options.pipeline = PDM::Pipeline::TETRAHEDRAL;
      else usage_error("--pipeline takes auto, planar, general, crust or tetrahedral, got '" + m + "'");
    }
    else if(s == "--layers") {
      const double n = number(s, value());
      if(!(n >= 0) || n != std::floor(n) || n > 100) usage_error("--layers takes a whole number from 0 to 100");
      a.layers.layers = std::size_t(n);
    }
    else if(s == "--first-layer") {
      a.layers.first_thickness = number(s, value());
      if(!(a.layers.first_thickness > 0)) usage_error("--first-layer takes a thickness > 0");
    }
    else if(s == "--growth") {
      a.layers.growth = number(s, value());
      if(!(a.layers.growth >= 1 && a.layers.growth <= 3)) usage_error("--growth takes a ratio from 1 to 3");
    }
    else if(s == "--layer-patches") {
      a.layers.patches.clear();
      std::stringstream list(value());
      for(std::string name; std::getline(list, name, ',');)
        if(!name.empty()) a.layers.patches.push_back(name);
      if(a.layers.patches.empty()) usage_error("--layer-patches takes patch names separated by commas");
    }
    else if(s == "--points") a.points = value();
    else if(s == "--write-sites") { a.sites = value(); a.options.report_sites = true; }
    else if(s == "--region") a.regions.push_back(region_seed(value()));
    else if(s == "--format") a.format = value();
    else if(s == "--binary") a.binary = true;
    else if(s == "--baffles") a.baffles = true;
    else if(s == "--split-regions") a.split_regions = true;
    else if(s == "--quiet") a.quiet = true;
    else if(s == "--clip") a.clips.push_back(clip_plane(value()));
    else if(s == "--clip-snap") {
      a.clip_snap = number(s, value());
      if(!(a.clip_snap >= 0)) usage_error("--clip-snap takes a distance >= 0");
    }
    else if(s == "--clip-patch") {
      a.clip_patch = value();
      if(!PDM::IO::internal::is_foam_word(a.clip_patch)) usage_error("--clip-patch takes a patch name (an OpenFOAM word), got '" + a.clip_patch + "'");
    }
    else if(!s.empty() && s[0] == '-') usage_error("unknown option " + s);
    else a.inputs.push_back(s);
  }
  if(a.inputs.empty()) usage_error("no input surface");
  if(a.inputs.size() > 1)
    for(const std::string& in : a.inputs)
      if(PDM::IO::is_tetrahedral_mesh_file(in)) usage_error("a tetrahedral mesh (" + in + ") is meshed alone, not with other inputs");
  if(a.output.empty()) usage_error("no output case directory (-o CASE_DIR)");
  if(a.format != "openfoam" && a.format != "vtu" && a.format != "openfoam,vtu" && a.format != "vtu,openfoam")
    usage_error("--format takes openfoam, vtu or openfoam,vtu");
  if(a.options.size < 0) usage_error("--size must be positive");
  if(a.layers.layers > 0 && !a.points.empty())
    usage_error("--layers and --points: the core is meshed on the walls moved inward, where given points do not fit");
  if(a.layers.layers > 0 && a.options.concave == PDM::Concave_method::INSERT)
    usage_error("--layers and --concave insert: the core under the layers is cut (--concave cut) or not (none)");
  if(!a.points.empty() && (a.options.concave == PDM::Concave_method::INSERT || a.options.pipeline == PDM::Pipeline::TETRAHEDRAL))
    usage_error("--points and the tetrahedral pipeline (--concave insert): TetGen makes the points");
  return a;
}

// The sites, x y z per line with the shortest exact decimal form, written to a
// temporary file renamed at the end.
bool write_sites(const std::string& path, const std::vector<std::array<double, 3> >& sites, std::string& error)
{
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp";
  std::ofstream out(tmp, std::ios::binary);
  std::string buffer;
  char number[32];
  for(const auto& p : sites) {
    for(int i = 0; i < 3; ++i) {
      const auto r = std::to_chars(number, number + sizeof(number), p[std::size_t(i)]);
      buffer.append(number, r.ptr);
      buffer.push_back(i < 2 ? ' ' : '\n');
    }
    if(buffer.size() > (1u << 20)) { out.write(buffer.data(), std::streamsize(buffer.size())); buffer.clear(); }
  }
  out.write(buffer.data(), std::streamsize(buffer.size()));
  out.close();
  std::error_code ec;
  if(!out) error = tmp + ": cannot write";
  else fs::rename(tmp, path, ec);
  if(ec) error = path + ": " + ec.message();
  if(!out || ec) { fs::remove(tmp, ec); return false; }
  return true;
}

void check_size(const PDM::Triangle_surface_3& s, double h)
{
  if(h <= 0) return;
  const double cells = enclosed_volume(s) / (h * h * h);
  if(cells > 3e7) {
    std::ostringstream os;
    os << "--size " << h << " is too small for this model: about " << std::setprecision(3) << cells
       << " cells (the limit is 3e7)";
    throw std::invalid_argument(os.str());
  }
}

// Writes `mesh`, or with --split-regions the meshes `regions`, in the formats asked for:
// all into a temporary directory that replaces the output directory when complete.
bool write_outputs(const Arguments& a, const PDM::Polyhedral_mesh_3& mesh,
                   const std::vector<PDM::Polyhedral_mesh_3>& regions, std::string& error)
{
  namespace fs = std::filesystem;
  const bool foam = a.format.find("openfoam") != std::string::npos;
  const bool vtu = a.format.find("vtu") != std::string::npos;
  auto write_vtk = [&](const fs::path& dir, std::string& err) {
    if(!vtu) return true;
    std::error_code ec;
    for(std::size_t r = 0; r < (a.split_regions ? regions.size() : 1); ++r) {
      const fs::path sub = a.split_regions ? dir / "VTK" / regions[r].region_names[0] : dir / "VTK";
      fs::create_directories(sub, ec);
      if(ec) { err = sub.string() + ": " + ec.message(); return false; }
      if(!PDM::IO::write_vtu((sub / "mesh.vtu").string(), a.split_regions ? regions[r] : mesh, err,
                             (sub / "boundary.vtp").string()))
        return false;
    }
    return true;
  };
  if(!foam) return PDM::IO::write_directory_atomically(a.output, write_vtk, error);
  return a.split_regions ? PDM::IO::write_openfoam_regions(a.output, regions, a.binary, error, write_vtk)
                         : PDM::IO::write_openfoam(a.output, mesh, a.binary, error, write_vtk);
}

// One line per region mesh: its size, volume and interface patches.
void print_regions(std::ostream& os, const std::vector<PDM::Polyhedral_mesh_3>& regions)
{
  for(const PDM::Polyhedral_mesh_3& m : regions) {
    const PDM::Mesh_quality q = PDM::compute_mesh_quality(m);
    os << "region " << m.region_names[0] << ": cells " << q.cells << "  faces " << q.faces << " (internal "
       << q.internal_faces << ")  points " << q.points << "  volume " << q.total_volume;
    for(std::size_t p = 0; p < m.patches.size(); ++p)
      if(m.patches[p].type == "mappedWall") os << "  " << m.patches[p].name << " area " << q.patch_area[p];
    os << "\n";
  }
}

// shows each phase's progress on one line of the terminal (a PolyhedralDualMeshVisitor_3)
struct Progress_printer
{
  void progress(const std::string& phase, double f) const
  {
    std::cerr << "\r" << phase << " " << std::setw(3) << int(100 * f) << "%" << (f >= 1 ? "\n" : "") << std::flush;
  }
};

// `mesh(np)` with the command line's settings as named parameters, the progress printed
// through the visitor unless --quiet.
template <class Mesh>
PDM::Polyhedral_mesh_3 with_meshing_parameters(const Arguments& a, PDM::Report& report, Mesh mesh)
{
  const Meshing& m = a.options;
  const auto np = CGAL::parameters::target_cell_size(m.size).minimum_cell_size(m.min_size).feature_angle(m.feature_angle)
                      .concave_edge_method(m.concave).meshing_pipeline(m.pipeline).interior_points(m.points)
                      .number_of_threads(m.threads).report_site_points(m.report_sites).report(report);
  if(a.quiet) return mesh(np);
  return mesh(np.visitor(Progress_printer()));
}

// The mesh of `input` (a surface or a tetrahedral mesh) with the command line's settings.
template <class Input>
PDM::Polyhedral_mesh_3 mesh_of(const Input& input, const Arguments& a, PDM::Report& report)
{
  return with_meshing_parameters(a, report, [&](const auto& np) { return PDM::polyhedral_dual_mesh_3(input, np); });
}

// The target cell size: --size, else the mesher's default.
double target_size(const PDM::Triangle_surface_3& s, const Arguments& a)
{
  return a.options.size > 0 ? a.options.size : PDM::internal::default_size(s);
}

// The model meshed; with --layers, with prism layers on its walls (the paper's Procedure I).
PDM::Polyhedral_mesh_3 mesh_of_model(const PDM::Triangle_surface_3& surface, Arguments& a, PDM::Report& report)
{
  if(a.layers.layers == 0) return mesh_of(surface, a, report);
  PDM::Prism_layer_parameters p = a.layers;
  p.feature_angle = a.options.feature_angle;
  if(!a.quiet) {
    const double t = p.first_thickness > 0 ? p.first_thickness : PDM::default_first_thickness(p, target_size(surface, a));
    PDM::Prism_layer_parameters q = p;
    q.first_thickness = t;
    std::cerr << "prism layers: " << p.layers << " layers, the first " << t << " thick, " << PDM::total_layer_thickness(q)
              << " in all; the core is meshed on the walls moved inward\n";
  }
  return with_meshing_parameters(a, report, [&](const auto& np) {
    return PDM::polyhedral_dual_mesh_with_prism_layers_3(surface, p, np, &a.layer_statistics);
  });
}

void print_layers(std::ostream& os, const Arguments& a, std::size_t merged_core_cells)
{
  const PDM::Prism_layer_statistics& s = a.layer_statistics;
  os << "prism layers: " << s.layer_cells << " cells (cellZone layers) on " << s.wall_faces << " wall faces ("
     << s.wall_triangles << " wall triangles, core: "
     << (s.planar_core ? std::string("planar pipeline")
                       : "dual of a TetGen mesh, " + std::to_string(merged_core_cells) + " cells merged where checkMesh would reject a face")
     << "); coverage";
  for(std::size_t i = 0; i < s.patch_names.size(); ++i) os << " " << s.patch_names[i] << " " << 100 * s.coverage[i] << "%";
  os << "\n  first layer thickness min " << s.min_first_thickness << " mean " << s.mean_first_thickness << " max "
     << s.max_first_thickness << "; " << s.shrunk_faces << " faces thinner than 95% of it";
  if(s.shrunk_faces) os << " (down to " << 100 * s.smallest_shrink << "%)";
  if(s.fanned_points) os << "; " << s.fanned_points << " wall points fanned out round sharp edges";
  os << "; max aspect ratio " << s.max_aspect_ratio << "\n";
}

// --clip on a surface: the half model is meshed, its cut a model face in the patch
// --clip-patch, so its cells conform to the plane. A surface that PMP cannot clip (several
// regions, internal surfaces) is meshed whole and its mesh clipped. False: nothing is left.
bool clip_model(Arguments& a, PDM::Triangle_surface_3& surface)
{
  PDM::Triangle_surface_3 half = surface;
  std::string error;
  for(const std::array<double, 4>& h : a.clips) {
    PDM::Triangle_surface_3 next;
    if(!PDM::clip_surface(half, h, a.clip_patch, next, error)) {
      if(error.find("nothing") != std::string::npos) {
        std::cerr << "polydual_mesh: --clip: " << error << "\n";
        return false;
      }
      std::cerr << "note: --clip: " << error << "; the whole model is meshed and its mesh clipped\n";
      return true;
    }
    half = std::move(next);
  }
  if(!a.quiet)
    std::cerr << "--clip: meshing the model's part on the kept side: " << half.triangles.size() << " triangles\n";
  surface = std::move(half);
  a.clip_the_mesh = false;
  return true;
}

// Reads the surface(s) and meshes them; 0, or the exit status.
int mesh_surface(Arguments& a, PDM::Triangle_surface_3& surface, PDM::Polyhedral_mesh_3& mesh, PDM::Report& report,
                 double& time_read)
{
  CGAL::Real_timer clock;
  clock.start();
  std::string error;
  bool flipped = false;
  std::size_t welded = 0;
  if(!PDM::IO::read_triangle_surfaces(a.inputs, surface, error, &flipped, &welded)) {
    std::cerr << "polydual_mesh: " << error << "\n";
    return 1;
  }
  for(const auto& seed : a.regions) surface.region_seeds.push_back(seed);   // after the input's own seeds
  if(!a.points.empty() && !PDM::IO::read_points(a.points, a.options.points, error)) {
    std::cerr << "polydual_mesh: " << error << "\n";
    return 1;
  }
  if(!a.quiet)
    std::cerr << "read " << surface.triangles.size() << " triangles, " << surface.patch_names.size() << " patches"
              << (flipped ? " (orientation flipped to outward)" : "")
              << (welded ? " (" + std::to_string(welded) + " vertices welded to a neighbour differing in the last digits)"
                         : std::string()) << "\n";
  if(!a.clips.empty() && a.points.empty() && !clip_model(a, surface)) return 1;
  time_read = clock.time();
  try {
    check_size(surface, a.options.size);
    mesh = mesh_of_model(surface, a, report);
  } catch(const std::invalid_argument& e) {
    std::cerr << "polydual_mesh: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "\npolydual_mesh: meshing failed: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

// The half model's cut: a symmetryPlane patch if OpenFOAM will take it as planar (its
// symmetryPlanePolyPatch: every face's unit normal within |n - mean|^2 <= 1e-15 of their
// mean; a face of zero area has none), else a symmetry patch: the crust pipeline's boundary
// faces only approximate the model's, and a tiny face left where the plane grazed a cell
// has a normal that rounding turns.
void name_symmetry_patch(const Arguments& a, PDM::Polyhedral_mesh_3& mesh, std::vector<std::string>& notes)
{
  typedef std::array<double, 3> Vec;
  for(PDM::Polyhedral_mesh_3::Patch& p : mesh.patches) {
    if(p.name != a.clip_patch || p.size == 0) continue;
    std::vector<Vec> normals;
    Vec mean = {{0, 0, 0}};
    for(std::size_t f = p.start; f < p.start + p.size; ++f) {
      const auto g = PDM::internal::foam_face_geometry(mesh.points, mesh.faces[f]);
      const double area = std::sqrt(g.area[0] * g.area[0] + g.area[1] * g.area[1] + g.area[2] * g.area[2]);
      Vec n = {{0, 0, 0}};
      if(area > 1e-300) n = {{g.area[0] / area, g.area[1] / area, g.area[2] / area}};
      normals.push_back(n);
      for(int i = 0; i < 3; ++i) mean[i] += n[i] / double(p.size);
    }
    double worst = 0;
    for(const Vec& n : normals)
      worst = std::max(worst, (n[0] - mean[0]) * (n[0] - mean[0]) + (n[1] - mean[1]) * (n[1] - mean[1])
                                + (n[2] - mean[2]) * (n[2] - mean[2]));
    const bool planar = a.clips.size() == 1 && worst <= 1e-16;   // OpenFOAM's bound with a margin
    p.type = planar ? "symmetryPlane" : "symmetry";
    if(a.clips.size() == 1 && !planar)
      notes.push_back("--clip: a face of the cut is off its plane (a unit normal " + std::to_string(std::sqrt(worst))
                      + " from their mean, OpenFOAM allows 3e-8): patch " + p.name + " is of type symmetry, not symmetryPlane");
  }
}

// Reads a tetrahedral mesh file and takes its dual (Algorithm I); 0, or the exit status.
// --clip on a tetrahedral mesh: the tetrahedra are clipped, so the dual's cells are whole
// and its cut flat. False: nothing is left.
bool clip_tetrahedra(Arguments& a, PDM::Tetrahedral_mesh_3& tets)
{
  if(a.clip_snap >= 0 && !a.quiet)
    std::cerr << "note: --clip-snap is not used for a tetrahedral mesh (points inside it near the plane are snapped)\n";
  for(const std::array<double, 4>& h : a.clips) {
    PDM::Tetrahedral_clip_statistics s;
    const double exact_part = PDM::volume_on_negative_side(tets, h);
    tets = PDM::clip_tetrahedral_mesh<CGAL::Epick>(tets, CGAL::Epick::Plane_3(h[0], h[1], h[2], h[3]), a.clip_patch, &s);
    if(s.kept_tetrahedra == 0) {
      std::cerr << "polydual_mesh: --clip " << h[0] << "," << h[1] << "," << h[2] << "," << h[3]
                << ": the plane keeps nothing of the mesh (keep A x + B y + C z + D < 0)\n";
      return false;
    }
    if(!a.quiet)
      std::cerr << "--clip " << h[0] << "," << h[1] << "," << h[2] << "," << h[3] << ": " << s.kept_tetrahedra
                << " tetrahedra kept (" << s.cut_tetrahedra << " cut), " << s.removed_tetrahedra << " removed, "
                << s.snapped_points << " points snapped onto the plane (" << s.slid_points << " slid on the curved surface, "
                << "the volume changed by " << std::setprecision(2) << (PDM::volume_on_negative_side(tets, h) - exact_part) / exact_part
                << std::setprecision(6) << " of it), " << s.cap_triangles << " triangles in patch " << a.clip_patch << "\n";
  }
  a.clip_the_mesh = false;
  return true;
}

int dual_of_tetrahedral_mesh(Arguments& a, PDM::Tetrahedral_mesh_3& tets, PDM::Polyhedral_mesh_3& mesh,
                             PDM::Report& report, double& time_read)
{
  CGAL::Real_timer clock;
  clock.start();
  std::string error;
  if(!PDM::IO::read_tetrahedral_mesh(a.inputs[0], tets, error)) {
    std::cerr << "polydual_mesh: " << error << "\n";
    return 1;
  }
  if(!a.quiet)
    std::cerr << "read " << tets.points.size() << " points, " << tets.tetrahedra.size() << " tetrahedra, "
              << tets.triangles.size() << " classified triangles, " << tets.region_names.size() << " regions\n";
  if(a.options.size > 0 || !a.points.empty() || !a.regions.empty() || a.options.pipeline != PDM::Pipeline::AUTOMATIC)
    std::cerr << "note: the dual of a tetrahedral mesh has one cell per vertex; --size, --points, --region and "
                 "--pipeline are not used\n";
  if(!a.clips.empty() && !clip_tetrahedra(a, tets)) return 1;
  time_read = clock.time();
  try {
    mesh = mesh_of(tets, a, report);
  } catch(const std::invalid_argument& e) {
    std::cerr << (a.quiet ? "" : "\n") << "polydual_mesh: " << a.inputs[0] << ": " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "\npolydual_mesh: meshing failed: " << e.what() << "\n";
    return 3;
  }
  return 0;
}

// --clip: cuts the mesh by each plane in turn; the volume to expect becomes the input's
// part on the kept side (not known for several regions of a surface or several planes:
// then 0). 0, or the exit status.
int clip_mesh(const Arguments& a, const PDM::Tetrahedral_mesh_3* tets, const PDM::Triangle_surface_3& surface,
              PDM::Polyhedral_mesh_3& mesh, PDM::Report& report, std::vector<std::string>& notes)
{
  // one plane: the input's volume on its kept side, seen from a point of the plane
  const bool volume_known = (tets != nullptr || report.regions <= 1) && a.clips.size() == 1;
  for(const std::array<double, 4>& h : a.clips) {
    PDM::Clip_statistics stats;
    try {
      mesh = PDM::clip_mesh<CGAL::Epick>(mesh, CGAL::Epick::Plane_3(h[0], h[1], h[2], h[3]), a.clip_patch, "symmetryPlane",
                                         &stats, a.clip_snap);
    } catch(const std::exception& e) {
      std::cerr << "polydual_mesh: --clip failed: " << e.what() << "\n";
      return 3;
    }
    if(stats.kept_cells == 0) {
      std::cerr << "polydual_mesh: --clip " << h[0] << "," << h[1] << "," << h[2] << "," << h[3]
                << ": the plane keeps nothing of the mesh (keep A x + B y + C z + D < 0)\n";
      return 1;
    }
    std::ostringstream note;
    note << "--clip " << h[0] << "," << h[1] << "," << h[2] << "," << h[3] << ": " << stats.kept_cells << " cells kept ("
         << stats.cut_cells << " cut by the plane), " << stats.removed_cells << " removed, " << stats.cap_faces
         << " faces in patch " << a.clip_patch;
    if(stats.split_cells) note << ", " << stats.split_cells << " cells added where a cell fell apart";
    if(stats.merged_cells) note << ", " << stats.merged_cells << " cut cells merged into a neighbour (checkMesh would reject a face)";
    notes.push_back(note.str());
    report.domain_volume = !volume_known ? 0
                         : tets != nullptr ? PDM::volume_on_negative_side(*tets, h)
                                           : PDM::volume_on_negative_side(surface.points, surface.triangles, h);
  }
  std::string problem;
  if(!PDM::check_mesh_topology(mesh, problem, a.options.threads)) {
    std::cerr << "polydual_mesh: internal error, the clipped mesh is not valid: " << problem << "\n";
    return 3;
  }
  return 0;
}

int run(int argc, char** argv)
{
  Arguments a = parse(argc, argv);
  CGAL::Real_timer clock;     // the tool's own steps, beside the meshing phases
  clock.start();
  CGAL::Real_timer total;     // the whole command, from the start of main()
  total.start();
  double time_read = 0, time_check = 0, time_write = 0, time_quality = 0;
  std::string error;
  PDM::Triangle_surface_3 surface;
  PDM::Tetrahedral_mesh_3 tets;
  PDM::Polyhedral_mesh_3 mesh;
  PDM::Report report;
  const bool tet_input = a.inputs.size() == 1 && PDM::IO::is_tetrahedral_mesh_file(a.inputs[0]);
  if(tet_input && a.layers.layers > 0)
    usage_error("--layers needs a surface (the core is meshed on the walls moved inward), not a tetrahedral mesh");
  const int status = tet_input ? dual_of_tetrahedral_mesh(a, tets, mesh, report, time_read)
                               : mesh_surface(a, surface, mesh, report, time_read);
  if(status != 0) return status;
  clock.reset();
  std::string problem;
  // the guarantee for every pipeline; the crust pipeline and the tetrahedral dual have
  // checked the very mesh they returned (not so a layered one: the layers come after)
  bool valid = (report.topology_checked && a.layers.layers == 0) || PDM::check_mesh_topology(mesh, problem, a.options.threads);
  if(!valid && !tet_input && report.planar_pipeline && a.options.pipeline == PDM::Pipeline::AUTOMATIC) {
    // a safety net (the planar pipeline left a cell open on faces flat only to rounding
    // until their edges and corners were put where the fitted planes meet; at a vertex of
    // four or more such planes that need not meet in one point it still could): the crust
    // pipeline takes any surface, and its mesh is checked the same
    std::cerr << "polydual_mesh: warning: the planar pipeline made a mesh that is not valid (" << problem
              << "); meshing again with --pipeline crust\n";
    try {
      a.options.pipeline = PDM::Pipeline::CRUST;
      mesh = mesh_of_model(surface, a, report);
    } catch(const std::exception& e) {
      std::cerr << "\npolydual_mesh: meshing failed: " << e.what() << "\n";
      return 3;
    }
    clock.reset();
    valid = PDM::check_mesh_topology(mesh, problem, a.options.threads);
  }
  if(!valid) {
    std::cerr << "polydual_mesh: internal error, the mesh is not valid: " << problem << "\n";
    return 3;
  }
  std::vector<std::string> notes;
  if(!a.clips.empty() && a.clip_the_mesh)
    if(const int status = clip_mesh(a, tet_input ? &tets : nullptr, surface, mesh, report, notes)) return status;
  if(!a.clips.empty()) name_symmetry_patch(a, mesh, notes);   // surface or mesh clipped: is the cut planar to OpenFOAM?
  std::vector<PDM::Polyhedral_mesh_3> regions;
  if(a.split_regions) {
    // region0 is OpenFOAM's default region (constant/polyMesh): the default names regionN
    // become domainN, as splitMeshRegions names unnamed regions
    for(std::string& name : mesh.region_names)
      if(name.size() > 6 && name.compare(0, 6, "region") == 0
         && name.find_first_not_of("0123456789", 6) == std::string::npos) {
        notes.push_back("--split-regions: region " + name + " is written as domain" + name.substr(6));
        name = "domain" + name.substr(6);
      }
    regions = PDM::split_regions(mesh);
    if(a.baffles) {
      std::size_t zones = 0;
      for(PDM::Polyhedral_mesh_3& r : regions) { zones += r.face_zones.size(); r = PDM::make_baffles(r); }
      if(zones == 0) notes.push_back("--baffles: no internal surface inside a region, nothing to baffle");
    }
  }
  else if(a.baffles) {
    if(mesh.face_zones.empty()) notes.push_back("--baffles: the model has no internal surface, nothing to baffle");
    mesh = PDM::make_baffles(mesh);
  }
  if(a.baffles || a.split_regions) {
    bool split_valid = PDM::check_mesh_topology(mesh, problem, a.options.threads);
    for(std::size_t r = 0; split_valid && r < regions.size(); ++r)
      split_valid = PDM::check_mesh_topology(regions[r], problem, a.options.threads);
    if(!split_valid) {
      std::cerr << "polydual_mesh: internal error, a baffled or region mesh is not valid: " << problem << "\n";
      return 3;
    }
  }
  time_check = clock.time();
  clock.reset();
  // with threads, the quality summary (read only, the same for any threads) is
  // computed while the files are written
  auto quality = [&] {
    CGAL::Real_timer t;
    t.start();
    PDM::Mesh_quality result = PDM::compute_mesh_quality(mesh, a.options.threads);
    time_quality = t.time();
    return result;
  };
  std::future<PDM::Mesh_quality> summary = std::async(a.options.threads == 1 ? std::launch::deferred : std::launch::async, quality);
  const bool written = write_outputs(a, mesh, regions, error);
  time_write = clock.time();
  const PDM::Mesh_quality q = summary.get();
  if(!written) {
    std::cerr << "polydual_mesh: " << error << "\n";
    return 1;
  }
  for(const std::string& n : notes) std::cerr << "note: " << n << "\n";
  const double v = report.domain_volume;
  if(!a.quiet) {
    if(tet_input || report.tetrahedral_pipeline)
      std::cerr << report.model_faces << " patches and zones, " << report.model_edges << " model edges, "
                << report.model_vertices << " model vertices; " << report.tetrahedra << " tetrahedra, "
                << report.cut_sites << " vertices cut along concave edges, " << report.face_centroids
                << " dual edges bent through a face centroid, " << report.flattened_faces << " faces flattened\n";
    else
    std::cerr << report.model_faces << " model faces, " << report.model_edges << " model edges ("
              << report.concave_edges << " concave), " << report.model_vertices << " model vertices; "
              << report.sites << " sites, " << report.tetrahedra << " Delaunay tetrahedra"
              << (!report.general_pipeline ? std::string()
                  : "; finest spacing " + std::to_string(report.finest_size) + ", "
                    + (report.balls ? std::to_string(report.balls) + " surface balls, " + std::to_string(report.uncovered_points)
                                        + " surface points uncovered, " + std::to_string(report.removed_sites) + " sites removed"
                                        + (report.unmerged_assembly ? " (vertices within rounding kept apart: merging them broke a cell)" : "")
                                    : std::to_string(report.flattened_faces) + " rejected faces flattened"))
              << "\n";
    std::cerr << "time: read " << time_read << " s, classify " << report.time_classify << " s, sample " << report.time_sample
              << " s, delaunay " << report.time_delaunay << " s, cospherical " << report.time_cospherical << " s, cells "
              << report.time_cells << " s, assemble " << report.time_assemble << " s"
              << (report.balls ? ", mending " + std::to_string(report.time_mending) + " s" : std::string())
              << (a.layers.layers > 0 ? ", layers " + std::to_string(report.time_layers) + " s" : std::string())
              << ", release " << report.time_release << " s, check " << time_check << " s, write " << time_write
              << " s, quality " << time_quality << (a.options.threads == 1 ? " s" : " s (while writing)") << ", total "
              << total.time() << " s\n";
    for(const std::string& failure : report.strip_failures)
      std::cerr << "polydual_mesh: warning: " << failure << "; meshed again with "
                << (&failure == &report.strip_failures.back() && report.strip_width == 0
                      ? std::string("no strips (the concave vertices cut by Algorithm IV alone)")
                      : std::string("strips half as wide")) << "\n";
    if(report.strip_triangles > 0 || report.fin_triangles > 0)
      std::cerr << "strips (Algorithm II): " << report.strip_triangles << " triangles along " << report.concave_edges
                << " concave surface edges (" << report.narrowed_strip_triangles << " narrowed, "
                << report.dropped_strip_triangles << " left out where they would cross)"
                << (report.fin_triangles ? ", and the input's " + std::to_string(report.fin_triangles) + " fin triangles"
                                         : std::string())
                << "; " << report.cut_sites << " vertices cut, " << report.healed_sites << " healed (on free edges)\n";
    if(report.decomposed_cells > 0)
      std::cerr << "conical decomposition: " << report.decomposed_cells << " cut cells split into " << report.cone_cells
                << " cones" << (report.undecomposed_sites ? ", " + std::to_string(report.undecomposed_sites)
                                + " cut sites left cut (their site is inside no edge of their pieces)" : std::string())
                << "\n";
    PDM::print_mesh_quality(std::cout, q, mesh);
    if(a.layers.layers > 0 && !tet_input) print_layers(std::cout, a, report.merged_cells);
    if(a.split_regions) print_regions(std::cout, regions);
  }
  if(!a.sites.empty() && !write_sites(a.sites, report.site_points, error)) {
    std::cerr << "polydual_mesh: " << error << "\n";
    return 1;
  }
  std::cout << "polydual_mesh: " << a.output << ": cells=" << q.cells << " faces=" << q.faces << " points=" << q.points
            << " maxNonOrtho=" << q.max_non_orthogonality << " maxSkewness=" << q.max_skewness
            << " concaveCells=" << q.concave_cells << " volumeError="
            << (v > 0 ? std::to_string(std::abs(q.total_volume - v) / v) : std::string("n/a"))
            << " minRelativeVolume=" << q.min_relative_volume << "\n";
  return 0;
}

} // namespace

// glibc's malloc backs its heap with transparent huge pages only if told so before the
// process starts (the tunable glibc.malloc.hugetlb=1). Where the kernel gives huge pages
// on request (THP "madvise"), this takes a tenth off a large run: the box at a million
// cells has 60% fewer page faults (518,000 to 201,000). So the tool starts itself once more
// with it, unless GLIBC_TUNABLES already names it (glibc.malloc.hugetlb=0 keeps it off)
// or something is preloaded (valgrind, a sanitizer's runtime, another malloc: the restart
// would leave valgrind behind, or not matter). Where the restart cannot be done, the tool
// runs as it is. (A profiler that follows the restart may lose the binary's symbols: set
// GLIBC_TUNABLES yourself when profiling.)
static void restart_with_huge_pages(char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if(const char* preload = std::getenv("LD_PRELOAD"))
    if(*preload != '\0') return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  const std::string given = tunables ? tunables : "";
  if(given.find("glibc.malloc.hugetlb") != std::string::npos) return;
  const std::string wanted = (given.empty() ? "" : given + ":") + "glibc.malloc.hugetlb=1";
  if(setenv("GLIBC_TUNABLES", wanted.c_str(), 1) != 0) return;
  execv("/proc/self/exe", argv);
  if(tunables) setenv("GLIBC_TUNABLES", given.c_str(), 1);     // not restarted: as it was
  else unsetenv("GLIBC_TUNABLES");
#else
  (void)argv;
#endif
}

// What escapes run() (memory exhausted, an error no step expected) still ends with a
// message and the exit status of a failed meshing; the output is written last, by rename.
int main(int argc, char** argv)
{
  restart_with_huge_pages(argv);
#ifdef SIGXFSZ
  std::signal(SIGXFSZ, SIG_IGN);     // over a file-size limit, a write fails with a message instead
#endif
  try {
    return run(argc, argv);
  } catch(const std::bad_alloc&) {
    std::cerr << "\npolydual_mesh: out of memory\n";
  } catch(const std::exception& e) {
    std::cerr << "\npolydual_mesh: internal error: " << e.what() << "\n";
  }
  return 3;
}
