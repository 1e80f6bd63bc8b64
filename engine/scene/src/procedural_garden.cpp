// Receivers (ground, box, bench) and the default garden scene.

#include "komorebi/scene/procedural.hpp"
#include "lawn.hpp"
#include "mesh_build.hpp"

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace kmr::scene {

using namespace detail;

Scene ground_plane(float half_size) {
    Scene scene;
    Mesh& m = add_mesh(scene, "ground", add_material(scene, flat_material("ground", {0.22f, 0.20f, 0.15f})));
    const float h = half_size;
    add_quad(m, {-h, 0, h}, {h, 0, h}, {h, 0, -h}, {-h, 0, -h}, {0, 1, 0});
    // UVs in metres so a detail texture tiles at 1 m.
    for (glm::vec2& uv : m.uvs)
        uv = (uv * 2.0f - 1.0f) * h;
    return scene;
}

namespace {

/// The garden's lawn: ground_plane with the lawn texture.
Scene lawn(float half_size) {
    Scene scene = ground_plane(half_size);
    cover_with_lawn(scene, 0);
    return scene;
}

} // namespace

Scene box(glm::vec3 centre, glm::vec3 half_extents, const std::string& name) {
    Scene scene;
    Mesh& m = add_mesh(scene, name, add_material(scene, flat_material(name, {0.55f, 0.42f, 0.30f})));
    add_box(m, glm::translate(glm::mat4(1.0f), centre), half_extents);
    return scene;
}

Scene bench(glm::vec3 position, float yaw_degrees) {
    Scene scene;
    Mesh& m = add_mesh(scene, "bench", add_material(scene, flat_material("bench", {0.45f, 0.30f, 0.18f})));
    const glm::mat4 xf =
        glm::rotate(glm::translate(glm::mat4(1.0f), position), glm::radians(yaw_degrees), glm::vec3(0, 1, 0));
    auto part = [&](glm::vec3 centre, glm::vec3 half) { add_box(m, glm::translate(xf, centre), half); };
    part({0.0f, 0.43f, 0.0f}, {0.80f, 0.025f, 0.20f});  // seat
    part({0.0f, 0.75f, 0.19f}, {0.80f, 0.12f, 0.015f}); // backrest
    for (float x : {-0.72f, 0.72f})
        for (float z : {-0.16f, 0.16f})
            part({x, 0.2025f, z}, {0.03f, 0.2025f, 0.03f}); // legs
    for (float x : {-0.72f, 0.72f})
        part({x, 0.59f, 0.19f}, {0.03f, 0.14f, 0.015f}); // back posts
    return scene;
}

Scene sample_garden() {
    Scene scene = lawn(40.0f); // 80 m: a 15 degree sun throws the crowns' spots 35 m
    scene.append(procedural_tree(tree_preset("maple"), 1u, {-3.0f, 0.0f, -2.0f}));
    scene.append(procedural_tree(tree_preset("birch"), 2u, {4.0f, 0.0f, 1.5f}));
    scene.append(procedural_tree(tree_preset("pine"), 3u, {-1.0f, 0.0f, 6.0f}));
    scene.append(bench({-2.5f, 0.0f, 0.5f}, 10.0f));
    scene.append(box({5.5f, 0.3f, -0.5f}, {0.3f, 0.3f, 0.3f}, "crate"));
    return scene;
}

} // namespace kmr::scene
