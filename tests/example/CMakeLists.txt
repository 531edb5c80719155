# The paper scene program, run as a user would (label example). Needs the examples built.
if(TARGET acto_paper_scene)
  acto_test(test_paper_scene LABEL example SOURCES test_paper_scene.cpp)
  target_compile_definitions(test_paper_scene PRIVATE ACTO_PAPER_SCENE_EXE="$<TARGET_FILE:acto_paper_scene>"
                                                      ACTO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(test_paper_scene acto_paper_scene)
endif()

include(cli.cmake)  # the programs' command lines: --help, bad flags and values
