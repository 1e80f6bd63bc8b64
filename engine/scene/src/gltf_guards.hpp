#pragma once
// Checks around tinygltf 2.7.0 (Debian 12) where it trusts a size from the file; each was
// found by fuzz_gltf_load. Internal to the scene module's loader.

#include <string>
#include <tiny_gltf.h>
#include <vector>

namespace kmr::scene::detail {

/// tinygltf's LoadBinaryFromFile with the GLB container's chunk lengths checked first:
/// tinygltf accepts a BIN chunk that fits the file only without its own 8-byte header and
/// copies past the end of the data. On failure returns false with `err` set.
bool load_glb(tinygltf::TinyGLTF& gltf, tinygltf::Model& model, std::string& err, std::string& warn,
              const std::string& path);

/// "" when image `image`'s bufferView (if any) lies inside its buffer, else what is wrong:
/// tinygltf hands the view to the image decoder unchecked. For the image-loader callback,
/// where `model` is being parsed (its buffers and views are already read).
std::string image_view_error(const tinygltf::Model& model, const tinygltf::Image& image);

/// A tinygltf ReadWholeFile callback for buffer and image URIs that refuses what is not a
/// regular file: on a directory tinygltf's own asks for a 9.2e18-byte vector.
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data);

} // namespace kmr::scene::detail
