# komorebi-walkthrough: its parts without a device (unit), and the program itself run
# headless, under Xvfb and with bad arguments.
komorebi_add_test(NAME walkthrough_unit_tests SOURCES walkthrough_unit_test.cpp
  LIBS komorebi_walkthrough komorebi::scene komorebi::oiio LABELS unit)

set(script ${CMAKE_CURRENT_SOURCE_DIR}/walkthrough_test.sh)
foreach(case headless still window args)
  add_test(NAME walkthrough.${case} COMMAND bash ${script} ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${case})
  set_tests_properties(walkthrough.${case} PROPERTIES LABELS vk TIMEOUT 600 SKIP_RETURN_CODE 77
    ENVIRONMENT "KOMOREBI_VALIDATION=sync")
endforeach()
set_tests_properties(walkthrough.args PROPERTIES LABELS unit)
