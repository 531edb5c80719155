acto_test(test_preconditioners LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_preconditioners.cpp)
acto_test(test_conjugate_gradient LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_conjugate_gradient.cpp)
acto_test(test_solid_elimination LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_solid_elimination.cpp)
acto_test(test_block_sparse_ldlt LABEL unit SOURCES ${CMAKE_CURRENT_LIST_DIR}/test_block_sparse_ldlt.cpp)
