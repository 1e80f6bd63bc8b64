// Instancing end to end: a mesh stored once and placed by instances casts as its flattened
// world-space copies do (GPU and Embree), a level draws only the copies its light volume
// touches, and each copy takes its own wind phase from where it stands.

#include "gpu_test.hpp"
#include "ground_harness.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/reference/reference.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

/// `base`'s meshes taken as their own space and placed by `placements`.
scene::Scene placed(scene::Scene base, const std::vector<glm::mat4>& placements) {
    for (scene::Mesh& m : base.meshes)
        for (const glm::mat4& p : placements)
            m.instances.push_back(scene::Instance::from_matrix(p));
    return base;
}

/// Three copies of a random-mask plate 2 m up: as it stands, turned 30 degrees 3 m east,
/// and scaled 1.5 times 3 m west.
scene::Scene three_plates() {
    const glm::mat4 id(1.0f);
    return placed(scene::random_mask_plate(2.0f, 1.0f, 0.3f, 0.1f, 7),
                  {id, glm::rotate(glm::translate(id, {3.0f, 0.0f, 0.0f}), glm::radians(30.0f), {0.0f, 1.0f, 0.0f}),
                   glm::scale(glm::translate(id, {-3.0f, -1.0f, 0.5f}), glm::vec3(1.5f))});
}

/// The ground under three_plates' copies, a 60 degree sun from the south-south-west.
test::GroundRequest under_the_plates(uint32_t width, uint32_t height) {
    test::GroundRequest q;
    q.elevation = 60;
    q.azimuth = 200;
    q.rect = {-6.0, -3.0, 6.0, 3.0};
    q.width = width;
    q.height = height;
    return q;
}

/// The renderer's request for `q`'s ground map.
HeadlessRequest ground_request(const test::GroundRequest& q) {
    HeadlessRequest r;
    r.settings.sun_elevation_deg = q.elevation;
    r.settings.sun_azimuth_deg = q.azimuth;
    r.settings.receivers = q.rect;
    r.settings.ground_texel = q.rect.width() / q.width;
    r.ground_width = q.width, r.ground_height = q.height;
    return r;
}

struct Difference {
    double rmse = 0, max = 0;
};
Difference difference(const FloatImage& a, const FloatImage& b) {
    Difference d;
    for (size_t i = 0; i < a.values.size(); ++i) {
        const double e = double(a.values[i]) - b.values[i];
        d.rmse += e * e, d.max = std::max(d.max, std::abs(e));
    }
    d.rmse = std::sqrt(d.rmse / double(a.values.size()));
    return d;
}

} // namespace

TEST(Instancing, SceneCountsAndBoundsFollowTheCopies) {
    const scene::Scene s = three_plates();
    ASSERT_FALSE(s.meshes.empty());
    EXPECT_EQ(s.meshes[0].copies(), 3u);
    const scene::Scene flat = s.flattened();
    EXPECT_EQ(flat.meshes.size(), 3 * s.meshes.size());
    EXPECT_EQ(s.triangle_count(), flat.triangle_count());
    // A copy's bounds are its placed box's: they hold the copy's triangles (the turned
    // plate's box is wider than the plate), and are the plate's where nothing turns.
    const scene::Bounds a = s.caster_bounds(), b = flat.caster_bounds();
    for (int k = 0; k < 3; ++k) {
        EXPECT_LE(a.min[k], b.min[k] + 1e-5f);
        EXPECT_GE(a.max[k], b.max[k] - 1e-5f);
    }
    EXPECT_NEAR(a.min.y, b.min.y, 1e-5f);
}

TEST(Instancing, EmbreeInstancesOccludeAsTheFlattenedCopies) {
    const scene::Scene s = three_plates();
    const reference::ReferenceScene instanced(s), flat(s.flattened());
    const glm::dvec3 dir = glm::normalize(glm::dvec3(0.3, 1.0, -0.2));
    // Receivers on a Weyl sequence: a regular grid puts rays exactly on the cells' edges,
    // where the two placements' last-bit roundings decide differently.
    int blocked = 0, open = 0, differ = 0;
    for (int k = 0; k < 6400; ++k) {
        const glm::dvec3 p(-6.0 + 12.0 * std::fmod(k * 0.6180339887498949, 1.0), 0.0,
                           -2.0 + 4.0 * std::fmod(k * 0.7548776662466927, 1.0));
        const float t = instanced.transmittance(p, dir);
        differ += t != flat.transmittance(p, dir);
        (t == 0.0f ? blocked : open) += 1;
    }
    EXPECT_LE(differ, 2);
    EXPECT_GT(blocked, 1000); // the rays do meet the plates
    EXPECT_GT(open, 1000);
}

TEST_F(GpuTest, InstancedCopiesCastAsTheirFlattenedCopies) {
    const scene::Scene s = three_plates();
    const test::GroundRequest q = under_the_plates(384, 192);
    DappledFrame frame;
    const FloatImage instanced = test::render_ground(*ctx, s, q, &frame);
    const FloatImage flat = test::render_ground(*ctx, s.flattened(), q);
    EXPECT_EQ(frame.casters_drawn, 3 * s.meshes.size());
    EXPECT_EQ(frame.triangles_drawn, s.triangle_count());
    // The shader places a copy in fp32 as the CPU does, rounding differently in the last
    // bits: a texel centre on a cut-out's edge may fall on the other side.
    const Difference d = difference(instanced, flat);
    EXPECT_LT(d.rmse, 2e-3) << "max " << d.max;
    double mean = 0;
    for (float v : instanced.values)
        mean += v / double(instanced.values.size());
    EXPECT_GT(mean, 0.3); // shade and light both present
    EXPECT_LT(mean, 0.95);
}

TEST_F(GpuTest, ALevelDrawsOnlyTheCopiesItsLightVolumeTouches) {
    const scene::Scene s = three_plates();
    test::GroundRequest q;
    q.elevation = 90;
    q.rect = {-0.5, -0.5, 0.5, 0.5}; // under the first copy only
    q.width = q.height = 32;
    DappledFrame frame;
    test::render_ground(*ctx, s, q, &frame);
    EXPECT_EQ(frame.casters_drawn, s.meshes.size());
    EXPECT_EQ(frame.casters_culled, 2 * s.meshes.size());
}

TEST_F(GpuTest, EachCopySwaysOnItsOwnPhase) {
    // Two copies 100 m apart across a north wind, each seen from a local origin at its own
    // foot: the shaders' positions are then the same for both, so without a phase of their
    // own (from the world translation) both would move exactly alike.
    scene::Scene plate = scene::random_mask_plate(2.0f, 1.0f, 0.3f, 0.1f, 3);
    for (scene::Mesh& m : plate.meshes) {
        m.wind.resize(m.positions.size());
        for (size_t i = 0; i < m.positions.size(); ++i)
            m.wind[i] = {glm::vec3(0.0f), 1.0f, 0.0f, 0.0f}; // bends around the origin, weight 1
    }
    const glm::mat4 id(1.0f);
    const scene::Scene s = placed(plate, {id, glm::translate(id, {100.0f, 0.0f, 0.0f})});
    const sun::Shape shape = sun::Shape::create({});
    WindSettings wind;
    wind.direction_deg = 180; // from the south, blowing north: along the wind is -z
    auto ground_under = [&](double x, double strength) {
        HeadlessRenderer renderer(*ctx, s, shape, glm::dvec3(x, 0.0, 0.0));
        HeadlessRequest r;
        r.settings.sun_elevation_deg = 90;
        r.settings.receivers = {x - 1.5, -1.5, x + 1.5, 1.5};
        r.settings.ground_texel = 3.0 / 96;
        wind.strength = strength;
        r.settings.wind = make_wind_gpu(wind, 3.7);
        r.ground_width = r.ground_height = 96;
        return renderer.run(r).ground;
    };
    const Difference still = difference(ground_under(0.0, 0.0), ground_under(100.0, 0.0));
    EXPECT_LT(still.rmse, 1e-3) << "the copies are the same plate";
    const Difference windy = difference(ground_under(0.0, 1.0), ground_under(100.0, 1.0));
    EXPECT_GT(windy.rmse, 10 * std::max(still.rmse, 1e-4)) << "max " << windy.max;
}

TEST_F(GpuTest, SetInstancesMovesTheCopiesAsANewSceneWould) {
    const scene::Scene before = three_plates();
    scene::Scene after = before;
    std::vector<scene::Instance> moved = after.meshes[0].instances;
    std::swap(moved[0], moved[2]); // the host's own order: the module sorts them again
    moved[1].rows[2].w += 0.75f;   // the turned copy 75 cm south
    after.meshes[0].instances = moved;
    const test::GroundRequest q = under_the_plates(192, 96);
    const FloatImage fresh = test::render_ground(*ctx, after, q);

    const glm::dvec3 origin(0.0);
    HeadlessRenderer renderer(*ctx, before, sun::Shape::create(q.shape), origin);
    const HeadlessRequest r = ground_request(q);
    const FloatImage old = renderer.run(r).ground;
    renderer.module().set_instances(0, moved);
    const FloatImage updated = renderer.run(r).ground;
    EXPECT_EQ(updated.values, fresh.values) << "the same copies, sorted the same way, give the same bits";
    EXPECT_GT(difference(updated, old).max, 0.5) << "the copy did move";

    const auto fails_with = [&](size_t mesh, std::span<const scene::Instance> placements, const char* want) {
        try {
            renderer.module().set_instances(mesh, placements);
            ADD_FAILURE() << "no error for " << want;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
        }
    };
    fails_with(0, std::span(moved).first(2), "has 3 copies, not 2");
    fails_with(7, moved, "out of range");
}

TEST_F(GpuTest, HostInstanceBufferDrawsTheCopiesAsTheModulesOwnWould) {
    // The host keeps its copies in a buffer of its own (two records of something else first):
    // the module draws them from there, culls by the bounds it is handed, and the ground is
    // the one a new scene with those copies gives.
    const scene::Scene before = three_plates();
    scene::Scene after = before;
    std::vector<scene::Instance> moved = after.meshes[0].instances;
    moved[1].rows[2].w += 0.75f;
    after.meshes[0].instances = moved;
    const test::GroundRequest q = under_the_plates(192, 96);
    const FloatImage fresh = test::render_ground(*ctx, after, q);

    HeadlessRenderer renderer(*ctx, before, sun::Shape::create(q.shape), glm::dvec3(0.0));
    Module& module = renderer.module();
    std::vector<InstanceGpu> records(2); // the host's other data
    std::vector<scene::Bounds> bounds;
    for (const scene::Instance& at : moved) {
        records.push_back(module.instance_record(at));
        bounds.push_back(at.apply(before.meshes[0].local_bounds()));
    }
    const VkDeviceSize bytes = records.size() * sizeof(InstanceGpu);
    vk::Buffer host(
        *ctx, {bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, "host.instances"});
    vk::upload_buffer(*ctx, host, records.data(), bytes);
    module.use_host_instances(0, {host.handle(), 2 * sizeof(InstanceGpu), bounds});

    const HeadlessRequest r = ground_request(q);
    const HeadlessResult drawn = renderer.run(r);
    EXPECT_EQ(drawn.last_frame.casters_drawn, 3u);
    // The host's order, not the module's Morton order: the sums add in another order.
    EXPECT_LT(difference(drawn.ground, fresh).max, 1e-4);

    const auto fails_with = [&](auto call, const char* want) {
        try {
            call();
            ADD_FAILURE() << "no error for " << want;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << e.what();
        }
    };
    fails_with([&] { module.use_host_instances(0, {VK_NULL_HANDLE, 0, bounds}); }, "null");
    fails_with([&] { module.use_host_instances(7, {host.handle(), 0, bounds}); }, "out of range");
    fails_with([&] { module.set_instances(0, moved); }, "host's instance buffer");
}
