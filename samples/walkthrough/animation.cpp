#include "animation.hpp"

#include "komorebi/base/error.hpp"

#include <OpenImageIO/imageio.h>
#include <filesystem>
#include <memory>

namespace kmr::walkthrough {

void check_animation_path(const std::string& path) {
    const std::filesystem::path p(path);
    std::string ext = p.extension().string();
    for (char& c : ext)
        c = char(std::tolower(static_cast<unsigned char>(c)));
    if (ext != ".gif") throw InputError("--animation: '" + path + "' must end in .gif (an animated GIF)");
    const std::filesystem::path dir = p.parent_path().empty() ? std::filesystem::path(".") : p.parent_path();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw InputError("--animation: cannot write '" + path + "': folder '" + dir.string() + "' does not exist");
}

Animation::Animation(uint32_t width, uint32_t height, uint32_t fps) : width_(width), height_(height), fps_(fps) {}

void Animation::add(const std::vector<uint8_t>& rgba) {
    std::vector<uint8_t> rgb(size_t(width_) * height_ * 3);
    for (size_t i = 0, n = size_t(width_) * height_; i < n; ++i)
        for (int c = 0; c < 3; ++c)
            rgb[i * 3 + c] = rgba[i * 4 + c];
    frames_.push_back(std::move(rgb));
}

void Animation::write(const std::string& path) const {
    auto fail = [&](const std::string& why) { throw InputError("--animation: cannot write '" + path + "': " + why); };
    if (frames_.empty()) fail("no frames");
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(path);
    if (!out) fail(OIIO::geterror());
    if (!out->supports("multiimage") || !out->supports("appendsubimage"))
        fail("this OpenImageIO cannot write animated GIF");
    OIIO::ImageSpec spec(int(width_), int(height_), 3, OIIO::TypeDesc::UINT8);
    const int rate[2] = {int(fps_), 1};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("oiio:Movie", 1);
    spec.attribute("oiio:LoopCount", 0); // forever
    for (size_t f = 0; f < frames_.size(); ++f) {
        const bool ok = f == 0 ? out->open(path, spec) : out->open(path, spec, OIIO::ImageOutput::AppendSubimage);
        if (!ok || !out->write_image(OIIO::TypeDesc::UINT8, frames_[f].data())) fail(out->geterror());
    }
    if (!out->close()) fail(out->geterror());
}

} // namespace kmr::walkthrough
