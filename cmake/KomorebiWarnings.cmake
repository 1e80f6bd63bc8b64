# komorebi_warnings(target): the project's warning set, applied to its own targets only.
function(komorebi_warnings target)
  # -Wno-restrict: GCC 12 false positives inside std::string concatenation (GCC bug 105329).
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-restrict
    -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion -Wno-missing-field-initializers)
endfunction()
