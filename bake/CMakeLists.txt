# dusk_core: errors, config, hashing, atomic files, logging (bake/core).
configure_file(core/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bake/core/version.h @ONLY)

add_library(dusk_core STATIC
  core/atomic_file.cpp
  core/compare.cpp
  core/config.cpp
  core/error.cpp
  core/flip.cpp
  core/frames.cpp
  core/hash.cpp
  core/log.cpp
  core/mesh.cpp
  core/progress.cpp)
target_include_directories(dusk_core PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(dusk_core
  PUBLIC yaml-cpp fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json glm::glm
  PRIVATE PkgConfig::xxhash dusk_warnings)

# dusk_bake: generators, file formats and the asset store.
add_library(dusk_bake STATIC
  astro/spa.cpp
  gen/registry.cpp
  noise/noise.cpp
  gen/cloud_volume.cpp
  gen/icosphere.cpp
  gen/materials.cpp
  gen/normal_map.cpp
  gen/sky_gradient.cpp
  gen/star_field.cpp
  gen/terrain.cpp
  io/draco_io.cpp
  io/exr_io.cpp
  io/gltf.cpp
  io/image_io.cpp
  store/recipe.cpp
  store/store.cpp
  store/scene.cpp)
dusk_embed_files(TARGET dusk_bake NAME embeddedConfig FILES island.yaml=${PROJECT_SOURCE_DIR}/configs/island.yaml)
target_link_libraries(dusk_bake
  PUBLIC dusk_core
  PRIVATE OpenEXR::OpenEXR
  draco::draco Threads::Threads dusk_warnings)
target_link_libraries(dusk_bake PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(dusk_bake PRIVATE DUSK_BUILD_PLUGIN_DIR="${CMAKE_BINARY_DIR}/lib")

# libdusk_oiio.so: every non-EXR image format through OpenImageIO, loaded with dlopen only when
# needed (see bake/io/oiio_plugin.h). It sits next to the dusk executable in the build tree.
add_library(dusk_oiio MODULE io/oiio_plugin.cpp)
target_include_directories(dusk_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dusk_oiio PRIVATE OpenImageIO::OpenImageIO dusk_warnings)
set_target_properties(dusk_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_dependencies(dusk_bake dusk_oiio)
