acto_test(test_checkpoint LABEL stability SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_checkpoint.cpp)
