// Integration sample (d), shaped like an engine's frame: a host with its own device, Vulkan
// 1.0-style render passes and its own shaders records, in one command buffer per frame,
//   1. its depth pre-pass (the ground, a table and the tree's wood it draws),
//   2. Komorebi's passes on that depth (Module::record_view), which hand the depth back
//      read-only for
//   3. its lit pass, which loads the depth, tests against it and multiplies the sun by the mask.
// Only installed headers are used. The picture is written as PNG.
//   komorebi-integration-frame [--out FILE.png] [--frames N]    exit 0, 2 bad arguments, 1 run time

#include "host_renderer.hpp"
#include "host_vulkan_device.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"

#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

namespace {

using namespace kmr;

constexpr VkExtent2D kExtent{640, 360};

/// The host's own camera matrix: right-handed, depth 0 at the near plane and 1 at the far one,
/// y down in clip space as Vulkan has it.
glm::dmat4 host_view_proj(const Camera& camera) {
    glm::dmat4 proj = glm::perspectiveRH_ZO(glm::radians(camera.vertical_fov_deg),
                                            double(kExtent.width) / kExtent.height, 0.1, 300.0);
    proj[1][1] = -proj[1][1];
    return proj * glm::lookAtRH(camera.position, camera.target, glm::dvec3(0, 1, 0));
}

int run(int argc, char** argv) {
    const auto [out, frames] = samples::parse_sample_args(argc, argv, {"integration_frame.png", 3});
    samples::HostDevice host("host validation");
    double shaded_share = 0;
    {
        // The host's world: a maple, a table under it, the ground. Komorebi gets all of it as
        // casters; the host draws the opaque meshes (its leaves would be its own alpha-tested pass).
        scene::Scene world = scene::procedural_tree(scene::tree_preset("maple"), 1);
        world.append(scene::box({-0.5f, 0.375f, -1.5f}, {0.6f, 0.375f, 0.4f}, "table"));
        world.append(scene::ground_plane(20));
        Module komorebi(host.host_vulkan(), world, sun::ShapeDesc{});
        samples::HostRenderer renderer(host, world, kExtent, KOMOREBI_SAMPLE_SPIRV_DIR);

        Camera camera;
        camera.position = {1.5, 1.6, 1.0};
        camera.target = {-1.0, 0.0, -2.5};
        camera.vertical_fov_deg = 60;
        const glm::dmat4 view_proj = host_view_proj(camera);

        // What Komorebi needs of the host's frame: its camera, its depth and the depth's states.
        Module::HostView view;
        view.camera = camera;
        view.transform = {view_proj, /*reversed_z=*/false};
        view.depth = {renderer.depth_image(),
                      renderer.depth_view(),
                      samples::HostRenderer::kDepthFormat,
                      samples::HostRenderer::kDepthUsage,
                      kExtent,
                      // as_left: the pre-pass's late fragment tests wrote it
                      {VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT, VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT,
                       samples::HostRenderer::kDepthWritten},
                      // wanted_back: the lit pass tests against it, read-only
                      graph::ResourceState{
                          VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                          VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT, samples::HostRenderer::kDepthReadOnly}};

        samples::HostCommands commands(host);
        for (uint32_t f = 0; f < frames; ++f) {
            DappledSettings s;
            s.sun_elevation_deg = 60;
            s.sun_azimuth_deg = 180;
            s.wind = make_wind_gpu(WindSettings{}, 0.5 * f);
            const VkCommandBuffer cmd = commands.begin();
            renderer.depth_prepass(cmd, glm::mat4(view_proj));
            const Module::RecordedView mask = komorebi.record_view(cmd, s, view);
            if (f == 0)
                for (size_t k = 0; k < mask.level_reports.size(); ++k)
                    std::printf("level %zu: %s (off the ground: %s)\n", k,
                                kernel_method_name(mask.level_reports[k].method),
                                mask.level_reports[k].off_ground.c_str());
            const glm::vec4 sun(glm::vec3(mask.sun.direction), mask.sun.up ? mask.sun.scale : 0.0f);
            renderer.lit_pass(cmd, glm::mat4(view_proj), sun, mask.view);
            commands.submit_and_wait();
        }
        const std::vector<uint8_t> rgba = samples::download_rgba8(
            host, renderer.colour_image(), kExtent.width, kExtent.height, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
            VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT);
        samples::write_png(out, kExtent.width, kExtent.height, rgba.data());
        // Under the maple the ground is part sun, part shade: the lit pass's green channel
        // (ambient 0.2 of the albedo in shade, several times that in sun) tells them apart.
        size_t shaded = 0, surface = 0;
        for (size_t i = 0; i < rgba.size(); i += 4) {
            const bool sky = rgba[i + 2] > rgba[i + 1] && rgba[i + 2] > 200;
            if (sky) continue;
            ++surface;
            shaded += rgba[i + 1] < 100;
        }
        shaded_share = surface ? double(shaded) / double(surface) : 0.0;
    }
    // Checked before the last line: the test passes on that line's validation count.
    if (shaded_share < 0.05 || shaded_share > 0.95)
        throw RuntimeError("the view under the maple is " + std::to_string(int(100 * shaded_share)) +
                           " % shade: the mask did not reach the lit pass");
    std::printf("komorebi %s in the host's frame: wrote %s, %.0f %% of the surface in shade, host validation "
                "messages %u\n",
                version_string(), out.c_str(), 100.0 * shaded_share, host.messages());
    return host.messages() == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    return kmr::samples::sample_main("komorebi-integration-frame", argc, argv, run);
}
