#include "hud.hpp"

#include "komorebi/base/error.hpp"
#include "komorebi/harness/level_report.hpp"
#include "komorebi/vk/check.hpp"
#include "komorebi/vk/context.hpp"

#include <algorithm>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <cstdio>
#include <imgui.h>

namespace kmr::walkthrough {

namespace {

void check_imgui_vk(VkResult r) {
    if (r < 0) throw RuntimeError(std::string("Dear ImGui's Vulkan backend: ") + vk::result_name(r));
}

/// Loads what is in the target, draws over it, leaves it as a colour attachment: the
/// graph's barriers put it in and take it out of COLOR_ATTACHMENT_OPTIMAL.
UniqueRenderPass make_render_pass(VkDevice device, VkFormat format) {
    VkAttachmentDescription color{};
    color.format = format;
    color.samples = VK_SAMPLE_COUNT_1_BIT;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &ref;
    // The graph's barriers order the pass against everything else; these only say so.
    VkSubpassDependency deps[2] = {};
    deps[0].srcSubpass = VK_SUBPASS_EXTERNAL;
    deps[0].dstSubpass = 0;
    deps[0].srcStageMask = deps[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].srcSubpass = 0;
    deps[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    deps[1].srcStageMask = deps[1].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    deps[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    deps[1].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 1;
    info.pAttachments = &color;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 2;
    info.pDependencies = deps;
    VkRenderPass pass = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
    return UniqueRenderPass(device, pass);
}

/// auto, then every registered method (settings.hpp).
std::vector<KernelMethod> method_choices() {
    std::vector<KernelMethod> methods{KernelMethod::Auto};
    for (const KernelMethodInfo& m : kernel_methods())
        methods.push_back(m.method);
    return methods;
}

/// Sun panel: the clock or a fixed position, and the shape. Returns true when the shape changed.
bool sun_panel(SunSettings& sun) {
    bool shape_changed = false;
    ImGui::Checkbox("clock (date, time, place)", &sun.use_clock);
    if (sun.use_clock) {
        float hours = float(sun::time_of_day_hours(sun.time));
        if (ImGui::SliderFloat("time of day", &hours, 0.0f, 23.99f, "%.2f h"))
            sun.time = sun::at_time_of_day(sun.time, hours);
        int date[3] = {sun.time.year, sun.time.month, sun.time.day};
        if (ImGui::InputInt3("date Y M D", date)) {
            sun::CivilTime t = sun.time;
            t.year = date[0], t.month = date[1], t.day = date[2];
            try {
                sun::solar_position(t, sun.place);
                sun.time = t;
            } catch (const InputError&) { // keep the last valid date while typing
            }
        }
        float lat = float(sun.place.latitude_deg), lon = float(sun.place.longitude_deg);
        float zone = float(sun.time.utc_offset_hours);
        if (ImGui::SliderFloat("latitude", &lat, -89.9f, 89.9f, "%.4f")) sun.place.latitude_deg = lat;
        if (ImGui::SliderFloat("longitude", &lon, -180.0f, 180.0f, "%.4f")) sun.place.longitude_deg = lon;
        if (ImGui::SliderFloat("UTC offset", &zone, -12.0f, 14.0f, "%.1f h")) sun.time.utc_offset_hours = zone;
        update_sun_position(sun);
        ImGui::Text("sun: elevation %.2f, azimuth %.2f deg", sun.elevation_deg, sun.azimuth_deg);
    } else {
        float e = float(sun.elevation_deg), a = float(sun.azimuth_deg);
        if (ImGui::SliderFloat("elevation", &e, -10.0f, 90.0f, "%.1f deg")) sun.elevation_deg = e;
        if (ImGui::SliderFloat("azimuth", &a, 0.0f, 360.0f, "%.1f deg")) sun.azimuth_deg = a;
    }
    if (sun.elevation_deg <= 0.0) ImGui::TextColored({1, 0.6f, 0.3f, 1}, "below the horizon: dappled light skipped");
    int shape = int(sun.shape);
    shape_changed |= ImGui::RadioButton("disk", &shape, int(SunShapeChoice::Disk));
    ImGui::SameLine();
    shape_changed |= ImGui::RadioButton("eclipse", &shape, int(SunShapeChoice::Eclipse));
    ImGui::SameLine();
    shape_changed |= ImGui::RadioButton("star", &shape, int(SunShapeChoice::Star));
    sun.shape = SunShapeChoice(shape);
    if (sun.shape == SunShapeChoice::Eclipse) {
        float percent = float(sun.eclipse_percent);
        if (ImGui::SliderFloat("eclipse", &percent, 0.0f, 95.0f, "%.0f %% hidden")) sun.eclipse_percent = percent;
        shape_changed |= ImGui::IsItemDeactivatedAfterEdit(); // rebuild once, on release
    }
    return shape_changed;
}

void wind_panel(WindSettings& wind) {
    float strength = float(wind.strength), direction = float(wind.direction_deg);
    float gusts = float(wind.gust_frequency_hz), flutter = float(wind.flutter);
    if (ImGui::SliderFloat("strength", &strength, 0.0f, 3.0f, "%.2f")) wind.strength = strength;
    if (ImGui::SliderFloat("from", &direction, 0.0f, 360.0f, "%.0f deg")) wind.direction_deg = direction;
    if (ImGui::SliderFloat("gusts", &gusts, 0.0f, 0.5f, "%.3f Hz")) wind.gust_frequency_hz = gusts;
    if (ImGui::SliderFloat("flutter", &flutter, 0.0f, 2.0f, "%.2f")) wind.flutter = flutter;
    if (ImGui::Button("still")) wind.strength = 0.0;
}

void kernel_panel(WalkSettings& s, const DappledFrame* frame) {
    if (ImGui::BeginCombo("method", kernel_method_name(s.method))) {
        for (KernelMethod m : method_choices())
            if (ImGui::Selectable(kernel_method_name(m), m == s.method)) s.method = m;
        ImGui::EndCombo();
    }
    if (s.method == KernelMethod::Layered) ImGui::SliderInt("slabs", &s.layers, 1, 8);
    if (s.method == KernelMethod::Separable) ImGui::SliderInt("rank (0 auto)", &s.separable_rank, 0, 8);
    static const int sizes[] = {256, 512, 1024, 2048};
    int ground = int(s.ground_map);
    if (ImGui::BeginCombo("ground map", std::to_string(ground).c_str())) {
        for (int size : sizes)
            if (ImGui::Selectable(std::to_string(size).c_str(), size == ground)) s.ground_map = uint32_t(size);
        ImGui::EndCombo();
    }
    if (frame && frame->active)
        ImGui::TextWrapped("ran %s (%s); sun map %ux%u, texel %.1f mm, radius <= %.1f texels",
                           kernel_method_name(frame->method), frame->method_reason.c_str(), frame->ls.width,
                           frame->ls.height, frame->ls.texel * 1e3, frame->ls.max_kernel_radius_texels);
    if (frame && frame->active && !frame->off_ground.name.empty())
        ImGui::TextWrapped("off the ground: %s", frame->off_ground.name.c_str());
}

/// Each cascade level: what it ran and its texels rendered, filtered and kept (the level cache).
void cascades_panel(const std::vector<DappledFrame>& levels) {
    for (size_t k = 0; k < levels.size(); ++k) {
        const DappledFrame& f = levels[k];
        if (!f.active) {
            ImGui::TextWrapped("level %zu: %s", k, f.skipped.c_str());
            continue;
        }
        ImGui::TextWrapped("level %zu: %s, %.0f mm; %s", k, kernel_method_name(f.method), f.ls.texel * 1e3,
                           describe_texels(f.texels).c_str());
    }
}

void profiler_panel(const FrameStats& stats) {
    ImGui::Text("frame %.1f ms, GPU %.1f ms", stats.cpu_median(), stats.gpu_median());
    ImGui::TextDisabled("medians of the last 60 frames");
    const std::vector<float> gpu = stats.gpu_history(), cpu = stats.cpu_history();
    const float top = std::max(1.0f, cpu.empty() ? 1.0f : *std::max_element(cpu.begin(), cpu.end()));
    ImGui::PlotLines("frame ms", cpu.data(), int(cpu.size()), 0, nullptr, 0.0f, top, ImVec2(0, 40));
    ImGui::PlotLines("GPU ms", gpu.data(), int(gpu.size()), 0, nullptr, 0.0f, top, ImVec2(0, 40));
    if (ImGui::BeginTable("passes", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingStretchProp)) {
        ImGui::TableSetupColumn("pass");
        ImGui::TableSetupColumn("GPU ms (median)");
        ImGui::TableHeadersRow();
        for (const auto& [name, ms] : stats.pass_medians()) {
            ImGui::TableNextRow();
            ImGui::TableNextColumn();
            ImGui::TextUnformatted(name.c_str());
            ImGui::TableNextColumn();
            ImGui::Text("%.2f", ms);
        }
        ImGui::EndTable();
    }
}

} // namespace

Hud::Hud(const vk::Context& ctx, GLFWwindow* window, VkFormat format) : ctx_(ctx) {
    VkDevice device = ctx.device();
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
    VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool_info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    pool_info.maxSets = 8;
    pool_info.poolSizeCount = 1;
    pool_info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool));
    pool_ = vk::UniqueDescriptorPool(device, pool);
    render_pass_ = make_render_pass(device, format);

    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr; // no imgui.ini next to the user's files
    ImGui::StyleColorsDark();
    ImGui::GetStyle().Alpha = 0.92f;
    ImGui_ImplGlfw_InitForVulkan(window, true);
    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = ctx.instance();
    info.PhysicalDevice = ctx.physical_device();
    info.Device = device;
    info.QueueFamily = ctx.queue_family();
    info.Queue = ctx.queue();
    info.DescriptorPool = pool;
    info.MinImageCount = 2;
    info.ImageCount = 4; // vertex buffers rotate over more frames than are ever in flight
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = check_imgui_vk;
    ImGui_ImplVulkan_Init(&info, render_pass_.get());
    ctx.submit_and_wait([](VkCommandBuffer cmd) { ImGui_ImplVulkan_CreateFontsTexture(cmd); });
    ImGui_ImplVulkan_DestroyFontUploadObjects();
}

Hud::~Hud() {
    vkDeviceWaitIdle(ctx_.device());
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

bool Hud::wants_mouse() const {
    return ImGui::GetIO().WantCaptureMouse;
}
bool Hud::wants_keyboard() const {
    return ImGui::GetIO().WantCaptureKeyboard;
}

HudActions Hud::build(WalkSettings& settings, const HudInfo& info) {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    HudActions actions;
    ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Komorebi");
    ImGui::Text("%s", info.device.c_str());
    ImGui::Text("camera %.2f %.2f %.2f  t = %.1f s", info.camera.x, info.camera.y, info.camera.z, info.sim_seconds);
    ImGui::TextDisabled("WASD/QE move, right mouse: look");
    ImGui::TextDisabled("shift: fast, F12 or P: screenshot");
    if (ImGui::CollapsingHeader("Sun", ImGuiTreeNodeFlags_DefaultOpen)) actions.shape_changed = sun_panel(settings.sun);
    if (ImGui::CollapsingHeader("Wind", ImGuiTreeNodeFlags_DefaultOpen)) wind_panel(settings.wind);
    if (ImGui::CollapsingHeader("Sun kernel", ImGuiTreeNodeFlags_DefaultOpen)) kernel_panel(settings, info.frame);
    if (info.levels && ImGui::CollapsingHeader("Cascades")) cascades_panel(*info.levels);
    actions.screenshot = ImGui::Button("screenshot");
    ImGui::SameLine();
    actions.reset_camera = ImGui::Button("reset camera");
    if (!info.last_screenshot.empty()) ImGui::TextWrapped("wrote %s", info.last_screenshot.c_str());
    ImGui::End();

    // The profiler in its own window, top right.
    const ImVec2 display = ImGui::GetIO().DisplaySize;
    ImGui::SetNextWindowPos(ImVec2(std::max(8.0f, display.x - 328.0f), 8), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(320, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("Profiler");
    if (info.stats) profiler_panel(*info.stats);
    ImGui::End();
    return actions;
}

VkFramebuffer Hud::framebuffer(VkImageView view, VkExtent2D extent) {
    auto it = framebuffers_.find(view);
    if (it != framebuffers_.end()) return it->second.get();
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = render_pass_.get();
    info.attachmentCount = 1;
    info.pAttachments = &view;
    info.width = extent.width;
    info.height = extent.height;
    info.layers = 1;
    VkFramebuffer fb = VK_NULL_HANDLE;
    KMR_VK_CHECK(vkCreateFramebuffer(ctx_.device(), &info, nullptr, &fb));
    return framebuffers_.emplace(view, UniqueFramebuffer(ctx_.device(), fb)).first->second.get();
}

graph::ImageHandle Hud::add_pass(graph::RenderGraph& graph, graph::ImageHandle target, uint32_t generation) {
    if (generation != generation_) {
        // A new swapchain: its recreation waited for the device, and no frame since has
        // used the old framebuffers (whose views are gone, and whose handles may come back).
        framebuffers_.clear();
        generation_ = generation;
    }
    ImGui::Render();
    ImDrawData* draw_data = ImGui::GetDrawData();
    struct HudData {
        graph::ImageHandle color;
    };
    const HudData& hud = graph.add_pass<HudData>(
        "hud", graph::PassKind::Graphics,
        [&](graph::PassBuilder& b, HudData& d) { d.color = b.color_output(target, graph::LoadOp::Load); },
        [this, draw_data](const HudData& d, graph::PassContext& c) {
            const VkExtent2D extent = c.extent(d.color);
            VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
            begin.renderPass = render_pass_.get();
            begin.framebuffer = framebuffer(c.view(d.color), extent);
            begin.renderArea = {{0, 0}, extent};
            vkCmdBeginRenderPass(c.cmd(), &begin, VK_SUBPASS_CONTENTS_INLINE);
            ImGui_ImplVulkan_RenderDrawData(draw_data, c.cmd());
            vkCmdEndRenderPass(c.cmd());
        });
    return hud.color;
}

} // namespace kmr::walkthrough
