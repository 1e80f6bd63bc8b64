#pragma once
// The frame graph builder. Each frame rebuilds the graph: declare resources and passes,
// say which handles leave the frame (present / mark_output), compile, execute.
//
//   RenderGraph graph;
//   auto swap = graph.import_image("swapchain", swapchain_import);
//   ImageHandle hdr;
//   graph.add_pass("sun", PassKind::Compute,
//       [&](PassBuilder& b) {
//           hdr = b.create_image("hdr", {1024, 1024, VK_FORMAT_R16G16B16A16_SFLOAT});
//           hdr = b.write_storage(hdr);
//       },
//       [&](PassContext& ctx) { /* vkCmdDispatch(ctx.cmd(), ...) */ });
//   graph.add_pass("tonemap", PassKind::Graphics,
//       [&](PassBuilder& b) { b.sample(hdr, Shader::Fragment); swap = b.color_output(swap); },
//       [&](PassContext& ctx) { /* draw */ });
//   graph.present(swap);
//   CompiledGraph compiled = graph.compile();

#include "komorebi/graph/compiled.hpp"
#include "komorebi/graph/handles.hpp"
#include "komorebi/graph/pass_context.hpp"

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace kmr::graph {

class RenderGraph;

/// Declares how one pass uses resources. Reads return the handle they declare (keep it in
/// the pass's data: `d.sat = b.read_storage(sat);`); writes return the next version and are
/// [[nodiscard]]: later passes must use the returned handle, and reading
/// or writing an older one throws GraphError naming the pass and the resource.
class PassBuilder {
  public:
    /// A transient image the graph allocates (and may alias with others):
    ///   auto depth = b.create_image("depth", {w, h, VK_FORMAT_D32_SFLOAT});
    ImageHandle create_image(std::string name, const ImageDesc& desc);
    /// A transient buffer: auto counts = b.create_buffer("counts", {4096});
    BufferHandle create_buffer(std::string name, const BufferDesc& desc);

    /// Sampled read through a combined image sampler: d.hdr = b.sample(hdr, Shader::Compute);
    ImageHandle sample(ImageHandle image, Shader stage = Shader::Fragment);
    /// Storage read (imageLoad): d.mask = b.read_storage(mask, Shader::Compute);
    ImageHandle read_storage(ImageHandle image, Shader stage = Shader::Compute);
    /// Storage buffer read: d.counts = b.read_storage(counts);
    BufferHandle read_storage(BufferHandle buffer, Shader stage = Shader::Compute);
    /// Storage write (imageStore); previous contents are kept where not written:
    ///   v = b.write_storage(v);
    [[nodiscard]] ImageHandle write_storage(ImageHandle image, Shader stage = Shader::Compute);
    /// Storage buffer write: counts = b.write_storage(counts);
    [[nodiscard]] BufferHandle write_storage(BufferHandle buffer, Shader stage = Shader::Compute);
    /// Colour attachment of a graphics pass: swap = b.color_output(swap, LoadOp::Clear);
    [[nodiscard]] ImageHandle color_output(ImageHandle image, LoadOp load = LoadOp::Clear);
    /// Depth attachment, tested and written: depth = b.depth_output(depth);
    [[nodiscard]] ImageHandle depth_output(ImageHandle image, LoadOp load = LoadOp::Clear);
    /// Depth attachment, tested but not written (read-only layout): b.depth_read(depth);
    ImageHandle depth_read(ImageHandle image);
    /// Copy source: d.image = b.transfer_src(image);
    ImageHandle transfer_src(ImageHandle image);
    /// Copy source: d.buffer = b.transfer_src(buffer);
    BufferHandle transfer_src(BufferHandle buffer);
    /// Copy or clear destination: image = b.transfer_dst(image);
    [[nodiscard]] ImageHandle transfer_dst(ImageHandle image);
    /// Copy or fill destination: buffer = b.transfer_dst(buffer);
    [[nodiscard]] BufferHandle transfer_dst(BufferHandle buffer);
    /// Uniform buffer read: b.uniform(params, Shader::Compute);
    BufferHandle uniform(BufferHandle buffer, Shader stage);
    /// Vertex buffer read: b.vertex_buffer(vertices);
    BufferHandle vertex_buffer(BufferHandle buffer);
    /// Index buffer read: b.index_buffer(indices);
    BufferHandle index_buffer(BufferHandle buffer);
    /// Indirect draw or dispatch arguments: b.indirect(args);
    BufferHandle indirect(BufferHandle buffer);

    /// The pass does something outside the graph (readback, timing) and is never culled
    /// by reference counting: b.side_effect();
    void side_effect();
    /// Runs this frame only when `enabled`: b.enable_if(settings.debug_overlay);
    /// A disabled pass is culled, and so is every pass that needs a version it would have
    /// written (transitively); outputs lost that way are listed in dropped_outputs.
    void enable_if(bool enabled);

    /// Makes this pass run after `before` although they share no resource:
    ///   b.after(upload_pass);
    void after(PassId before);

  private:
    friend class RenderGraph;
    PassBuilder(RenderGraph& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
    void read(uint32_t resource, uint32_t version, ResourceType type, Access access);
    uint32_t write(uint32_t resource, uint32_t version, ResourceType type, Access access, LoadOp load);

    RenderGraph& graph_;
    uint32_t pass_;
};

/// A frame's passes and resources. Rebuild it every frame; compile() is cheap.
class RenderGraph {
  public:
    /// Declares a pass: `setup` runs now and declares its resource uses; `execute` runs when
    /// the compiled graph executes, unless the pass is culled.
    ///   graph.add_pass("clear", PassKind::Transfer,
    ///       [&](PassBuilder& b) { img = b.transfer_dst(img); },
    ///       [=](PassContext& ctx) { vkCmdClearColorImage(ctx.cmd(), ctx.image(img), ...); });
    template <typename Setup> PassId add_pass(std::string name, PassKind kind, Setup&& setup, ExecuteFn execute) {
        PassId id = begin_pass(std::move(name), kind);
        PassBuilder builder(*this, id.index);
        setup(builder);
        passes_[id.index].execute = std::move(execute);
        return id;
    }

    /// Filament's form: the pass's handles live in a `Data` struct that setup fills and
    /// execute reads. Returns the Data, valid as long as the compiled graph.
    ///   struct Blur { ImageHandle in, out; };
    ///   const Blur& blur = graph.add_pass<Blur>("blur", PassKind::Compute,
    ///       [&](PassBuilder& b, Blur& d) { d.in = hdr; b.sample(d.in, Shader::Compute); ... },
    ///       [](const Blur& d, PassContext& ctx) { ... });
    template <typename Data, typename Setup, typename Execute>
    const Data& add_pass(std::string name, PassKind kind, Setup&& setup, Execute&& execute) {
        auto data = std::make_shared<Data>();
        PassId id = begin_pass(std::move(name), kind);
        PassBuilder builder(*this, id.index);
        setup(builder, *data);
        passes_[id.index].execute = [data, exec = std::forward<Execute>(execute)](PassContext& ctx) {
            exec(static_cast<const Data&>(*data), ctx);
        };
        return *data;
    }

    /// A transient image outside any pass: auto hdr = graph.create_image("hdr", desc);
    ImageHandle create_image(std::string name, const ImageDesc& desc);
    /// A transient buffer outside any pass.
    BufferHandle create_buffer(std::string name, const BufferDesc& desc);
    /// An image the graph does not own; version 0 holds its incoming contents:
    ///   auto swap = graph.import_image("swapchain", {image, view, desc, initial, final});
    ImageHandle import_image(std::string name, const ImportedImage& image);
    /// A buffer the graph does not own: auto readback = graph.import_buffer("readback", b);
    BufferHandle import_buffer(std::string name, const ImportedBuffer& buffer);

    /// Roots culling at `image` (which must be imported) and leaves it in PRESENT_SRC_KHR:
    ///   graph.present(swap);
    void present(ImageHandle image);
    /// Roots culling at this version; a transient output lives to the end of the frame:
    ///   graph.mark_output(visibility);
    void mark_output(ImageHandle image);
    /// As above, for a buffer.
    void mark_output(BufferHandle buffer);
    /// `after` runs after `before` although they share no resource.
    void add_dependency(PassId before, PassId after);

    /// Validates, culls, orders, computes lifetimes, aliases transients and derives
    /// barriers. Throws GraphError on declaration mistakes.
    CompiledGraph compile(const CompileOptions& options = {}) const;

    /// Declared passes, in declaration order.
    const std::vector<PassDecl>& passes() const { return passes_; }
    /// Declared resources; a handle's index points here.
    const std::vector<ResourceDecl>& resources() const { return resources_; }
    /// The (resource, version) pairs rooting culling.
    const std::vector<std::pair<uint32_t, uint32_t>>& outputs() const { return outputs_; }

  private:
    friend class PassBuilder;
    PassId begin_pass(std::string name, PassKind kind);
    uint32_t add_resource(ResourceDecl decl);
    void add_output(uint32_t resource, uint32_t version, ResourceType type, const char* verb);

    std::vector<PassDecl> passes_;
    std::vector<ResourceDecl> resources_;
    std::vector<std::pair<uint32_t, uint32_t>> outputs_;
};

} // namespace kmr::graph
