#include "viz/render/figure_writer.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include "core/common/atomic_file.h"
#include "core/common/errors.h"

namespace ms::viz {

FigureOutput::Format figureFormatFromPath(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".png") return FigureOutput::Format::Png;
  if (extension == ".svg") return FigureOutput::Format::Svg;
  if (extension == ".pdf") return FigureOutput::Format::Pdf;
  if (extension == ".eps") return FigureOutput::Format::Eps;
  throw InvalidInputError("The figure '" + path.string() + "' has the extension '" + extension +
                          "'; use .png, .svg, .pdf or .eps.");
}

namespace detail {

void writePng(const FigureOutput& out, std::vector<std::uint8_t>& pixels, int channels, bool bottomRowFirst) {
  const std::size_t rowBytes = static_cast<std::size_t>(channels) * out.width;
  if (!bottomRowFirst) {  // VTK images start at the bottom row
    for (int row = 0; row < out.height / 2; ++row) {
      std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * row),
                       pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * (row + 1)),
                       pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * (out.height - 1 - row)));
    }
  }
  vtkNew<vtkUnsignedCharArray> wrapped;  // the pixels in place, not copied
  wrapped->SetNumberOfComponents(channels);
  wrapped->SetArray(pixels.data(), static_cast<vtkIdType>(pixels.size()), /*save=*/1);
  vtkNew<vtkImageData> image;
  image->SetDimensions(out.width, out.height, 1);
  image->GetPointData()->SetScalars(wrapped);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  const double megapixels = static_cast<double>(out.width) * out.height / 1e6;
  writer->SetCompressionLevel(out.pngCompressionLevel >= 0 ? std::min(out.pngCompressionLevel, 9)
                                                           : (megapixels > 4.0 ? 1 : 6));
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* encoded = writer->GetResult();
  if (encoded == nullptr || encoded->GetNumberOfValues() == 0) {
    throw FileError(out.path, "The PNG encoder produced no data.");
  }
  const auto* bytes = reinterpret_cast<const char*>(encoded->GetPointer(0));
  const auto count = static_cast<std::streamsize>(encoded->GetNumberOfValues());
  writeFileAtomically(out.path, [bytes, count](std::ostream& stream) { stream.write(bytes, count); }, /*binary=*/true);
}

void writeVectorFigure(const FigureOutput& out, vtkRenderWindow& window) {
  namespace fs = std::filesystem;
  // GL2PS writes <prefix>.<ext> itself: it writes into a private folder beside the target, whose
  // bytes then go to the target atomically, so a failure never leaves a partial figure.
  const fs::path folder = out.path.has_parent_path() ? out.path.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(folder, error)) throw FileError(out.path, "The folder does not exist.");
  const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
  const fs::path scratch = folder / (".figure-" + std::to_string(stamp) + ".tmp");
  if (!fs::create_directory(scratch, error)) throw FileError(out.path, "Cannot create a temporary folder beside it.");
  struct Cleanup {
    fs::path path;
    ~Cleanup() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  } cleanup{scratch};

  vtkNew<vtkOpenGLGL2PSExporter> exporter;
  exporter->SetRenderWindow(&window);
  exporter->SetFilePrefix((scratch / "figure").string().c_str());
  const char* extension = ".svg";
  switch (out.format) {
    case FigureOutput::Format::Svg: exporter->SetFileFormatToSVG(); extension = ".svg"; break;
    case FigureOutput::Format::Pdf: exporter->SetFileFormatToPDF(); extension = ".pdf"; break;
    case FigureOutput::Format::Eps: exporter->SetFileFormatToEPS(); extension = ".eps"; break;
    case FigureOutput::Format::Png: throw InvalidInputError("writeVectorFigure: PNG is not a vector format.");
  }
  exporter->CompressOff();
  exporter->TextAsPathOff();  // text stays text: searchable and editable in the figure
  exporter->SetSortToBSP();   // correct occlusion of surfaces in the vector output
  exporter->DrawBackgroundOn();
  exporter->SetTitle("MorphoSphere figure");
  exporter->Write();
  const fs::path written = scratch / (std::string("figure") + extension);
  if (!fs::exists(written, error) || fs::file_size(written, error) == 0) {
    throw FileError(out.path, "The vector exporter (GL2PS) wrote no file.");
  }
  std::ifstream in(written, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  const std::string bytes = content.str();
  writeFileAtomically(out.path, [&bytes](std::ostream& stream) { stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
                      /*binary=*/true);
}

}  // namespace detail
}  // namespace ms::viz
