#include "viz/render/color_map.h"

#include <vtkColorTransferFunction.h>
#include <vtkNew.h>

#include <algorithm>
#include <array>

namespace ms::viz {
namespace {

constexpr double kByte = 1.0 / 255.0;

// Nine-class viridis (t = 0, 1/8, ..., 1), as tabulated by the R package viridisLite.
constexpr std::array<std::array<int, 3>, 9> kViridis = {{{0x44, 0x01, 0x54},
                                                         {0x47, 0x2d, 0x7b},
                                                         {0x3b, 0x52, 0x8b},
                                                         {0x2c, 0x72, 0x8e},
                                                         {0x21, 0x90, 0x8c},
                                                         {0x27, 0xad, 0x81},
                                                         {0x5d, 0xc8, 0x63},
                                                         {0xaa, 0xdc, 0x32},
                                                         {0xfd, 0xe7, 0x25}}};

Rgb viridisAt(double t) {
  const double position = t * static_cast<double>(kViridis.size() - 1);
  const auto lower = std::min(static_cast<std::size_t>(position), kViridis.size() - 2);
  const double w = position - static_cast<double>(lower);
  const auto& a = kViridis[lower];
  const auto& b = kViridis[lower + 1];
  return {((1.0 - w) * a[0] + w * b[0]) * kByte, ((1.0 - w) * a[1] + w * b[1]) * kByte,
          ((1.0 - w) * a[2] + w * b[2]) * kByte};
}

Rgb coolWarmAt(double t) {
  // vtkColorTransferFunction's diverging space is Moreland's Msh interpolation.
  vtkNew<vtkColorTransferFunction> function;
  function->SetColorSpaceToDiverging();
  function->AddRGBPoint(0.0, 59 * kByte, 76 * kByte, 192 * kByte);
  function->AddRGBPoint(1.0, 180 * kByte, 4 * kByte, 38 * kByte);
  double rgb[3];
  function->GetColor(t, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

// Three-anchor diverging map, linear in sRGB between low - middle - high (bytes).
Rgb divergingAt(double t, const std::array<int, 3>& low, const std::array<int, 3>& high) {
  constexpr std::array<int, 3> kMiddle{0xf2, 0xf2, 0xf2};
  const bool upper = t >= 0.5;
  const double w = upper ? 2.0 * t - 1.0 : 2.0 * t;
  const auto& a = upper ? kMiddle : low;
  const auto& b = upper ? high : kMiddle;
  return {((1.0 - w) * a[0] + w * b[0]) * kByte, ((1.0 - w) * a[1] + w * b[1]) * kByte,
          ((1.0 - w) * a[2] + w * b[2]) * kByte};
}

}  // namespace

Rgb colorMapAt(ColorMap map, double t) {
  t = std::clamp(t, 0.0, 1.0);
  switch (map) {
    case ColorMap::CoolWarm:
      return coolWarmAt(t);
    case ColorMap::Viridis:
      return viridisAt(t);
    case ColorMap::GreenRed:
      return divergingAt(t, {0x1a, 0x98, 0x50}, {0xd7, 0x30, 0x27});
    case ColorMap::PurpleYellow:
      return divergingAt(t, {0x54, 0x27, 0x88}, {0xe6, 0xab, 0x02});
    case ColorMap::BlueOrange:
      return divergingAt(t, {0x21, 0x66, 0xac}, {0xe0, 0x82, 0x14});
  }
  return {};
}

std::string colorMapName(ColorMap map) {
  switch (map) {
    case ColorMap::CoolWarm:
      return "cool-warm";
    case ColorMap::Viridis:
      return "viridis";
    case ColorMap::GreenRed:
      return "green-red";
    case ColorMap::PurpleYellow:
      return "purple-yellow";
    case ColorMap::BlueOrange:
      return "blue-orange";
  }
  return "unknown";
}

}  // namespace ms::viz
