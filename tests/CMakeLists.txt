find_package(Catch2 2.13 REQUIRED)
include(Catch)

# Catch2 v2's main is slow to compile: build it once.
add_library(acto_catch_main STATIC catch_main.cpp)
target_link_libraries(acto_catch_main PUBLIC Catch2::Catch2)

# A test file that steps a scene costs g++ -O3 about 70 s on a 2 GHz core, nearly all of it the
# integrator's and the objects' code that every scene shares (a second scene adds 3 s): so a
# folder's files compile as one unit, each in its own namespace. OFF compiles them one by one.
option(ACTO_UNITY_TESTS "Compile each test executable's files as one translation unit" ON)

# acto_test(name LABEL label SOURCES file...): one Catch2 executable, each TEST_CASE its own CTest
# test, labelled. Cases tagged [.] (hidden: long, full-size runs) are not registered.
function(acto_test name)
  cmake_parse_arguments(T "" "LABEL" "SOURCES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES UNITY_BUILD ${ACTO_UNITY_TESTS} UNITY_BUILD_BATCH_SIZE 0)
  target_link_libraries(${name} PRIVATE acto::acto acto_catch_main)
  acto_warnings(${name})
  if(ACTO_ASAN)
    target_compile_definitions(${name} PRIVATE ACTO_SANITIZED)
  endif()
  # --warn NoTests: a registered name that matches no case (a ';' splits a name into two) fails
  # instead of passing with nothing run.
  catch_discover_tests(${name} TEST_PREFIX "${T_LABEL}/" EXTRA_ARGS --warn NoTests PROPERTIES LABELS ${T_LABEL}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# acto_test_folder(label): every test_*.cpp of the calling folder and its subfolders (which mirror
# include/acto: unit/record/test_recorder.cpp tests acto/record/recorder.hpp) in one executable, test_<label>.
function(acto_test_folder label)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
  acto_test(test_${label} LABEL ${label} SOURCES ${sources})
endfunction()

set(ACTO_TEST_FOLDERS unit physics stability graph stats package example compile_fail readme campaign CACHE STRING "Test folders to build")
foreach(dir ${ACTO_TEST_FOLDERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
