#include "whole_frame.hpp"

#include "komorebi/harness/headless_renderer.hpp"
#include "komorebi/scene/procedural.hpp"
#include "scene_setup.hpp"
#include "scenes.hpp"

#include <algorithm>
#include <cmath>

namespace kmr::bench {

FrameResult run_whole_frame(const vk::Context& ctx, const FrameSetting& fs, const FrameCounts& plan) {
    const scene::Scene garden = scene::sample_garden();
    const sun::SunFrame sun = sun::make_sun_frame(fs.elevation_deg, fs.azimuth_deg);
    // Receivers: the shadow of everything above the ground (the ground casts nothing).
    const scene::Bounds raised = samples::raised_caster_bounds(garden);
    const GroundRect rect = shadow_footprint(raised, sun);
    const glm::dvec3 origin(std::round(0.5 * (rect.x0 + rect.x1)), 0.0, std::round(0.5 * (rect.z0 + rect.z1)));
    HeadlessRenderer renderer(ctx, garden, sun::Shape::disk(), origin);

    HeadlessRequest r;
    r.settings.sun_elevation_deg = fs.elevation_deg;
    r.settings.sun_azimuth_deg = fs.azimuth_deg;
    r.settings.method = KernelMethod::Auto;
    r.settings.receivers = rect;
    r.settings.sun_map_size = fs.map_size;
    r.view_width = fs.view_width;
    r.view_height = fs.view_height;
    // The overhead view (south-east of the footprint, above the canopy) that komorebi-render used
    // by default before the eye-level camera; kept so the frame rows stay comparable across runs.
    const glm::dvec3 centre(0.5 * (rect.x0 + rect.x1), 0.0, 0.5 * (rect.z0 + rect.z1));
    const double size = std::max(rect.width(), rect.depth()), top = raised.max.y;
    r.camera.target = centre + glm::dvec3(0, 0.1 * top, 0);
    r.camera.position = centre + glm::dvec3(0.22 * size, std::max(0.3 * size, 1.2 * top), 0.5 * size);

    r.frames = uint32_t(std::max(plan.warmup, 1));
    renderer.run(r); // warm-up: transients, pipelines, caches
    r.frames = uint32_t(plan.frames);
    const HeadlessResult res = renderer.run(r);

    FrameResult f;
    f.setting = fs;
    f.method = kernel_method_name(res.last_frame.method);
    f.map_w = res.last_frame.ls.width;
    f.map_h = res.last_frame.ls.height;
    f.frames = int(res.profile.frames());
    for (const std::string& name : res.profile.pass_names())
        f.passes[name] = res.profile.pass(name);
    f.total = res.profile.total_gpu();
    f.wall = res.profile.cpu();
    return f;
}

} // namespace kmr::bench
