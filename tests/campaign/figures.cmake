# Tests of the campaign figures (label campaign; docs/campaigns.md), included from this folder's
# CMakeLists.txt: acto_draw_graph on a snapshot fixture, and scripts/plot_campaign.py on a
# synthetic campaign in acto_campaign's formats (make_figure_fixture.py). Both need Debian's
# /usr/bin/python3 with matplotlib, numpy and scipy (scripts/install-deps.sh), and the tools.
set(_acto_figures_python /usr/bin/python3)
execute_process(COMMAND ${_acto_figures_python} -c "import matplotlib, numpy, scipy"
                RESULT_VARIABLE _acto_figures_python_status OUTPUT_QUIET ERROR_QUIET)
if(NOT ACTO_BUILD_TOOLS)
  message(STATUS "acto: campaign figure tests need the tools (ACTO_BUILD_TOOLS)")
elseif(NOT _acto_figures_python_status EQUAL 0)
  message(STATUS "acto: campaign figure tests skipped: no ${_acto_figures_python} with matplotlib, numpy and scipy")
else()
  set(_acto_figures_check ${CMAKE_CURRENT_LIST_DIR}/check_figures.py)
  set(_acto_snapshot ${PROJECT_SOURCE_DIR}/tests/graph/fixtures/snapshot_a_vertices.csv)
  add_test(NAME campaign/draw_graph
           COMMAND ${_acto_figures_python} ${_acto_figures_check} draw-graph $<TARGET_FILE:acto_draw_graph> ${_acto_snapshot}
                   ${PROJECT_SOURCE_DIR}/tests/graph/fixtures/expected.csv ${CMAKE_CURRENT_BINARY_DIR}/draw_graph)
  add_test(NAME campaign/plot_campaign
           COMMAND ${_acto_figures_python} ${_acto_figures_check} plot ${PROJECT_SOURCE_DIR}/scripts/plot_campaign.py
                   $<TARGET_FILE:acto_draw_graph> ${_acto_snapshot} ${CMAKE_CURRENT_BINARY_DIR}/plot_campaign)
  # Bad input: no output asked for, an unreadable snapshot, an out-of-range flag (exit 2, named).
  set(_acto_cli ${PROJECT_SOURCE_DIR}/tests/example/check_cli.cmake)
  add_test(NAME campaign/draw_graph_no_output
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:acto_draw_graph> "-DARGS=${_acto_snapshot}" -DSTATUS=2
                   "-DSTDERR=nothing to write: give --svg, --layout or --edge-list" -P ${_acto_cli})
  add_test(NAME campaign/draw_graph_missing_file
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:acto_draw_graph> "-DARGS=--svg|g.svg|no-such-file.csv" -DSTATUS=2
                   "-DSTDERR=no-such-file.csv" -P ${_acto_cli})
  add_test(NAME campaign/draw_graph_bad_cutoff
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:acto_draw_graph> "-DARGS=--cutoff|-1|--svg|g.svg|${_acto_snapshot}"
                   -DSTATUS=2 "-DSTDERR=--cutoff = -1 is out of range" -P ${_acto_cli})
  set_tests_properties(campaign/draw_graph campaign/plot_campaign campaign/draw_graph_no_output campaign/draw_graph_missing_file
                       campaign/draw_graph_bad_cutoff PROPERTIES LABELS campaign)
endif()
