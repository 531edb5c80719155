# acto_app_support: the headers acto's own programs share (command line, progress line, output
# checks). Not part of the installed library, which never depends on CLI11.
find_package(CLI11 2.1 CONFIG REQUIRED)
add_library(acto_app_support INTERFACE)
target_include_directories(acto_app_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(acto_app_support INTERFACE acto::acto CLI11::CLI11)
