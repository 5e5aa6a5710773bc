# Voronoi / Laguerre tessellation (issue 13): CGAL (header-only, with GMP and
# MPFR for its exact predicates) in one translation unit, voro++ for 3D.
find_path(POURPACK_CGAL_INCLUDE_DIR CGAL/Regular_triangulation_2.h REQUIRED)
find_library(POURPACK_GMP_LIBRARY gmp REQUIRED)
find_library(POURPACK_MPFR_LIBRARY mpfr REQUIRED)
find_path(POURPACK_VOROPP_INCLUDE_DIR voro++/voro++.hh REQUIRED)
find_library(POURPACK_VOROPP_LIBRARY voro++ REQUIRED)
set(POURPACK_VORONOI_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/voronoi_files.cpp
  ${CMAKE_CURRENT_LIST_DIR}/voronoi_check.cpp
)
# The fuzz build links only readers (validate's voronoi_check among them): it
# leaves out the tessellation itself, whose CGAL unit is the longest compile.
if(NOT POURPACK_FUZZ)
  list(APPEND POURPACK_VORONOI_SOURCES
    ${CMAKE_CURRENT_LIST_DIR}/voronoi.cpp
    ${CMAKE_CURRENT_LIST_DIR}/laguerre_2d.cpp
    ${CMAKE_CURRENT_LIST_DIR}/radical_3d.cpp)
endif()
set(POURPACK_VORONOI_LIBRARIES ${POURPACK_VOROPP_LIBRARY} ${POURPACK_MPFR_LIBRARY} ${POURPACK_GMP_LIBRARY})
# CGAL's interval arithmetic needs the rounding mode respected (its own
# CMake target adds the same flag); only the one CGAL unit gets it.
set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/laguerre_2d.cpp PROPERTIES
  COMPILE_OPTIONS "-frounding-math")
# The headers' folders, unless they are the compiler's own (adding /usr/include
# with -I would break the C++ library's #include_next).
foreach(dir IN ITEMS ${POURPACK_CGAL_INCLUDE_DIR} ${POURPACK_VOROPP_INCLUDE_DIR})
  if(NOT dir STREQUAL "/usr/include")
    target_include_directories(pourpack SYSTEM PRIVATE ${dir})
  endif()
endforeach()
