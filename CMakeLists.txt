# Top-level CMakeLists.txt of the out-of-tree CGAL package Polyhedral_dual_mesh_3.
#
# In-tree CGAL packages have no top-level CMakeLists.txt (see CONVENTIONS.md 2.11); this
# one builds the examples (including the command-line tool `polydual_mesh`) and the tests,
# and installs the headers with a CMake package config so that users can write
#
#   find_package(Polyhedral_dual_mesh_3 REQUIRED)
#   target_link_libraries(app PRIVATE Polyhedral_dual_mesh_3::Polyhedral_dual_mesh_3)
#
# The examples/ and test/ CMakeLists.txt also work as standalone projects.

cmake_minimum_required(VERSION 3.12...3.31)
project(Polyhedral_dual_mesh_3 VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

# Default to an optimised build (CGAL warns about unoptimised builds). Test programs keep
# their asserts even in Release, see test/Polyhedral_dual_mesh_3/CMakeLists.txt.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING
      "Choose the type of build: Debug Release RelWithDebInfo MinSizeRel." FORCE)
endif()

set(PDM3_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH
    "Shared test directory (contains geometry/ and tools/); passed to the tests")
option(PDM3_INSTALL_TOOL "Install the command-line tool polydual_mesh" ON)
# scripts/sanitize.sh (run by .ci/run) builds the tests with both sanitizers.
option(PDM3_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(PDM3_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# include(CTest) must come BEFORE find_package(CGAL): CGAL_add_test.cmake declares
# option(BUILD_TESTING OFF), and if it runs first no ctest test is registered.
include(CTest)

# No version in find_package: find_package(CGAL 5.5) would reject CGAL 6.x
# (CGALConfigVersion requires the same major version).
find_package(CGAL REQUIRED)
if(NOT DEFINED CGAL_VERSION OR CGAL_VERSION VERSION_LESS 5.5)
  message(FATAL_ERROR
    "Polyhedral_dual_mesh_3 requires CGAL >= 5.5 (found: '${CGAL_VERSION}').")
endif()
message(STATUS "Polyhedral_dual_mesh_3: using CGAL ${CGAL_VERSION}")

# ----------------------------------------------------------------------------
# Optional dependencies (visible in examples/ and test/ below this directory)
# ----------------------------------------------------------------------------
find_package(Eigen3 3.1.0 QUIET)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  message(STATUS "Polyhedral_dual_mesh_3: Eigen3 found (CGAL::Eigen3_support)")
else()
  message(STATUS "NOTICE: Eigen3 not found; code that needs it will not be compiled")
endif()

find_package(TBB QUIET)
include(CGAL_TBB_support)
if(TARGET CGAL::TBB_support)
  message(STATUS "Polyhedral_dual_mesh_3: TBB found (CGAL::TBB_support, CGAL_LINKED_WITH_TBB)")
else()
  message(STATUS "NOTICE: TBB not found; the programs will run sequentially")
endif()

# TetGen: the general pipeline (curved surfaces, several regions) tetrahedralizes the
# surface with it. The same module is installed for the package config.
include("${CMAKE_CURRENT_SOURCE_DIR}/cmake/Polyhedral_dual_mesh_3_TetGen.cmake")
if(PDM3_TETGEN_FOUND)
  message(STATUS "Polyhedral_dual_mesh_3: TetGen found (${PDM3_TETGEN_LIBRARY})")
else()
  message(FATAL_ERROR "TetGen not found (Debian: apt-get install libtet1.5-dev): the general pipeline "
                      "(curved surfaces, several regions) tetrahedralizes the surface with it")
endif()

# ----------------------------------------------------------------------------
# The header-only library target
# ----------------------------------------------------------------------------
add_library(Polyhedral_dual_mesh_3 INTERFACE)
target_include_directories(Polyhedral_dual_mesh_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
# CGALConfig.cmake makes CGAL::CGAL an ALIAS of the imported target `CGAL`; the export
# therefore records `CGAL` (see the shim in the generated package config below).
target_link_libraries(Polyhedral_dual_mesh_3 INTERFACE CGAL::CGAL PDM3::TetGen)
target_compile_features(Polyhedral_dual_mesh_3 INTERFACE cxx_std_17)
add_library(Polyhedral_dual_mesh_3::Polyhedral_dual_mesh_3 ALIAS Polyhedral_dual_mesh_3)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")

add_subdirectory(examples/Polyhedral_dual_mesh_3)
# benchmark (not a test): bench/run.sh builds and runs it
add_executable(bench_box EXCLUDE_FROM_ALL bench/bench_box.cpp)
target_link_libraries(bench_box PRIVATE Polyhedral_dual_mesh_3)
if(TARGET CGAL::TBB_support)
  target_link_libraries(bench_box PRIVATE CGAL::TBB_support)
endif()
# bench/given_triangulation.sh: a user's triangulation adopted, against triangulated anew
add_executable(bench_given_triangulation EXCLUDE_FROM_ALL bench/bench_given_triangulation.cpp)
target_link_libraries(bench_given_triangulation PRIVATE Polyhedral_dual_mesh_3)
if(TARGET CGAL::TBB_support)
  target_link_libraries(bench_given_triangulation PRIVATE CGAL::TBB_support)
endif()
# bench/large_surface.sh: a single solid's regions without TetGen, against TetGen
add_executable(bench_regions EXCLUDE_FROM_ALL bench/bench_regions.cpp)
target_link_libraries(bench_regions PRIVATE Polyhedral_dual_mesh_3)
add_executable(bench_delaunay EXCLUDE_FROM_ALL bench/bench_delaunay.cpp)
target_link_libraries(bench_delaunay PRIVATE Polyhedral_dual_mesh_3)
if(TARGET CGAL::TBB_support)
  target_link_libraries(bench_delaunay PRIVATE CGAL::TBB_support)
endif()
if(BUILD_TESTING)
  add_subdirectory(test/Polyhedral_dual_mesh_3)
  # one target for the unit tests alone, built in parallel (the top-level Makefile builds
  # the targets named on its command line one after the other): scripts/sanitize.sh
  add_custom_target(unit_tests DEPENDS test_io_and_quality test_tetrahedral_dual test_dual_mesh test_prism_layers)
endif()

# ----------------------------------------------------------------------------
# Documentation: `cmake --build build --target doc` (not part of ALL) writes the manual to
# build/doc/html; any doxygen warning or error fails the target. Formulas use MathJax, so
# no LaTeX is needed, and HAVE_DOT = NO, so no Graphviz.
# ----------------------------------------------------------------------------
find_package(Doxygen QUIET)
set(PDM3_DOC_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/doc/Polyhedral_dual_mesh_3")
set(PDM3_DOC_BINARY_DIR "${CMAKE_BINARY_DIR}/doc")
# WARN_AS_ERROR = FAIL_ON_WARNINGS exists since doxygen 1.9.0
if(DOXYGEN_FOUND AND NOT DOXYGEN_VERSION VERSION_LESS 1.9.0)
  # Doxyfile.in is the file CGAL's documentation build configures; out of tree its
  # @INCLUDE of CGAL's defaults gets an empty file, and the paths CGAL's defaults would
  # give (absolute, as CGAL runs doxygen in its build tree) are added after it.
  set(CGAL_DOC_VERSION "${PROJECT_VERSION}")
  set(CGAL_DOC_PACKAGE_DEFAULTS "${PDM3_DOC_BINARY_DIR}/no_cgal_defaults.dxy")
  file(WRITE "${CGAL_DOC_PACKAGE_DEFAULTS}" "# out of tree: no CGAL documentation defaults\n")
  configure_file("${PDM3_DOC_SOURCE_DIR}/Doxyfile.in" "${PDM3_DOC_BINARY_DIR}/Polyhedral_dual_mesh_3.dxy")
  file(WRITE "${PDM3_DOC_BINARY_DIR}/Doxyfile"
"# Generated by CMakeLists.txt: doc/Polyhedral_dual_mesh_3/Doxyfile.in, configured, then
# the paths CGAL's documentation build would supply and the settings of the target doc.
@INCLUDE               = \"${PDM3_DOC_BINARY_DIR}/Polyhedral_dual_mesh_3.dxy\"
INPUT                  = \"${PDM3_DOC_SOURCE_DIR}\" \"${CMAKE_CURRENT_SOURCE_DIR}/include\"
EXAMPLE_PATH           = \"${CMAKE_CURRENT_SOURCE_DIR}/examples\"
IMAGE_PATH             = \"${PDM3_DOC_SOURCE_DIR}/fig\"
STRIP_FROM_PATH        = \"${PDM3_DOC_SOURCE_DIR}/\" \"${CMAKE_CURRENT_SOURCE_DIR}/include/\"
STRIP_FROM_INC_PATH    = \"${PDM3_DOC_SOURCE_DIR}/\" \"${CMAKE_CURRENT_SOURCE_DIR}/include/\"
OUTPUT_DIRECTORY       = \"${PDM3_DOC_BINARY_DIR}\"
HAVE_DOT               = NO
QUIET                  = YES
WARN_AS_ERROR          = FAIL_ON_WARNINGS
")
  unset(CGAL_DOC_VERSION)
  unset(CGAL_DOC_PACKAGE_DEFAULTS)
  # Run in the build tree, as CGAL's documentation build does; the old pages are removed
  # first so that nothing stale survives.
  add_custom_target(doc
    COMMAND "${CMAKE_COMMAND}" -E remove_directory "${PDM3_DOC_BINARY_DIR}/html"
    COMMAND "${DOXYGEN_EXECUTABLE}" "${PDM3_DOC_BINARY_DIR}/Doxyfile"
    WORKING_DIRECTORY "${PDM3_DOC_BINARY_DIR}"
    COMMENT "Building the manual with doxygen ${DOXYGEN_VERSION} in ${PDM3_DOC_BINARY_DIR}/html"
    VERBATIM)
else()
  if(DOXYGEN_FOUND)
    set(PDM3_DOC_MISSING "doxygen ${DOXYGEN_VERSION} is older than 1.9.0")
  else()
    set(PDM3_DOC_MISSING "doxygen was not found")
  endif()
  message(STATUS "NOTICE: ${PDM3_DOC_MISSING}; the target doc (the manual) will fail")
  file(WRITE "${PDM3_DOC_BINARY_DIR}/no_doxygen.cmake"
       "message(FATAL_ERROR \"doc: ${PDM3_DOC_MISSING}: install doxygen >= 1.9.0 (scripts/install-deps.sh) and configure again\")\n")
  add_custom_target(doc
    COMMAND "${CMAKE_COMMAND}" -P "${PDM3_DOC_BINARY_DIR}/no_doxygen.cmake"
    VERBATIM)
endif()

# ----------------------------------------------------------------------------
# Installation: headers, exported target, package config
# ----------------------------------------------------------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PDM3_CONFIG_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cmake/Polyhedral_dual_mesh_3")

install(DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}/include/"
        DESTINATION include
        FILES_MATCHING PATTERN "*.h" PATTERN "*.hpp")

install(TARGETS Polyhedral_dual_mesh_3 EXPORT Polyhedral_dual_mesh_3Targets)
install(EXPORT Polyhedral_dual_mesh_3Targets
        NAMESPACE Polyhedral_dual_mesh_3::
        FILE Polyhedral_dual_mesh_3Targets.cmake
        DESTINATION "${PDM3_CONFIG_INSTALL_DIR}")

if(PDM3_INSTALL_TOOL AND TARGET polydual_mesh AND NOT CMAKE_VERSION VERSION_LESS 3.13)
  # OPTIONAL: `cmake --install` still works when the tool has not been built.
  install(TARGETS polydual_mesh RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" OPTIONAL)
endif()

# The config template is generated here, so the source tree needs no .in file.
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3Config.cmake.in" [=[
# Package config of Polyhedral_dual_mesh_3 (header-only CGAL package).
@PACKAGE_INIT@

include(CMakeFindDependencyMacro)
# No version here, for the same reason as in the package's own CMakeLists.txt.
find_dependency(CGAL)
if(CGAL_VERSION VERSION_LESS 5.5)
  set(Polyhedral_dual_mesh_3_FOUND FALSE)
  set(Polyhedral_dual_mesh_3_NOT_FOUND_MESSAGE
      "Polyhedral_dual_mesh_3 requires CGAL >= 5.5 (found: ${CGAL_VERSION})")
  return()
endif()

# The exported target links `CGAL`, the real name behind the alias CGAL::CGAL that
# CGALConfig.cmake defines; provide it should a CGAL config define only CGAL::CGAL.
if(NOT TARGET CGAL AND TARGET CGAL::CGAL)
  add_library(CGAL INTERFACE IMPORTED)
  set_target_properties(CGAL PROPERTIES INTERFACE_LINK_LIBRARIES CGAL::CGAL)
endif()

# TetGen (Debian: libtet1.5-dev), which the general pipeline links.
include("${CMAKE_CURRENT_LIST_DIR}/Polyhedral_dual_mesh_3_TetGen.cmake")
if(NOT PDM3_TETGEN_FOUND)
  set(Polyhedral_dual_mesh_3_FOUND FALSE)
  set(Polyhedral_dual_mesh_3_NOT_FOUND_MESSAGE "Polyhedral_dual_mesh_3 requires TetGen (libtet1.5-dev)")
  return()
endif()

if(NOT TARGET Polyhedral_dual_mesh_3::Polyhedral_dual_mesh_3)
  include("${CMAKE_CURRENT_LIST_DIR}/Polyhedral_dual_mesh_3Targets.cmake")
endif()
set_and_check(Polyhedral_dual_mesh_3_INCLUDE_DIR "@PACKAGE_PDM3_INSTALL_INCLUDEDIR@")
check_required_components(Polyhedral_dual_mesh_3)
]=])

set(PDM3_INSTALL_INCLUDEDIR include)
configure_package_config_file(
  "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3Config.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3Config.cmake"
  INSTALL_DESTINATION "${PDM3_CONFIG_INSTALL_DIR}"
  PATH_VARS PDM3_INSTALL_INCLUDEDIR)

if(CMAKE_VERSION VERSION_LESS 3.14)
  write_basic_package_version_file(
    "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3ConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
else()
  write_basic_package_version_file(
    "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3ConfigVersion.cmake"
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
endif()

install(FILES
  "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3Config.cmake"
  "${CMAKE_CURRENT_BINARY_DIR}/Polyhedral_dual_mesh_3ConfigVersion.cmake"
  "${CMAKE_CURRENT_SOURCE_DIR}/cmake/Polyhedral_dual_mesh_3_TetGen.cmake"
  DESTINATION "${PDM3_CONFIG_INSTALL_DIR}")
