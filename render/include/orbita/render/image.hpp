#pragma once
// Images: scalar maps on a pixel grid (what the interpolators produce) and 8-bit RGB pictures.
#include <cstdint>
#include <filesystem>
#include <vector>

namespace orbita::render {

// A scalar field on nx x ny pixels covering [x0, x1] x [y0, y1] of the image plane (code units).
// Pixel (i, j) covers [x0 + i dx, x0 + (i+1) dx] x [y0 + j dy, ...]; value at v[j * nx + i], so
// row j = 0 is the bottom of the picture.
struct Map2D {
  int nx = 0, ny = 0;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  std::vector<double> v;

  double dx() const { return (x1 - x0) / nx; }
  double dy() const { return (y1 - y0) / ny; }
  double& at(int i, int j) { return v[std::size_t(j) * nx + i]; }
  double at(int i, int j) const { return v[std::size_t(j) * nx + i]; }
  // Sum of value x pixel area (for a column density: the mass in the image).
  double integral() const;
};

// 8-bit RGB, rows top to bottom (PNG order).
struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // 3 * width * height

  std::uint8_t* pixel(int x, int y) { return rgb.data() + 3 * (std::size_t(y) * width + x); }
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + 3 * (std::size_t(y) * width + x);
  }
};

// PNG files through VTK's writer/reader. Throw FileError on failure.
void write_png(const std::filesystem::path& path, const RgbImage& img);
RgbImage read_png(const std::filesystem::path& path);

// Root-mean-square difference of two equally sized images, per channel, in 0..255 units.
// Throws InputError when the sizes differ.
double rms_difference(const RgbImage& a, const RgbImage& b);

}  // namespace orbita::render
