# Benchmarks; run by scripts/bench.sh, not by ctest.
add_executable(dusk_bench_store bench_store.cpp)
target_link_libraries(dusk_bench_store PRIVATE dusk_bake benchmark::benchmark dusk_warnings)
add_executable(dusk_bench_diff bench_diff.cpp)
target_link_libraries(dusk_bench_diff PRIVATE dusk_diff dusk_noise benchmark::benchmark dusk_warnings)
add_executable(dusk_bench_bake bench_bake.cpp)
target_link_libraries(dusk_bench_bake PRIVATE dusk_bake dusk_noise benchmark::benchmark dusk_warnings)
