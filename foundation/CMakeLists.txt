# dusk_foundation: what every module uses (errors and checks, the config reader, hashing, atomic
# files, logging, progress, the Image and Mesh types, frame patterns, parallel loops).
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/dusk/version.h @ONLY)
dusk_module(foundation
  SOURCES atomic_file.cpp config.cpp error.cpp frames.cpp hash.cpp log.cpp mesh.cpp progress.cpp schema.cpp
  PUBLIC yaml-cpp fmt::fmt spdlog::spdlog nlohmann_json::nlohmann_json glm::glm Threads::Threads
  PRIVATE PkgConfig::xxhash)
target_include_directories(dusk_foundation PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
