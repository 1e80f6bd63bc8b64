#include "window.hpp"

#define GLFW_INCLUDE_VULKAN
#include "komorebi/base/error.hpp"
#include "komorebi/vk/check.hpp"

#include <GLFW/glfw3.h>

namespace kmr::samples {

namespace {

std::string glfw_error() {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : "unknown GLFW error";
}

} // namespace

Window::Window(const std::string& title, uint32_t width, uint32_t height) {
    if (!glfwInit()) throw RuntimeError("cannot open a window: " + glfw_error() + " (no display? try xvfb-run)");
    if (!glfwVulkanSupported()) {
        glfwTerminate();
        throw RuntimeError("GLFW finds no Vulkan loader");
    }
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (!window_) {
        const std::string why = glfw_error();
        glfwTerminate();
        throw RuntimeError("cannot open a window: " + why);
    }
}

Window::~Window() {
    if (window_) glfwDestroyWindow(window_);
    glfwTerminate();
}

std::vector<std::string> Window::required_extensions() {
    uint32_t n = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&n);
    if (!names) throw RuntimeError("GLFW cannot present with Vulkan here: " + glfw_error());
    return std::vector<std::string>(names, names + n);
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
    VkSurfaceKHR surface = VK_NULL_HANDLE;
    KMR_VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
    return surface;
}

VkExtent2D Window::framebuffer_size() const {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return {uint32_t(w), uint32_t(h)};
}

bool Window::should_close() const {
    return glfwWindowShouldClose(window_);
}
void Window::poll() const {
    glfwPollEvents();
}
void Window::resize(uint32_t width, uint32_t height) {
    glfwSetWindowSize(window_, int(width), int(height));
}

} // namespace kmr::samples
