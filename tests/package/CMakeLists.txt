# find_package(komorebi) from an installed tree, built by a consumer outside the tree.
add_test(NAME package.consumer_builds_against_the_installed_tree
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(package.consumer_builds_against_the_installed_tree PROPERTIES LABELS unit TIMEOUT 300)
