acto_test(test_preconditioners LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_preconditioners.cpp)
