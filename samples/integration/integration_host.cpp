// Integration sample (b): a host engine with its own VkInstance, VkDevice, command buffers
// and validation messenger hands them to Komorebi, records the module's passes into its
// own command buffer, then shades its ground with its own shader reading the visibility.
//   komorebi-integration-host [--out FILE.png] [--frames N]    exit 0, 2 bad arguments, 1 run time

#include "host_ground.hpp"
#include "host_vulkan_device.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/komorebi.hpp"
#include "komorebi/scene/procedural.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace {

using namespace kmr;

int run(int argc, char** argv) {
    const auto [out, frames] = samples::parse_sample_args(argc, argv, {"integration_host.png", 2});
    samples::HostDevice host("host validation"); // the host's instance, messenger and device
    {
        const GroundRect rect{-4.5, -7, -1.5, -4};
        const glm::dvec3 origin(-3, 0, -5.5);
        Module komorebi(host.host_vulkan(), scene::sample_garden(), sun::ShapeDesc{}, origin);
        samples::HostGroundShader shader(host.device(), KOMOREBI_SAMPLE_SPIRV_DIR "/host_ground.comp.spv");
        samples::HostImage target(host, 512, 512, VK_FORMAT_R8G8B8A8_UNORM,
                                  VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        samples::HostCommands commands(host);

        for (uint32_t f = 0; f < frames; ++f) {
            DappledSettings s;
            s.sun_elevation_deg = 60;
            s.sun_azimuth_deg = 180;
            s.receivers = rect;
            s.ground_texel = rect.width() / 512;
            const VkCommandBuffer cmd = commands.begin();
            const Module::RecordedFrame frame = komorebi.record(cmd, s); // the module's passes
            // The host's own work in the same command buffer.
            samples::image_barrier(cmd, target.image(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                                   VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL);
            shader.dispatch(cmd, frame, origin, rect, frame.view, target.view(), {512, 512});
            commands.submit_and_wait();
        }
        const std::vector<uint8_t> rgba =
            samples::download_rgba8(host, target.image(), 512, 512, VK_IMAGE_LAYOUT_GENERAL,
                                    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
        samples::write_png(out, 512, 512, rgba.data());
    }
    std::printf("komorebi %s on the host's device: wrote %s, host validation messages %u\n", version_string(),
                out.c_str(), host.messages());
    return host.messages() == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char** argv) {
    return kmr::samples::sample_main("komorebi-integration-host", argc, argv, run);
}
