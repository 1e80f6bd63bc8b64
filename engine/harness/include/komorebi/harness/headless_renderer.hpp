#pragma once
// Runs the module's frame graph offscreen (no window), N frames in a row with GPU timestamps,
// then reads back what was asked for. A ground map runs the module fitted to its rectangle;
// a view runs the depth pre-pass, the camera's cascades and view_visibility, then lighting.

#include "casters/gpu_scene.hpp"
#include "frame/dappled_light.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/graph/traffic.hpp"
#include "komorebi/harness/image_io.hpp"
#include "komorebi/harness/lighting_pass.hpp"
#include "komorebi/profile/frame_profile.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kmr {

/// What to render and what to read back.
struct HeadlessRequest {
    DappledSettings settings;
    uint32_t frames = 1;
    uint32_t ground_width = 0, ground_height = 0; ///< 0: no ground map
    /// The ground map's sampling in metres (0: settings.ground_texel). The view keeps
    /// settings.ground_texel as its finest level's texel, so a coarse ground map beside it
    /// does not coarsen the view.
    double ground_map_texel = 0.0;
    uint32_t view_width = 0, view_height = 0; ///< 0: no picture
    /// Read the view's per-pixel visibility and positions back (HeadlessResult::view_*).
    bool view_visibility = false;
    /// Render the lit picture of the view (HeadlessResult::rgba); off when only V is wanted.
    bool view_picture = true;
    Camera camera;
    /// Fit the cascades around this camera instead (LitViewRequest::cascade_camera).
    std::optional<Camera> cascade_camera;
    CascadeOptions cascades; ///< the view's sun-map levels
    DisplayCurve curve = DisplayCurve::Srgb;
    /// Read the last frame's tile classes back (HeadlessResult::tiles); adds a small copy
    /// pass, readback.tiles, to that frame.
    bool count_tiles = false;
    /// Let the module reuse what did not change since the previous frame, as a host's
    /// frames do (an unchanged frame, a still view's levels). Off: every frame is computed
    /// in full, so the frames measure the passes.
    bool reuse_unchanged = false;
    /// Time every pass by the CPU clock (graph::Executor::execute_clocked: one submission a
    /// pass) instead of by timestamps, which miss lavapipe's compute dispatches. The profile's
    /// passes are then the clock's; the frame is slower, as passes no longer overlap.
    bool clock_passes = false;
};

/// How many of a frame's 8 x 8 sun-map tiles kernel.tiles found open, opaque or mixed, and
/// (a view level's) left unseen by the view.
struct TileCounts {
    uint64_t open = 0, opaque = 0, mixed = 0, unseen = 0;
    uint64_t total() const { return open + opaque + mixed + unseen; }
    /// Share of the tiles the kernel skipped (0 when there were none).
    double skipped_fraction() const { return total() ? double(open + opaque + unseen) / double(total()) : 0.0; }
};

/// What came back.
struct HeadlessResult {
    FloatImage ground;          ///< empty unless requested
    std::vector<uint8_t> rgba;  ///< view_width * view_height * 4, empty unless requested
    FloatImage view_visibility; ///< V per view pixel (before n.L), with HeadlessRequest::view_visibility
    /// World x, y, z and w per view pixel, row-major, with view_visibility: w = 0 for the sky,
    /// 1 + the pixel's level and blend on a surface (ViewFrame::positions).
    std::vector<float> view_positions;
    ViewFrame view;                ///< the last frame's cascade levels (handles no longer valid)
    profile::FrameProfile profile; ///< passes grouped as sun, kernel, ground_map, lighting
    std::string graph_dot;         ///< the last frame's compiled graph
    std::string graph_text;
    /// With HeadlessRequest::clock_passes: every frame's passes in order, by the CPU clock.
    std::vector<std::vector<graph::PassTiming>> clocked_frames;
    std::vector<graph::PassTraffic> traffic; ///< the last frame's bytes per pass (graph::pass_traffic)
    uint64_t transient_bytes = 0;            ///< the last frame's transient memory, aliased
    uint64_t transient_bytes_unaliased = 0;  ///< what it would take without aliasing
    uint64_t transient_bytes_live = 0;       ///< live at the busiest pass (what aliasing cannot go under)
    DappledFrame last_frame;
    uint64_t view_instances_drawn = 0, view_triangles_drawn = 0; ///< by each view pass (frustum culled)
    TileCounts tiles; ///< with HeadlessRequest::count_tiles, when the frame had kernel.tiles
};

class HeadlessRenderer {
  public:
    HeadlessRenderer(const vk::Context& ctx, const scene::Scene& scene, const sun::Shape& shape, glm::dvec3 origin);
    ~HeadlessRenderer();

    HeadlessResult run(const HeadlessRequest& request);
    /// The module it drives, as a host holds it (set_instances, set_casters between runs).
    Module& module();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// Groups a pass name into the profile's categories: "kernel.sat" -> "kernel".
std::string profile_category(const std::string& pass);

} // namespace kmr
