acto_test(test_couples LABEL physics SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_couples.cpp)
acto_test(test_couples_mechanics LABEL physics SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_couples_mechanics.cpp)
