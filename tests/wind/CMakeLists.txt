# Wind: the CPU side (settings -> WindGpu, time wrapping) without a device, and the GPU
# side, wind.glsl itself evaluated by a tiny compute shader plus still/moving frame checks.
komorebi_add_test(NAME wind_unit_tests SOURCES wind_settings_test.cpp LIBS komorebi::harness LABELS unit)

komorebi_add_shaders(TARGET wind_test_shaders SOURCES shaders/wind_eval.comp
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders/common ${PROJECT_SOURCE_DIR}/engine/komorebi/include)
komorebi_add_test(NAME wind_vk_tests SOURCES wind_shader_test.cpp still_frames_test.cpp
  LIBS komorebi::harness komorebi::scene LABELS vk)
add_dependencies(wind_vk_tests wind_test_shaders)
