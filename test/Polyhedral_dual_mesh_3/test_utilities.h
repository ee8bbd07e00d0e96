// What the tests of Polyhedral_dual_mesh_3 share: a check that survives NDEBUG, reading a
// file, and OpenFOAM's checkMesh on a written case.

#ifndef PDM3_TEST_UTILITIES_H
#define PDM3_TEST_UTILITIES_H

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#define PDM3_CHECK(c) do { if(!(c)) { std::cerr << "check failed: " #c " at line " << __LINE__ << "\n"; std::exit(EXIT_FAILURE); } } while(0)

inline std::string read_text(const std::filesystem::path& path)
{
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs checkMesh on `case_dir` (the region `region`, if given) and checks `Mesh OK` and,
/// unless 0, the number of cells. Without OpenFOAM it is skipped, except under CI=true.
inline void run_check_mesh(const std::filesystem::path& case_dir, std::size_t cells = 0,
                           const std::string& region = std::string())
{
  if(!std::filesystem::exists("/usr/bin/checkMesh")) {
    std::cout << "checkMesh not found: skipped\n";
    PDM3_CHECK(std::getenv("CI") == nullptr || std::string(std::getenv("CI")) != "true");
    return;
  }
  const std::filesystem::path log = case_dir.string() + (region.empty() ? "" : "." + region) + ".log";
  const std::string command = "WM_PROJECT_DIR=/usr/share/openfoam /usr/bin/checkMesh -case '" + case_dir.string()
                              + "'" + (region.empty() ? "" : " -region " + region) + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  const std::string output = read_text(log);
  if(output.find("Mesh OK") == std::string::npos) std::cout << output << "\n";
  PDM3_CHECK(status == 0);
  PDM3_CHECK(output.find("Mesh OK") != std::string::npos);
  PDM3_CHECK(cells == 0 || output.find("cells:            " + std::to_string(cells) + "\n") != std::string::npos);
}

#endif // PDM3_TEST_UTILITIES_H
