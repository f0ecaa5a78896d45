#include "viz/render/png_image.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdint>

#include "core/common/errors.h"

namespace ms::viz {

TextureImage readPngImage(const std::filesystem::path& path) {
  if (!std::filesystem::is_regular_file(path)) throw FileError(path, "does not exist (expected a PNG file).");
  vtkNew<vtkPNGReader> reader;
  if (reader->CanReadFile(path.string().c_str()) == 0) throw FileError(path, "is not a PNG image.");
  reader->SetFileName(path.string().c_str());
  reader->Update();
  vtkImageData* data = reader->GetOutput();
  int dims[3];
  data->GetDimensions(dims);
  const int channels = data->GetNumberOfScalarComponents();
  if (dims[0] < 1 || dims[1] < 1 || data->GetScalarType() != VTK_UNSIGNED_CHAR || channels < 1 || channels > 4) {
    throw FileError(path, "is not an 8-bit PNG image this program can read.");
  }
  TextureImage image{dims[0], dims[1], std::vector<std::uint8_t>(4 * static_cast<std::size_t>(dims[0]) * dims[1])};
  const auto* src = static_cast<const std::uint8_t*>(data->GetScalarPointer());
  for (int y = 0; y < dims[1]; ++y) {
    const int srcRow = dims[1] - 1 - y;  // VTK's first row is the bottom of the picture
    for (int x = 0; x < dims[0]; ++x) {
      const std::uint8_t* s = src + (static_cast<std::size_t>(srcRow) * dims[0] + x) * channels;
      std::uint8_t* d = &image.rgba[4 * (static_cast<std::size_t>(y) * dims[0] + x)];
      const bool grey = channels <= 2;
      d[0] = s[0];
      d[1] = grey ? s[0] : s[1];
      d[2] = grey ? s[0] : s[2];
      d[3] = channels == 2 ? s[1] : channels == 4 ? s[3] : 255;
    }
  }
  return image;
}

}  // namespace ms::viz
