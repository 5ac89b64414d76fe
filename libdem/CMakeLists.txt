# libdem: the solver library and the file formats it shares with the tools.
# It depends on neither CGAL nor VTK.
set(DEM_VERSION_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/libdem/core/version.hpp)
add_custom_target(dem_version_header
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DIN=${CMAKE_CURRENT_SOURCE_DIR}/core/version.hpp.in
          -DOUT=${DEM_VERSION_HEADER} -DPROJECT_VERSION=${PROJECT_VERSION} -DGIT_EXECUTABLE=${GIT_EXECUTABLE}
          -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${DEM_VERSION_HEADER}
  COMMENT "git revision for the tool version"
  VERBATIM)

# dem_core: configuration, errors, outputs, geometry and the particle-mesh file.
add_library(dem_core STATIC
  core/config.cpp
  core/output.cpp
  core/cli.cpp
  geometry/polygon.cpp
  io/vtk_xml.cpp
  io/particle_mesh.cpp
)
target_include_directories(dem_core PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dem_core PUBLIC yaml-cpp PRIVATE dem_warnings)
add_dependencies(dem_core dem_version_header)

# dem_analysis: curves, reference softening laws and CSV tables, shared by
# dem-post, the studies and the benchmarks.
add_library(dem_analysis STATIC analysis/reference_curves.cpp analysis/curves.cpp analysis/csv_table.cpp)
target_link_libraries(dem_analysis PUBLIC dem_core PRIVATE dem_warnings)

# dem: the solver (particles, contacts, integrators, the step) and the bond
# models. Sources are globbed so that adding a file needs no edit here.
file(GLOB DEM_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/solver/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/bonds/*.cpp)
add_library(dem STATIC ${DEM_SOLVER_SOURCES})
target_link_libraries(dem PUBLIC dem_core Eigen3::Eigen OpenMP::OpenMP_CXX PRIVATE dem_warnings)
