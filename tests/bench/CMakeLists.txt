# The benchmark's smoke test (label bench): komorebi-bench --quick with validation and
# synchronization validation on, then a check that its outputs exist and are well formed
# and that every method's error stays inside its documented bound. It asserts no timings.
if(TARGET komorebi-bench)
  find_program(KOMOREBI_CHECK_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT KOMOREBI_CHECK_PYTHON)
    set(KOMOREBI_CHECK_PYTHON python3)
  endif()
  set(out ${CMAKE_CURRENT_BINARY_DIR}/bench-quick)
  add_test(NAME bench.quick_smoke
    COMMAND bash -c "rm -rf '${out}' && '$<TARGET_FILE:komorebi-bench>' --quick --out '${out}' --require-clean-validation && '${KOMOREBI_CHECK_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/check_outputs.py' '${out}' '${PROJECT_SOURCE_DIR}/benchmarks/error_bounds.json'")
  set_tests_properties(bench.quick_smoke PROPERTIES LABELS bench TIMEOUT 900
    ENVIRONMENT "KOMOREBI_VALIDATION=sync")
endif()
