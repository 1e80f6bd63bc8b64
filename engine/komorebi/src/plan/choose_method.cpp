#include "plan/choose_method.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kmr {

namespace {

/// Rule 1: the factor (<= 1) to scale the ground texel by, 1 for no refinement.
double refined_texel_scale(const LightSpace& ls, const LightSpaceRequest& request) {
    const double r = ls.max_kernel_radius_texels;
    if (r < kAutoRefineFrom || r >= kAutoMinKernelTexels || ls.capped || ls.kernel_capped) return 1.0;
    // The receivers' own extent: a view level's blend band (edge_texels) does not count; a
    // stable frame's largest window, so that the window of the moment never changes the texel.
    const double side_share = request.stable_extent > 0.0
                                  ? request.stable_extent / ls.texel / kAutoRefinedStableMax
                                  : (double(std::max(ls.width, ls.height)) - 2.0 * ls.edge_texels) / kAutoRefinedMapMax;
    return std::min(1.0, std::max({r / kAutoMinKernelTexels, 0.5, side_share}));
}

} // namespace

bool casters_need_layers(const scene::Bounds& casters, const LightSpace& ls, double sun_radius_deg,
                         std::string* reason) {
    const double lo = std::max(double(casters.min.y), 0.0), hi = double(casters.max.y);
    const double spread = hi > lo ? (hi - lo) / ls.L.y * std::tan(sun_radius_deg * M_PI / 180.0) / ls.texel : 0.0;
    const bool layers = spread >= kLayeredFromSpreadTexels;
    if (reason) {
        char text[200];
        std::snprintf(
            text, sizeof text,
            layers ? "casters at depths whose kernels differ by %.1f texels: height slabs, joint where they overlap"
                   : "casters at one depth (kernels within %.1f texels)",
            spread);
        *reason = text;
    }
    return layers;
}

MethodChoice choose_method(const MethodQuery& q) {
    MethodChoice c;
    LightSpaceRequest request = q.light;
    c.ls = fit_light_space(request);
    if (q.requested != KernelMethod::Auto) {
        c.method = q.requested;
        c.reason = "requested";
        return c;
    }
    if (request.forced_map_size == 0) c.texel_scale = refined_texel_scale(c.ls, request);
    if (c.texel_scale < 1.0) {
        request.ground_texel *= c.texel_scale;
        request.min_kernel_texels /= c.texel_scale; // a texel set by the sun images scales alike
        c.ls = fit_light_space(request);
    }
    // The span tables this frame needs reach ceil(r) + 1 texels; at 2 or fewer, brute's
    // gather is as cheap as the spans and exact for any shape.
    if (std::ceil(c.ls.max_kernel_radius_texels) <= 1.0) {
        c.method = KernelMethod::Brute;
        c.reason = "kernels of at most 2 texels: brute gathers as few taps as spans";
    } else {
        c.method = casters_need_layers(request.casters, c.ls, request.sun_radius_deg, &c.reason) ? KernelMethod::Layered
                                                                                                 : KernelMethod::Sat;
        if (c.method == KernelMethod::Layered && !q.allow_layered) {
            c.method = KernelMethod::Sat;
            c.reason += "; sat on a coarser cascade level";
        }
    }
    if (c.texel_scale < 1.0) {
        char text[80];
        std::snprintf(text, sizeof text, "; sun map %.2fx finer for kernels of %.0f texels", 1.0 / c.texel_scale,
                      kAutoMinKernelTexels);
        c.reason += text;
    }
    return c;
}

OffGroundKernel choose_off_ground(KernelMethod requested, KernelMethod resolved, const PcssOptions& pcss, int slabs) {
    OffGroundKernel k;
    char text[120];
    if (requested == KernelMethod::Hard) {
        k.search_taps = k.kernel_taps = 0;
        k.name = "hard at its own height";
    } else if (requested == KernelMethod::Pcss) {
        k.search_taps = pcss.blocker_taps;
        k.kernel_taps = pcss.pcf_taps;
        std::snprintf(text, sizeof text, "pcss at its own height, %d + %d taps", k.search_taps, k.kernel_taps);
        k.name = text;
    } else if (slabs > 1) {
        k.height_slabs = true;
        std::snprintf(text, sizeof text, "height slabs (%d)", slabs);
        k.name = text;
    } else {
        std::snprintf(text, sizeof text, "blocker search, %d + %d taps (%s has no slabs here)", k.search_taps,
                      k.kernel_taps, kernel_method_name(resolved));
        k.name = text;
    }
    return k;
}

} // namespace kmr
