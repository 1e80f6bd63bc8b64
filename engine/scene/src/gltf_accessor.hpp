#pragma once
// Bounds-checked reading of glTF accessors into flat float or index arrays. Internal to
// the scene module's loader.

#include <cstdint>
#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace kmr::scene::detail {

/// Reads accessor `index` as `components` floats per element (integer types are
/// converted, normalised ones mapped to [0, 1] or [-1, 1]); sparse accessors are applied.
/// `where` names the referring element for messages ("mesh 3 primitive 0 POSITION").
/// Throws kmr::InputError("<file>: <where>: ...") for any index or byte range that does
/// not fit, or an element type that does not have `components` components.
std::vector<float> read_float_accessor(const tinygltf::Model& model, int index, int components, const std::string& file,
                                       const std::string& where);

/// Reads a scalar unsigned-integer accessor (UNSIGNED_BYTE/SHORT/INT) as uint32 indices.
std::vector<uint32_t> read_index_accessor(const tinygltf::Model& model, int index, const std::string& file,
                                          const std::string& where);

} // namespace kmr::scene::detail
