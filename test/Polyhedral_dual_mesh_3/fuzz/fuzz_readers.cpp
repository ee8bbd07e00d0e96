// fuzz_readers.cpp -- libFuzzer target for the package's readers (scripts/fuzz.sh builds it
// with clang -fsanitize=fuzzer,address,undefined and runs it on seeds from the shared models).
//
// PDM3_FUZZ_FORMAT names the reader: stl, off, obj, smesh, poly (IO::read_triangle_surface,
// which tells ASCII from binary STL by content), xyz (IO::read_points), or mesh and msh
// (IO::read_tetrahedral_mesh; a mesh it reads is then dualized, with the cuts along
// concave edges, and checked: no crash, hang or unbounded allocation anywhere). Each input is
// written to a file with that extension, since the readers take paths, and read back: the
// reader must return (true or false, with a message), never crash, hang or allocate without
// bound.
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_points.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_tetrahedral_mesh.h>
#include <CGAL/Polyhedral_dual_mesh_3/IO/read_triangle_surface.h>
#include <CGAL/Polyhedral_dual_mesh_3/Mesh_quality.h>
#include <CGAL/Polyhedral_dual_mesh_3/internal/tetrahedral_dual_3.h>

#include <stdexcept>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <unistd.h>

namespace PDM = CGAL::Polyhedral_dual_meshes_3;

namespace {

const std::string& format()
{
  static const std::string f = [] {
    const char* e = std::getenv("PDM3_FUZZ_FORMAT");
    return std::string(e ? e : "stl");
  }();
  return f;
}

const std::string& input_path()
{
  static const std::string path = [] {
    const char* dir = std::getenv("TMPDIR");
    return std::string(dir ? dir : "/tmp") + "/pdm3_fuzz_" + std::to_string(getpid()) + "." + format();
  }();
  return path;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string& path = input_path();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if(!f) std::abort();
  if(size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  std::string error;
  if(format() == "mesh" || format() == "msh") {
    PDM::Tetrahedral_mesh_3 t;
    const bool ok = PDM::IO::read_tetrahedral_mesh(path, t, error);
    if(!ok && error.empty()) std::abort();
    if(ok) {
      for(const auto& tet : t.tetrahedra) for(std::size_t v : tet) if(v >= t.points.size()) std::abort();
      try {
        const PDM::internal::Tetrahedral_mesh_topology_3 topology(t, 30, true);
        PDM::internal::Tetrahedral_dual_3 dual(topology);
        const PDM::Polyhedral_mesh_3 m = dual.build();
        // an invalid dual is what polyhedral_dual_mesh_3() refuses with std::runtime_error
        // (a cell pinched where a region touches itself along an edge); it must only be found
        std::string problem;
        (void)PDM::check_mesh_topology(m, problem);
      } catch(const std::invalid_argument&) {
      }
    }
  } else if(format() == "xyz") {
    std::vector<std::array<double, 3> > points;
    if(!PDM::IO::read_points(path, points, error) && error.empty()) std::abort();   // refused: says why
  } else {
    PDM::Triangle_surface_3 s;
    const bool ok = PDM::IO::read_triangle_surface(path, s, error);
    if(!ok && error.empty()) std::abort();
    if(ok)     // what the reader promises: indices in range, one patch per triangle
      for(std::size_t t = 0; t < s.triangles.size(); ++t) {
        for(std::size_t v : s.triangles[t])
          if(v >= s.points.size()) std::abort();
        if(s.triangle_patch.at(t) >= s.patch_names.size()) std::abort();
      }
  }
  return 0;
}
