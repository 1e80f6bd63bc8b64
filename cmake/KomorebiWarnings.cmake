# komorebi_warnings(target): the project's warning set, applied to its own targets only.
function(komorebi_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)
endfunction()
