# libFuzzer targets for the file loaders: glTF scenes (kmr::scene::load_gltf) and sun images
# (kmr::sun::Shape::create through OpenImageIO). Built only by clang with -DKOMOREBI_FUZZ=ON,
# which scripts/sanitize.sh and scripts/fuzz.sh set together with ASan + UBSan for the whole
# build; the main g++ build skips this folder. Seed corpus: corpus/<target>/ plus the files
# the loaders' own tests use (tests/data, samples/assets), not copied.
option(KOMOREBI_FUZZ "Build the libFuzzer targets (clang only)" OFF)
if(NOT KOMOREBI_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "KOMOREBI_FUZZ needs clang (libFuzzer): CXX=clang++ cmake ...")
endif()

set(seeds_gltf_load ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf_load ${PROJECT_SOURCE_DIR}/tests/data)
set(seeds_sun_image ${CMAKE_CURRENT_SOURCE_DIR}/corpus/sun_image ${PROJECT_SOURCE_DIR}/tests/data
  ${PROJECT_SOURCE_DIR}/samples/assets)
foreach(target gltf_load sun_image)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  komorebi_warnings(fuzz_${target})
  # CI replays the seed corpus once (-runs=0: every file, no mutation).
  add_test(NAME fuzz.${target}.corpus
    COMMAND fuzz_${target} -runs=0 ${seeds_${target}})
  set_tests_properties(fuzz.${target}.corpus PROPERTIES LABELS "unit;fuzz" TIMEOUT 300)
endforeach()
target_link_libraries(fuzz_gltf_load PRIVATE komorebi::scene)
target_link_libraries(fuzz_sun_image PRIVATE komorebi::sun komorebi::harness)
