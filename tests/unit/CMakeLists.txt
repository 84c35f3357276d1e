include(GoogleTest)
add_executable(dusk_unit_tests
  test_atmosphere.cpp
  test_sky_environment.cpp
  test_cloud_volume.cpp
  test_compare.cpp
  test_config.cpp
  test_progress.cpp
  test_recipe.cpp
  test_schema.cpp
  test_store.cpp
  test_atomic_file.cpp
  test_icosphere.cpp
  test_exr_io.cpp
  test_frames.cpp
  test_materials.cpp
  test_noise.cpp
  test_scene.cpp
  test_spa.cpp
  test_star_field.cpp
  test_terrain.cpp
  test_support.cpp)
target_link_libraries(dusk_unit_tests PRIVATE dusk_bake dusk_diff dusk_astro dusk_atmosphere dusk_noise OpenEXR::OpenEXR GTest::gtest_main GTest::gmock dusk_warnings)
target_compile_definitions(dusk_unit_tests PRIVATE DUSK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(DUSK_BUILD_RENDER)
  target_sources(dusk_unit_tests PRIVATE test_animation.cpp test_atmosphere_gpu.cpp test_gl.cpp test_grass.cpp test_preview.cpp test_samples.cpp test_settings.cpp test_terrain_lod.cpp)
  target_link_libraries(dusk_unit_tests PRIVATE dusk_render dusk_gl)
endif()
gtest_discover_tests(dusk_unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
