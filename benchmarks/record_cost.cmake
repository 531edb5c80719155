# record_cost: one record of the order parameters against one simulated second of the paper
# scene, by size, threads and betweenness method (docs/graphs.md, "Cost and scaling"). A plain
# program (a run at 100,000 filaments takes minutes, not a Google Benchmark's repetitions),
# built with the benchmarks (ACTO_BUILD_BENCHMARKS; benchmarks/CMakeLists.txt includes this file).
include_guard(GLOBAL)
acto_program(record_cost ${CMAKE_CURRENT_LIST_DIR}/record_cost.cpp)
target_link_libraries(record_cost PRIVATE acto_app_support)
