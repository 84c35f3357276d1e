# The dusk executable: argument parsing and one call into the libraries per command.
add_executable(dusk main.cpp cmd_bake.cpp cmd_diff.cpp cmd_info.cpp cmd_schema.cpp cmd_sun.cpp scene.cpp)
target_link_libraries(dusk PRIVATE dusk_bake dusk_diff dusk_astro dusk_io CLI11::CLI11 dusk_warnings)
if(DUSK_BUILD_RENDER)
  target_sources(dusk PRIVATE cmd_render.cpp)
  target_link_libraries(dusk PRIVATE dusk_render dusk_gl)
  target_compile_definitions(dusk PRIVATE DUSK_HAVE_RENDER)
endif()
