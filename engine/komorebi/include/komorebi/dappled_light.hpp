#pragma once
// The dappled-light module as render-graph passes:
//
//   sun                (graphics) casters along L  -> sun map (sums, T) + nearest depth
//   kernel.sat_rows    (compute)  sun map          -> row prefix sums
//   kernel.sat_columns (compute)  row sums         -> summed-area table
//   kernel.<method>    (compute)  SAT (+ map)      -> visibility V in light space
//
// A frame whose sun is at or below the horizon, or fully eclipsed, adds no pass and
// reports V = 0 (DappledFrame::active is false).

#include <memory>
#include <string>

#include "komorebi/gpu_scene.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/ground_map_pass.hpp"
#include "komorebi/light_space.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"
#include "komorebi/sun_kernel_pass.hpp"
#include "komorebi/sun_map_pass.hpp"

namespace kmr {

/// Everything that decides one frame's dappled light.
struct DappledSettings {
    double sun_elevation_deg = 60.0;
    double sun_azimuth_deg = 180.0;
    KernelMethod method = KernelMethod::Auto;
    GroundRect receivers;             ///< ground region whose visibility matters
    double ground_texel = 0.01;       ///< metres per ground sample wanted
    uint32_t sun_map_size = 0;        ///< 0: chosen from ground_texel and the sun
    uint32_t max_sun_map_size = 4096;
    WindGpu wind;                     ///< strength 0 = still
};

/// What a frame's passes produce, for the passes that consume it.
struct DappledFrame {
    bool active = false;             ///< false: no passes, V = 0 everywhere
    LightSpace ls;
    KernelMethod method = KernelMethod::Auto; ///< the method that ran (auto resolved)
    std::string method_reason;
    float sun_scale = 0.0f;          ///< eclipse dimming: visible share of the sun's light
    graph::ImageHandle sun_map;      ///< RGBA32F (sums, T)
    graph::ImageHandle nearest;      ///< R32F nearest-caster depth
    graph::ImageHandle visibility;   ///< R32F V in light space
};

class DappledLight {
public:
    /// `scene` must outlive this object; its origin is the light space's local origin.
    DappledLight(const vk::Context& ctx, const GpuScene& scene, const sun::Shape& shape);

    /// Fits the light space and adds this frame's passes to `graph`. Throws
    /// kmr::InputError for invalid settings (bad rectangle, elevation out of range).
    DappledFrame add_passes(graph::RenderGraph& graph, const DappledSettings& settings);

    /// Adds a pass that resamples V onto the ground raster [rect] into `ground`
    /// (R32F storage). Returns the written version.
    graph::ImageHandle add_ground_map(graph::RenderGraph& graph, const DappledFrame& frame, const GroundRect& rect,
                                      graph::ImageHandle ground);

    const sun::Shape& shape() const { return kernel_.shape(); }

private:
    const vk::Context& ctx_;
    const GpuScene& scene_;
    SunMapPass sun_pass_;
    SunKernelPass kernel_;
    GroundMapPass ground_pass_;
};

} // namespace kmr
