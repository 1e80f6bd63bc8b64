#pragma once
// A GLFW window for Vulkan (no client API): the instance extensions it needs, its surface
// and its framebuffer size. Owns glfwInit/glfwTerminate for its lifetime.

#include <string>
#include <vector>
#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace kmr::samples {

class Window {
  public:
    /// Opens a resizable window; throws kmr::RuntimeError naming GLFW's error when there is
    /// no display (run under Xvfb on a headless machine).
    Window(const std::string& title, uint32_t width, uint32_t height);
    ~Window();
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    /// Instance extensions the surface needs (VK_KHR_surface plus the platform's).
    static std::vector<std::string> required_extensions();
    /// Creates the surface; the Context owns and destroys it.
    VkSurfaceKHR create_surface(VkInstance instance) const;
    /// Current framebuffer size in pixels; 0 x 0 while minimised.
    VkExtent2D framebuffer_size() const;
    bool should_close() const;
    void poll() const;
    /// Asks the window system for a new size (used by tests to exercise recreation).
    void resize(uint32_t width, uint32_t height);
    GLFWwindow* handle() const { return window_; }

  private:
    GLFWwindow* window_ = nullptr;
};

} // namespace kmr::samples
