komorebi_add_test(NAME komorebi_reference_tests
  SOURCES materials_test.cpp ground_map_test.cpp pinhole_test.cpp
  LIBS komorebi::reference komorebi::sun komorebi::harness
  LABELS unit)
