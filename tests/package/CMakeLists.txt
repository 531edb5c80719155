# Consumption tests: a user project builds against acto through add_subdirectory, and through
# find_package(acto CONFIG) after `cmake --install` into a temporary prefix.
set(_work ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME package/add_subdirectory
  COMMAND ${CMAKE_COMMAND} -DMODE=subdirectory -DACTO_SOURCE=${PROJECT_SOURCE_DIR}
          -DWORK=${_work}/subdirectory -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME package/find_package
  COMMAND ${CMAKE_COMMAND} -DMODE=package -DACTO_SOURCE=${PROJECT_SOURCE_DIR} -DACTO_BUILD=${PROJECT_BINARY_DIR}
          -DWORK=${_work}/package -DCONSUMER=${CMAKE_CURRENT_SOURCE_DIR}/consumer
          -DCXX=${CMAKE_CXX_COMPILER} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(package/add_subdirectory package/find_package PROPERTIES LABELS package TIMEOUT 600)
