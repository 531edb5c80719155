acto_test(test_foundation LABEL unit SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/test_parameters.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_fiber_geometry.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_gradients.cpp
  ${CMAKE_CURRENT_LIST_DIR}/test_reproducibility.cpp)
