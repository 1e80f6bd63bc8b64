#pragma once
// Checks of the sizes an image file's header declares, made before the file reaches a
// decoder that would trust them (private to the harness).

#include <string>

namespace kmr::detail {

/// Refuses a PNG or OpenEXR file whose header declares more bytes than it holds, or that
/// OpenEXR would parse differently than its declared sizes say. Throws kmr::InputError
/// starting with `what`; other formats pass unchecked.
void check_declared_sizes(const std::string& path, const std::string& what);

} // namespace kmr::detail
