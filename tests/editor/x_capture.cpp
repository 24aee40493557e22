// donut_x_capture WINDOW_ID OUT.ppm: what the X server shows of a window,
// read back from the server (XGetImage), as a binary PPM. The xdotool tests
// compare it with the editor's own screenshot of the same frame: a frame
// that presents only its view must leave the panel on screen, and the view
// it presents must be the one it drew.
#include <X11/Xlib.h>
#include <X11/Xutil.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

int fail(const std::string& message) {
    std::fprintf(stderr, "donut_x_capture: %s\n", message.c_str());
    return 1;
}

// The 8 bits of `pixel` under `mask` (a visual's red, green or blue mask).
unsigned char channel(unsigned long pixel, unsigned long mask) {
    if (mask == 0) return 0;
    int shift = 0;
    while (((mask >> shift) & 1ul) == 0) ++shift;
    const unsigned long value = (pixel & mask) >> shift, maximum = mask >> shift;
    return static_cast<unsigned char>((value * 255ul + maximum / 2) / maximum);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return fail("usage: donut_x_capture WINDOW_ID OUT.ppm");
    char* end = nullptr;
    const Window window = std::strtoul(argv[1], &end, 0);
    if (end == argv[1] || *end != '\0') return fail(std::string("not a window id: '") + argv[1] + "'");
    Display* display = XOpenDisplay(nullptr);
    if (!display) return fail("cannot open the X display (DISPLAY unset or not reachable)");
    XWindowAttributes attributes;
    if (!XGetWindowAttributes(display, window, &attributes)) return fail("no such window: " + std::string(argv[1]));
    XImage* image = XGetImage(display, window, 0, 0, unsigned(attributes.width), unsigned(attributes.height), AllPlanes,
                              ZPixmap);
    if (!image) return fail("XGetImage failed (is the window mapped?)");
    std::vector<unsigned char> rgb(std::size_t(attributes.width) * std::size_t(attributes.height) * 3);
    for (int y = 0; y < attributes.height; ++y)
        for (int x = 0; x < attributes.width; ++x) {
            const unsigned long pixel = XGetPixel(image, x, y);
            unsigned char* out = &rgb[(std::size_t(y) * std::size_t(attributes.width) + std::size_t(x)) * 3];
            out[0] = channel(pixel, image->red_mask);
            out[1] = channel(pixel, image->green_mask);
            out[2] = channel(pixel, image->blue_mask);
        }
    XDestroyImage(image);
    XCloseDisplay(display);
    const std::string partial = std::string(argv[2]) + ".partial";
    FILE* file = std::fopen(partial.c_str(), "wb");
    if (!file) return fail("cannot write " + partial);
    std::fprintf(file, "P6\n%d %d\n255\n", attributes.width, attributes.height);
    const bool written = std::fwrite(rgb.data(), 1, rgb.size(), file) == rgb.size();
    if (std::fclose(file) != 0 || !written || std::rename(partial.c_str(), argv[2]) != 0)
        return fail("cannot write " + std::string(argv[2]));
    return 0;
}
