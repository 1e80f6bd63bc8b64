komorebi_add_test(NAME komorebi_scene_tests
  SOURCES gltf_load_test.cpp gltf_roundtrip_test.cpp procedural_test.cpp canopy_test.cpp forest_test.cpp
          ground_test.cpp
  LIBS komorebi::scene
  LABELS unit)
