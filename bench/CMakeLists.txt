# Google Benchmark targets. Run: build/bench/specshade_bench --benchmark_counters_tabular=true
find_package(benchmark CONFIG REQUIRED)
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
add_executable(specshade_bench ${BENCH_SOURCES})
target_link_libraries(specshade_bench PRIVATE specshade::analysis benchmark::benchmark_main specshade_warnings)
target_compile_definitions(specshade_bench PRIVATE SPECSHADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
