#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace volpaint {

// Writes 8-bit RGB pixels (rows top-down) as PNG, atomically; throws VolumeError naming the file.
void write_png_rgb(const std::string& path, int width, int height,
                   const std::vector<std::uint8_t>& rgb);

}  // namespace volpaint
