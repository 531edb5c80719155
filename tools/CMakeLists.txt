# Command-line tools, built by default.
file(GLOB _tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${_tool_sources})
  get_filename_component(name ${src} NAME_WE)
  acto_program(${name} ${src})
  target_link_libraries(${name} PRIVATE acto_app_support)
endforeach()

# acto_draw_graph (the paper's Fig. 4, docs/campaigns.md): the glob above builds it while it takes
# every *.cpp; declared here otherwise, so that the program stays whatever the glob becomes.
if(NOT TARGET acto_draw_graph)
  acto_program(acto_draw_graph ${CMAKE_CURRENT_SOURCE_DIR}/acto_draw_graph.cpp)
  target_link_libraries(acto_draw_graph PRIVATE acto_app_support)
endif()

# acto_campaign (tools/campaign/): plans, runs (acto_paper_scene as child processes), follows and
# summarises campaigns; its campaign files are JSON (Debian's nlohmann-json3-dev).
find_package(nlohmann_json 3 REQUIRED)
acto_program(acto_campaign ${CMAKE_CURRENT_SOURCE_DIR}/campaign/acto_campaign.cpp)
target_link_libraries(acto_campaign PRIVATE acto_app_support nlohmann_json::nlohmann_json)
if(TARGET acto_paper_scene)  # its default program when none lies beside it (the build tree)
  target_compile_definitions(acto_campaign PRIVATE ACTO_CAMPAIGN_PAPER_SCENE="$<TARGET_FILE:acto_paper_scene>")
endif()
