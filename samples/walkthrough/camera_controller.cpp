#include "camera_controller.hpp"

#include <GLFW/glfw3.h>
#include <algorithm>
#include <cmath>

namespace kmr::walkthrough {

namespace {

glm::dvec3 look_direction(double yaw, double pitch) {
    return {std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}

} // namespace

FlyInput read_fly_input(GLFWwindow* window, CursorState& cursor, bool hud_wants_mouse, bool hud_wants_keyboard) {
    FlyInput in;
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(window, &x, &y);
    const bool looking = !hud_wants_mouse && glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    if (looking && cursor.looking) in.mouse_dx = x - cursor.x, in.mouse_dy = y - cursor.y;
    cursor = {x, y, looking};
    in.looking = looking;
    if (hud_wants_keyboard) return in;
    auto down = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS; };
    in.forward = down(GLFW_KEY_W) || down(GLFW_KEY_UP);
    in.back = down(GLFW_KEY_S) || down(GLFW_KEY_DOWN);
    in.left = down(GLFW_KEY_A) || down(GLFW_KEY_LEFT);
    in.right = down(GLFW_KEY_D) || down(GLFW_KEY_RIGHT);
    in.up = down(GLFW_KEY_E) || down(GLFW_KEY_SPACE);
    in.down = down(GLFW_KEY_Q) || down(GLFW_KEY_LEFT_CONTROL);
    in.fast = down(GLFW_KEY_LEFT_SHIFT) || down(GLFW_KEY_RIGHT_SHIFT);
    return in;
}

FlyCamera::FlyCamera(const Camera& camera) : position_(camera.position), fov_(camera.vertical_fov_deg) {
    const glm::dvec3 d = glm::normalize(camera.target - camera.position);
    yaw_ = std::atan2(d.x, -d.z);
    pitch_ = std::asin(std::clamp(d.y, -1.0, 1.0));
}

void FlyCamera::update(const FlyInput& in, double dt) {
    const double before_yaw = yaw_, before_pitch = pitch_;
    const glm::dvec3 before = position_;
    const double turn = glm::radians(0.15);
    yaw_ += in.mouse_dx * turn;
    pitch_ = std::clamp(pitch_ - in.mouse_dy * turn, glm::radians(-89.0), glm::radians(89.0));
    const glm::dvec3 ahead(std::sin(yaw_), 0.0, -std::cos(yaw_));
    const glm::dvec3 side(std::cos(yaw_), 0.0, std::sin(yaw_));
    glm::dvec3 move(0.0);
    move += (in.forward ? 1.0 : 0.0) * ahead - (in.back ? 1.0 : 0.0) * ahead;
    move += (in.right ? 1.0 : 0.0) * side - (in.left ? 1.0 : 0.0) * side;
    move.y += (in.up ? 1.0 : 0.0) - (in.down ? 1.0 : 0.0);
    if (glm::length(move) > 0.0) position_ += glm::normalize(move) * (in.fast ? 6.0 : 1.5) * dt;
    position_.y = std::max(position_.y, 0.05);
    moved_ = position_ != before || yaw_ != before_yaw || pitch_ != before_pitch;
}

Camera FlyCamera::camera() const {
    Camera c;
    c.position = position_;
    c.target = position_ + look_direction(yaw_, pitch_);
    c.vertical_fov_deg = fov_;
    return c;
}

} // namespace kmr::walkthrough
