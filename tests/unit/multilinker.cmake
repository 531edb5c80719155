acto_test(test_tammes LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_tammes.cpp)
acto_test(test_solid LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_solid.cpp)
