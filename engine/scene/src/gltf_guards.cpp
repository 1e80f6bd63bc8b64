// tinygltf 2.7.0 trusts sizes from the file in three places; each check below was found by
// fuzz_gltf_load (an ASan report or std::bad_alloc instead of a message).

#include "gltf_guards.hpp"

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

namespace kmr::scene::detail {
namespace {

/// Reads a little-endian uint32 at `p`.
uint64_t read_u32(const unsigned char* p) {
    return uint64_t(p[0]) | uint64_t(p[1]) << 8 | uint64_t(p[2]) << 16 | uint64_t(p[3]) << 24;
}

/// Checks the GLB container's chunk lengths that tinygltf 2.7.0 gets wrong: it compares the
/// BIN chunk's length with the file's without counting the chunk's own 8-byte header, then
/// copies up to 8 bytes past the end of the data (found by fuzz_gltf_load). Returns "" when
/// fine or when tinygltf's own checks cover what is wrong.
std::string glb_layout_error(const std::vector<unsigned char>& bytes) {
    if (bytes.size() < 20) return "";
    const uint64_t end = std::min<uint64_t>(read_u32(&bytes[8]), bytes.size());
    const uint64_t json_end = 20 + read_u32(&bytes[12]);
    if (json_end + 8 > end) return ""; // no BIN chunk header
    const uint64_t bin_end = json_end + 8 + read_u32(&bytes[json_end]);
    if (bin_end > end)
        return "BIN chunk of " + std::to_string(bin_end - json_end - 8) + " bytes ends at byte " +
               std::to_string(bin_end) + ", past the end of the data (" + std::to_string(end) + " bytes)";
    return "";
}

} // namespace

bool load_glb(tinygltf::TinyGLTF& gltf, tinygltf::Model& model, std::string& err, std::string& warn,
              const std::string& path) {
    std::error_code ec;
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > std::numeric_limits<uint32_t>::max()) {
        err = "GLB data exceeds 4 GB"; // tinygltf takes the size as uint32
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    const std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)), {});
    if (in.bad()) {
        err = "cannot be read";
        return false;
    }
    err = glb_layout_error(bytes);
    if (!err.empty()) return false;
    const std::string base_dir = std::filesystem::path(path).parent_path().string();
    return gltf.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()),
                                     base_dir);
}

// A GLB whose image view ran 17 bytes past the BIN chunk: a heap overflow in stb_image.
std::string image_view_error(const tinygltf::Model& model, const tinygltf::Image& image) {
    if (image.bufferView < 0) return ""; // a file or data URI: tinygltf owns exact bytes
    const tinygltf::BufferView& view = model.bufferViews.at(size_t(image.bufferView));
    const size_t buffer_size = model.buffers.at(size_t(view.buffer)).data.size();
    if (view.byteOffset <= buffer_size && view.byteLength <= buffer_size - view.byteOffset) return "";
    return "bufferView " + std::to_string(image.bufferView) + " (bytes " + std::to_string(view.byteOffset) + " + " +
           std::to_string(view.byteLength) + ") extends past the end of buffer " + std::to_string(view.buffer) + " (" +
           std::to_string(buffer_size) + " bytes)";
}

// A buffer with "uri": "/": tinygltf's reader sized the directory at 9.2e18 bytes.
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* /*user_data*/) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        if (err) *err += "not a regular file"; // tinygltf prefixes "File read error : PATH : "
        return false;
    }
    std::ifstream in(path, std::ios::binary);
    out->assign(std::istreambuf_iterator<char>(in), {});
    if (in.bad()) {
        if (err) *err += "cannot be read";
        return false;
    }
    return true;
}

} // namespace kmr::scene::detail
