// Integration sample (a): Komorebi inside the project's render graph, on a device the host
// created. The host declares its own pass that samples the module's visibility through
// komorebi_visibility.glsl and shades a ground raster, then writes it as PNG.
//   komorebi-integration-graph [--out FILE.png] [--frames N]    exit 0, 2 bad arguments, 1 run time

#include "host_ground.hpp"
#include "host_vulkan_device.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/graph/executor.hpp"
#include "komorebi/graph/graph.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/vk/context.hpp" // only to hand graph::Executor the host's device

#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace kmr;

int run(int argc, char** argv) {
    const auto [out, frames] = samples::parse_sample_args(argc, argv, {"integration_graph.png", 2});
    samples::HostDevice host("validation"); // the host's instance, messenger and device
    {
        const GroundRect rect{-4.5, -7, -1.5, -4}; // under the maple of the sample garden
        const glm::dvec3 origin(-3, 0, -5.5);
        Module komorebi(host.host_vulkan(), scene::sample_garden(), sun::ShapeDesc{}, origin);
        samples::HostGroundShader shader(host.device(), KOMOREBI_SAMPLE_SPIRV_DIR "/host_ground.comp.spv");
        const VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
        samples::HostImage target(host, 512, 512, VK_FORMAT_R8G8B8A8_UNORM, usage);
        // graph::Executor runs on a vk::Context; this one borrows the host's objects.
        const vk::Context ctx(host.host_vulkan());
        graph::Executor executor(ctx);
        samples::HostCommands commands(host);

        for (uint32_t f = 0; f < frames; ++f) {
            DappledSettings s;
            s.sun_elevation_deg = 60;
            s.sun_azimuth_deg = 180;
            s.receivers = rect;
            s.ground_texel = rect.width() / 512;
            graph::RenderGraph g;
            const Module::GraphFrame frame = komorebi.add_to_graph(g, s);
            graph::ImportedImage imp{
                target.image(),
                target.view(),
                {512, 512, VK_FORMAT_R8G8B8A8_UNORM, 1, usage},
                {},
                {VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL}};
            graph::ImageHandle ground = g.import_image("host.ground", imp);
            // The host's own pass, declared like any other: it samples the module's output.
            struct HostData {
                graph::ImageHandle visibility, ground;
            };
            const HostData& h = g.add_pass<HostData>(
                "host_ground", graph::PassKind::Compute,
                [&](graph::PassBuilder& b, HostData& d) {
                    d.visibility = b.sample(frame.visibility, graph::Shader::Compute);
                    d.ground = b.write_storage(ground);
                },
                [&, lighting = static_cast<Module::Lighting>(frame)](const HostData& d, graph::PassContext& c) {
                    shader.dispatch(c.cmd(), lighting, origin, rect, c.view(d.visibility), c.view(d.ground),
                                    {512, 512});
                });
            g.mark_output(h.ground);
            const VkCommandBuffer cmd = commands.begin();
            executor.execute(executor.compile(g), cmd);
            commands.submit_and_wait();
        }
        const std::vector<uint8_t> rgba =
            samples::download_rgba8(host, target.image(), 512, 512, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE);
        samples::write_png(out, 512, 512, rgba.data());
    }
    std::printf("komorebi %s inside the render graph: wrote %s, validation messages %u\n", version_string(),
                out.c_str(), host.messages());
    return host.messages() == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    return kmr::samples::sample_main("komorebi-integration-graph", argc, argv, run);
}
