cmake_minimum_required(VERSION 3.22)
project(acto VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only actomyosin network mechanics and graph analytics")

# Tests, examples and benchmarks are built by default only when acto is the top-level project.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ACTO_TOP_LEVEL ON)
else()
  set(ACTO_TOP_LEVEL OFF)
endif()
option(ACTO_BUILD_TESTS "Build acto's tests" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_EXAMPLES "Build acto's examples" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_TOOLS "Build acto's command-line tools" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_BENCHMARKS "Build acto's benchmarks (needs Google Benchmark)" ${ACTO_TOP_LEVEL})
option(ACTO_WERROR "Treat warnings as errors" OFF)
option(ACTO_ASAN "Sanitizer build: tests shrink their statistical runs" OFF)
# For acto's own programs only (examples, tools, tests, benchmarks); the library target never
# carries it: a user's flags are the user's. Paper scene after 100 s: 15% off a step.
option(ACTO_NATIVE "Build acto's programs for this machine's processor (-march=native)" OFF)
if(ACTO_NATIVE)
  add_compile_options(-march=native)
  # g++ 12 flags Eigen 3.4's AVX-512 packet transpose (_mm256_undefined_pd): a false positive.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

include(GNUInstallDirs)  # before the target: its install interface names CMAKE_INSTALL_INCLUDEDIR
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)  # io/background_job.hpp: the paper scene's output thread

add_library(acto INTERFACE)
add_library(acto::acto ALIAS acto)
target_compile_features(acto INTERFACE cxx_std_20)
target_include_directories(acto INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(acto INTERFACE Eigen3::Eigen Boost::boost Threads::Threads)

include(CMakePackageConfigHelpers)
install(DIRECTORY include/acto DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS acto EXPORT actoTargets)
install(EXPORT actoTargets NAMESPACE acto:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/acto)
configure_package_config_file(cmake/actoConfig.cmake.in
  ${PROJECT_BINARY_DIR}/actoConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/acto)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/actoConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${PROJECT_BINARY_DIR}/actoConfig.cmake ${PROJECT_BINARY_DIR}/actoConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/acto)

if(ACTO_BUILD_TESTS OR ACTO_BUILD_EXAMPLES OR ACTO_BUILD_TOOLS OR ACTO_BUILD_BENCHMARKS)
  include(cmake/actoWarnings.cmake)
endif()
if(ACTO_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(ACTO_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
# After examples and tools: some tests run them.
if(ACTO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
include(benchmarks/accuracy_cost.cmake)  # a plain program, built in every preset (guard inside)
if(ACTO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
