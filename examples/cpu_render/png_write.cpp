// PNG output through stb_image_write (Debian: libstb-dev). The implementation is compiled here,
// in this one translation unit, so the program needs the header only (not libstb.so).
#include "cpu_render.hpp"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

namespace cpu_render {

std::string write_png(const std::string& path, const image& img) {
  if (img.rgb.size() != 3u * static_cast<std::size_t>(img.width) * static_cast<std::size_t>(img.height))
    return "image has no display data (call encode first)";
  if (stbi_write_png(path.c_str(), img.width, img.height, 3, img.rgb.data(), 3 * img.width) == 0)
    return "cannot write PNG '" + path + "'";
  return {};
}

}  // namespace cpu_render
