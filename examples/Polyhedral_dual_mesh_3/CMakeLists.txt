# Examples of Polyhedral_dual_mesh_3, and the command-line tool `polydual_mesh`.
#
# Works as a subdirectory of the package's top-level CMakeLists.txt and standalone:
#   cmake -S examples/Polyhedral_dual_mesh_3 -B build-examples
# Every *.cpp file present in this directory is built (none is required to exist).

cmake_minimum_required(VERSION 3.12...3.31)

if(NOT TARGET Polyhedral_dual_mesh_3)
  # ---- standalone --------------------------------------------------------
  project(Polyhedral_dual_mesh_3_Examples LANGUAGES CXX)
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

  find_package(Eigen3 3.1.0 QUIET)
  include(CGAL_Eigen3_support)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)

  include("${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/Polyhedral_dual_mesh_3_TetGen.cmake")   # PDM3::TetGen if found

  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
  set(PDM3_EXAMPLES_LIB CGAL::CGAL)
else()
  # ---- part of the package build ------------------------------------------
  set(PDM3_EXAMPLES_LIB Polyhedral_dual_mesh_3::Polyhedral_dual_mesh_3)
endif()

if(NOT TARGET CGAL::Eigen3_support)
  message(STATUS "NOTICE: Eigen3 not found; examples are built without CGAL::Eigen3_support")
endif()
if(NOT TARGET CGAL::TBB_support)
  message(STATUS "NOTICE: TBB not found; examples are built without CGAL::TBB_support")
endif()

# Small inputs next to the examples are opened by relative path ("data/..."): make them
# visible from the working directory of the tests.
if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/data"
   AND NOT EXISTS "${CMAKE_CURRENT_BINARY_DIR}/data")
  if(CMAKE_VERSION VERSION_LESS 3.14)
    file(COPY "${CMAKE_CURRENT_SOURCE_DIR}/data" DESTINATION "${CMAKE_CURRENT_BINARY_DIR}")
  else()
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/data" "${CMAKE_CURRENT_BINARY_DIR}/data"
         SYMBOLIC COPY_ON_ERROR)
  endif()
endif()

function(pdm3_add_example source)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_link_libraries(${name} PRIVATE ${PDM3_EXAMPLES_LIB})
  foreach(opt CGAL::Eigen3_support CGAL::TBB_support PDM3::TetGen)
    if(TARGET ${opt})
      target_link_libraries(${name} PRIVATE ${opt})
    endif()
  endforeach()
  # The tool is run by test/Polyhedral_dual_mesh_3/tool_checks.sh, not here.
  # Examples that read the shared models run as tests when PDM3_SHARED_DIR is known.
  if(BUILD_TESTING AND NOT name STREQUAL "polydual_mesh" AND DEFINED PDM3_EXAMPLE_ARGS_${name})
    if(PDM3_SHARED_DIR AND EXISTS "${PDM3_SHARED_DIR}/geometry")
      string(REPLACE "@GEOMETRY@" "${PDM3_SHARED_DIR}/geometry" args "${PDM3_EXAMPLE_ARGS_${name}}")
      add_test(NAME example_${name} COMMAND ${name} ${args}
               WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
      set_tests_properties(example_${name} PROPERTIES TIMEOUT 1200 LABELS "example")
    endif()
  endif()
endfunction()

set(PDM3_EXAMPLE_ARGS_dual_of_surface "@GEOMETRY@/cavityClipped/cavityClipped.stl;0.1")
set(PDM3_EXAMPLE_ARGS_curved_and_regions "@GEOMETRY@/mergedChecks/mergedChecks.stl;0.25")
set(PDM3_EXAMPLE_ARGS_half_model "@GEOMETRY@/box/box.mesh;0;1;0;-0.5")
set(PDM3_EXAMPLE_ARGS_dual_of_mesh_3 "@GEOMETRY@/external/fandisk.off;0.1")
set(PDM3_EXAMPLE_ARGS_prism_layers "@GEOMETRY@/cavityClipped/cavityClipped.stl;5;0.002;1.2")

# The programs named in the manual, each only if its source exists yet ...
set(PDM3_NAMED_EXAMPLES polydual_mesh.cpp dual_of_surface.cpp curved_and_regions.cpp half_model.cpp
    dual_of_mesh_3.cpp prism_layers.cpp)
foreach(src IN LISTS PDM3_NAMED_EXAMPLES)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${src}")
    pdm3_add_example("${src}")
  else()
    message(STATUS "NOTICE: examples/Polyhedral_dual_mesh_3/${src} does not exist yet; not built")
  endif()
endforeach()

# The tool as test/Polyhedral_dual_mesh_3/tool_checks.sh runs it: the same source with its
# assertions on (-UNDEBUG), as the unit tests are; the installed tool stays optimised.
if(BUILD_TESTING AND TARGET polydual_mesh)
  add_executable(polydual_mesh_checked polydual_mesh.cpp)
  target_link_libraries(polydual_mesh_checked PRIVATE ${PDM3_EXAMPLES_LIB})
  foreach(opt CGAL::Eigen3_support CGAL::TBB_support PDM3::TetGen)
    if(TARGET ${opt})
      target_link_libraries(polydual_mesh_checked PRIVATE ${opt})
    endif()
  endforeach()
  target_compile_options(polydual_mesh_checked PRIVATE
    $<$<CXX_COMPILER_ID:MSVC>:/UNDEBUG> $<$<NOT:$<CXX_COMPILER_ID:MSVC>>:-UNDEBUG>)
endif()

# ... and any other example. CONFIGURE_DEPENDS re-runs CMake when a file is added.
file(GLOB PDM3_OTHER_EXAMPLES CONFIGURE_DEPENDS
     RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}" "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(REMOVE_ITEM PDM3_OTHER_EXAMPLES ${PDM3_NAMED_EXAMPLES})
list(SORT PDM3_OTHER_EXAMPLES)
foreach(src IN LISTS PDM3_OTHER_EXAMPLES)
  pdm3_add_example("${src}")
endforeach()
