# bench: Google Benchmark timings of the analysis kernels (not part of the test suite).
# Run: build/bench/bench [--benchmark_filter=Dtw]
find_package(benchmark REQUIRED)
file(GLOB KOSEI_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(bench ${KOSEI_BENCH_SOURCES})
target_link_libraries(bench PRIVATE kosei_core benchmark::benchmark benchmark::benchmark_main)
kosei_warnings(bench)
