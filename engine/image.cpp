#include "image.h"

#include "atomic_file.h"
#include "error.h"

#include <fmt/format.h>
#include <stb_image.h>
#include <stb_image_write.h>

namespace donut {

void writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 || image.rgba.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        throw Error(fmt::format("cannot write '{}': the image is empty or malformed", path));
    std::string bytes;
    const auto append = [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<const char*>(data), std::size_t(size));
    };
    if (stbi_write_png_to_func(append, &bytes, image.width, image.height, 4, image.rgba.data(), image.width * 4) == 0)
        throw Error(fmt::format("cannot write '{}': PNG encoding failed", path));
    writeFileAtomically(path, bytes);
}

Image readPng(const std::string& path) {
    const std::string bytes = readFile(path);
    int w = 0, h = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()), int(bytes.size()), &w, &h,
                                          &channels, 4);
    if (data == nullptr) throw Error(fmt::format("'{}' is not a readable PNG: {}", path, stbi_failure_reason()));
    Image image{w, h, std::vector<std::uint8_t>(data, data + std::size_t(w) * std::size_t(h) * 4)};
    stbi_image_free(data);
    return image;
}

}  // namespace donut
