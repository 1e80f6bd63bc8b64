// Stratified sampling of the sun's shape per receiver, and the threaded ground map.
#include "impl.hpp"
#include "komorebi/base/error.hpp"

#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>

namespace kmr::reference {
namespace {

uint64_t splitmix64(uint64_t x) {
    x += 0x9E3779B97F4A7C15ull;
    x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
    x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
    return x ^ (x >> 31);
}

// Small counter-based generator: each receiver gets its own stream, so results do not
// depend on which thread ran which row.
struct Rng {
    uint64_t state;
    double next() { return static_cast<double>(splitmix64(state++) >> 11) * 0x1.0p-53; }
};

int grid_side(int samples) {
    return std::max(1, static_cast<int>(std::lround(std::sqrt(static_cast<double>(samples)))));
}

void validate(const Options& o) {
    if (o.samples < 1 || o.samples > (1 << 20))
        throw InputError("samples: must be in [1, 1048576] per receiver, got " + std::to_string(o.samples));
    if (o.threads < 0 || o.threads > 1024)
        throw InputError("threads: must be in [0, 1024] (0 = all cores), got " + std::to_string(o.threads));
    if (!std::isfinite(o.ray_epsilon) || o.ray_epsilon < 0.0f)
        throw InputError("ray_epsilon: must be finite and >= 0 metres");
}

} // namespace

double ReferenceScene::visibility(const glm::dvec3& p, const sun::Shape& shape, const sun::SunFrame& frame,
                                  const Options& options, uint64_t stream, bool ground_blocks) const {
    if (shape.fully_eclipsed()) return 0.0;
    const int m = grid_side(options.samples);
    const double h = shape.half_extent();
    const double cell = 2.0 * h / m;
    Rng rng{splitmix64(options.seed ^ splitmix64(stream))};
    double weighted = 0.0;
    double total = 0.0;
    for (int y = 0; y < m; ++y) {
        for (int x = 0; x < m; ++x) {
            // Draw both jitters first so the pattern does not depend on which samples hit.
            const double dr = -h + (x + rng.next()) * cell;
            const double du = h - (y + rng.next()) * cell;
            const double s = shape.radiance(dr, du);
            if (s <= 0.0) continue;
            const glm::dvec3 dir = frame.direction(dr, du);
            const double t = ground_blocks && dir.y <= 0.0 ? 0.0 : transmittance(p, dir);
            weighted += s * t; // t == 1 everywhere reproduces `total` exactly: V = 1
            total += s;
        }
    }
    return total > 0.0 ? weighted / total : 0.0;
}

std::vector<float> ground_visibility(const ReferenceScene& scene, const sun::Shape& shape, const sun::SunFrame& frame,
                                     const GroundRect& rect, const Options& options) {
    validate(options);
    if (!(std::isfinite(rect.x0) && std::isfinite(rect.x1) && rect.x0 < rect.x1))
        throw InputError("ground rectangle: x0 < x1 must be finite, got " + std::to_string(rect.x0) + ", " +
                         std::to_string(rect.x1));
    if (!(std::isfinite(rect.z0) && std::isfinite(rect.z1) && rect.z0 < rect.z1))
        throw InputError("ground rectangle: z0 < z1 must be finite, got " + std::to_string(rect.z0) + ", " +
                         std::to_string(rect.z1));
    if (rect.width < 1 || rect.width > 16384 || rect.height < 1 || rect.height > 16384)
        throw InputError("map size: width and height must be in [1, 16384], got " + std::to_string(rect.width) + "x" +
                         std::to_string(rect.height));

    std::vector<float> out(static_cast<size_t>(rect.width) * rect.height, 0.0f);
    if (!frame.above_horizon() || shape.fully_eclipsed()) {
        if (options.progress) options.progress(1.0);
        return out;
    }

    std::atomic<int> next_row{0};
    int rows_done = 0; // under progress_mutex
    std::mutex progress_mutex;
    auto worker = [&] {
        for (int j = next_row++; j < rect.height; j = next_row++) {
            for (int i = 0; i < rect.width; ++i) {
                glm::dvec3 p = rect.pixel_centre(i, j);
                p.y = options.ray_epsilon;
                const uint64_t pixel = static_cast<uint64_t>(j) * rect.width + i;
                out[pixel] = static_cast<float>(scene.visibility(p, shape, frame, options, pixel, true));
            }
            if (options.progress) {
                // Counted under the lock, so the fractions reported only ever grow.
                std::lock_guard<std::mutex> lock(progress_mutex);
                options.progress(static_cast<double>(++rows_done) / rect.height);
            }
        }
    };
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const int count = std::min(rect.height, options.threads > 0 ? options.threads : static_cast<int>(hw));
    std::vector<std::thread> threads;
    for (int t = 1; t < count; ++t)
        threads.emplace_back(worker);
    worker(); // the calling thread works too
    for (std::thread& t : threads)
        t.join();
    return out;
}

std::vector<float> ground_visibility(const scene::Scene& scene, const sun::Shape& shape, const sun::SunFrame& frame,
                                     double x0, double z0, double x1, double z1, int width, int height,
                                     const Options& options) {
    validate(options);
    const ReferenceScene rs(scene);
    return ground_visibility(rs, shape, frame, GroundRect{x0, z0, x1, z1, width, height}, options);
}

} // namespace kmr::reference
