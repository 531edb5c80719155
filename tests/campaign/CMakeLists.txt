# acto_campaign as a user runs it (label campaign): plan, run (jobs, array tasks, killed and failed
# runs, corrupt checkpoints), status, and collect against numpy/scipy (fixtures/make_collect_fixture.py).
if(TARGET acto_campaign AND TARGET acto_paper_scene)
  acto_test_folder(campaign)
  target_compile_definitions(test_campaign PRIVATE ACTO_CAMPAIGN_EXE="$<TARGET_FILE:acto_campaign>"
                                                   ACTO_PAPER_SCENE_EXE="$<TARGET_FILE:acto_paper_scene>"
                                                   ACTO_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures"
                                                   ACTO_WORK_DIR="${CMAKE_CURRENT_BINARY_DIR}")
  add_dependencies(test_campaign acto_campaign acto_paper_scene)
endif()
# The campaign figures' tests (acto_draw_graph, scripts/plot_campaign.py), kept in figures.cmake.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/figures.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/figures.cmake)
endif()
# The Snakemake workflow gives the same files as acto_campaign run (where snakemake is installed).
find_program(ACTO_SNAKEMAKE snakemake)
if(ACTO_SNAKEMAKE AND TARGET acto_campaign AND TARGET acto_paper_scene)
  add_test(NAME campaign/snakemake_same_files
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/snakemake_same.sh $<TARGET_FILE:acto_campaign> $<TARGET_FILE:acto_paper_scene>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/snakemake)
  set_tests_properties(campaign/snakemake_same_files PROPERTIES LABELS campaign TIMEOUT 600)
endif()
