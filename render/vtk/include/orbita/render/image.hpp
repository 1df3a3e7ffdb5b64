#pragma once
// PNG files of pictures (maps::RgbImage), through VTK's PNG writer and reader.
#include <filesystem>

#include "orbita/maps/rgb_image.hpp"

namespace orbita::render {

// Throw FileError on failure.
void write_png(const std::filesystem::path& path, const maps::RgbImage& img);
maps::RgbImage read_png(const std::filesystem::path& path);

}  // namespace orbita::render
