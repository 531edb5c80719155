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
