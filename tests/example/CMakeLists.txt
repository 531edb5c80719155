# The paper scene program, run as a user would (label example). Needs the examples built.
if(TARGET acto_paper_scene)
  acto_test(test_paper_scene LABEL example SOURCES test_paper_scene.cpp)
  target_compile_definitions(test_paper_scene PRIVATE ACTO_PAPER_SCENE_EXE="$<TARGET_FILE:acto_paper_scene>"
                                                      ACTO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(test_paper_scene acto_paper_scene)
endif()

include(cli.cmake)  # the programs' command lines: --help, bad flags and values

# The gallery's programs at reduced size (label example): each one's JSON against its page's physics.
if(TARGET acto_aster AND TARGET acto_contractile_network_2d AND TARGET acto_gliding_assay AND TARGET acto_clamped_filament)
  find_package(nlohmann_json 3 REQUIRED)
  acto_test(test_gallery LABEL example SOURCES test_gallery.cpp)
  target_link_libraries(test_gallery PRIVATE nlohmann_json::nlohmann_json)
  target_compile_definitions(test_gallery PRIVATE ACTO_GALLERY_DIR="$<TARGET_FILE_DIR:acto_aster>"
                                                  ACTO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(test_gallery acto_aster acto_contractile_network_2d acto_gliding_assay acto_clamped_filament)
  set(_p acto_gliding_assay)
  acto_cli_help(${_p} "--density REAL|[default: 400]|--loads X1,X2,...")
  acto_cli_refused(gliding_assay_side ${_p} "--side|3" "--side: too small for filaments of --length gliding at v0 for --time")
  acto_cli_refused(gliding_assay_loads ${_p} "--loads|1,-2" "--loads = 1,-2 holds -2, out of range")
  acto_cli_refused(gliding_assay_filaments ${_p} "--filaments|2|--loads|0,1,2" "--filaments: expected at least one filament per load")
  acto_cli_help(acto_contractile_network_2d "--motor-speed REAL|0: passive hands, the control|--end-dwelling")
  acto_cli_refused(contractile_network_2d_speed acto_contractile_network_2d "--motor-speed|-1" "--motor-speed = -1 is out of range")
  acto_cli_help(acto_aster "--complexes INT|--radius REAL")
  acto_cli_refused(aster_radius acto_aster "--radius|0.5" "fiber length (µm) = 2 is out of range")
  acto_cli_help(acto_clamped_filament "--forces X1,X2,...|--per-force INT")
  acto_cli_refused(clamped_filament_per_force acto_clamped_filament "--per-force|1" "--per-force = 1 is out of range")
endif()
