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

void requireFigureSize(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxFigureSide || height > kMaxFigureSide) {
    throw InvalidInputError("An image of " + std::to_string(width) + " x " + std::to_string(height) +
                            " pixels was requested; each side must be between 1 and " +
                            std::to_string(kMaxFigureSide) + ".");
  }
}

std::string encodePng(int width, int height, std::vector<std::uint8_t>& pixels, int channels, int level) {
  vtkNew<vtkUnsignedCharArray> wrapped;  // the pixels in place, not copied
  wrapped->SetNumberOfComponents(channels);
  wrapped->SetArray(pixels.data(), static_cast<vtkIdType>(pixels.size()), /*save=*/1);
  vtkNew<vtkImageData> image;
  image->SetDimensions(width, height, 1);
  image->GetPointData()->SetScalars(wrapped);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetCompressionLevel(std::clamp(level, 0, 9));
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* encoded = writer->GetResult();
  if (encoded == nullptr || encoded->GetNumberOfValues() == 0) return {};
  const auto* bytes = reinterpret_cast<const char*>(encoded->GetPointer(0));
  return std::string(bytes, bytes + encoded->GetNumberOfValues());
}

void writePng(const FigureOutput& out, std::vector<std::uint8_t>& pixels, int channels, bool bottomRowFirst,
              double* encodeSeconds, double* writeSeconds) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  const std::size_t rowBytes = static_cast<std::size_t>(channels) * out.width;
  if (!bottomRowFirst) {  // VTK images start at the bottom row
    for (int row = 0; row < out.height / 2; ++row) {
      std::swap_ranges(pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * row),
                       pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * (row + 1)),
                       pixels.begin() + static_cast<std::ptrdiff_t>(rowBytes * (out.height - 1 - row)));
    }
  }
  const double megapixels = static_cast<double>(out.width) * out.height / 1e6;
  const int level = out.pngCompressionLevel >= 0 ? out.pngCompressionLevel : (megapixels > 4.0 ? 1 : 6);
  const std::string encoded = encodePng(out.width, out.height, pixels, channels, level);
  if (encoded.empty()) throw FileError(out.path, "The PNG encoder produced no data.");
  const auto encodedAt = Clock::now();
  writeFileAtomically(out.path, [&encoded](std::ostream& stream) {
    stream.write(encoded.data(), static_cast<std::streamsize>(encoded.size()));
  }, /*binary=*/true);
  if (encodeSeconds) *encodeSeconds = std::chrono::duration<double>(encodedAt - start).count();
  if (writeSeconds) *writeSeconds = std::chrono::duration<double>(Clock::now() - encodedAt).count();
}

namespace {
std::string base64(const std::string& bytes) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string text;
  text.reserve(4 * ((bytes.size() + 2) / 3));
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
    std::uint32_t v = 0;
    for (std::size_t k = 0; k < 3; ++k) v = (v << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
    for (std::size_t k = 0; k < 4; ++k) text += k <= n ? digits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return text;
}
}  // namespace

void writeVectorFigure(const FigureOutput& out, vtkRenderWindow& window, const std::string* svgUnderlayPng) {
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
  std::string bytes = content.str();
  if (svgUnderlayPng != nullptr && out.format == FigureOutput::Format::Svg) {
    const std::size_t group = bytes.find("<g>");
    if (group == std::string::npos) throw FileError(out.path, "The SVG written by GL2PS has no drawing group.");
    const std::string image = "<g>\n<image x=\"0\" y=\"0\" width=\"" + std::to_string(out.width) + "\" height=\"" +
                              std::to_string(out.height) + "\" xlink:href=\"data:image/png;base64," +
                              base64(*svgUnderlayPng) + "\"/>";
    bytes.replace(group, 3, image);
  }
  writeFileAtomically(out.path, [&bytes](std::ostream& stream) { stream.write(bytes.data(), static_cast<std::streamsize>(bytes.size())); },
                      /*binary=*/true);
}

}  // namespace detail
}  // namespace ms::viz
