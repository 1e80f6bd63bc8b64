komorebi_add_test(NAME graph_unit_tests
  SOURCES culling_order_test.cpp barriers_test.cpp aliasing_test.cpp errors_test.cpp dump_test.cpp
  LIBS komorebi::graph_core LABELS unit)
