// Decoders that trust a header's sizes turn a file of a few hundred bytes into gigabytes of
// touched memory (each case below was found by fuzz_sun_image). Walking the header first, the
// way the decoder will, and refusing what does not fit keeps a bad file a clear error.

#include "header_checks.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <vector>

namespace kmr::detail {
namespace {

using Bytes = std::vector<char>;

/// libpng allocates and fills a chunk at its declared length: a 234-byte file whose tEXt
/// chunk declared 2 GB touched 2 GB. Chunk lengths past the end of file are refused.
void check_png_chunks(const Bytes& bytes, const std::string& what) {
    size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const auto* b = reinterpret_cast<const uint8_t*>(&bytes[at]);
        const uint32_t length = uint32_t(b[0]) << 24 | uint32_t(b[1]) << 16 | uint32_t(b[2]) << 8 | b[3];
        const std::string type(&bytes[at + 4], 4);
        if (length > bytes.size() - at - 8)
            throw InputError(what + "PNG chunk '" + type + "' claims " + std::to_string(length) +
                             " bytes, the file has " + std::to_string(bytes.size() - at - 8) + " left");
        if (type == "IEND") return;
        at += 12 + size_t(length);
    }
}

/// OpenEXR 3.1's header parse, walked without allocating. OpenEXR allocates and fills each
/// attribute at the size the file declares (a 403-byte file: 2 GB), and for most types reads
/// the type's own size, not the declared one: where the two differ, or where a name runs past
/// the length OpenEXR reads, it goes on from another byte than the declared sizes say and
/// meets sizes this walk never saw (a 1.2 GB and a 1.9 GB allocation from files under 1 kB).
/// So the declared sizes must match what OpenEXR will read, and fit the file.
class ExrHeaderWalk {
  public:
    ExrHeaderWalk(const Bytes& bytes, const std::string& what)
        : bytes_(bytes), what_(what),
          // Names: at most 31 characters, 255 with the long-names bit (version bit 10).
          max_name_((uint8_t(bytes[5]) & 0x04) != 0 ? 255 : 31) {}

    void walk() {
        const bool multipart = (uint8_t(bytes_[5]) & 0x10) != 0; // version bit 12
        for (;;) { // one header, or for multi-part files a list ended by an empty header
            for (std::string name = cstring(); !name.empty(); name = cstring())
                attribute(name);
            if (!multipart || at_ >= bytes_.size() || bytes_[at_] == '\0') return;
        }
    }

  private:
    [[noreturn]] void fail(const std::string& problem) const { throw InputError(what_ + "OpenEXR " + problem); }

    std::string cstring() {
        const auto begin = bytes_.begin() + long(at_);
        const auto end = std::find(begin, bytes_.end(), '\0');
        if (end == bytes_.end()) fail("header is truncated");
        if (size_t(end - begin) > max_name_)
            fail("header name of " + std::to_string(end - begin) + " characters; at most " + std::to_string(max_name_) +
                 " are allowed");
        at_ += size_t(end - begin) + 1;
        return {begin, end};
    }

    uint32_t u32_at(size_t at) const {
        if (at + 4 > bytes_.size()) fail("header is truncated");
        uint32_t v;
        std::memcpy(&v, &bytes_[at], 4); // little-endian, as OpenEXR and x86 are
        return v;
    }

    void attribute(const std::string& name) {
        const std::string type = cstring();
        const auto size = static_cast<int32_t>(u32_at(at_));
        at_ += 4;
        if (size < 0 || size_t(size) > bytes_.size() - at_)
            fail("attribute '" + name + "' claims " + std::to_string(size) + " bytes, the file has " +
                 std::to_string(bytes_.size() - at_) + " left");
        const uint64_t reads = bytes_read(type, size_t(size));
        if (reads != uint64_t(size))
            fail("attribute '" + name + "' of type '" + type + "' declares " + std::to_string(size) +
                 " bytes, but its value takes " +
                 (reads > bytes_.size() ? "more than the file holds" : std::to_string(reads)));
        at_ += size_t(size);
    }

    /// The bytes OpenEXR reads for a value of `type` that starts at at_ and declares `size`.
    uint64_t bytes_read(const std::string& type, size_t size) const {
        static const std::map<std::string, uint64_t> fixed = {
            {"box2i", 16},      {"box2f", 16},   {"chromaticities", 32},
            {"compression", 1}, {"double", 8},   {"envmap", 1},
            {"float", 4},       {"int", 4},      {"keycode", 28},
            {"lineOrder", 1},   {"m33f", 36},    {"m33d", 72},
            {"m44f", 64},       {"m44d", 128},   {"rational", 8},
            {"tiledesc", 9},    {"timecode", 8}, {"v2i", 8},
            {"v2f", 8},         {"v2d", 16},     {"v3i", 12},
            {"v3f", 12},        {"v3d", 24},     {"deepImageState", 1}};
        if (auto it = fixed.find(type); it != fixed.end()) return it->second;
        if (type == "chlist") return channel_list_bytes(size);
        if (type == "preview") {
            if (size < 8) return 8;
            const uint64_t pixels = uint64_t(u32_at(at_)) * u32_at(at_ + 4); // width x height
            return pixels > bytes_.size() ? UINT64_MAX : 8 + pixels * 4;     // RGBA8, no wrap
        }
        return size; // string, stringvector, floatvector, opaque types: read as declared
    }

    /// A channel list is read up to its empty name, whatever size it declares: each channel
    /// is a name and 16 bytes (pixel type, pLinear, 3 reserved, x and y sampling).
    uint64_t channel_list_bytes(size_t size) const {
        size_t at = at_;
        const size_t end = at_ + size;
        while (at < end && bytes_[at] != '\0') {
            const auto name_end = std::find(bytes_.begin() + long(at), bytes_.begin() + long(end), '\0');
            // Channel names: up to 255 characters, whatever the long-names bit says.
            if (size_t(name_end - bytes_.begin()) - at > 255) return uint64_t(end - at_) + 1;
            at = size_t(name_end - bytes_.begin()) + 1 + 16;
        }
        return uint64_t(at - at_) + 1; // the empty name that ends the list
    }

    const Bytes& bytes_;
    const std::string& what_;
    const size_t max_name_;
    size_t at_ = 8;
};

} // namespace

void check_declared_sizes(const std::string& path, const std::string& what) {
    std::ifstream f(path, std::ios::binary);
    const Bytes bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0) check_png_chunks(bytes, what);
    if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x76\x2f\x31\x01", 4) == 0) ExrHeaderWalk(bytes, what).walk();
}

} // namespace kmr::detail
