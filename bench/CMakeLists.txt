# bench: Google Benchmark timings of the analysis kernels (not part of the test suite).
# Run: build/bench/bench [--benchmark_filter=Dtw]
# long_pair: writes the long salsa pair of the scale benchmark as BVH files for kosei-cli.
find_package(benchmark REQUIRED)
add_library(kosei_bench_data STATIC ${CMAKE_CURRENT_SOURCE_DIR}/long_performance.cpp)
target_link_libraries(kosei_bench_data PUBLIC kosei_core)
target_compile_definitions(kosei_bench_data PRIVATE
  KOSEI_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
kosei_warnings(kosei_bench_data)

file(GLOB KOSEI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(bench ${KOSEI_BENCH_SOURCES})
target_link_libraries(bench PRIVATE kosei_bench_data benchmark::benchmark benchmark::benchmark_main)
kosei_warnings(bench)

add_executable(long_pair ${CMAKE_CURRENT_SOURCE_DIR}/long_pair_main.cpp)
target_link_libraries(long_pair PRIVATE kosei_bench_data)
kosei_warnings(long_pair)
