#include "scene_setup.hpp"

#include "komorebi/scene/gltf.hpp"
#include "komorebi/scene/ground.hpp"
#include "komorebi/scene/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

namespace kmr::samples {

scene::Scene load_scene(const std::string& path) {
    if (path.empty()) return scene::sample_garden();
    if (path.rfind(kBuiltinPrefix, 0) == 0) return scene::builtin_scene(path.substr(std::strlen(kBuiltinPrefix)));
    std::vector<std::string> warnings;
    scene::Scene s = scene::load_gltf(path, &warnings);
    for (const auto& w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    return s;
}

bool apply_ground_plane(scene::Scene& scene, const std::string& mode) {
    const bool add = mode == "on" || (mode == "auto" && !scene::has_own_ground(scene));
    if (add) scene::add_ground_plane(scene);
    return add;
}

scene::Bounds raised_caster_bounds(const scene::Scene& scene) {
    scene::Bounds b;
    for (const scene::Mesh& m : scene.meshes) {
        if (!m.casts) continue;
        if (!m.instances.empty()) { // each copy's box: instanced meshes are objects, not the ground
            b.extend(m.world_bounds());
            continue;
        }
        for (const glm::vec3& p : m.positions)
            if (p.y > 1e-3f) b.extend(p);
    }
    return b;
}

GroundRect shadow_footprint(const scene::Scene& scene, const sun::SunFrame& sun) {
    const scene::Bounds b = raised_caster_bounds(scene);
    if (b.empty()) {
        const scene::Bounds all = scene.bounds();
        if (all.empty() || all.max.x <= all.min.x || all.max.z <= all.min.z) return {};
        return {all.min.x, all.min.z, all.max.x, all.max.z};
    }
    double x0 = b.min.x, z0 = b.min.z, x1 = b.max.x, z1 = b.max.z;
    if (sun.above_horizon()) {
        for (int c = 0; c < 8; ++c) {
            glm::dvec3 p(c & 1 ? b.max.x : b.min.x, c & 2 ? b.max.y : b.min.y, c & 4 ? b.max.z : b.min.z);
            glm::dvec3 g = p - (p.y / sun.L.y) * sun.L; // along -L down to y = 0
            x0 = std::min(x0, g.x), x1 = std::max(x1, g.x);
            z0 = std::min(z0, g.z), z1 = std::max(z1, g.z);
        }
    }
    const double margin = 0.05 * std::max(x1 - x0, z1 - z0);
    return {x0 - margin, z0 - margin, x1 + margin, z1 + margin};
}

Camera default_camera(const GroundRect& rect, const scene::Bounds& casters) {
    const glm::dvec3 centre(0.5 * (rect.x0 + rect.x1), 0.0, 0.5 * (rect.z0 + rect.z1));
    const double size = std::max(rect.width(), rect.depth());
    const double top = casters.empty() ? 2.0 : casters.max.y;
    Camera c;
    c.target = centre + glm::dvec3(0, 0.1 * top, 0);
    c.position = centre + glm::dvec3(0.22 * size, std::max(0.3 * size, 1.2 * top), 0.5 * size);
    return c;
}

CanopyView canopy_view(const scene::Scene& scene, const sun::SunFrame& sun) {
    const scene::Mesh* best = nullptr;
    for (const scene::Mesh& m : scene.meshes) {
        const bool leaves = m.name.size() >= 7 && m.name.compare(m.name.size() - 7, 7, "/leaves") == 0;
        if (m.casts && leaves && (!best || m.indices.size() > best->indices.size())) best = &m;
    }
    scene::Bounds b;
    if (best && !best->instances.empty()) { // a forest of copies: the one standing nearest the centre
        const scene::Bounds local = best->local_bounds();
        double nearest = 1e300;
        for (const scene::Instance& at : best->instances) {
            const scene::Bounds copy = at.apply(local);
            const double d = glm::length(glm::dvec2(copy.min.x + copy.max.x, copy.min.z + copy.max.z));
            if (d < nearest) nearest = d, b = copy;
        }
    } else if (best) {
        b = best->world_bounds();
    } else {
        b = raised_caster_bounds(scene);
    }
    CanopyView v;
    if (b.empty()) return v;
    v.tree = glm::dvec3(0.5 * (b.min.x + b.max.x), 0.0, 0.5 * (b.min.z + b.max.z));
    v.canopy_top = b.max.y;
    const double mid_height = 0.5 * (double(b.min.y) + b.max.y);
    glm::dvec3 shift(1.4, 0.0, 1.4);
    if (sun.above_horizon()) {
        // A gap at height h lights the ground h / tan(e) away from the sun (-H).
        const glm::dvec3 H = glm::normalize(glm::dvec3(sun.L.x, 0.0, sun.L.z) + glm::dvec3(1e-9, 0, 0));
        const double e = glm::radians(sun.elevation_deg);
        shift = -H * std::min(mid_height / std::tan(e), 30.0);
        if (glm::length(shift) < 0.5) shift = glm::dvec3(0.0, 0.0, 0.5); // sun near the zenith
    }
    v.focus = v.tree + shift;
    v.away = glm::normalize(shift);
    return v;
}

Camera close_up_camera(const CanopyView& view) {
    Camera c;
    // Eye height 1.6 m in the canopy's shade, 2 m to the side of the middle of its spots,
    // looking across the shade (30 degrees off the perpendicular to the sun's azimuth, toward
    // the trunk, so the spots' long axes lie across the frame and the trunk stands in it) and
    // 24 degrees down: the dappled ground fills the lower two thirds, the lit lawn beyond the
    // shade the top.
    const glm::dvec3 side = glm::cross(view.away, glm::dvec3(0.0, 1.0, 0.0));
    const glm::dvec3 ahead = -std::cos(glm::radians(30.0)) * side - std::sin(glm::radians(30.0)) * view.away;
    c.position = view.focus + 2.0 * side + glm::dvec3(0.0, 1.6, 0.0);
    c.target = c.position + 3.0 * ahead - glm::dvec3(0.0, 3.0 * std::tan(glm::radians(24.0)), 0.0);
    c.vertical_fov_deg = 62.0;
    return c;
}

} // namespace kmr::samples
