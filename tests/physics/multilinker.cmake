acto_test(test_solid_diffusion LABEL physics SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_solid_diffusion.cpp)
acto_test(test_steric LABEL physics SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_steric.cpp)
acto_test(test_multilinkers LABEL physics SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_multilinkers.cpp)
