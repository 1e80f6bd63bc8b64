#include "plan/view_footprint.hpp"

#include <algorithm>
#include <cmath>

namespace kmr {

namespace {

/// The camera's axes, scaled so that forward + u * x + v * y with u, v in [-1, 1] spans the
/// view frustum.
struct FrustumBasis {
    glm::dvec3 forward, x, y;
    FrustumBasis(const Camera& camera, double aspect) {
        forward = glm::normalize(camera.target - camera.position);
        glm::dvec3 right = glm::cross(forward, glm::dvec3(0, 1, 0));
        right = glm::length(right) < 1e-9 ? glm::dvec3(1, 0, 0) : glm::normalize(right);
        const double ty = std::tan(camera.vertical_fov_deg * M_PI / 360.0);
        x = right * (ty * aspect);
        y = glm::cross(right, forward) * ty;
    }
    glm::dvec3 ray(double u, double v) const { return glm::normalize(forward + u * x + v * y); }
};

} // namespace

std::optional<GroundRect> view_ground_rect(const Camera& camera, double aspect, double max_distance) {
    const glm::dvec3 eye = camera.position;
    if (eye.y <= 0.0) return std::nullopt;
    const FrustumBasis f(camera, aspect);

    double x0 = 1e300, z0 = 1e300, x1 = -1e300, z1 = -1e300;
    bool any = false;
    // Sample the frustum's border: corners and edge midpoints, where the footprint's
    // extremes lie for a planar cut.
    const int steps = 8;
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j) {
            if (i != 0 && i != steps && j != 0 && j != steps) continue;
            const double u = 2.0 * i / steps - 1.0, v = 2.0 * j / steps - 1.0;
            const glm::dvec3 dir = f.ray(u, v);
            // Where the ray meets y = 0, or its point at max_distance pulled down to it.
            double s = dir.y < 0 ? -eye.y / dir.y : max_distance;
            s = std::min(s, max_distance);
            const glm::dvec3 p = eye + s * dir;
            if (dir.y >= 0 && s <= 0) continue;
            any |= dir.y < 0;
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
            z0 = std::min(z0, p.z), z1 = std::max(z1, p.z);
        }
    if (!any || !(x1 > x0) || !(z1 > z0)) return std::nullopt;
    return GroundRect{x0, z0, x1, z1};
}

std::optional<GroundRect> view_light_footprint(const Camera& camera, double aspect, double max_distance,
                                               const glm::dvec3& L, double bottom, double top) {
    const glm::dvec3 eye = camera.position;
    const FrustumBasis f(camera, aspect);

    double x0 = 1e300, z0 = 1e300, x1 = -1e300, z1 = -1e300;
    auto add = [&](const glm::dvec3& p) { // carried along L down to y = 0
        const glm::dvec3 q = p - (p.y / L.y) * L;
        x0 = std::min(x0, q.x), x1 = std::max(x1, q.x);
        z0 = std::min(z0, q.z), z1 = std::max(z1, q.z);
    };
    // The frustum (a convex pyramid) clipped by the slab bottom <= y <= top is convex, and
    // so is its footprint: the hull of the clipped border rays' end points.
    const int steps = 8;
    for (int i = 0; i <= steps; ++i)
        for (int j = 0; j <= steps; ++j) {
            if (i != 0 && i != steps && j != 0 && j != steps && !(i == steps / 2 && j == steps / 2)) continue;
            const double u = 2.0 * i / steps - 1.0, v = 2.0 * j / steps - 1.0;
            const glm::dvec3 dir = f.ray(u, v);
            // The ray's part inside the slab, s in [s0, s1].
            double s0 = 0.0, s1 = max_distance;
            if (std::abs(dir.y) < 1e-12) {
                if (eye.y < bottom || eye.y > top) continue;
            } else {
                const double a = (bottom - eye.y) / dir.y, b = (top - eye.y) / dir.y;
                s0 = std::max(s0, std::min(a, b));
                s1 = std::min(s1, std::max(a, b));
            }
            if (s1 < s0) continue;
            add(eye + s0 * dir);
            add(eye + s1 * dir);
        }
    if (!(x1 > x0) || !(z1 > z0)) return std::nullopt;
    return GroundRect{x0, z0, x1, z1};
}

} // namespace kmr
