#include "komorebi/harness/level_report.hpp"

#include <cstdio>

namespace kmr {

namespace {

std::string millions(uint64_t texels) {
    if (texels == 0) return "0";
    char text[32];
    std::snprintf(text, sizeof text, "%.2f M", double(texels) / 1e6);
    return text;
}

} // namespace

std::string describe_texels(const LevelTexels& t) {
    const std::string wind = t.wind_refresh == 0   ? "casters at rest"
                             : t.wind_refresh == 1 ? "every frame"
                                                   : "every " + std::to_string(t.wind_refresh) + " frames";
    return millions(t.rendered) + " rendered, " + (t.marked ? "at most " : "") + millions(t.filtered) + " filtered, " +
           millions(t.kept) + " kept; with wind " + wind;
}

} // namespace kmr
