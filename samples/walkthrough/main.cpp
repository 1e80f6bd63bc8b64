// komorebi-walkthrough: the sample garden with dappled light under its trees, in a window
// (WASD + mouse, a HUD) or headless (--headless: a PNG sequence, a contact sheet and a
// profile). Windowed on any display, Xvfb included; `--frames N` exits after N frames.
// Exit codes: 0 success, 2 bad arguments, 1 failures at run time.

#include "apps.hpp"
#include "komorebi/base/error.hpp"

#include <cstdio>
#include <new>

int main(int argc, char** argv) {
    using namespace kmr::walkthrough;
    try {
        const Options o = parse_options(argc, argv);
        if (o.help) {
            std::printf("%s", o.help_text.c_str());
            return 0;
        }
        return o.headless ? run_headless(o) : run_window(o);
    } catch (const kmr::InputError& e) {
        std::fprintf(stderr, "komorebi-walkthrough: %s\n", e.what());
        return 2;
    } catch (const std::bad_alloc&) { // the loaders and the upload name what they allocate; this is the rest
        std::fprintf(stderr, "komorebi-walkthrough: error: out of host memory (std::bad_alloc)\n");
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "komorebi-walkthrough: error: %s\n", e.what());
        return 1;
    }
}
