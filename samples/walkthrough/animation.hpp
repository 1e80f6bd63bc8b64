#pragma once
// --animation FILE.gif: the headless frames as one looping animated GIF, written through
// OpenImageIO's GIF writer (one subimage per frame, "FramesPerSecond" sets the delay).

#include <cstdint>
#include <string>
#include <vector>

namespace kmr::walkthrough {

/// Throws kmr::InputError unless `path` names a .gif file in a folder that exists.
void check_animation_path(const std::string& path);

class Animation {
  public:
    /// Frames of width x height shown at `fps` frames a second, looping forever.
    Animation(uint32_t width, uint32_t height, uint32_t fps);

    /// Keeps frame `rgba` (RGBA8, width x height x 4 bytes; alpha is dropped).
    void add(const std::vector<uint8_t>& rgba);
    /// Writes every frame kept so far; throws kmr::InputError when the file cannot be written.
    void write(const std::string& path) const;

    size_t frames() const { return frames_.size(); }

  private:
    uint32_t width_, height_, fps_;
    std::vector<std::vector<uint8_t>> frames_; ///< RGB8
};

} // namespace kmr::walkthrough
