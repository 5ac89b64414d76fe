# resolved_configs: the resolved config of every shipped config through its
# tool's schema (config_bytes.sh); needs the mesh and post libraries.
if(TARGET dem_mesh AND TARGET dem_post_lib)
  add_executable(resolved_configs resolved_configs.cpp)
  target_link_libraries(resolved_configs PRIVATE dem dem_mesh dem_post_lib dem_warnings)
endif()
