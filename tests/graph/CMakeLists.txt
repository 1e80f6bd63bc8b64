komorebi_add_test(NAME graph_unit_tests
  SOURCES culling_order_test.cpp barriers_test.cpp aliasing_test.cpp errors_test.cpp dump_test.cpp traffic_test.cpp
  LIBS komorebi::graph_core LABELS unit)

# GPU tests of the executor; their tiny shaders are compiled at build time and loaded
# from ${PROJECT_BINARY_DIR}/shaders.
komorebi_add_shaders(TARGET graph_test_shaders
  SOURCES shaders/graph_transform.comp shaders/graph_invert_red.comp
          shaders/graph_triangle.vert shaders/graph_triangle.frag)
komorebi_add_test(NAME graph_vk_tests SOURCES executor_test.cpp LIBS komorebi::graph LABELS vk)
add_dependencies(graph_vk_tests graph_test_shaders)
target_compile_definitions(graph_vk_tests PRIVATE KMR_GRAPH_SHADER_DIR="${PROJECT_BINARY_DIR}/shaders")
