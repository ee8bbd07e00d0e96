# Finds TetGen (Debian: libtet1.5-dev -> /usr/include/tetgen.h, libtet.so) and defines the
# imported target PDM3::TetGen, which defines TETLIBRARY (the library interface of tetgen.h)
# and CGAL_PDM3_HAS_TETGEN. Sets PDM3_TETGEN_FOUND. Included by the package build, the
# standalone example and test builds, and the installed package config.
if(TARGET PDM3::TetGen)
  set(PDM3_TETGEN_FOUND TRUE)
  return()
endif()
find_path(PDM3_TETGEN_INCLUDE_DIR NAMES tetgen.h)
find_library(PDM3_TETGEN_LIBRARY NAMES tet tetgen)
mark_as_advanced(PDM3_TETGEN_INCLUDE_DIR PDM3_TETGEN_LIBRARY)
if(PDM3_TETGEN_INCLUDE_DIR AND PDM3_TETGEN_LIBRARY)
  add_library(PDM3::TetGen UNKNOWN IMPORTED)
  set_target_properties(PDM3::TetGen PROPERTIES
    IMPORTED_LOCATION "${PDM3_TETGEN_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${PDM3_TETGEN_INCLUDE_DIR}"
    INTERFACE_COMPILE_DEFINITIONS "TETLIBRARY;CGAL_PDM3_HAS_TETGEN")
  set(PDM3_TETGEN_FOUND TRUE)
else()
  set(PDM3_TETGEN_FOUND FALSE)
endif()
