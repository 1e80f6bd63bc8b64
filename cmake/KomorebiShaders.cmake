# komorebi_add_shaders(TARGET name SOURCES a.comp b.vert ... INCLUDE_DIRS dir ...)
# Compiles GLSL to SPIR-V at build time with glslangValidator. A broken shader fails the
# build and glslang prints its file and line. Outputs land in ${PROJECT_BINARY_DIR}/shaders
# as <name>.spv (for example sun_kernel_brute.comp.spv); the depfile makes edits of an
# #include rebuild every shader that uses it.
function(komorebi_add_shaders)
  cmake_parse_arguments(ARG "" "TARGET" "SOURCES;INCLUDE_DIRS" ${ARGN})
  set(out_dir ${PROJECT_BINARY_DIR}/shaders)
  file(MAKE_DIRECTORY ${out_dir})
  set(include_flags)
  foreach(dir IN LISTS ARG_INCLUDE_DIRS)
    list(APPEND include_flags -I${dir})
  endforeach()
  set(outputs)
  foreach(src IN LISTS ARG_SOURCES)
    get_filename_component(abs ${src} ABSOLUTE)
    get_filename_component(name ${src} NAME)
    set(spv ${out_dir}/${name}.spv)
    add_custom_command(
      OUTPUT ${spv}
      COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -g -Os ${include_flags}
              --depfile ${spv}.d -o ${spv} ${abs}
      DEPENDS ${abs}
      DEPFILE ${spv}.d
      COMMENT "glslang ${name}"
      VERBATIM)
    list(APPEND outputs ${spv})
  endforeach()
  add_custom_target(${ARG_TARGET} ALL DEPENDS ${outputs})
endfunction()
