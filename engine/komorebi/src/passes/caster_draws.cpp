#include "passes/caster_draws.hpp"

#include "komorebi/vk/context.hpp"

namespace kmr {

glm::vec4 material_constants(const GpuMaterial& m) {
    return {m.alpha_mode, m.alpha_cutoff, m.base_alpha, m.has_texture};
}

vk::GraphicsPipelineDesc sun_raster_desc(const char* fragment_shader, uint32_t push_bytes) {
    vk::GraphicsPipelineDesc desc;
    desc.vertex_shader = "sun_map.vert";
    desc.fragment_shader = fragment_shader;
    desc.bindings = {vk::binding(0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT)};
    desc.push_constant_bytes = push_bytes;
    desc.vertex_bindings = caster_vertex_bindings();
    desc.vertex_attributes = caster_vertex_attributes();
    desc.cull_mode = VK_CULL_MODE_NONE; // both faces of every triangle cast
    return desc;
}

void set_full_viewport(VkCommandBuffer cmd, VkExtent2D extent) {
    VkViewport viewport{0, 0, float(extent.width), float(extent.height), 0, 1};
    VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void draw_casters(const vk::Context& ctx, VkCommandBuffer cmd, const GpuScene& scene, const vk::Pipeline& pipeline,
                  std::span<const DrawRun> runs, std::span<const VkWriteDescriptorSet> extra_writes,
                  const std::function<void(const GpuDraw&)>& push) {
    if (runs.empty()) return;
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.pipeline.get());
    const VkDeviceSize offsets[2] = {0, 0};
    const VkBuffer buffers[2] = {scene.vertices().handle(), scene.instances().handle()};
    vkCmdBindVertexBuffers(cmd, 0, 2, buffers, offsets);
    VkBuffer bound = buffers[1]; // binding 1: the scene's instances, or a host's for its meshes
    VkDeviceSize bound_offset = 0;
    VkBuffer bound_vertices = buffers[0]; // binding 0: the scene's vertices, or a host's for its meshes
    VkDeviceSize bound_vertex_offset = 0;
    vkCmdBindIndexBuffer(cmd, scene.indices().handle(), 0, VK_INDEX_TYPE_UINT32);
    std::vector<VkWriteDescriptorSet> writes(1 + extra_writes.size());
    std::copy(extra_writes.begin(), extra_writes.end(), writes.begin() + 1);
    for (size_t r = 0; r < runs.size(); ++r) {
        const GpuDraw& draw = scene.draws()[runs[r].draw];
        VkDescriptorImageInfo image{scene.sampler(), scene.texture_view(draw.texture),
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
        VkWriteDescriptorSet& w = writes[0];
        w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = 0;
        w.descriptorCount = 1;
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &image;
        ctx.push_descriptors(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline.layout.get(), 0, writes);
        push(draw);
        const VkBuffer instances = draw.host_instances ? draw.host_instances : buffers[1];
        const VkDeviceSize offset = draw.host_instances ? draw.host_offset : 0;
        if (instances != bound || offset != bound_offset) {
            vkCmdBindVertexBuffers(cmd, 1, 1, &instances, &offset);
            bound = instances, bound_offset = offset;
        }
        const VkBuffer vertices = draw.host_vertices ? draw.host_vertices : buffers[0];
        const VkDeviceSize vertex_offset = draw.host_vertices ? draw.host_vertex_offset : 0;
        if (vertices != bound_vertices || vertex_offset != bound_vertex_offset) {
            vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &vertex_offset);
            bound_vertices = vertices, bound_vertex_offset = vertex_offset;
        }
        for (const uint32_t mesh = runs[r].draw;; ++r) {
            const GpuLod& lod = draw.lods[runs[r].lod];
            vkCmdDrawIndexed(cmd, lod.index_count, runs[r].instance_count, lod.first_index, lod.vertex_offset,
                             runs[r].first_instance);
            if (r + 1 == runs.size() || runs[r + 1].draw != mesh) break;
        }
    }
}

} // namespace kmr
