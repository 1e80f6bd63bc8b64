#pragma once
// WASD + mouse-look: a first-person camera moved by the keyboard in the horizontal plane
// and turned by the mouse while the right button is held (the left one stays the HUD's).

#include "plan/view_footprint.hpp"

struct GLFWwindow;

namespace kmr::walkthrough {

/// The keys and mouse motion of one frame, gathered from the window.
struct FlyInput {
    bool forward = false, back = false, left = false, right = false, up = false, down = false;
    bool fast = false;
    bool looking = false;                  ///< right mouse button held
    double mouse_dx = 0.0, mouse_dy = 0.0; ///< pixels since the last frame
};

/// Where the cursor was last frame, for mouse-look deltas.
struct CursorState {
    double x = 0.0, y = 0.0;
    bool looking = false;
};

/// Reads FlyInput from `window`, leaving out what the HUD wants for itself.
FlyInput read_fly_input(GLFWwindow* window, CursorState& cursor, bool hud_wants_mouse, bool hud_wants_keyboard);

class FlyCamera {
  public:
    /// Starts at `camera`'s position, looking at its target.
    explicit FlyCamera(const Camera& camera);

    /// Moves at 1.5 m/s (6 m/s with shift), turns 0.15 degrees per pixel; never below 5 cm.
    void update(const FlyInput& input, double dt);
    /// The camera now (target one metre ahead).
    Camera camera() const;
    /// True when the last update moved or turned the camera.
    bool moved() const { return moved_; }

  private:
    glm::dvec3 position_;
    double yaw_ = 0.0;   ///< radians, 0 looks north (-Z), grows clockwise seen from above
    double pitch_ = 0.0; ///< radians above the horizon
    double fov_ = 55.0;
    bool moved_ = false;
};

} // namespace kmr::walkthrough
