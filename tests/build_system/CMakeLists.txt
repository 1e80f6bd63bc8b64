add_test(NAME build_system.broken_shader_fails_with_file_and_line
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/broken_shader_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(build_system.broken_shader_fails_with_file_and_line PROPERTIES LABELS unit TIMEOUT 120)
add_test(NAME build_system.include_order_is_the_folders_order
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/include_order_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(build_system.include_order_is_the_folders_order PROPERTIES LABELS unit TIMEOUT 60)
