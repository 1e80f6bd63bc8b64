# Numerical stress (issue 5), label `stress`: sun directions, radii and kernel radii at their
# limits, map sizes from 1x1 to the device's maximum, geometry far from the origin, degenerate
# and huge, and a 10 000-frame soak. Every GPU test runs under synchronization validation
# (kmr::test::GpuTest) and asserts zero messages; the soak runs once more without it, for
# resident memory alone.
komorebi_add_test(NAME stress_tests
  SOURCES sun_extremes_test.cpp map_sizes_test.cpp geometry_test.cpp
  LIBS komorebi::harness LABELS stress TIMEOUT 900)
komorebi_add_test(NAME stress_soak_tests SOURCES soak_test.cpp LIBS komorebi::harness LABELS stress TIMEOUT 600)
# The same soak without the validation layers, whose own bookkeeping grows: resident memory
# must stay flat (5000 frames).
add_test(NAME stress.soak_without_validation
  COMMAND stress_soak_tests --gtest_filter=GpuTest.TenThousandFramesGrowNothing)
set_tests_properties(stress.soak_without_validation PROPERTIES LABELS stress TIMEOUT 600
  ENVIRONMENT "KOMOREBI_VALIDATION=off;KOMOREBI_SOAK_FRAMES=5000;XDG_RUNTIME_DIR=/tmp")

# Stress cases that live with the code they test, run again under this label so `ctest -L
# stress` is the whole list: SAT box sums at 4096^2 (random, all open, all opaque) against
# exact CPU sums, and the wind phase 30 simulated days in.
add_test(NAME stress.sat_precision_4096
  COMMAND komorebi_accuracy_tests --gtest_filter=GpuTest.SatBoxSumsAreExactAt4096)
add_test(NAME stress.wind_after_30_days
  COMMAND wind_vk_tests --gtest_filter=WindShader.ThirtyDaysLaterAsSmoothAsAtTheStart)
set_tests_properties(stress.sat_precision_4096 stress.wind_after_30_days PROPERTIES LABELS stress TIMEOUT 600)

# The walkthrough's headless mode for 300 frames (small: 64x36 view, 32-sample ground map, the
# sat kernel, so a frame costs ~0.1 s) under synchronization validation: it prints
# the count and exits 1 on any message (--require-clean-validation).
if(TARGET komorebi-walkthrough)
  add_test(NAME stress.walkthrough_soak
    COMMAND komorebi-walkthrough --headless --frames 300 --size 64x36 --wind 1.5 --ground-map 32 --method sat
            --out ${CMAKE_CURRENT_BINARY_DIR}/walkthrough_soak --require-clean-validation)
  set_tests_properties(stress.walkthrough_soak PROPERTIES LABELS stress TIMEOUT 600
    ENVIRONMENT "KOMOREBI_VALIDATION=sync;XDG_RUNTIME_DIR=/tmp"
    PASS_REGULAR_EXPRESSION "frames 300, validation messages 0")
endif()
