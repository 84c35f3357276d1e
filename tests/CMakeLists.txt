# Test-only tools the CLI tests call.
add_executable(dusk_test_reproject tools/reproject.cpp)
target_link_libraries(dusk_test_reproject PRIVATE dusk_io dusk_warnings)
add_subdirectory(unit)
add_subdirectory(cli)
add_subdirectory(golden)
if(DUSK_BUILD_BENCH)
  add_subdirectory(bench)
endif()
