#include "viz/render/scene_view.h"

#include <vtkUnsignedCharArray.h>

#include <chrono>
#include <cstring>

#include "viz/render/scene_view_impl.h"

namespace ms::viz {

std::vector<std::uint8_t> SceneView::Impl::renderOffscreen(int imageWidth, int imageHeight, bool rgba, bool transparent,
                                                           int tileLimit, RowOrder order, bool standIns) {
  using Clock = std::chrono::steady_clock;
  detail::requireFigureSize(imageWidth, imageHeight);
  timings = RenderTimings{};
  ensureOffscreen();
  const int limit = tileLimit > 0 ? std::min(tileLimit, maxTileSide) : maxTileSide;
  const int columns = (imageWidth + limit - 1) / limit;
  const int rows = (imageHeight + limit - 1) / limit;
  const int channels = rgba ? 4 : 3;
  detail::Target& target = offscreen;
  const auto syncStart = Clock::now();
  syncTarget(target, imageWidth, imageHeight, standIns);
  timings.renderSeconds += std::chrono::duration<double>(Clock::now() - syncStart).count();
  target.renderer->SetBackgroundAlpha(transparent ? 0.0 : 1.0);
  if (transparent) target.renderer->GradientBackgroundOff();
  if (showAxes && !target.axes) target.axes = detail::addOrientationAxes(*target.window);
  if (target.axes) target.axes->SetDraw(showAxes);

  // A tile is the full image's view frustum cut down: the view angle (or parallel scale) shrinks
  // to the tile's height and the window centre moves to the tile's centre (vtkCamera's frustum is
  // [(c - 1) w, (c + 1) w] for window centre c and half-width w).
  const std::vector<std::optional<Vec2>> anchors = labelAnchors(imageWidth, imageHeight);
  vtkNew<vtkCamera> tileCamera;
  const double fullTan = tanHalfAngle();
  std::vector<std::uint8_t> image(static_cast<std::size_t>(channels) * imageWidth * imageHeight);
  vtkNew<vtkUnsignedCharArray> tilePixels;
  for (int row = 0; row < rows; ++row) {
    for (int column = 0; column < columns; ++column) {
      const int x0 = column * imageWidth / columns;
      const int x1 = (column + 1) * imageWidth / columns;
      const int y0 = row * imageHeight / rows;
      const int y1 = (row + 1) * imageHeight / rows;
      const int tileWidth = x1 - x0;
      const int tileHeight = y1 - y0;
      target.window->SetSize(tileWidth, tileHeight);
      const bool tiled = columns > 1 || rows > 1;
      if (tiled) {
        tileCamera->DeepCopy(camera);
        const double fraction = static_cast<double>(tileHeight) / imageHeight;
        tileCamera->SetViewAngle(2.0 * std::atan(fullTan * fraction) * 180.0 / M_PI);
        tileCamera->SetParallelScale(camera->GetParallelScale() * fraction);
        const double centreX = 2.0 * (x0 + 0.5 * tileWidth) / imageWidth - 1.0;
        const double centreY = 2.0 * (y0 + 0.5 * tileHeight) / imageHeight - 1.0;
        // The tile's middle in the full frustum, which is itself offset by the camera's window centre.
        const double* fullCentre = camera->GetWindowCenter();
        tileCamera->SetWindowCenter((centreX + fullCentre[0]) * imageWidth / tileWidth,
                                    (centreY + fullCentre[1]) * imageHeight / tileHeight);
        target.renderer->SetActiveCamera(tileCamera);
        resetClippingRange(*target.renderer);
      }
      target.props->placeOverlays(imageWidth, imageHeight, x0, y0, tileWidth, tileHeight);
      target.props->placeLabels(content, anchors, imageWidth, imageHeight, x0, y0);
      if (target.axes && showAxes) {
        // The corner triad belongs to the lower-left tile only.
        target.axes->SetDraw(x0 == 0 && y0 == 0);
        detail::updateOrientationAxes(*target.axes, *camera, tileWidth, tileHeight);
      }
      const auto renderStart = Clock::now();
      target.window->Render();
      const auto readStart = Clock::now();
      timings.renderSeconds += std::chrono::duration<double>(readStart - renderStart).count();
      if (rgba) {
        target.window->GetRGBACharPixelData(0, 0, tileWidth - 1, tileHeight - 1, 0, tilePixels);
      } else {
        target.window->GetPixelData(0, 0, tileWidth - 1, tileHeight - 1, 0, tilePixels);
      }
      const auto* source = tilePixels->GetPointer(0);
      const std::size_t rowBytes = static_cast<std::size_t>(channels) * tileWidth;
      for (int y = 0; y < tileHeight; ++y) {  // VTK's rows start at the bottom
        const int imageRow = order == RowOrder::BottomFirst ? y0 + y : imageHeight - 1 - (y0 + y);
        std::memcpy(image.data() + static_cast<std::size_t>(channels) * (static_cast<std::size_t>(imageRow) * imageWidth + x0),
                    source + rowBytes * y, rowBytes);
      }
      timings.readBackSeconds += std::chrono::duration<double>(Clock::now() - readStart).count();
    }
  }
  timings.tiles = rows * columns;
  target.renderer->SetActiveCamera(camera);
  target.renderer->SetBackgroundAlpha(1.0);
  return image;
}

void SceneView::attachToNativeWindow(std::uintptr_t windowId, int width, int height) {
  detachFromWindow();
  impl_->attached.create(impl_->requireDisplay());
  impl_->attached.window->SetWindowId(reinterpret_cast<void*>(windowId));
  // No multisampling on screen: VTK's default 8x MSAA made a level-7 frame 5x slower on Mesa's llvmpipe
  // (1070 -> 229 ms, test_gui_results ReportsTheMorphFrameRate...), like the offscreen figures.
  impl_->attached.window->SetMultiSamples(0);
  impl_->attached.axes = detail::addOrientationAxes(*impl_->attached.window);
  resizeWindow(width, height);
}

void SceneView::resizeWindow(int width, int height) {
  setViewportSize(width, height);
  if (impl_->attached.window) impl_->attached.window->SetSize(impl_->width, impl_->height);
}

void SceneView::detachFromWindow() { impl_->attached.release(); }

bool SceneView::isAttached() const { return impl_->attached.window != nullptr; }

void SceneView::render() {
  detail::Target& target = impl_->attached;
  if (!target.window) return;
  impl_->syncTarget(target, impl_->width, impl_->height, impl_->interacting());
  target.props->placeOverlays(impl_->width, impl_->height, 0, 0, impl_->width, impl_->height);
  target.props->placeLabels(impl_->content, impl_->labelAnchors(impl_->width, impl_->height), impl_->width, impl_->height, 0, 0);
  target.axes->SetDraw(impl_->showAxes);
  if (impl_->showAxes) detail::updateOrientationAxes(*target.axes, *impl_->camera, impl_->width, impl_->height);
  target.window->Render();
  detail::syncXDisplay(impl_->display.get());  // the frame is on screen when render() returns
}

RgbImage SceneView::renderImage(int width, int height) const {
  RgbImage result;
  // What the window shows: the stand-ins while the camera moves.
  result.pixels = impl_->renderOffscreen(width, height, false, false, 0, Impl::RowOrder::TopFirst, impl_->interacting());
  result.width = width;
  result.height = height;
  return result;
}

std::vector<std::uint8_t> SceneView::renderRgba(int width, int height, bool transparentBackground, int maxTileSide) const {
  return impl_->renderOffscreen(width, height, true, transparentBackground, maxTileSide, Impl::RowOrder::TopFirst);
}

RenderTimings SceneView::lastRenderTimings() const { return impl_->timings; }

int SceneView::maximumTileSide() const {
  impl_->ensureOffscreen();
  return impl_->maxTileSide;
}

void SceneView::exportPng(const std::filesystem::path& path, int width, int height) const {
  FigureOutput out;
  out.path = path;
  out.width = width;
  out.height = height;
  exportFigure(out);
}

void SceneView::exportFigure(const FigureOutput& out) const {
  detail::requireFigureSize(out.width, out.height);
  if (out.format == FigureOutput::Format::Png) {
    const bool alpha = out.transparentBackground;
    std::vector<std::uint8_t> pixels =
        impl_->renderOffscreen(out.width, out.height, alpha, out.transparentBackground, out.maxTileSide,
                               Impl::RowOrder::BottomFirst);
    detail::writePng(out, pixels, alpha ? 4 : 3, /*bottomRowFirst=*/true, &impl_->timings.encodeSeconds,
                     &impl_->timings.writeSeconds);
    return;
  }
  std::string underlay;
  if (out.format == FigureOutput::Format::Svg) {  // see writeVectorFigure: the 3D part as an image
    impl_->ensureOffscreen();
    impl_->offscreen.props->sync(impl_->content);
    impl_->offscreen.props->setTextVisible(false);
    std::vector<std::uint8_t> pixels = impl_->renderOffscreen(out.width, out.height, false, false, out.maxTileSide, Impl::RowOrder::BottomFirst);
    impl_->offscreen.props->setTextVisible(true);
    underlay = detail::encodePng(out.width, out.height, pixels, 3, 6);
  }
  impl_->ensureOffscreen();
  detail::Target& target = impl_->offscreen;
  target.window->SetSize(out.width, out.height);
  impl_->syncTarget(target, out.width, out.height, /*standIns=*/false);
  target.props->placeOverlays(out.width, out.height, 0, 0, out.width, out.height);
  target.props->placeLabels(impl_->content, impl_->labelAnchors(out.width, out.height), out.width, out.height, 0, 0);
  if (target.axes) target.axes->SetDraw(false);
  target.window->Render();
  detail::writeVectorFigure(out, *target.window, underlay.empty() ? nullptr : &underlay);
}

}  // namespace ms::viz
