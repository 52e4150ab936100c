#pragma once
// PNG in and out with stb_image_write / stb_image (Debian libstb-dev).

#include <string>

#include "text.hpp"

namespace sbrdf_example {

// Writes an 8-bit RGB PNG (alpha dropped); creates missing parent folders. Throws
// std::runtime_error with the path on failure.
void write_png(const std::string& path, const rgba_image& image);
// Reads any PNG as 8-bit RGBA; throws std::runtime_error with the path and stb's reason.
rgba_image read_png(const std::string& path);

}  // namespace sbrdf_example
