// Geometry that breaks naive renderers: a scene 100 km from the world origin (rendered
// relative to a local origin, it must give the map it gives at the origin), degenerate
// triangles (no area: they must change nothing), leaves of zero area, and a tree of
// 2 million leaf triangles (must run; its peak memory is printed).

#include "frame_driver.hpp"
#include "gpu_test.hpp"
#include "komorebi/scene/procedural.hpp"

#include <chrono>
#include <cstdio>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

void translate(scene::Scene& s, glm::vec3 offset) {
    for (scene::Mesh& m : s.meshes) {
        for (glm::vec3& p : m.positions)
            p += offset;
        for (scene::WindVertex& w : m.wind)
            w.pivot += offset;
    }
}

DappledSettings settings_for(GroundRect rect, uint32_t size, double elevation = 65, double azimuth = 160) {
    DappledSettings s;
    s.sun_elevation_deg = elevation;
    s.sun_azimuth_deg = azimuth;
    s.receivers = rect;
    s.ground_texel = rect.width() / size;
    return s;
}

GroundRect shifted(GroundRect r, double dx, double dz) {
    return {r.x0 + dx, r.z0 + dz, r.x1 + dx, r.z1 + dz};
}

} // namespace

// Every vertex coordinate here is a multiple of 1/64 m below 2^17 m, so fp32 holds it
// exactly 100 km out as well: any difference between the two maps is the renderer's.
TEST_F(GpuTest, SceneHundredKilometresFromTheOrigin) {
    const sun::Shape shape = sun::Shape::create({});
    const scene::Scene near = scene::pinhole_plate(1.0f, 0.5f, {scene::HoleShape::Square, 0.0625f, 0, 0});
    scene::Scene far = near;
    const double d = 100000.0;
    translate(far, glm::vec3(float(d), 0.0f, float(d)));
    const GroundRect rect{-0.25, -0.25, 0.25, 0.25};
    const sun::SpotPrediction spot = sun::predict_spot(sun::make_sun_frame(65, 160), {0, 1, 0});
    const GroundRect around = shifted(rect, spot.centre.x, spot.centre.z);
    test::FrameDriver at_origin(*ctx, near, shape, {0, 0, 0});
    const test::FrameOutputs a = at_origin.run(settings_for(around, 64), 64, 64);
    test::FrameDriver out_there(*ctx, far, shape, {d, 0, d});
    const test::FrameOutputs b = out_there.run(settings_for(shifted(around, d, d), 64), 64, 64);
    test::expect_invariants(a, "origin");
    test::expect_invariants(b, "100 km");
    const double diff = test::max_abs_diff(a.ground.values, b.ground.values);
    std::printf("[ measured ] 100 km from the origin: mean V %.6f vs %.6f at the origin, max |diff| %.3g\n",
                test::mean(b.ground.values), test::mean(a.ground.values), diff);
    EXPECT_GT(test::mean(a.ground.values), 0.01) << "the spot is in the rectangle";
    EXPECT_LE(diff, 1e-4);
}

// Triangles with no area inside the plate's bounds: three equal corners, collinear corners
// (across the hole). No fragment, no change.
TEST_F(GpuTest, DegenerateTrianglesChangeNothing) {
    const sun::Shape shape = sun::Shape::create({});
    const scene::Scene plate = scene::pinhole_plate(1.0f, 0.5f, {scene::HoleShape::Square, 0.05f, 0, 0});
    scene::Scene spoiled = plate;
    scene::Mesh junk = plate.meshes.front();
    junk.name = "degenerate";
    // At the plate's own height, so the casters' bounds (and the fitted depth range) stay put.
    junk.positions = {{0, 1, 0},         {0, 1, 0},         {0, 1, 0},    // a point
                      {-0.4f, 1, 0},     {0, 1, 0},         {0.4f, 1, 0}, // a line across the hole
                      {0, 1, -0.3f},     {0, 1, 0.1f},      {0, 1, 0.3f}, // another, along z
                      {0.01f, 1, 0.01f}, {0.01f, 1, 0.01f}, {-0.01f, 1, -0.01f}};
    junk.normals.assign(junk.positions.size(), glm::vec3(0, 1, 0));
    junk.uvs.assign(junk.positions.size(), glm::vec2(0));
    junk.wind.assign(junk.positions.size(), scene::WindVertex{});
    junk.indices = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 2, 2, 5};
    spoiled.meshes.push_back(junk);
    const sun::SpotPrediction spot = sun::predict_spot(sun::make_sun_frame(90, 0), {0, 1, 0});
    const DappledSettings s = settings_for(shifted({-0.1, -0.1, 0.1, 0.1}, spot.centre.x, spot.centre.z), 48, 90, 0);
    test::FrameDriver clean(*ctx, plate, shape, {0, 0, 0});
    test::FrameDriver dirty(*ctx, spoiled, shape, {0, 0, 0});
    const test::FrameOutputs a = clean.run(s, 48, 48), b = dirty.run(s, 48, 48);
    test::expect_invariants(b, "degenerate triangles");
    const double diff = test::max_abs_diff(a.ground.values, b.ground.values);
    std::printf("[ measured ] degenerate triangles: mean V %.6f with, %.6f without, max |diff| %.3g\n",
                test::mean(b.ground.values), test::mean(a.ground.values), diff);
    EXPECT_GT(test::mean(a.ground.values), 0.01);
    EXPECT_EQ(diff, 0.0);
}

// Leaf cards collapsed to their petiole point (zero area) cast nothing: the map equals the
// map of the bare tree, wood only.
TEST_F(GpuTest, ZeroAreaLeavesCastNothing) {
    const sun::Shape shape = sun::Shape::create({});
    scene::TreeParams p = scene::tree_preset("birch");
    p.leaves = 3000;
    scene::Scene zero = scene::procedural_tree(p, 5u);
    scene::Scene bare = zero;
    size_t leaves = 0;
    for (size_t m = 0; m < zero.meshes.size(); ++m) {
        scene::Mesh& mesh = zero.meshes[m];
        if (mesh.name.find("leaves") == std::string::npos) continue;
        for (size_t k = 0; k + 3 < mesh.positions.size(); k += 4) {
            mesh.positions[k + 1] = mesh.positions[k + 2] = mesh.positions[k + 3] = mesh.positions[k];
            ++leaves;
        }
        bare.meshes[m].casts = false;
    }
    ASSERT_GT(leaves, 0u);
    const DappledSettings s = settings_for({-1.5, -1.5, 1.5, 1.5}, 48, 70, 200);
    test::FrameDriver a_driver(*ctx, zero, shape, {0, 0, 0});
    test::FrameDriver b_driver(*ctx, bare, shape, {0, 0, 0});
    const test::FrameOutputs a = a_driver.run(s, 48, 48), b = b_driver.run(s, 48, 48);
    test::expect_invariants(a, "zero-area leaves");
    const double diff = test::max_abs_diff(a.ground.values, b.ground.values);
    std::printf("[ measured ] %zu zero-area leaves: mean V %.6f, bare tree %.6f, max |diff| %.3g\n", leaves,
                test::mean(a.ground.values), test::mean(b.ground.values), diff);
    EXPECT_LT(test::mean(b.ground.values), 1.0) << "the trunk shades part of the rectangle";
    EXPECT_LE(diff, 1e-6);
}

// One million leaf cards = 2 million leaf triangles. Peak resident memory (VmHWM) before,
// after building the scene and after a frame; the frame must keep the invariants and the
// canopy must shade the ground it stands over.
TEST_F(GpuTest, TwoMillionLeafTriangles) {
    const long hwm0 = test::proc_status_kb("VmHWM"), rss0 = test::proc_status_kb("VmRSS");
    const auto t0 = std::chrono::steady_clock::now();
    scene::TreeParams p = scene::tree_preset("maple");
    p.leaves = 1000000;
    p.leaf_min = 0.02f;
    p.leaf_max = 0.04f;
    const scene::Scene tree = scene::procedural_tree(p, 3u);
    size_t leaf_triangles = 0;
    for (const scene::Mesh& m : tree.meshes)
        if (m.name.find("leaves") != std::string::npos) leaf_triangles += m.indices.size() / 3;
    ASSERT_GE(leaf_triangles, 2000000u);
    const long hwm_scene = test::proc_status_kb("VmHWM");
    const auto t1 = std::chrono::steady_clock::now();
    const sun::Shape shape = sun::Shape::create({});
    test::FrameDriver driver(*ctx, tree, shape, {0, 0, 0});
    const DappledSettings s = settings_for({-1, -1, 1, 1}, 64, 90, 0); // the crown straight overhead
    const test::FrameOutputs out = driver.run(s, 64, 64);
    const auto t2 = std::chrono::steady_clock::now();
    const long hwm_frame = test::proc_status_kb("VmHWM");
    test::expect_invariants(out, "2M leaf triangles");
    const double mean_v = test::mean(out.ground.values);
    std::printf("[ measured ] tree of %zu leaf triangles: build %.1f s, upload + 1 frame %.1f s (sun map %ux%u); "
                "VmRSS at start %.0f MiB, VmHWM %.0f MiB at start, %.0f MiB after the scene, %.0f MiB after the "
                "frame; mean V under the crown %.3f\n",
                leaf_triangles, std::chrono::duration<double>(t1 - t0).count(),
                std::chrono::duration<double>(t2 - t1).count(), out.frame.ls.width, out.frame.ls.height,
                double(rss0) / 1024.0, double(hwm0) / 1024.0, double(hwm_scene) / 1024.0, double(hwm_frame) / 1024.0,
                mean_v);
    EXPECT_LT(mean_v, 0.5) << "a dense crown shades the ground under it";
    EXPECT_LT(hwm_frame - hwm0, 4L * 1024 * 1024) << "peak memory grew by more than 4 GiB";
}
