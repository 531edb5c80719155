acto_test(test_hands LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_hands.cpp)
