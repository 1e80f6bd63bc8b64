// Fits the module's light space for a noon sun and checks the installed GLSL include is
// where the package says. Exit 0 on success. Includes the whole integration API
// (komorebi/komorebi.hpp), so every public header compiles in a consumer's build.
#include "komorebi/komorebi.hpp"
#include "plan/light_space.hpp"
#include "komorebi/sun/frame.hpp"

#include <cstdio>
#include <filesystem>

int main() {
    kmr::LightSpaceRequest q;
    q.sun = kmr::sun::make_sun_frame(60.0, 180.0);
    q.receivers = {-2, -2, 2, 2};
    q.ground_texel = 0.01;
    const kmr::LightSpace ls = kmr::fit_light_space(q);
    const bool glsl = std::filesystem::exists(std::filesystem::path(KOMOREBI_GLSL_DIR) / "komorebi_visibility.glsl");
    std::printf("consumer: sun map %ux%u, glsl include %s\n", ls.width, ls.height, glsl ? "found" : "missing");
    return ls.width > 0 && glsl ? 0 : 1;
}
