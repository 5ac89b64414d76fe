# dem-microstructure: aggregates / matrix / interface layer (paper §5.1).
if(NOT TARGET dem_mesh)
  return()
endif()
add_executable(dem-microstructure main.cpp)
target_link_libraries(dem-microstructure PRIVATE dem_mesh dem_io dem_warnings)

# Smoke tests: the paper's 75 × 75 cm² mesh from dem-mesh (fixture), then every
# example config in configs/micro/ on it, outputs under smoke/dem-microstructure.
if(TARGET dem-mesh AND EXISTS ${PROJECT_SOURCE_DIR}/configs/mesh/plate_75x75.yaml)
  set(smoke ${CMAKE_BINARY_DIR}/smoke/dem-microstructure)
  add_test(NAME smoke:dem-microstructure:input-mesh
           COMMAND dem-mesh --config ${PROJECT_SOURCE_DIR}/configs/mesh/plate_75x75.yaml
                   --set output.file=${smoke}/plate_75x75.vtp --force)
  set_tests_properties(smoke:dem-microstructure:input-mesh PROPERTIES
                       FIXTURES_SETUP micro_input_mesh LABELS "smoke;microstructure")
  file(GLOB micro_configs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/configs/micro/*.yaml)
  foreach(cfg ${micro_configs})
    get_filename_component(name ${cfg} NAME_WE)
    add_test(NAME smoke:dem-microstructure:${name}
             COMMAND dem-microstructure --config ${cfg} --set input.mesh=${smoke}/plate_75x75.vtp
                     --set output.mesh=${smoke}/${name}.vtp --set output.summary=${smoke}/${name}.summary.yaml --force)
    set_tests_properties(smoke:dem-microstructure:${name} PROPERTIES
                         FIXTURES_REQUIRED micro_input_mesh LABELS "smoke;microstructure")
  endforeach()
  # Determinism: two runs of the same config write the same bytes.
  add_test(NAME smoke:dem-microstructure:same-bytes
           COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:dem-microstructure>
                   "-DARGS=--config ${PROJECT_SOURCE_DIR}/configs/micro/compression_s1.yaml --set input.mesh=${smoke}/plate_75x75.vtp --set output.summary=${smoke}/same_bytes.summary.yaml"
                   -DOUT=${smoke}/same_bytes.vtp -P ${CMAKE_CURRENT_SOURCE_DIR}/same_bytes.cmake)
  set_tests_properties(smoke:dem-microstructure:same-bytes PROPERTIES FIXTURES_REQUIRED micro_input_mesh
                       LABELS "smoke;microstructure")
  # Bad input: nothing written, the documented exit code (3: bad config).
  add_test(NAME smoke:dem-microstructure:rejects-bad-fraction
           COMMAND dem-microstructure --config ${PROJECT_SOURCE_DIR}/configs/micro/compression_s1.yaml
                   --set input.mesh=${smoke}/plate_75x75.vtp --set output.mesh=${smoke}/rejected.vtp
                   --set output.summary=${smoke}/rejected.yaml --set target_fraction=1.2)
  set_tests_properties(smoke:dem-microstructure:rejects-bad-fraction PROPERTIES
                       FIXTURES_REQUIRED micro_input_mesh WILL_FAIL TRUE LABELS "smoke;microstructure")
endif()
