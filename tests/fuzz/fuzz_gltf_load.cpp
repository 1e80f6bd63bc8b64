// libFuzzer target: kmr::scene::load_gltf on arbitrary bytes, as .glb when they start with
// the GLB magic and as .gltf otherwise. The only acceptable failure is kmr::InputError
// (exit 2 in komorebi-render); anything else (a crash, a sanitizer report, another
// exception, a leak) is a bug. A scene that loads must satisfy Scene's own invariants.

#include "fuzz_input_file.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/gltf.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool glb = kmr::fuzz::starts_with(data, size, "glTF", 4);
    const std::string path = kmr::fuzz::write_input(data, size, glb ? ".glb" : ".gltf");
    try {
        std::vector<std::string> warnings;
        const kmr::scene::Scene s = kmr::scene::load_gltf(path, &warnings);
        for (const kmr::scene::Mesh& m : s.meshes) {
            // What the loader promises its consumers (scene.hpp).
            if (m.indices.size() % 3 != 0 || m.material >= s.materials.size()) std::abort();
            if (!m.normals.empty() && m.normals.size() != m.positions.size()) std::abort();
            if (!m.uvs.empty() && m.uvs.size() != m.positions.size()) std::abort();
            for (uint32_t i : m.indices)
                if (i >= m.positions.size()) std::abort();
        }
        for (const kmr::scene::Material& mat : s.materials)
            if (mat.base_color_texture >= int32_t(s.textures.size())) std::abort();
        for (const kmr::scene::Texture& t : s.textures)
            if (t.rgba.size() != size_t(t.width) * t.height * 4) std::abort();
    } catch (const kmr::InputError&) {
        // A clear message for the user: the expected outcome for most inputs.
    }
    return 0;
}
