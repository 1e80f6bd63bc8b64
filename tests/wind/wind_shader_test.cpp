// shaders/common/wind.glsl evaluated on the GPU (tests/wind/shaders/wind_eval.comp) for
// vertices of a real procedural tree: still air is exactly still, the motion is
// continuous across the time wrap, and after 30 days of simulated time the per-frame
// motion is as smooth as at the start.

#include "casters/wind_pose.hpp"
#include "gpu_test.hpp"
#include "komorebi/base/error.hpp"
#include "komorebi/scene/procedural.hpp"
#include "komorebi/settings.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/pipeline.hpp"
#include "komorebi/vk/resources.hpp"
#include "komorebi/vk/transfer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <gtest/gtest.h>
#include <string>
#include <vector>

namespace kmr {
namespace {

/// wind_eval.comp's Vertex (std430).
struct EvalVertex {
    glm::vec4 position, pivot, weights;
};

class WindShader : public test::GpuTest {
  protected:
    void SetUp() override {
        GpuTest::SetUp();
        pipeline_ = make_pipeline();
        // Every 23rd vertex of a birch: trunk, branches, leaf petioles and tips.
        const scene::Scene tree = scene::procedural_tree(scene::tree_preset("birch"), 7u);
        for (const scene::Mesh& m : tree.meshes)
            for (size_t i = 0; i < m.positions.size(); i += 23) {
                const scene::WindVertex& w = m.wind[i];
                vertices_.push_back({glm::vec4(m.positions[i], 1), glm::vec4(w.pivot, 1),
                                     glm::vec4(w.branch_weight, w.flutter_weight, w.phase, 0)});
            }
    }
    void TearDown() override {
        pipeline_ = {};
        GpuTest::TearDown();
    }

    /// Displaced positions, winds.size() blocks of vertices_.size().
    std::vector<glm::vec3> evaluate(const std::vector<WindGpu>& winds) const {
        const VkDeviceSize vbytes = vertices_.size() * sizeof(EvalVertex), wbytes = winds.size() * sizeof(WindGpu);
        const size_t count = vertices_.size() * winds.size();
        const VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
        vk::Buffer vb(*ctx, {vbytes, usage, true, "wind_test.vertices"});
        vk::Buffer wb(*ctx, {wbytes, usage, true, "wind_test.winds"});
        vk::Buffer out(*ctx, {count * sizeof(glm::vec4), usage, true, "wind_test.displaced"});
        std::memcpy(vb.mapped(), vertices_.data(), vbytes);
        std::memcpy(wb.mapped(), winds.data(), wbytes);
        const uint32_t push[2] = {uint32_t(vertices_.size()), uint32_t(winds.size())};
        ctx->submit_and_wait([&](VkCommandBuffer cmd) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.pipeline.get());
            VkDescriptorBufferInfo infos[3] = {
                {vb.handle(), 0, VK_WHOLE_SIZE}, {wb.handle(), 0, VK_WHOLE_SIZE}, {out.handle(), 0, VK_WHOLE_SIZE}};
            std::vector<VkWriteDescriptorSet> writes;
            for (uint32_t b = 0; b < 3; ++b) {
                VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
                w.dstBinding = b;
                w.descriptorCount = 1;
                w.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
                w.pBufferInfo = &infos[b];
                writes.push_back(w);
            }
            ctx->push_descriptors(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_.layout.get(), 0, writes);
            vkCmdPushConstants(cmd, pipeline_.layout.get(), VK_SHADER_STAGE_COMPUTE_BIT, 0, sizeof push, push);
            vkCmdDispatch(cmd, (push[0] + 63) / 64, push[1], 1);
            vk::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        std::vector<glm::vec3> result(count);
        const glm::vec4* mapped = static_cast<const glm::vec4*>(out.mapped());
        for (size_t i = 0; i < count; ++i)
            result[i] = glm::vec3(mapped[i]);
        return result;
    }

    /// Frame-to-frame motion of every vertex: block k+1 minus block k.
    std::vector<glm::vec3> deltas(const std::vector<glm::vec3>& frames) const {
        const size_t n = vertices_.size();
        std::vector<glm::vec3> d;
        for (size_t i = n; i < frames.size(); ++i)
            d.push_back(frames[i] - frames[i - n]);
        return d;
    }

    static float max_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
        float m = 0.0f;
        for (size_t i = 0; i < a.size(); ++i)
            m = std::max(m, glm::length(a[i] - b[i]));
        return m;
    }

    std::vector<EvalVertex> vertices_;

  private:
    vk::Pipeline make_pipeline() const {
        const std::string path = std::string(KOMOREBI_BINARY_DIR) + "/shaders/wind_eval.comp.spv";
        std::ifstream file(path, std::ios::binary | std::ios::ate);
        if (!file) throw RuntimeError("cannot open " + path);
        std::vector<uint32_t> words(size_t(file.tellg()) / 4);
        file.seekg(0);
        file.read(reinterpret_cast<char*>(words.data()), std::streamsize(words.size() * 4));
        VkDevice device = ctx->device();

        vk::Pipeline p;
        std::vector<VkDescriptorSetLayoutBinding> bindings;
        for (uint32_t b = 0; b < 3; ++b)
            bindings.push_back(vk::binding(b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT));
        VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
        set_info.flags = VK_DESCRIPTOR_SET_LAYOUT_CREATE_PUSH_DESCRIPTOR_BIT_KHR;
        set_info.bindingCount = uint32_t(bindings.size());
        set_info.pBindings = bindings.data();
        VkDescriptorSetLayout set = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &set));
        p.set_layout = vk::UniqueDescriptorSetLayout(device, set);
        VkPushConstantRange range{VK_SHADER_STAGE_COMPUTE_BIT, 0, 2 * sizeof(uint32_t)};
        VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
        layout_info.setLayoutCount = 1;
        layout_info.pSetLayouts = &set;
        layout_info.pushConstantRangeCount = 1;
        layout_info.pPushConstantRanges = &range;
        VkPipelineLayout layout = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));
        p.layout = vk::UniquePipelineLayout(device, layout);

        VkShaderModuleCreateInfo module_info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
        module_info.codeSize = words.size() * 4;
        module_info.pCode = words.data();
        VkShaderModule module = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateShaderModule(device, &module_info, nullptr, &module));
        vk::UniqueShaderModule owned(device, module);
        VkComputePipelineCreateInfo info{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
        info.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO};
        info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
        info.stage.module = module;
        info.stage.pName = "main";
        info.layout = layout;
        VkPipeline pipeline = VK_NULL_HANDLE;
        KMR_VK_CHECK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
        p.pipeline = vk::UniquePipeline(device, pipeline);
        return p;
    }

    vk::Pipeline pipeline_;
};

WindSettings breeze() {
    WindSettings s;
    s.strength = 1.0;
    s.direction_deg = 250.0;
    s.flutter = 1.0;
    return s;
}

TEST_F(WindShader, StillAirLeavesEveryVertexExactlyInPlace) {
    WindSettings still = breeze();
    still.strength = 0.0;
    const std::vector<WindGpu> winds = {make_wind_gpu(still, 0.0), make_wind_gpu(still, 17.3),
                                        make_wind_gpu(still, kWindPeriod - 1e-3), make_wind_gpu(still, 1e7)};
    const std::vector<glm::vec3> out = evaluate(winds);
    for (size_t k = 0; k < winds.size(); ++k)
        for (size_t i = 0; i < vertices_.size(); ++i)
            ASSERT_EQ(std::memcmp(&out[k * vertices_.size() + i], &vertices_[i].position, sizeof(glm::vec3)), 0)
                << "vertex " << i << " moved in still air (wind " << k << ")";
}

TEST_F(WindShader, BreezeMovesTwigsAndLeavesNotTheTrunkBase) {
    const std::vector<glm::vec3> out = evaluate({make_wind_gpu(breeze(), 33.0)});
    float most = 0.0f, base = 0.0f;
    for (size_t i = 0; i < vertices_.size(); ++i) {
        const float d = glm::length(out[i] - glm::vec3(vertices_[i].position));
        most = std::max(most, d);
        if (vertices_[i].weights.x == 0.0f && vertices_[i].weights.y == 0.0f) base = std::max(base, d);
    }
    EXPECT_GT(most, 0.02f) << "the breeze should move twig tips by centimetres";
    EXPECT_LT(most, 1.0f) << "but not by metres";
    EXPECT_EQ(base, 0.0f) << "zero weights mean the vertex does not move";
}

TEST_F(WindShader, TheCpuPoseMirrorsTheShader) {
    // casters/wind_pose.hpp poses the reference's casters: it must put every vertex where the
    // shader does, at any time, gust and strength (fp32 on both sides, sines of arguments of a
    // few hundred radians: 7.6 um apart at most on lavapipe, where a wrong term would be cm).
    WindSettings gusty = breeze();
    gusty.strength = 2.0;
    gusty.gust_frequency_hz = 0.3;
    const std::vector<WindGpu> winds = {make_wind_gpu(breeze(), 0.0), make_wind_gpu(breeze(), 33.0),
                                        make_wind_gpu(gusty, 71.4), make_wind_gpu(gusty, kWindPeriod - 1e-3)};
    const std::vector<glm::vec3> gpu = evaluate(winds);
    float worst = 0.0f, moved = 0.0f;
    for (size_t k = 0; k < winds.size(); ++k)
        for (size_t i = 0; i < vertices_.size(); ++i) {
            const EvalVertex& v = vertices_[i];
            const glm::vec3 cpu =
                wind_displace(glm::vec3(v.position), glm::vec3(v.pivot), glm::vec3(v.weights), winds[k]);
            worst = std::max(worst, glm::length(cpu - gpu[k * vertices_.size() + i]));
            moved = std::max(moved, glm::length(cpu - glm::vec3(v.position)));
        }
    std::printf("[ measured ] CPU pose against wind.glsl over %zu vertices and %zu winds: largest difference %.3g m "
                "(largest motion %.3g m)\n",
                vertices_.size(), winds.size(), double(worst), double(moved));
    EXPECT_GT(moved, 0.02f);
    EXPECT_LT(worst, 2e-5f);
}

TEST_F(WindShader, ContinuousAcrossTheTimeWrap) {
    const double eps = 1e-3;
    const WindSettings s = breeze();
    const std::vector<glm::vec3> across =
        evaluate({make_wind_gpu(s, kWindPeriod - eps), make_wind_gpu(s, kWindPeriod + eps)});
    const size_t n = vertices_.size();
    const std::vector<glm::vec3> before(across.begin(), across.begin() + long(n)),
        after(across.begin() + long(n), across.end());
    const float jump = max_distance(before, after);
    // The same 2 eps step anywhere else in the period: the largest honest motion.
    std::vector<WindGpu> pairs;
    for (int k = 1; k < 64; ++k) {
        const double t = kWindPeriod * k / 64.0;
        pairs.push_back(make_wind_gpu(s, t - eps));
        pairs.push_back(make_wind_gpu(s, t + eps));
    }
    const std::vector<glm::vec3> out = evaluate(pairs);
    float step = 0.0f;
    for (size_t k = 0; k < pairs.size(); k += 2) {
        const std::vector<glm::vec3> a(out.begin() + long(k * n), out.begin() + long((k + 1) * n));
        const std::vector<glm::vec3> b(out.begin() + long((k + 1) * n), out.begin() + long((k + 2) * n));
        step = std::max(step, max_distance(a, b));
    }
    std::printf("wrap jump %.3g m, largest 2 ms step elsewhere %.3g m\n", double(jump), double(step));
    EXPECT_GT(step, 0.0f);
    EXPECT_LE(jump, 1.05f * step + 1e-6f)
        << "jump at the wrap " << jump << " m vs the largest 2 ms step " << step << " m";
    EXPECT_LT(jump, 2e-3f);
}

TEST_F(WindShader, ThirtyDaysLaterAsSmoothAsAtTheStart) {
    const WindSettings s = breeze();
    const double start = 0.123, month = 30.0 * 86400.0;
    std::vector<WindGpu> early, late, naive;
    for (int k = 0; k <= 60; ++k) { // one second at 60 frames per second
        early.push_back(make_wind_gpu(s, start + k / 60.0));
        late.push_back(make_wind_gpu(s, month + start + k / 60.0));
        WindGpu unwrapped = late.back(); // what fp32 time without the wrap would give
        unwrapped.time_gust.x = float(month + start + k / 60.0);
        naive.push_back(unwrapped);
    }
    const std::vector<glm::vec3> d_early = deltas(evaluate(early));
    const std::vector<glm::vec3> d_late = deltas(evaluate(late));
    const std::vector<glm::vec3> d_naive = deltas(evaluate(naive));
    float largest = 0.0f;
    for (const glm::vec3& d : d_early)
        largest = std::max(largest, glm::length(d));
    ASSERT_GT(largest, 1e-3f) << "the breeze should move something each frame";
    const float drift = max_distance(d_early, d_late);
    std::printf("largest frame step %.3g m; 30-day drift %.3g m; unwrapped fp32 %.3g m\n", double(largest),
                double(drift), double(max_distance(d_early, d_naive)));
    EXPECT_LT(drift, 1e-5f) << "per-frame motion after 30 days differs from t = 0 by " << drift << " m";
    // The check has teeth: unwrapped fp32 time (0.25 s resolution at 30 days) stutters.
    EXPECT_GT(max_distance(d_early, d_naive), 100.0f * std::max(drift, 1e-6f));
}

} // namespace
} // namespace kmr
