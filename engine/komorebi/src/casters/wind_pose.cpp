#include "casters/wind_pose.hpp"

#include "casters/gpu_scene.hpp"
#include "wind_model.h"

#include <algorithm>
#include <cmath>

namespace kmr {

namespace {

constexpr float kTau = 6.28318530718f;

/// wind.glsl's periodic: a sine with a whole number of cycles per period.
float periodic(float cycles_per_period, float t, float phase) {
    return std::sin(kTau * (std::round(cycles_per_period) * t / float(kWindPeriod) + phase));
}

float fract(float x) {
    return x - std::floor(x);
}

} // namespace

glm::vec3 wind_displace(const glm::vec3& p, const glm::vec3& pivot, const glm::vec3& w, const WindGpu& wind,
                        float instance_phase) {
    // Line for line as wind.glsl's wind_displace; see there for what each motion is.
    const float strength = wind.dir_strength.z;
    if (strength == 0.0f) return p;
    const float t = wind.time_gust.x;
    const glm::vec3 dir(wind.dir_strength.x, 0.0f, wind.dir_strength.y);
    const glm::vec3 across(-dir.z, 0.0f, dir.x);
    const float along = (p.x * dir.x + p.z * dir.z) / 12.0f + instance_phase;
    const float g = std::max(wind.time_gust.y, 1.0f);
    const float gust =
        float(KOMOREBI_WIND_GUST_FLOOR) + float(KOMOREBI_WIND_GUST_SWING) * (0.5f + 0.5f * periodic(g, t, -along)) *
                                              (0.6f + 0.4f * periodic(2.0f * g + 1.0f, t, 0.31f - along));
    const float weight = w.x * strength;

    const float lean = float(KOMOREBI_WIND_LEAN) * gust;
    const float sway_along =
        float(KOMOREBI_WIND_SWAY_ALONG) * periodic(float(KOMOREBI_WIND_SWAY_ALONG_CYCLES), t, -1.7f * along);
    const float sway_across =
        float(KOMOREBI_WIND_SWAY_ACROSS) * periodic(float(KOMOREBI_WIND_SWAY_ACROSS_CYCLES), t, 0.25f - 1.3f * along);
    glm::vec3 move = weight * gust * ((lean + sway_along) * dir + sway_across * across);
    const float bend_phase = fract(glm::dot(pivot, glm::vec3(0.37f, 0.11f, 0.53f))) + instance_phase;
    move += w.x * weight * gust * float(KOMOREBI_WIND_BEND) *
            periodic(float(KOMOREBI_WIND_BEND_CYCLES), t, bend_phase) *
            (dir + glm::vec3(0.0f, float(KOMOREBI_WIND_BEND_RISE), 0.0f));
    move.y -= 0.5f * (move.x * move.x + move.z * move.z) / std::max(glm::length(p - pivot), 0.5f);

    const float flutter = w.y * wind.dir_strength.w * strength * gust;
    const float leaf_phase = w.z + instance_phase;
    const float flap =
        periodic(float(KOMOREBI_WIND_FLAP_CYCLES), t, leaf_phase) +
        float(KOMOREBI_WIND_FLAP2) * periodic(float(KOMOREBI_WIND_FLAP2_CYCLES), t, 3.0f * leaf_phase + 0.2f);
    move += flutter * float(KOMOREBI_WIND_FLUTTER) * flap *
            (glm::vec3(0.0f, 1.0f, 0.0f) + float(KOMOREBI_WIND_TWIST) * across);
    return p + move;
}

scene::Scene posed_in_wind(const scene::Scene& scene, const WindGpu& wind, glm::dvec3 origin) {
    if (wind.still()) return scene;
    scene::Scene out = scene;
    out.meshes.clear();
    const glm::vec3 o(origin);
    for (const scene::Mesh& mesh : scene.meshes) {
        if (!mesh.casts || mesh.wind.size() != mesh.positions.size()) {
            out.meshes.push_back(mesh);
            continue;
        }
        // As the sun pass: placed (relative to the local origin), then displaced.
        const auto pose = [&](const scene::Instance* at, float phase) {
            scene::Mesh m = mesh;
            m.instances.clear();
            for (size_t i = 0; i < m.positions.size(); ++i) {
                const scene::WindVertex& v = mesh.wind[i];
                const glm::vec3 p = (at ? at->apply(mesh.positions[i]) : mesh.positions[i]) - o;
                const glm::vec3 pivot = (at ? at->apply(v.pivot) : v.pivot) - o;
                m.positions[i] = wind_displace(p, pivot, {v.branch_weight, v.flutter_weight, v.phase}, wind, phase) + o;
                m.wind[i].pivot = pivot + o;
            }
            m.normals.clear(); // the posed surface's own normals are not needed to cast
            out.meshes.push_back(std::move(m));
        };
        if (mesh.instances.empty())
            pose(nullptr, 0.0f);
        else
            for (const scene::Instance& at : mesh.instances)
                pose(&at, instance_wind_phase(glm::dvec3(at.translation())));
    }
    return out;
}

} // namespace kmr
