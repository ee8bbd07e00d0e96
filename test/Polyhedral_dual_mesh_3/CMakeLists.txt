# Tests of Polyhedral_dual_mesh_3.
#
# Works as a subdirectory of the package's top-level CMakeLists.txt and standalone:
#   cmake -S test/Polyhedral_dual_mesh_3 -B build-tests -DPDM3_SHARED_DIR=/path/to/shared
# Every test_*.cpp in this directory becomes one executable and one ctest test, run as
#   <exe> ${PDM3_SHARED_DIR}/geometry
# in the build directory. Tests are plain programs that check with assert() and return
# EXIT_SUCCESS (CONVENTIONS.md 2.9).

cmake_minimum_required(VERSION 3.12...3.31)

if(NOT TARGET Polyhedral_dual_mesh_3)
  # ---- standalone --------------------------------------------------------
  project(Polyhedral_dual_mesh_3_Tests LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  endif()
  include(CTest) # before find_package(CGAL), see CONVENTIONS.md 2.11
  find_package(CGAL REQUIRED)
  if(CGAL_VERSION VERSION_LESS 5.5)
    message(FATAL_ERROR "Polyhedral_dual_mesh_3 requires CGAL >= 5.5 (found: ${CGAL_VERSION})")
  endif()
  include_directories(BEFORE "${CMAKE_CURRENT_SOURCE_DIR}/../../include")

  set(PDM3_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../../../shared" CACHE PATH
      "Shared test directory (contains geometry/ and tools/); passed to the tests")

  find_package(Eigen3 3.1.0 QUIET)
  include(CGAL_Eigen3_support)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)

  include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/Polyhedral_dual_mesh_3_TetGen.cmake")   # PDM3::TetGen if found

  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  set(PDM3_TESTS_LIB CGAL::CGAL)
else()
  # ---- part of the package build ------------------------------------------
  set(PDM3_TESTS_LIB Polyhedral_dual_mesh_3::Polyhedral_dual_mesh_3)
endif()

# The tests check with assert(). The default build type is Release, whose -DNDEBUG would
# remove every check, so the test programs undefine NDEBUG again (optimised, but checked;
# CGAL's own test suite gets the same effect by building in Debug).
option(PDM3_TESTS_KEEP_ASSERTS "Keep assert() and CGAL checks active in the tests in every build type" ON)

if(NOT EXISTS "${PDM3_SHARED_DIR}/geometry")
  message(STATUS "NOTICE: PDM3_SHARED_DIR=${PDM3_SHARED_DIR} has no geometry/; tests that read it will fail")
endif()

# Small inputs opened by relative path ("data/...") from the working directory.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/data"
   AND NOT EXISTS "${CMAKE_CURRENT_BINARY_DIR}/data")
  if(CMAKE_VERSION VERSION_LESS 3.14)
    file(COPY "${CMAKE_CURRENT_SOURCE_DIR}/data" DESTINATION "${CMAKE_CURRENT_BINARY_DIR}")
  else()
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/data" "${CMAKE_CURRENT_BINARY_DIR}/data"
         SYMBOLIC COPY_ON_ERROR)
  endif()
endif()

file(GLOB PDM3_TEST_SOURCES CONFIGURE_DEPENDS
     RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
list(SORT PDM3_TEST_SOURCES)
if(NOT PDM3_TEST_SOURCES)
  message(STATUS "NOTICE: no test_*.cpp in test/Polyhedral_dual_mesh_3 yet; no unit test is built")
endif()

foreach(src IN LISTS PDM3_TEST_SOURCES)
  get_filename_component(name "${src}" NAME_WE)
  add_executable(${name} "${src}")
  target_link_libraries(${name} PRIVATE ${PDM3_TESTS_LIB})
  foreach(opt CGAL::Eigen3_support CGAL::TBB_support PDM3::TetGen)
    if(TARGET ${opt})
      target_link_libraries(${name} PRIVATE ${opt})
    endif()
  endforeach()
  if(PDM3_TESTS_KEEP_ASSERTS)
    target_compile_options(${name} PRIVATE
      $<$<CXX_COMPILER_ID:MSVC>:/UNDEBUG>
      $<$<NOT:$<CXX_COMPILER_ID:MSVC>>:-UNDEBUG>)
  endif()
  add_test(NAME ${name}
           COMMAND ${name} "${PDM3_SHARED_DIR}/geometry"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(${name} PROPERTIES TIMEOUT 1200 LABELS "unit")
endforeach()

# End-to-end checks of the command-line tool, built with its assertions on
# (polydual_mesh_checked); the OpenFOAM parts are skipped without checkMesh, but for CI=true.
if(TARGET polydual_mesh_checked)
  add_test(NAME tool_cavityClipped_checkMesh
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tool_checks.sh"
                   $<TARGET_FILE:polydual_mesh_checked> "${PDM3_SHARED_DIR}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(tool_cavityClipped_checkMesh PROPERTIES TIMEOUT 1200 LABELS "tool")
  # killed while writing, over a file-size limit: the old case or the new one, never a mixture
  add_test(NAME tool_faults
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/tool_faults.sh"
                   $<TARGET_FILE:polydual_mesh> "${PDM3_SHARED_DIR}" 50
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(tool_faults PROPERTIES TIMEOUT 1200 LABELS "tool")
else()
  message(STATUS "NOTICE: target polydual_mesh_checked does not exist; tool_cavityClipped_checkMesh is not registered")
endif()
# make_mesh_3's output of fandisk at two sizes, dualized by the class: checkMesh says Mesh OK
if(TARGET dual_of_mesh_3)
  add_test(NAME example_dual_of_mesh_3_checkMesh
           COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/mesh_3_checks.sh" $<TARGET_FILE:dual_of_mesh_3> "${PDM3_SHARED_DIR}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example_dual_of_mesh_3_checkMesh PROPERTIES TIMEOUT 600 LABELS "example")
endif()
