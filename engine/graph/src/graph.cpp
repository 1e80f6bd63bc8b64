// The builder: records passes, resources and versions, and rejects stale handles and
// double writers at the moment they are declared.

#include "komorebi/graph/graph.hpp"

#include "komorebi/graph/error.hpp"

namespace kmr::graph {

namespace {

const char* type_name(ResourceType type) {
    return type == ResourceType::Image ? "image" : "buffer";
}

Access shader_access(Shader stage, Access vertex, Access fragment, Access compute) {
    switch (stage) {
    case Shader::Vertex:
        return vertex;
    case Shader::Fragment:
        return fragment;
    case Shader::Compute:
        return compute;
    }
    return compute;
}

// Storage accesses exist for fragment and compute only.
Access storage_access(Shader stage, Access fragment, Access compute, const std::string& pass) {
    if (stage == Shader::Vertex)
        throw GraphError("pass '" + pass + "': storage access from the vertex stage is not supported", pass);
    return stage == Shader::Fragment ? fragment : compute;
}

} // namespace

// ---- RenderGraph ---------------------------------------------------------------------------

PassId RenderGraph::begin_pass(std::string name, PassKind kind) {
    if (name.empty()) throw GraphError("a pass needs a name");
    PassDecl pass;
    pass.name = std::move(name);
    pass.kind = kind;
    passes_.push_back(std::move(pass));
    return PassId{static_cast<uint32_t>(passes_.size() - 1)};
}

uint32_t RenderGraph::add_resource(ResourceDecl decl) {
    if (decl.name.empty()) throw GraphError("a resource needs a name");
    if (decl.type == ResourceType::Image) {
        const ImageDesc& d = decl.image;
        if (d.width == 0 || d.height == 0 || d.mip_levels == 0)
            throw GraphError("image '" + decl.name + "' has a zero extent or mip count", {}, decl.name);
        if (d.format == VK_FORMAT_UNDEFINED) throw GraphError("image '" + decl.name + "' has no format", {}, decl.name);
    } else if (decl.buffer.size == 0) {
        throw GraphError("buffer '" + decl.name + "' has size 0", {}, decl.name);
    }
    resources_.push_back(std::move(decl));
    return static_cast<uint32_t>(resources_.size() - 1);
}

ImageHandle RenderGraph::create_image(std::string name, const ImageDesc& desc) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.type = ResourceType::Image;
    decl.image = desc;
    return ImageHandle{add_resource(std::move(decl)), 0};
}

BufferHandle RenderGraph::create_buffer(std::string name, const BufferDesc& desc) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.type = ResourceType::Buffer;
    decl.buffer = desc;
    return BufferHandle{add_resource(std::move(decl)), 0};
}

ImageHandle RenderGraph::import_image(std::string name, const ImportedImage& image) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.type = ResourceType::Image;
    decl.imported = true;
    decl.image = image.desc;
    decl.vk_image = image.image;
    decl.vk_view = image.view;
    decl.initial = image.initial;
    decl.final = image.final;
    decl.writers = {kImportWriter};
    return ImageHandle{add_resource(std::move(decl)), 0};
}

BufferHandle RenderGraph::import_buffer(std::string name, const ImportedBuffer& buffer) {
    ResourceDecl decl;
    decl.name = std::move(name);
    decl.type = ResourceType::Buffer;
    decl.imported = true;
    decl.buffer = buffer.desc;
    decl.vk_buffer = buffer.buffer;
    decl.initial = buffer.initial;
    decl.final = buffer.final;
    decl.initial.layout = decl.final.layout = VK_IMAGE_LAYOUT_UNDEFINED;
    decl.writers = {kImportWriter};
    return BufferHandle{add_resource(std::move(decl)), 0};
}

void RenderGraph::add_output(uint32_t resource, uint32_t version, ResourceType type, const char* verb) {
    if (resource >= resources_.size() || resources_[resource].type != type || version > resources_[resource].latest())
        throw GraphError(std::string(verb) + ": invalid " + type_name(type) + " handle");
    outputs_.emplace_back(resource, version);
}

void RenderGraph::present(ImageHandle image) {
    add_output(image.index, image.version, ResourceType::Image, "present");
    ResourceDecl& r = resources_[image.index];
    if (!r.imported)
        throw GraphError("present: '" + r.name + "' is a transient; only imported images can be presented", {}, r.name);
    const AccessInfo& info = access_info(Access::Present);
    r.final = {info.stages, info.access, info.layout};
}

void RenderGraph::mark_output(ImageHandle image) {
    add_output(image.index, image.version, ResourceType::Image, "mark_output");
}

void RenderGraph::mark_output(BufferHandle buffer) {
    add_output(buffer.index, buffer.version, ResourceType::Buffer, "mark_output");
}

void RenderGraph::add_dependency(PassId before, PassId after) {
    if (before.index >= passes_.size() || after.index >= passes_.size())
        throw GraphError("add_dependency: invalid pass id");
    if (before.index == after.index)
        throw GraphError("add_dependency: pass '" + passes_[before.index].name + "' cannot depend on itself",
                         passes_[before.index].name);
    passes_[after.index].after.push_back(before.index);
}

// ---- PassBuilder ---------------------------------------------------------------------------

ImageHandle PassBuilder::create_image(std::string name, const ImageDesc& desc) {
    return graph_.create_image(std::move(name), desc);
}

BufferHandle PassBuilder::create_buffer(std::string name, const BufferDesc& desc) {
    return graph_.create_buffer(std::move(name), desc);
}

void PassBuilder::read(uint32_t resource, uint32_t version, ResourceType type, Access access) {
    PassDecl& pass = graph_.passes_[pass_];
    if (resource >= graph_.resources_.size() || graph_.resources_[resource].type != type)
        throw GraphError("pass '" + pass.name + "' uses an invalid " + type_name(type) + " handle (" +
                             access_info(access).name + ")",
                         pass.name);
    const ResourceDecl& r = graph_.resources_[resource];
    if (version > r.latest())
        throw GraphError("pass '" + pass.name + "' uses '" + r.name + "' version " + std::to_string(version) +
                             ", which does not exist",
                         pass.name, r.name);
    // Reading the version this very pass replaces is a read-modify-write, not stale.
    bool own_write = version + 1 == r.latest() && r.writers[r.latest()] == int32_t(pass_);
    if (version < r.latest() && !own_write) {
        int32_t later = r.writers[version + 1];
        throw GraphError("pass '" + pass.name + "' reads '" + r.name + "' version " + std::to_string(version) +
                             ", but pass '" + graph_.passes_[later].name + "' wrote version " +
                             std::to_string(version + 1) +
                             " after it (stale handle; use the handle that write returned)",
                         pass.name, r.name);
    }
    pass.accesses.push_back({resource, version, access, LoadOp::Load});
}

uint32_t PassBuilder::write(uint32_t resource, uint32_t version, ResourceType type, Access access, LoadOp load) {
    PassDecl& pass = graph_.passes_[pass_];
    if (resource >= graph_.resources_.size() || graph_.resources_[resource].type != type)
        throw GraphError("pass '" + pass.name + "' uses an invalid " + type_name(type) + " handle (" +
                             access_info(access).name + ")",
                         pass.name);
    ResourceDecl& r = graph_.resources_[resource];
    if (version > r.latest())
        throw GraphError("pass '" + pass.name + "' uses '" + r.name + "' version " + std::to_string(version) +
                             ", which does not exist",
                         pass.name, r.name);
    if (r.writers[r.latest()] == int32_t(pass_))
        throw GraphError("pass '" + pass.name + "' writes '" + r.name +
                             "' twice; declare one write per resource and pass",
                         pass.name, r.name);
    if (version < r.latest()) {
        int32_t other = r.writers[version + 1];
        throw GraphError("pass '" + pass.name + "' writes '" + r.name + "' version " + std::to_string(version) +
                             ", which pass '" + graph_.passes_[other].name +
                             "' already wrote: two writers of one version (use the handle '" +
                             graph_.passes_[other].name + "' returned)",
                         pass.name, r.name);
    }
    r.writers.push_back(int32_t(pass_));
    pass.accesses.push_back({resource, r.latest(), access, load});
    return r.latest();
}

ImageHandle PassBuilder::sample(ImageHandle image, Shader stage) {
    read(image.index, image.version, ResourceType::Image,
         shader_access(stage, Access::SampledVertex, Access::SampledFragment, Access::SampledCompute));
    return image;
}

ImageHandle PassBuilder::read_storage(ImageHandle image, Shader stage) {
    const std::string& name = graph_.passes_[pass_].name;
    read(image.index, image.version, ResourceType::Image,
         storage_access(stage, Access::StorageReadFragment, Access::StorageReadCompute, name));
    return image;
}

BufferHandle PassBuilder::read_storage(BufferHandle buffer, Shader stage) {
    const std::string& name = graph_.passes_[pass_].name;
    read(buffer.index, buffer.version, ResourceType::Buffer,
         storage_access(stage, Access::StorageReadFragment, Access::StorageReadCompute, name));
    return buffer;
}

ImageHandle PassBuilder::write_storage(ImageHandle image, Shader stage) {
    const std::string& name = graph_.passes_[pass_].name;
    Access a = storage_access(stage, Access::StorageWriteFragment, Access::StorageWriteCompute, name);
    return {image.index, write(image.index, image.version, ResourceType::Image, a, LoadOp::Load)};
}

BufferHandle PassBuilder::write_storage(BufferHandle buffer, Shader stage) {
    const std::string& name = graph_.passes_[pass_].name;
    Access a = storage_access(stage, Access::StorageWriteFragment, Access::StorageWriteCompute, name);
    return {buffer.index, write(buffer.index, buffer.version, ResourceType::Buffer, a, LoadOp::Load)};
}

ImageHandle PassBuilder::color_output(ImageHandle image, LoadOp load) {
    Access a = load == LoadOp::Load ? Access::ColorOutputLoad : Access::ColorOutput;
    return {image.index, write(image.index, image.version, ResourceType::Image, a, load)};
}

ImageHandle PassBuilder::depth_output(ImageHandle image, LoadOp load) {
    Access a = load == LoadOp::Load ? Access::DepthOutputLoad : Access::DepthOutput;
    return {image.index, write(image.index, image.version, ResourceType::Image, a, load)};
}

ImageHandle PassBuilder::depth_read(ImageHandle image) {
    read(image.index, image.version, ResourceType::Image, Access::DepthRead);
    return image;
}

ImageHandle PassBuilder::transfer_src(ImageHandle image) {
    read(image.index, image.version, ResourceType::Image, Access::TransferSrc);
    return image;
}

BufferHandle PassBuilder::transfer_src(BufferHandle buffer) {
    read(buffer.index, buffer.version, ResourceType::Buffer, Access::TransferSrc);
    return buffer;
}

ImageHandle PassBuilder::transfer_dst(ImageHandle image) {
    return {image.index, write(image.index, image.version, ResourceType::Image, Access::TransferDst, LoadOp::Load)};
}

BufferHandle PassBuilder::transfer_dst(BufferHandle buffer) {
    return {buffer.index, write(buffer.index, buffer.version, ResourceType::Buffer, Access::TransferDst, LoadOp::Load)};
}

BufferHandle PassBuilder::uniform(BufferHandle buffer, Shader stage) {
    read(buffer.index, buffer.version, ResourceType::Buffer,
         shader_access(stage, Access::UniformVertex, Access::UniformFragment, Access::UniformCompute));
    return buffer;
}

BufferHandle PassBuilder::vertex_buffer(BufferHandle buffer) {
    read(buffer.index, buffer.version, ResourceType::Buffer, Access::VertexBuffer);
    return buffer;
}

BufferHandle PassBuilder::index_buffer(BufferHandle buffer) {
    read(buffer.index, buffer.version, ResourceType::Buffer, Access::IndexBuffer);
    return buffer;
}

BufferHandle PassBuilder::indirect(BufferHandle buffer) {
    read(buffer.index, buffer.version, ResourceType::Buffer, Access::IndirectBuffer);
    return buffer;
}

void PassBuilder::side_effect() {
    graph_.passes_[pass_].side_effect = true;
}

void PassBuilder::enable_if(bool enabled) {
    graph_.passes_[pass_].enabled = enabled;
}

void PassBuilder::after(PassId before) {
    graph_.add_dependency(before, PassId{pass_});
}

} // namespace kmr::graph
