acto_test(test_hard_cases LABEL stability SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_hard_cases.cpp)
