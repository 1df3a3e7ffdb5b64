#include "orbita/render/image.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <cstring>

#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"

namespace orbita::render {

void write_png(const std::filesystem::path& path, const maps::RgbImage& img) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(img.width, img.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<std::uint8_t*>(data->GetScalarPointer());
  const std::size_t row = std::size_t(3) * img.width;
  // VTK images start at the bottom row.
  for (int y = 0; y < img.height; ++y)
    std::memcpy(dst + row * y, img.rgb.data() + row * (img.height - 1 - y), row);
  io::AtomicFile out(path);
  vtkNew<vtkPNGWriter> w;
  w->SetFileName(out.temp_path().string().c_str());
  w->SetInputData(data);
  w->Write();
  if (w->GetErrorCode() != 0) throw FileError("cannot write PNG " + path.string());
  out.commit();
}

maps::RgbImage read_png(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw FileError("no such PNG: " + path.string());
  vtkNew<vtkPNGReader> r;
  if (!r->CanReadFile(path.string().c_str())) throw FileError("not a PNG: " + path.string());
  r->SetFileName(path.string().c_str());
  r->Update();
  vtkImageData* data = r->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int nc = data->GetNumberOfScalarComponents();
  if (nc < 3 || data->GetScalarType() != VTK_UNSIGNED_CHAR)
    throw FileError("PNG " + path.string() + " is not 8-bit RGB(A)");
  maps::RgbImage img{dims[0], dims[1], {}};
  img.rgb.resize(std::size_t(3) * img.width * img.height);
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c)
        img.pixel(x, img.height - 1 - y)[c] = src[(std::size_t(y) * img.width + x) * nc + c];
  return img;
}

}  // namespace orbita::render
