# Command-line tools, built by default.
file(GLOB _tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_tool_sources})
  get_filename_component(name ${src} NAME_WE)
  acto_program(${name} ${src})
  target_link_libraries(${name} PRIVATE acto_app_support)
endforeach()
