// SAT precision at 4096² (docs/design.md#summed-area-table-precision): the engine's SAT
// is uint32 of 16-bit fixed-point texels with wrap-around differences, so every box of at
// most 65536 texels must come out exactly, though the table's own entries wrap many times
// over. The real shaders (sat_rows.comp, sat_columns.comp) build the table from a 4096²
// RGBA32F sun map; a small test shader gathers thousands of boxes through the engine's box_sum
// (common/sun_kernel.glsl, edge clamping included), and each is compared with a uint64 sum
// of the same quantised values on the CPU. An fp32 SAT of the same data is measured beside
// it to show what the fixed point buys.

#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/gpu_types.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"
#include "passes/sun_kernel_pass.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <random>

using namespace kmr;
using kmr::test::GpuTest;

namespace {

constexpr uint32_t kSize = 4096;
constexpr double kOne = 65535.0;

/// The sun-map texel the SAT quantises, (sum opacity * depth, sum opacity, 0, T), with
/// its quantised (T, w, w * depth) as sat_rows.comp computes them for d_min = 0, d_range = 1.
struct Texel {
    float sums[4];
    uint16_t q[3];
};

/// Texels whose quantisation no fp32 rounding can tip: T = k / 65535, opacity m / 65535
/// (or above 1, which clamps to w = 1), depth n / 65535, redrawn while m * n / 65535 lies
/// within 0.1 of a half (GLSL's round() and fp32 division may go either way there).
Texel random_texel(std::mt19937& rng) {
    std::uniform_int_distribution<int> u16(0, 65535);
    for (;;) {
        const int k = u16(rng), n = u16(rng);
        const int m = rng() % 8 == 0 ? 65535 + 1 + u16(rng) : u16(rng); // 1 in 8 above 1
        const double opacity = m / kOne, w = std::min(m, 65535) / kOne;
        const double qd = w * kOne * (n / kOne);
        if (m > 0 && std::abs(qd - std::floor(qd) - 0.5) < 0.1) continue;
        Texel t;
        t.sums[1] = float(opacity);
        t.sums[0] = float(opacity * (n / kOne));
        t.sums[2] = 0;
        t.sums[3] = float(k / kOne);
        t.q[0] = uint16_t(k);
        t.q[1] = uint16_t(std::min(m, 65535));
        t.q[2] = m > 0 ? uint16_t(std::lround(qd)) : 0;
        return t;
    }
}

struct Box {
    int32_t lo_x, lo_y, hi_x, hi_y; // inclusive; may reach past the map (box_sum clamps)
};

/// Random boxes of 1..255 texels a side anywhere, 4 in 10 pushed against an edge or corner,
/// 2 in 10 hanging over the map's edge (box_sum clamps them), and every 50th exactly
/// 256 x 256 = 65536 texels, the largest the claim covers.
std::vector<Box> random_boxes(std::mt19937& rng, int count) {
    std::uniform_int_distribution<int> side(1, 255), pick(0, 9);
    std::vector<Box> boxes;
    for (int i = 0; i < count; ++i) {
        const int w = i % 50 == 0 ? 256 : side(rng), h = i % 50 == 0 ? 256 : side(rng);
        int x = int(rng() % (kSize - w + 1)), y = int(rng() % (kSize - h + 1));
        switch (pick(rng)) {
        case 0:
            x = 0;
            break;
        case 1:
            x = int(kSize) - w;
            break;
        case 2:
            y = 0;
            break;
        case 3:
            y = int(kSize) - h, x = i % 2 ? 0 : int(kSize) - w;
            break;
        case 4:
            x = -int(rng() % uint32_t(w)), y = -int(rng() % uint32_t(h));
            break; // over the top-left
        case 5:
            x = int(kSize) - 1 - int(rng() % uint32_t(w));
            break; // over the right
        default:
            break;
        }
        boxes.push_back({x, y, x + w - 1, y + h - 1});
    }
    return boxes;
}

std::vector<uint32_t> load_spirv(const std::string& name) {
    const std::string path = std::string(KOMOREBI_BINARY_DIR) + "/shaders/" + name + ".spv";
    std::ifstream file(path, std::ios::binary | std::ios::ate);
    if (!file) throw RuntimeError("cannot open " + path);
    std::vector<uint32_t> words(size_t(file.tellg()) / 4);
    file.seekg(0);
    file.read(reinterpret_cast<char*>(words.data()), std::streamsize(words.size() * 4));
    return words;
}

/// The gather pipeline: binding 0 the SAT (as in sun_kernel.glsl), 1 boxes, 2 sums; the
/// push constants name the number of boxes.
struct GatherPipeline {
    vk::UniqueDescriptorSetLayout set_layout;
    vk::UniquePipelineLayout layout;
    vk::UniquePipeline pipeline;

    explicit GatherPipeline(const vk::Context& ctx) {
        const VkShaderStageFlags cs = VK_SHADER_STAGE_COMPUTE_BIT;
        const VkDescriptorSetLayoutBinding bindings[3] = {vk::binding(0, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, cs),
                                                          vk::binding(1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs),
                                                          vk::binding(2, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, cs)};
        VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
        set_info.bindingCount = 3;
        set_info.pBindings = bindings;
        VkDescriptorSetLayout set = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateDescriptorSetLayout(ctx.device(), &set_info, nullptr, &set));
        set_layout = vk::UniqueDescriptorSetLayout(ctx.device(), set);
        const VkPushConstantRange push{cs, 0, sizeof(Push)};
        VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layout_info.setLayoutCount = 1;
        layout_info.pSetLayouts = &set;
        layout_info.pushConstantRangeCount = 1;
        layout_info.pPushConstantRanges = &push;
        VkPipelineLayout pl = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreatePipelineLayout(ctx.device(), &layout_info, nullptr, &pl));
        layout = vk::UniquePipelineLayout(ctx.device(), pl);
        const std::vector<uint32_t> words = load_spirv("sat_gather_boxes.comp");
        VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        module_info.codeSize = words.size() * 4;
        module_info.pCode = words.data();
        VkShaderModule module = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateShaderModule(ctx.device(), &module_info, nullptr, &module));
        vk::UniqueShaderModule owned(ctx.device(), module);
        VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        info.stage.module = module;
        info.stage.pName = "main";
        info.layout = pl;
        VkPipeline p = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateComputePipelines(ctx.device(), VK_NULL_HANDLE, 1, &info, nullptr, &p));
        pipeline = vk::UniquePipeline(ctx.device(), p);
    }

    struct Push { // = sat_gather_boxes.comp's GatherPush
        LightSpaceGpu ls;
        float tan_alpha, max_radius; // read by sun_kernel.glsl's receiver search, unused here
        int box_count, pad;
    };
    static_assert(sizeof(Push) == 80);
};

const vk::ImageState kComputeRead{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                  VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
const vk::ImageState kComputeWrite{VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT};

/// Builds the SAT of `texels` with the engine's two passes and returns the box sums the
/// gather shader reads from it.
std::vector<glm::uvec4> gpu_box_sums(const vk::Context& ctx, const std::vector<Texel>& texels,
                                     const std::vector<Box>& boxes) {
    LightSpace ls;
    ls.width = ls.height = kSize;
    ls.d_min = 0;
    ls.d_max = 1;
    const VkImageUsageFlags storage = VK_IMAGE_USAGE_STORAGE_BIT;
    vk::Image sun_map(ctx, {kSize, kSize, VK_FORMAT_R32G32B32A32_SFLOAT, storage | VK_IMAGE_USAGE_TRANSFER_DST_BIT, 1,
                            "test.sun_map"});
    {
        std::vector<float> packed(size_t(kSize) * kSize * 4);
        for (size_t i = 0; i < texels.size(); ++i)
            std::memcpy(&packed[4 * i], texels[i].sums, 16);
        vk::upload_image(ctx, sun_map, packed.data(), kComputeRead);
    }
    vk::Image rows(ctx, {kSize, kSize, SunKernelPass::kSatFormat, storage, 1, "test.sat_rows"});
    vk::Image sat(ctx, {kSize, kSize, SunKernelPass::kSatFormat, storage, 1, "test.sat"}); // square: transposed fits
    vk::Buffer row_t(ctx, {SunKernelPass::row_t_bytes(ls), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, "test.row_t"});
    vk::Buffer sat_t(ctx, {SunKernelPass::row_t_bytes(ls), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, false, "test.sat_t"});
    vk::Buffer box_buffer(ctx, {boxes.size() * sizeof(Box), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "test.boxes"});
    std::memcpy(box_buffer.mapped(), boxes.data(), boxes.size() * sizeof(Box));
    vk::Buffer sums(ctx, {boxes.size() * sizeof(glm::uvec4), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, true, "test.sums"});

    const SunKernelPass pass(ctx, sun::Shape::disk());
    const GatherPipeline gather(ctx);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        const VkImageAspectFlags color = VK_IMAGE_ASPECT_COLOR_BIT;
        vk::image_barrier(cmd, rows.handle(), color, {}, kComputeWrite);
        vk::image_barrier(cmd, sat.handle(), color, {}, kComputeWrite);
        pass.record_row_sums(cmd, ls, sun_map.view(), rows.view(), row_t.handle());
        vk::image_barrier(cmd, rows.handle(), color, kComputeWrite, kComputeRead);
        pass.record_columns(cmd, ls, rows.view(), sat.view(), sat_t.handle());
        vk::image_barrier(cmd, sat.handle(), color, kComputeWrite, kComputeRead);

        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gather.pipeline.get());
        VkDescriptorImageInfo sat_info{VK_NULL_HANDLE, sat.view(), VK_IMAGE_LAYOUT_GENERAL};
        VkDescriptorBufferInfo box_info{box_buffer.handle(), 0, VK_WHOLE_SIZE},
            sum_info{sums.handle(), 0, VK_WHOLE_SIZE};
        std::vector<VkWriteDescriptorSet> writes(3, {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET});
        for (uint32_t b = 0; b < 3; ++b) {
            writes[b].dstBinding = b;
            writes[b].descriptorCount = 1;
            writes[b].descriptorType = b == 0 ? VK_DESCRIPTOR_TYPE_STORAGE_IMAGE : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
        }
        writes[0].pImageInfo = &sat_info;
        writes[1].pBufferInfo = &box_info;
        writes[2].pBufferInfo = &sum_info;
        ctx.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, gather.layout.get(), 0, writes);
        GatherPipeline::Push push{pack(ls), 0.0f, 0.0f, int(boxes.size()), 0};
        vkCmdPushConstants(cmd, gather.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, &push);
        vkCmdDispatch(cmd, uint32_t(boxes.size() + 63) / 64, 1, 1);

        vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                           VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
    });
    std::vector<glm::uvec4> out(boxes.size());
    std::memcpy(out.data(), sums.mapped(), out.size() * sizeof(glm::uvec4));
    return out;
}

/// What each case measured.
struct Result {
    uint64_t worst = 0; ///< largest |gpu - exact| over boxes and channels
    size_t boxes_checked = 0;
    double fp32_worst_rel = 0; ///< an fp32 SAT of the T channel: worst |error| / box area (in T units)
};

Result check(const vk::Context& ctx, const std::vector<Texel>& texels, const std::vector<Box>& boxes) {
    const std::vector<glm::uvec4> gpu = gpu_box_sums(ctx, texels, boxes);
    // An fp32 SAT of T in [0, 1], the alternative docs/design.md#summed-area-table-precision
    // warns about.
    std::vector<float> f32(size_t(kSize) * kSize);
    for (uint32_t y = 0; y < kSize; ++y) {
        float row = 0;
        for (uint32_t x = 0; x < kSize; ++x) {
            row += float(texels[size_t(y) * kSize + x].q[0] / kOne);
            f32[size_t(y) * kSize + x] = row + (y ? f32[size_t(y - 1) * kSize + x] : 0.0f);
        }
    }
    auto f32_at = [&](int x, int y) { return x < 0 || y < 0 ? 0.0f : f32[size_t(y) * kSize + size_t(x)]; };
    Result r;
    for (size_t b = 0; b < boxes.size(); ++b) {
        const int x0 = std::max(boxes[b].lo_x, 0), y0 = std::max(boxes[b].lo_y, 0);
        const int x1 = std::min(boxes[b].hi_x, int(kSize) - 1), y1 = std::min(boxes[b].hi_y, int(kSize) - 1);
        uint64_t exact[3] = {0, 0, 0};
        for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x)
                for (int c = 0; c < 3; ++c)
                    exact[c] += texels[size_t(y) * kSize + size_t(x)].q[c];
        const uint64_t area = uint64_t(x1 - x0 + 1) * uint64_t(y1 - y0 + 1);
        if (area > 65536) continue; // outside the claim
        ++r.boxes_checked;
        for (int c = 0; c < 3; ++c) {
            const uint64_t g = gpu[b][c];
            r.worst = std::max(r.worst, g > exact[c] ? g - exact[c] : exact[c] - g);
        }
        r.worst = std::max<uint64_t>(r.worst, gpu[b][3]); // channel 3 holds zeros
        const double f = double(f32_at(x1, y1)) - f32_at(x0 - 1, y1) - f32_at(x1, y0 - 1) + f32_at(x0 - 1, y0 - 1);
        r.fp32_worst_rel = std::max(r.fp32_worst_rel, std::abs(f - double(exact[0]) / kOne) / double(area));
    }
    return r;
}

void report(const char* name, const Result& r, const std::vector<Texel>& texels) {
    uint64_t total = 0;
    for (const Texel& t : texels)
        total += t.q[0];
    std::printf("[ measured ] sat 4096^2 %s: %zu boxes (1..256 a side, edges and overhangs), worst |error| %llu "
                "(T total %.3g = %.1f wraps of 2^32); an fp32 SAT's worst mean-T error %.3g\n",
                name, r.boxes_checked, static_cast<unsigned long long>(r.worst), double(total),
                double(total) / 4294967296.0, r.fp32_worst_rel);
    std::fflush(stdout);
}

} // namespace

TEST_F(GpuTest, SatBoxSumsAreExactAt4096) {
    std::mt19937 rng(4096);
    const std::vector<Box> boxes = random_boxes(rng, 3000);
    std::vector<Texel> texels(size_t(kSize) * kSize);

    for (Texel& t : texels)
        t = random_texel(rng);
    const Result random = check(*ctx, texels, boxes);
    report("random", random, texels);
    EXPECT_EQ(random.worst, 0u) << "random map";
    EXPECT_GT(random.boxes_checked, 2900u);

    const Texel open{{0, 0, 0, 1}, {65535, 0, 0}};
    std::fill(texels.begin(), texels.end(), open);
    const Result all_open = check(*ctx, texels, boxes);
    report("all open (T = 1)", all_open, texels);
    EXPECT_EQ(all_open.worst, 0u) << "all open: 256^2 boxes sum to 65536 * 65535, the largest that fits";

    // Opaque at depth 0.37 of the range (two layers: opacity 2 clamps to w = 1).
    const Texel opaque{{0.74f, 2, 0, 0}, {0, 65535, uint16_t(std::lround(0.37 * kOne))}};
    std::fill(texels.begin(), texels.end(), opaque);
    const Result all_opaque = check(*ctx, texels, boxes);
    report("all opaque", all_opaque, texels);
    EXPECT_EQ(all_opaque.worst, 0u) << "all opaque";
}
