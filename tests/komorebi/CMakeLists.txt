komorebi_add_test(NAME komorebi_unit_tests SOURCES light_space_test.cpp choose_method_test.cpp frame_plan_test.cpp lods_test.cpp
  LIBS komorebi::harness LABELS unit)
komorebi_add_test(NAME komorebi_physics_tests SOURCES open_sky_test.cpp pinhole_test.cpp orientation_test.cpp
  methods_test.cpp separable_test.cpp layered_test.cpp LIBS komorebi::harness komorebi::reference LABELS vk)

# Accuracy against the Embree reference, SAT precision at 4096², materials and sun-direction
# edge cases through the GPU path. The SAT test gathers box sums with a tiny shader of its own;
# forward_cascades.frag builds the public cascade include as a host's forward shader would.
komorebi_add_shaders(TARGET komorebi_accuracy_test_shaders SOURCES shaders/sat_gather_boxes.comp
  shaders/forward_cascades.frag
  INCLUDE_DIRS ${PROJECT_SOURCE_DIR}/shaders ${PROJECT_SOURCE_DIR}/shaders/common ${PROJECT_SOURCE_DIR}/engine/komorebi/include)
komorebi_add_test(NAME komorebi_accuracy_tests
  SOURCES accuracy_test.cpp sat_precision_test.cpp materials_test.cpp instancing_test.cpp card_lod_test.cpp
  LIBS komorebi::harness komorebi::reference LABELS vk)
add_dependencies(komorebi_accuracy_tests komorebi_accuracy_test_shaders)
komorebi_add_test(NAME komorebi_receiver_tests SOURCES off_ground_test.cpp off_ground_methods_test.cpp view_visibility_test.cpp level_reuse_test.cpp level_cache_test.cpp stable_cascades_test.cpp wind_truth_test.cpp host_shadows_test.cpp record_view_test.cpp skip_test.cpp reuse_test.cpp
  view_tiles_test.cpp clocked_passes_test.cpp
  LIBS komorebi::harness komorebi::reference komorebi_samples_common LABELS vk)
# The procedural crowns against real ones: gap fraction seen from the sun, and the sun images
# under the maple against the pinhole law (gap distances ray cast on the CPU).
komorebi_add_test(NAME komorebi_crown_tests SOURCES crown_test.cpp LIBS komorebi::harness LABELS vk)
