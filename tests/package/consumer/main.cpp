// A host's first build against the installed package: it includes only the integration API
// (komorebi/komorebi.hpp) and links komorebi::komorebi, so every public header compiles and
// the static libraries link in a consumer's build with nothing else found. Runs the API's
// CPU-side parts (no device needed) and checks the installed GLSL includes are where the
// package says. Exit 0 on success.
#include "komorebi/komorebi.hpp"

#include <cstdio>
#include <filesystem>

int main() {
    const kmr::WindGpu wind = kmr::make_wind_gpu(kmr::WindSettings{}, 1.0);
    kmr::DappledSettings a, b;
    a.wind = wind;
    b.wind = kmr::make_wind_gpu(kmr::WindSettings{}, 2.0);
    const bool wind_moves = !kmr::same_visibility_inputs(a, b);
    const bool method = kmr::parse_kernel_method("layered") == kmr::KernelMethod::Layered;
    const std::filesystem::path glsl(KOMOREBI_GLSL_DIR);
    const bool includes = std::filesystem::exists(glsl / "komorebi_cascades.glsl") &&
                          std::filesystem::exists(glsl / "komorebi_visibility.glsl") &&
                          std::filesystem::exists(glsl / "komorebi" / "limits.h");
    std::printf("consumer: komorebi %s, wind %s, method %s, glsl includes %s\n", kmr::version_string(),
                wind_moves ? "moves" : "still", method ? "parsed" : "wrong", includes ? "found" : "missing");
    return wind_moves && method && includes ? 0 : 1;
}
