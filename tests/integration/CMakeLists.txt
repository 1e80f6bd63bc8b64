# Both integration samples run to completion with validation silent, and produce the
# same picture (the graph path and the host-command-buffer path run the same passes).
add_test(NAME integration.inside_the_render_graph
  COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/komorebi-integration-graph --out ${CMAKE_CURRENT_BINARY_DIR}/graph.png)
add_test(NAME integration.host_command_buffers
  COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/komorebi-integration-host --out ${CMAKE_CURRENT_BINARY_DIR}/host.png)
# (d) in a host's frame: render passes around record_view, validation silent, the mask in the
# lit picture (the view under the maple part sun, part shade).
add_test(NAME integration.in_the_hosts_frame
  COMMAND ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/komorebi-integration-frame --out ${CMAKE_CURRENT_BINARY_DIR}/frame.png)
set_tests_properties(integration.in_the_hosts_frame PROPERTIES LABELS vk TIMEOUT 300
  PASS_REGULAR_EXPRESSION "host validation messages 0")
add_test(NAME integration.both_paths_agree
  COMMAND ${CMAKE_COMMAND} -E compare_files ${CMAKE_CURRENT_BINARY_DIR}/graph.png ${CMAKE_CURRENT_BINARY_DIR}/host.png)
set_tests_properties(integration.inside_the_render_graph PROPERTIES LABELS vk TIMEOUT 300
  ENVIRONMENT "KOMOREBI_VALIDATION=sync" FIXTURES_SETUP integration_pictures
  PASS_REGULAR_EXPRESSION "validation messages 0")
set_tests_properties(integration.host_command_buffers PROPERTIES LABELS vk TIMEOUT 300
  FIXTURES_SETUP integration_pictures PASS_REGULAR_EXPRESSION "host validation messages 0")
set_tests_properties(integration.both_paths_agree PROPERTIES LABELS vk FIXTURES_REQUIRED integration_pictures)
