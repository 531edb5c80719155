cmake_minimum_required(VERSION 3.22)
# Whether a build type was asked for, read before project() defines CMAKE_BUILD_TYPE (empty): an
# explicit empty one (the asan preset's, with its own -O1) is the user's and is kept.
if(DEFINED CMAKE_BUILD_TYPE OR DEFINED ENV{CMAKE_BUILD_TYPE})
  set(_acto_build_type_given ON)
endif()
project(acto VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Header-only actomyosin network mechanics and graph analytics")

# Tests, examples and benchmarks are built by default only when acto is the top-level project.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ACTO_TOP_LEVEL ON)
else()
  set(ACTO_TOP_LEVEL OFF)
endif()
# Release unless told otherwise: acto's programs run about 70x slower unoptimised. Single-config
# generators only; a multi-config one chooses at build time.
get_property(_acto_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(ACTO_TOP_LEVEL AND NOT _acto_build_type_given AND NOT _acto_multi_config)
  message(STATUS "acto: no CMAKE_BUILD_TYPE given, using Release")
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Debug, Release, RelWithDebInfo, MinSizeRel)" FORCE)
endif()
option(ACTO_BUILD_TESTS "Build acto's tests" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_EXAMPLES "Build acto's examples" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_TOOLS "Build acto's command-line tools" ${ACTO_TOP_LEVEL})
option(ACTO_BUILD_BENCHMARKS "Build acto's benchmarks (needs Google Benchmark)" ${ACTO_TOP_LEVEL})
option(ACTO_WERROR "Treat warnings as errors" OFF)
option(ACTO_ASAN "Sanitizer build: tests shrink their statistical runs" OFF)
option(ACTO_FUZZ "Build the readers' libFuzzer harnesses, tests/fuzz/ (clang++ 14; docs/fuzzing.md)" OFF)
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
# oneTBB for the threads inside a step and an analysis (core/parallel.hpp): one pool for the
# process, so the output thread's analysis shares the cores with the step instead of spinning.
find_package(TBB REQUIRED)

add_library(acto INTERFACE)
add_library(acto::acto ALIAS acto)
target_compile_features(acto INTERFACE cxx_std_20)
target_include_directories(acto INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(acto INTERFACE Eigen3::Eigen Boost::boost Threads::Threads TBB::tbb)
target_compile_definitions(acto INTERFACE ACTO_WITH_TBB)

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
  # The compiler reads CMAKE_CXX_FLAGS, then the build type's flags: the last -O decides.
  string(TOUPPER "${CMAKE_BUILD_TYPE}" _acto_type)
  string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_acto_type}}" _acto_flags)
  string(REGEX MATCHALL "(^| )-O[^ ]*" _acto_levels "${_acto_flags}")
  set(_acto_level "")
  if(_acto_levels)
    list(GET _acto_levels -1 _acto_level)
    string(STRIP "${_acto_level}" _acto_level)
  endif()
  if(NOT _acto_multi_config AND (_acto_level STREQUAL "" OR _acto_level STREQUAL "-O0"))
    message(WARNING "acto: its programs and tests are built without optimisation (CMAKE_BUILD_TYPE "
                    "'${CMAKE_BUILD_TYPE}', compiler flags '${_acto_flags}'): they run about 70x slower. "
                    "Configure with -DCMAKE_BUILD_TYPE=Release for anything but debugging.")
  endif()
  add_subdirectory(apps/support)  # acto_app_support: the programs' command line (CLI11)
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
if(ACTO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
include(benchmarks/accuracy_cost.cmake)  # a plain program, built in every preset (guard inside)
if(ACTO_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
