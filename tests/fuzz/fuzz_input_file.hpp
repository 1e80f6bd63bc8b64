#pragma once
// The loaders under fuzz take paths, as komorebi-render gives them: each input is written
// to a file in a private temporary directory (so relative URIs in a glTF resolve there and
// nowhere else), named with the extension its magic bytes suggest.

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace kmr::fuzz {

inline const std::string& scratch_dir() {
    static const std::string dir = [] {
        char name[] = "/tmp/komorebi-fuzz-XXXXXX";
        if (!mkdtemp(name)) std::abort();
        return std::string(name);
    }();
    return dir;
}

inline std::string write_input(const uint8_t* data, size_t size, const std::string& extension) {
    const std::string path = scratch_dir() + "/input" + extension;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();
    if (size && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

inline bool starts_with(const uint8_t* data, size_t size, const char* magic, size_t n) {
    return size >= n && std::equal(magic, magic + n, reinterpret_cast<const char*>(data));
}

} // namespace kmr::fuzz
