#include "komorebi/shaders.hpp"

namespace kmr::shaders {

struct Entry {
    std::string_view name;
    const uint32_t* words;
    size_t count;
};
// Defined in the generated embedded_shaders.cpp.
extern const Entry kEntries[];
extern const size_t kEntryCount;

std::span<const uint32_t> find(std::string_view name) {
    for (size_t i = 0; i < kEntryCount; ++i)
        if (kEntries[i].name == name) return {kEntries[i].words, kEntries[i].count};
    return {};
}

std::vector<std::string_view> names() {
    std::vector<std::string_view> out;
    for (size_t i = 0; i < kEntryCount; ++i)
        out.push_back(kEntries[i].name);
    return out;
}

} // namespace kmr::shaders
