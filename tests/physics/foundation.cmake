acto_test(test_fiber_physics LABEL physics SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/test_fiber_thermal.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_fiber_dynamics.cpp)
