komorebi_add_test(NAME komorebi_unit_tests SOURCES light_space_test.cpp
  LIBS komorebi::core LABELS unit)
komorebi_add_test(NAME komorebi_physics_tests SOURCES open_sky_test.cpp pinhole_test.cpp orientation_test.cpp
  methods_test.cpp separable_test.cpp layered_test.cpp LIBS komorebi::core komorebi::reference LABELS vk)
