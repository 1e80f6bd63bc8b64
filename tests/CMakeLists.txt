include(GoogleTest)

# komorebi_add_test(NAME name SOURCES ... LIBS ... LABELS unit|vk|golden|stress|bench)
# One gtest executable per call; every gtest case becomes a ctest test carrying LABELS.
# GPU tiers (vk, golden, stress) run with validation and synchronization validation on,
# and each test asserts that the messenger counted zero messages.
function(komorebi_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  komorebi_warnings(${ARG_NAME})
  # Paths are compiled in; GPU tests force synchronization validation in their fixture
  # (tests/common/gpu_test.hpp) unless KOMOREBI_VALIDATION says otherwise.
  target_compile_definitions(${ARG_NAME} PRIVATE
    KOMOREBI_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
    KOMOREBI_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${ARG_NAME}
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()


file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
