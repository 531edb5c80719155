# Programs that must not compile (Eigen's failtest habit): each file is compiled with the
# project's flags and the test passes only if the compiler rejects it.
get_target_property(_eigen_inc Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
file(GLOB _cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_cases})
  get_filename_component(name ${src} NAME_WE)
  add_test(NAME unit/compile_fail/${name}
           COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${_eigen_inc} ${src})
  set_tests_properties(unit/compile_fail/${name} PROPERTIES WILL_FAIL TRUE LABELS unit)
endforeach()
# The control: the same includes and a valid scene compile, so a failure above is the point.
add_test(NAME unit/compile_fail/control
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include -I${_eigen_inc}
                 ${CMAKE_CURRENT_SOURCE_DIR}/control.cxx)
set_tests_properties(unit/compile_fail/control PROPERTIES LABELS unit)
