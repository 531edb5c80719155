# Every unit test file in one executable (label unit), compiled as one unit: see acto_test.
file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
acto_test(test_unit LABEL unit SOURCES ${_sources})
