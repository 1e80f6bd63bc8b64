# komorebi-render's command-line contract, run as a program (label vk: it renders).
add_test(NAME cli.render_contract
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh ${CMAKE_RUNTIME_OUTPUT_DIRECTORY} ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.render_contract PROPERTIES LABELS vk TIMEOUT 600)

# The walkthrough in a real window under Xvfb: frames, a resize that recreates the
# swapchain, and no validation message.
find_program(XVFB_RUN xvfb-run)
if(XVFB_RUN)
  add_test(NAME window.walkthrough_under_xvfb
    COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24"
            ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/komorebi-walkthrough --frames 6 --size 320x180
            --resize-at 2:300x200 --require-clean-validation)
  set_tests_properties(window.walkthrough_under_xvfb PROPERTIES LABELS vk TIMEOUT 300
    ENVIRONMENT "KOMOREBI_VALIDATION=sync"
    PASS_REGULAR_EXPRESSION "swapchain generations [2-9], validation messages 0")
endif()
