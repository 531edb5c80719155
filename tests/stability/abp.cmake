acto_test(test_couples_stability LABEL stability SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_couples.cpp)
