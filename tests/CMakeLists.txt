find_package(GTest REQUIRED)
include(GoogleTest)

# komorebi_add_test(NAME name SOURCES ... LIBS ... LABELS unit|vk|golden|stress|bench)
# One gtest executable per call; every gtest case becomes a ctest test carrying LABELS.
# GPU tiers (vk, golden, stress) run with validation and synchronization validation forced
# on (KOMOREBI_VALIDATION=sync), and the tests assert that the messenger counted zero.
function(komorebi_add_test)
  cmake_parse_arguments(ARG "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  add_executable(${ARG_NAME} ${ARG_SOURCES})
  target_link_libraries(${ARG_NAME} PRIVATE GTest::gtest GTest::gtest_main ${ARG_LIBS})
  target_include_directories(${ARG_NAME} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../common)
  komorebi_warnings(${ARG_NAME})
  set(env "KOMOREBI_TEST_DATA=${PROJECT_SOURCE_DIR}/tests/data")
  if(NOT "unit" IN_LIST ARG_LABELS)
    list(APPEND env "KOMOREBI_VALIDATION=sync" "VK_DRIVER_FILES=${KOMOREBI_ICD}" "XDG_RUNTIME_DIR=/tmp")
  endif()
  gtest_discover_tests(${ARG_NAME}
    PROPERTIES LABELS "${ARG_LABELS}" ENVIRONMENT "${env}" TIMEOUT ${ARG_TIMEOUT}
    DISCOVERY_TIMEOUT 60)
endfunction()

# Tests run on lavapipe unless the caller points VK_DRIVER_FILES elsewhere.
set(KOMOREBI_ICD "/usr/share/vulkan/icd.d/lvp_icd.x86_64.json" CACHE STRING "Vulkan ICD JSON the GPU tests use")

file(GLOB test_dirs LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS test_dirs)
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
