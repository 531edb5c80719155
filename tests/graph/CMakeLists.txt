# Graph analytics tests (label graph). Two executables: Boost/Eigen TUs compile slowly.
acto_test(test_graph LABEL graph SOURCES
  test_small_graphs.cpp test_fixtures.cpp test_proximity_graph.cpp test_bgl_interop.cpp
  test_betweenness_centrality.cpp test_betweenness_sampling.cpp test_order_parameters.cpp)
if(ACTO_BUILD_TOOLS)
  acto_test(test_order_parameters_tool LABEL graph SOURCES test_order_parameters_tool.cpp test_cytosim_order_parameters.cpp)
  target_compile_definitions(test_order_parameters_tool PRIVATE
    ACTO_ORDER_PARAMETERS_EXE="$<TARGET_FILE:acto_order_parameters>")
  add_dependencies(test_order_parameters_tool acto_order_parameters)
endif()
