komorebi_add_test(NAME komorebi_scene_tests
  SOURCES gltf_load_test.cpp gltf_roundtrip_test.cpp procedural_test.cpp canopy_test.cpp forest_test.cpp
          ground_test.cpp derived_wind_test.cpp
  LIBS komorebi::scene
  LABELS unit)

# Sprig-card trees; their zenith gap fraction is measured with the Embree reference.
komorebi_add_test(NAME komorebi_card_tree_tests
  SOURCES card_tree_test.cpp
  LIBS komorebi::scene komorebi::reference
  LABELS unit)
