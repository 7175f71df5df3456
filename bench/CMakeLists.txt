# Google Benchmark programs (CANDELA_BUILD_BENCH), run from the build tree:
#   build/bench/candela_bench --benchmark_counters_tabular=true    path tracing vs raw Embree (path_tracing_bench.cpp)
#   build/bench/candela_profile render|replay|minimal|...           the same work for perf / callgrind
#   build/bench/candela_<name>                                      every other <name>.cpp with "_bench" in its name
add_library(candela_bench_support STATIC bench_support.cpp minimal_path_tracer.cpp)
target_link_libraries(candela_bench_support PUBLIC candela::integrators candela::scenes candela::geometry embree TBB::tbb
                      PRIVATE candela_warnings)

add_executable(candela_bench path_tracing_bench.cpp)
target_link_libraries(candela_bench PRIVATE candela_bench_support benchmark::benchmark candela_warnings)

add_executable(candela_profile profile_render.cpp)
target_link_libraries(candela_profile PRIVATE candela_bench_support candela::imaging candela_warnings)
set(CANDELA_BENCH_PROGRAMS candela_bench candela_profile)

file(GLOB CANDELA_OTHER_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
list(REMOVE_ITEM CANDELA_OTHER_BENCHES ${CMAKE_CURRENT_SOURCE_DIR}/path_tracing_bench.cpp)
foreach(source IN LISTS CANDELA_OTHER_BENCHES)
  get_filename_component(name ${source} NAME_WE)
  add_executable(candela_${name} ${source})
  target_link_libraries(candela_${name} PRIVATE candela_bench_support benchmark::benchmark candela_warnings)
  list(APPEND CANDELA_BENCH_PROGRAMS candela_${name})
endforeach()

set_target_properties(${CANDELA_BENCH_PROGRAMS} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
# Where benchmarks find the shipped scenes (scenes/analytic/ ...).
foreach(program IN LISTS CANDELA_BENCH_PROGRAMS)
  target_compile_definitions(${program} PRIVATE CANDELA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The equal-error benchmark compares images with app/reference_image_error.h.
target_link_libraries(candela_equal_error_bench PRIVATE candela_cli)
