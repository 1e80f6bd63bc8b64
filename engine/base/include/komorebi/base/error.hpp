#pragma once
// The two kinds of failure the module reports. Programs map InputError to exit code 2
// (bad arguments or input files) and RuntimeError to exit code 1 (a failure while running,
// for example a Vulkan call). Messages always name the parameter, file or call at fault.

#include <stdexcept>
#include <string>

namespace kmr {

/// A user-supplied value or file is invalid. The message names it and says what is allowed.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Something failed at run time although the input was valid (device lost, out of memory).
struct RuntimeError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

} // namespace kmr
