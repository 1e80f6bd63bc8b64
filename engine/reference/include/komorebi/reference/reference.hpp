#pragma once
// Ground truth for the sun-kernel pass: visibility V(p) of the sun's shape by ray tracing
// stratified directions through the real alpha-tested geometry with Embree 3 (CPU).
// Slow by design; used by tests and the benchmark as the yardstick
// (docs/design.md#reference).

#include "komorebi/scene/scene.hpp"
#include "komorebi/sun/frame.hpp"
#include "komorebi/sun/shape.hpp"

#include <cstdint>
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

namespace kmr::reference {

/// Sampling and scheduling knobs. Results depend only on (samples, seed), never on the
/// thread count.
struct Options {
    int samples = 256;         ///< per receiver, rounded to the nearest square m^2; [1, 1 << 20]
    uint64_t seed = 1;         ///< jitter seed; a fixed seed gives bit-identical maps
    int threads = 0;           ///< worker threads; 0 = std::thread::hardware_concurrency()
    float ray_epsilon = 1e-4f; ///< ground rays start this far above y = 0 (metres)
    /// Called with the finished fraction in (0, 1] after each map row, from the worker
    /// threads but never concurrently. May be empty.
    std::function<void(double)> progress;
};

/// An Embree scene of every casting mesh of a kmr::scene::Scene (world space, both faces
/// cast). Materials follow glTF: OPAQUE blocks; MASK blocks where alpha =
/// texture alpha (nearest, wrap repeat) x base_color_factor.a >= alpha_cutoff; BLEND
/// multiplies the transmittance by 1 - alpha. Every surface along a ray counts, not only
/// the first. Move-only; safe to query from many threads at once.
class ReferenceScene {
  public:
    /// Builds and commits the Embree scene. Throws kmr::InputError for a mesh whose indices
    /// or material are out of range and kmr::RuntimeError when Embree fails.
    explicit ReferenceScene(const scene::Scene& scene);
    ~ReferenceScene();
    ReferenceScene(ReferenceScene&&) noexcept;
    ReferenceScene& operator=(ReferenceScene&&) noexcept;
    ReferenceScene(const ReferenceScene&) = delete;
    ReferenceScene& operator=(const ReferenceScene&) = delete;

    /// Transmittance in [0, 1] along the ray origin + s dir, s in (0, inf): the product of
    /// (1 - opacity) over every surface hit. `dir` need not be normalised.
    float transmittance(const glm::dvec3& origin, const glm::dvec3& dir) const;

    /// V(p) = sum S(d) T(p, dir(d)) / sum S(d) over a jittered m x m grid of offsets d on
    /// the sun's 2 alpha square, dir(d) = normalize(L + dr R + du U); zero-radiance samples
    /// are skipped. `stream` picks an independent jitter pattern (ground maps use the
    /// pixel index). With `ground_blocks`, directions at or below the horizon count as
    /// blocked (the receiver lies on the ground). Returns 0 when nothing of the sun is
    /// visible to sample (full eclipse).
    double visibility(const glm::dvec3& p, const sun::Shape& shape, const sun::SunFrame& frame, const Options& options,
                      uint64_t stream = 0, bool ground_blocks = false) const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// A ground rectangle x0 < x1, z0 < z1 rasterized W x H (docs/design.md#ground-visibility-maps).
struct GroundRect {
    double x0 = -1.0, z0 = -1.0, x1 = 1.0, z1 = 1.0;
    int width = 128;
    int height = 128;

    /// World position of the centre of pixel (column i, row j) on y = 0; row 0 is the
    /// north (z0) edge.
    glm::dvec3 pixel_centre(int i, int j) const {
        return {x0 + (i + 0.5) * (x1 - x0) / width, 0.0, z0 + (j + 0.5) * (z1 - z0) / height};
    }
};

/// Visibility map of the ground y = 0: width * height floats, row-major, row 0 north.
/// Receivers sit at the pixel centres; rays start ray_epsilon above them. All zeros when
/// the sun is at or below the horizon or fully eclipsed. Rows run on options.threads
/// threads. Throws kmr::InputError for a degenerate rectangle, a size outside
/// [1, 16384] or samples outside [1, 1 << 20].
std::vector<float> ground_visibility(const ReferenceScene& scene, const sun::Shape& shape, const sun::SunFrame& frame,
                                     const GroundRect& rect, const Options& options = {});

/// Same, building the Embree scene from `scene` first.
std::vector<float> ground_visibility(const scene::Scene& scene, const sun::Shape& shape, const sun::SunFrame& frame,
                                     double x0, double z0, double x1, double z1, int width, int height,
                                     const Options& options = {});

} // namespace kmr::reference
