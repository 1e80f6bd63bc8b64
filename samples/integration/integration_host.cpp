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
    std::string out = "integration_host.png";
    uint32_t frames = 2;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--out" && i + 1 < argc)
            out = argv[++i];
        else if (a == "--frames" && i + 1 < argc)
            frames = uint32_t(std::stoul(argv[++i]));
        else
            throw InputError("unknown argument '" + a + "' (use --out FILE.png, --frames N)");
    }
    samples::HostDevice host("host validation"); // the host's instance, messenger and device
    {
        const GroundRect rect{-4.5, -7, -1.5, -4};
        const glm::dvec3 origin(-3, 0, -5.5);
        Module komorebi(host.host_vulkan(), scene::sample_garden(), sun::ShapeDesc{}, origin);
        samples::HostGroundShader shader(host.device(), KOMOREBI_SAMPLE_SPIRV_DIR "/host_ground.comp.spv");
        samples::HostImage target(host, 512, 512, VK_FORMAT_R8G8B8A8_UNORM,
                                  VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
        VkCommandPool pool = VK_NULL_HANDLE;
        VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool_info.queueFamilyIndex = host.queue_family();
        SAMPLE_VK_CHECK(vkCreateCommandPool(host.device(), &pool_info, nullptr, &pool));
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO, nullptr, pool,
                                          VK_COMMAND_BUFFER_LEVEL_PRIMARY, 1};
        SAMPLE_VK_CHECK(vkAllocateCommandBuffers(host.device(), &alloc, &cmd));

        for (uint32_t f = 0; f < frames; ++f) {
            DappledSettings s;
            s.sun_elevation_deg = 60;
            s.sun_azimuth_deg = 180;
            s.receivers = rect;
            s.ground_texel = rect.width() / 512;
            SAMPLE_VK_CHECK(vkResetCommandBuffer(cmd, 0));
            VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
            SAMPLE_VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
            const Module::RecordedFrame frame = komorebi.record(cmd, s); // the module's passes
            // The host's own work in the same command buffer.
            samples::image_barrier(cmd, target.image(), VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_NONE,
                                   VK_IMAGE_LAYOUT_UNDEFINED, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_IMAGE_LAYOUT_GENERAL);
            shader.dispatch(cmd, frame, origin, rect, frame.view, target.view(), {512, 512});
            SAMPLE_VK_CHECK(vkEndCommandBuffer(cmd));
            VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
            submit.commandBufferCount = 1;
            submit.pCommandBuffers = &cmd;
            SAMPLE_VK_CHECK(vkQueueSubmit(host.queue(), 1, &submit, VK_NULL_HANDLE));
            SAMPLE_VK_CHECK(vkQueueWaitIdle(host.queue()));
        }
        vkDestroyCommandPool(host.device(), pool, nullptr);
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
    try {
        return run(argc, argv);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-integration-host: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-integration-host: error: %s\n", e.what());
        return 1;
    }
}
