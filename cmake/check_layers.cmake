# The layer rule of libdem (docs/architecture.md): a file in a layer may
# include headers of its own layer and of the layers listed for it, nothing
# else. dem_check_layers(<libdem dir>) reads every #include "libdem/..." line
# and stops the configure step with the file, line and edge of a violation.
# Also run in script mode by the test core:layers:
#   cmake -DLIBDEM_DIR=<dir> -P check_layers.cmake
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.18) # IN_LIST
endif()
set(DEM_LAYER_USES_core "")
set(DEM_LAYER_USES_geometry "")
set(DEM_LAYER_USES_io "core;geometry")
set(DEM_LAYER_USES_analysis "core")
set(DEM_LAYER_USES_solver "core;geometry;io")
set(DEM_LAYER_USES_bonds "core;geometry;io;solver")
set(DEM_LAYER_USES_scene "core;geometry;io;solver;bonds")

function(dem_check_layers libdem_dir)
  set(violations "")
  foreach(layer core geometry io analysis solver bonds scene)
    file(GLOB_RECURSE files ${libdem_dir}/${layer}/*.hpp ${libdem_dir}/${layer}/*.cpp ${libdem_dir}/${layer}/*.in)
    set(allowed ${layer} ${DEM_LAYER_USES_${layer}})
    foreach(f ${files})
      file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]+\"libdem/")
      foreach(line ${lines})
        string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]+\"libdem/([a-z_]+)/.*" "\\1" used "${line}")
        if(NOT used IN_LIST allowed)
          file(RELATIVE_PATH rel ${libdem_dir} ${f})
          string(APPEND violations "\n  libdem/${rel}: ${layer} -> ${used} (${line})")
        endif()
      endforeach()
    endforeach()
  endforeach()
  if(violations)
    message(FATAL_ERROR "libdem layer rule broken (a layer may use only the layers below it; "
                        "docs/architecture.md):${violations}")
  endif()
endfunction()

if(CMAKE_SCRIPT_MODE_FILE AND LIBDEM_DIR)
  dem_check_layers(${LIBDEM_DIR})
  message(STATUS "libdem layers: no back edge")
endif()
