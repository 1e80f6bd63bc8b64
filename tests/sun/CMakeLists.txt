komorebi_add_test(NAME komorebi_sun_tests
  SOURCES frame_test.cpp shape_test.cpp image_shape_test.cpp separable_test.cpp spans_test.cpp solar_position_test.cpp
  LIBS komorebi::sun komorebi::harness komorebi::oiio
  LABELS unit)
