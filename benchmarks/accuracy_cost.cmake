# accuracy_cost: what accuracy costs in time (issue 6). A plain program, not a Google Benchmark,
# so it does not need ACTO_BUILD_BENCHMARKS (which the dev preset turns off): the top-level
# CMakeLists.txt includes this file directly, and benchmarks/CMakeLists.txt (which includes every
# *.cmake here) then finds it already included. It is built whenever any of acto's programs or
# tests are, i.e. by default for the top-level project, in every preset.
include_guard(GLOBAL)
if(NOT (ACTO_BUILD_TESTS OR ACTO_BUILD_EXAMPLES OR ACTO_BUILD_TOOLS OR ACTO_BUILD_BENCHMARKS))
  return()
endif()
acto_program(accuracy_cost ${CMAKE_CURRENT_LIST_DIR}/accuracy_cost.cpp)
target_link_libraries(accuracy_cost PRIVATE acto_app_support)
# Next to the other benchmarks, wherever this file is included from.
set_target_properties(accuracy_cost PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/benchmarks)

# CI smoke test: the reduced sweep runs, every reference is reached (exit 0), CSV comes out.
# enable_testing() has run by now (tests/ is added before this file is included).
if(ACTO_BUILD_TESTS AND "example" IN_LIST ACTO_TEST_FOLDERS)
  add_test(NAME example/accuracy_cost_quick COMMAND accuracy_cost --quick --out ${PROJECT_BINARY_DIR}/benchmarks/accuracy_cost_quick.csv)
  set_tests_properties(example/accuracy_cost_quick PROPERTIES LABELS example TIMEOUT 300)
endif()
