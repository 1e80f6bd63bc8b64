// has_own_ground and add_ground_plane: see ground.hpp for the rule.

#include "komorebi/scene/ground.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace kmr::scene {
namespace {

constexpr int kSamples = 64;         ///< points per side of the footprint
constexpr float kMinUpNormal = 0.9f; ///< |n.y| of a near-horizontal triangle
constexpr float kGroundReach = 0.5f; ///< metres from y = 0, and the step between points
constexpr float kMaxSlope = 0.5f;    ///< rise per run a step may add (|n.y| > 0.9 allows 0.48)
constexpr float kGroundShare = 0.5f; ///< of the sampled points

/// The lowest surface over each sample point and whether it could be ground.
struct LowestSurface {
    std::vector<float> height;
    std::vector<bool> ground_like;
};

LowestSurface lowest_surface(const Scene& scene, glm::vec2 origin, glm::vec2 step) {
    const size_t n = size_t(kSamples) * kSamples;
    LowestSurface low{std::vector<float>(n, std::numeric_limits<float>::infinity()), std::vector<bool>(n, false)};
    const Instance identity;
    // Whether a box holds a sample point's centre (origin + (i + 1/2) step): a forest's
    // many small copies mostly hold none, and their triangles are not visited.
    const auto holds_a_sample = [&](const Bounds& b) {
        for (int axis = 0; axis < 2; ++axis) {
            const float lo = axis == 0 ? b.min.x : b.min.z, hi = axis == 0 ? b.max.x : b.max.z;
            if (std::floor((hi - origin[axis]) / step[axis] - 0.5f) <
                std::ceil((lo - origin[axis]) / step[axis] - 0.5f))
                return false;
        }
        return true;
    };
    for (const Mesh& mesh : scene.meshes) {
        const Bounds local = mesh.local_bounds();
        for (size_t copy = 0; copy < mesh.copies(); ++copy) {
            const Instance& at = mesh.instances.empty() ? identity : mesh.instances[copy];
            if (!mesh.instances.empty() && !holds_a_sample(at.apply(local))) continue;
            for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
                const glm::vec3 a = at.apply(mesh.positions[mesh.indices[t]]),
                                b = at.apply(mesh.positions[mesh.indices[t + 1]]),
                                c = at.apply(mesh.positions[mesh.indices[t + 2]]);
                const float det = (b.z - c.z) * (a.x - c.x) + (c.x - b.x) * (a.z - c.z);
                if (std::abs(det) < 1e-12f) continue; // edge-on from above: covers no point
                const glm::vec3 cross = glm::cross(b - a, c - a);
                const bool ground_like = mesh.receives && std::abs(cross.y) > kMinUpNormal * glm::length(cross);
                // Sample points whose centres (origin + (i + 1/2) step) fall in the triangle's box.
                auto first = [&](float lo, int axis) {
                    return std::max(0, int(std::ceil((lo - origin[axis]) / step[axis] - 0.5f)));
                };
                auto last = [&](float hi, int axis) {
                    return std::min(kSamples - 1, int(std::floor((hi - origin[axis]) / step[axis] - 0.5f)));
                };
                const int i0 = first(std::min({a.x, b.x, c.x}), 0), i1 = last(std::max({a.x, b.x, c.x}), 0);
                const int j0 = first(std::min({a.z, b.z, c.z}), 1), j1 = last(std::max({a.z, b.z, c.z}), 1);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i) {
                        const float x = origin.x + (float(i) + 0.5f) * step.x,
                                    z = origin.y + (float(j) + 0.5f) * step.y;
                        const float wa = ((b.z - c.z) * (x - c.x) + (c.x - b.x) * (z - c.z)) / det;
                        const float wb = ((c.z - a.z) * (x - c.x) + (a.x - c.x) * (z - c.z)) / det;
                        const float wc = 1.0f - wa - wb;
                        constexpr float kEdge = -1e-5f; // points on a shared edge belong to both
                        if (wa < kEdge || wb < kEdge || wc < kEdge) continue;
                        const float y = wa * a.y + wb * b.y + wc * c.y;
                        const size_t s = size_t(j) * kSamples + size_t(i);
                        if (y < low.height[s]) low.height[s] = y, low.ground_like[s] = ground_like;
                    }
            }
        }
    }
    return low;
}

} // namespace

bool has_own_ground(const Scene& scene) {
    const Bounds bounds = scene.bounds();
    if (bounds.empty() || !(bounds.max.x > bounds.min.x) || !(bounds.max.z > bounds.min.z)) return false;
    const glm::vec2 origin(bounds.min.x, bounds.min.z);
    const glm::vec2 step = (glm::vec2(bounds.max.x, bounds.max.z) - origin) / float(kSamples);
    const LowestSurface low = lowest_surface(scene, origin, step);

    // Flood fill from the ground-like points near y = 0 over steps the slope allows.
    std::vector<bool> reached(low.height.size(), false);
    std::vector<size_t> front;
    for (size_t s = 0; s < low.height.size(); ++s)
        if (low.ground_like[s] && std::abs(low.height[s]) <= kGroundReach) reached[s] = true, front.push_back(s);
    size_t grounded = front.size();
    while (!front.empty()) {
        const size_t s = front.back();
        front.pop_back();
        const int i = int(s % kSamples), j = int(s / kSamples);
        const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
            const int ni = i + di[k], nj = j + dj[k];
            if (ni < 0 || nj < 0 || ni >= kSamples || nj >= kSamples) continue;
            const size_t t = size_t(nj) * kSamples + size_t(ni);
            const float max_step = kGroundReach + kMaxSlope * (di[k] != 0 ? step.x : step.y);
            if (reached[t] || !low.ground_like[t] || std::abs(low.height[t] - low.height[s]) > max_step) continue;
            reached[t] = true;
            front.push_back(t);
            ++grounded;
        }
    }
    return float(grounded) >= kGroundShare * float(low.height.size());
}

void add_ground_plane(Scene& scene, float margin) {
    if (!(std::isfinite(margin) && margin >= 0.0f))
        throw InputError("add_ground_plane: margin " + std::to_string(margin) +
                         " must be a finite number of metres >= 0");
    const Bounds bounds = scene.bounds();
    if (bounds.empty()) throw InputError("add_ground_plane: the scene has no geometry to put a ground under");
    const float half = 0.5f * std::max(bounds.max.x - bounds.min.x, bounds.max.z - bounds.min.z) + margin;
    if (!(half > 0.0f)) throw InputError("add_ground_plane: the scene is a single point; give a margin > 0");
    const glm::vec3 centre(0.5f * (bounds.min.x + bounds.max.x), 0.0f, 0.5f * (bounds.min.z + bounds.max.z));
    Scene ground = ground_plane(half);
    Mesh& mesh = ground.meshes[0];
    for (size_t v = 0; v < mesh.positions.size(); ++v) {
        mesh.positions[v] += centre;
        mesh.uvs[v] = {mesh.positions[v].x, mesh.positions[v].z};
    }
    scene.append(std::move(ground));
}

} // namespace kmr::scene
