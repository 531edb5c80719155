# multilinker_binding: the multilinkers' hands bound against the time step, noise and solid
# motion (docs/numerics.md, "kinetics"). A plain program, built with the benchmarks
# (ACTO_BUILD_BENCHMARKS; benchmarks/CMakeLists.txt includes this file).
include_guard(GLOBAL)
acto_program(multilinker_binding ${CMAKE_CURRENT_LIST_DIR}/multilinker_binding.cpp)
target_link_libraries(multilinker_binding PRIVATE acto_app_support)
