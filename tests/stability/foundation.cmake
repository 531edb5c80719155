acto_test(test_fiber_stability LABEL stability SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_fiber_stability.cpp)
