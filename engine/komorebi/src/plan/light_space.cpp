#include "plan/light_space.hpp"

#include "komorebi/base/error.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace kmr {

glm::dvec3 LightSpace::to_light(const glm::dvec3& world) const {
    const glm::dvec3 p = world - origin;
    return {glm::dot(p, R), glm::dot(p, U), glm::dot(p, L)};
}

glm::dvec2 LightSpace::to_texel(double a, double b) const {
    return {(a - a0) / texel, (b0 - b) / texel};
}

glm::dvec3 LightSpace::to_world(double a, double b, double d) const {
    return origin + a * R + b * U + d * L;
}

double LightSpace::ground_depth(double a, double b) const {
    // The ray origin + aR + bU + dL meets y = 0 where origin.y + a R.y + b U.y + d L.y = 0.
    return -(origin.y + a * R.y + b * U.y) / L.y;
}

bool light_space_sees(const LightSpace& ls, const scene::Bounds& b, double margin) {
    if (b.empty() || b.max.y + margin <= 1e-3) return false; // at or below the receivers' plane
    glm::dvec2 lo(1e300), hi(-1e300);
    for (int c = 0; c < 8; ++c) {
        const glm::dvec3 corner(c & 1 ? b.max.x + margin : b.min.x - margin,
                                c & 2 ? b.max.y + margin : b.min.y - margin,
                                c & 4 ? b.max.z + margin : b.min.z - margin);
        const glm::dvec3 l = ls.to_light(corner);
        lo = glm::min(lo, glm::dvec2(l.x, l.y));
        hi = glm::max(hi, glm::dvec2(l.x, l.y));
    }
    const double a1 = ls.a0 + ls.width * ls.texel, b1 = ls.b0 - ls.height * ls.texel;
    return hi.x >= ls.a0 && lo.x <= a1 && hi.y >= b1 && lo.y <= ls.b0;
}

LightSpace fit_light_space(const LightSpaceRequest& q) {
    if (!q.sun.above_horizon())
        throw InputError("sun elevation " + std::to_string(q.sun.elevation_deg) +
                         " is not above the horizon; the dappled-light passes are skipped");
    const GroundRect& g = q.receivers;
    if (!(g.x1 > g.x0) || !(g.z1 > g.z0) || !std::isfinite(g.width()) || !std::isfinite(g.depth()))
        throw InputError("ground rectangle must have x0 < x1 and z0 < z1 (finite metres)");
    if (!(q.ground_texel > 0) || !std::isfinite(q.ground_texel))
        throw InputError("ground texel size must be a positive number of metres");

    LightSpace ls;
    ls.origin = {q.local_origin.x, 0.0, q.local_origin.z};
    ls.R = q.sun.R;
    ls.U = q.sun.U;
    ls.L = q.sun.L;
    const double tan_alpha = std::tan(q.sun_radius_deg * M_PI / 180.0);

    // Lateral footprint and depth range of the receivers (the rectangle's corners).
    glm::dvec2 lo(1e300), hi(-1e300);
    double d_lo = 1e300, d_hi = -1e300;
    auto add = [&](const glm::dvec3& w, bool lateral) {
        glm::dvec3 l = ls.to_light(w);
        if (lateral) {
            lo = glm::min(lo, glm::dvec2(l.x, l.y));
            hi = glm::max(hi, glm::dvec2(l.x, l.y));
        }
        d_lo = std::min(d_lo, l.z);
        d_hi = std::max(d_hi, l.z);
    };
    for (double x : {g.x0, g.x1})
        for (double z : {g.z0, g.z1})
            add({x, 0.0, z}, true);
    const double receivers_lo = d_lo;

    // Casters only widen the depth range: the lateral extent is set by the receivers'
    // rays; a caster beside them shadows nothing we look at.
    if (!q.casters.empty())
        for (int c = 0; c < 8; ++c)
            add({c & 1 ? q.casters.max.x : q.casters.min.x, c & 2 ? q.casters.max.y : q.casters.min.y,
                 c & 4 ? q.casters.max.z : q.casters.min.z},
                false);
    const double sin_e = std::max(q.sun.L.y, 1e-6);
    const bool stable = q.stable_extent > 0.0;
    if (stable) {
        // From the receivers and the casters' lowest point alone (the casters' box reaches far
        // beside a moving window), in whole steps: a texel's depth relative to it is then the
        // same number in every window (an integer subtracted exactly).
        const double below = std::min(0.0, double(q.casters.empty() ? 0.0f : q.casters.min.y)) / sin_e;
        d_lo = (std::floor((receivers_lo + below) / kStableDepthStep) - 1.0) * kStableDepthStep;
    }
    ls.d_min = d_lo;
    ls.d_max = std::max(d_hi, d_lo + 1e-3);

    // Largest distance from a receiver to an occluder, and the kernel radius it gives: no
    // caster is farther than the depth range, and from the ground no caster is farther
    // than its height over sin(e) (the tighter bound over a wide map).
    double t_bound = ls.d_max - d_lo;
    const double caster_bound = std::max(double(q.casters.max.y), 1e-3) / sin_e;
    if (!q.casters.empty()) t_bound = stable ? caster_bound : std::min(t_bound, caster_bound);
    const double margin = t_bound * tan_alpha;
    if (stable) {
        // One depth range for every window the level takes (the kernels store depths as
        // fractions of it): the ground under the largest window spans its extent along U
        // times cot(e), and the casters above it t_bound more.
        const double cot_e = std::hypot(q.sun.L.x, q.sun.L.z) / sin_e;
        const double span = (q.stable_extent + 2.0 * margin) * cot_e + t_bound + 2.0 * kStableDepthStep;
        ls.d_max = ls.d_min + std::ceil(span / kStableDepthStep) * kStableDepthStep;
    }
    lo -= glm::dvec2(margin);
    hi += glm::dvec2(margin);

    // The ground's own sampling, and finer where the sun images need it. Where even the widest
    // sun image is under a texel of it, the ground's samples cannot show the sun images (they
    // alias V) and a texel's coverage gives their mean instead: no refinement. The size cap may
    // give up the refinement silently; giving up the ground's sampling is reported (capped).
    const double ground_texel = q.ground_texel * std::min(1.0, sin_e);
    double texel = ground_texel;
    if (q.min_kernel_texels > 0.0 && margin >= ground_texel) texel = std::min(texel, margin / q.min_kernel_texels);
    // A stable frame is capped for the largest window it can have, with its blend band and
    // snapping, so that every window it takes fits.
    const double extent = stable ? q.stable_extent + 2.0 * margin : std::max(hi.x - lo.x, hi.y - lo.y);
    const double cap_texels =
        stable ? std::max(1.0, q.max_map_size - 2.0 * (q.edge_texels + kStableSnapTexels)) : double(q.max_map_size);
    if (q.forced_map_size) {
        texel = extent / q.forced_map_size;
    } else if (extent / texel > cap_texels) {
        texel = extent / cap_texels;
        ls.capped = texel > ground_texel;
    }
    // Kernels wider than the kernel pass's limit would be cut short: coarsen instead.
    const double min_texel = t_bound * tan_alpha / std::max(q.max_kernel_radius, 1.0);
    if (texel < min_texel) {
        texel = min_texel;
        ls.kernel_capped = true;
    }
    ls.texel = texel;
    ls.edge_texels = q.edge_texels;
    lo -= glm::dvec2(q.edge_texels * texel);
    hi += glm::dvec2(q.edge_texels * texel);
    // Snap the corner to whole texels from the local origin (a stable frame: whole tiles).
    const double snap = stable ? kStableSnapTexels * texel : texel;
    ls.a0 = std::floor(lo.x / snap) * snap;
    const double b_top = std::ceil(hi.y / snap) * snap;
    ls.b0 = b_top;
    ls.width = static_cast<uint32_t>(std::ceil((hi.x - ls.a0) / texel));
    ls.height = static_cast<uint32_t>(std::ceil((b_top - lo.y) / texel));
    const uint32_t cap = q.forced_map_size && !ls.kernel_capped ? q.forced_map_size + 1 : q.max_map_size + 1;
    ls.width = std::clamp<uint32_t>(ls.width, 1, cap);
    ls.height = std::clamp<uint32_t>(ls.height, 1, cap);
    ls.max_kernel_radius_texels = t_bound * tan_alpha / texel;
    return ls;
}

} // namespace kmr
