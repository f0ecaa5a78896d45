#include "app/gui/results/window_grab.h"

#include <QGuiApplication>
#include <cstdlib>
#include <xcb/xcb.h>

namespace ms::gui {

QImage grabNativeWindow(const QWindow& window) {
  auto* x11 = qGuiApp->nativeInterface<QNativeInterface::QX11Application>();
  if (x11 == nullptr || x11->connection() == nullptr) return {};
  xcb_connection_t* connection = x11->connection();
  const auto id = static_cast<xcb_window_t>(window.winId());
  xcb_get_geometry_reply_t* geometry = xcb_get_geometry_reply(connection, xcb_get_geometry(connection, id), nullptr);
  if (geometry == nullptr) return {};
  const int width = geometry->width, height = geometry->height, depth = geometry->depth;
  std::free(geometry);
  xcb_get_image_reply_t* reply = xcb_get_image_reply(
      connection, xcb_get_image(connection, XCB_IMAGE_FORMAT_Z_PIXMAP, id, 0, 0, static_cast<uint16_t>(width),
                                static_cast<uint16_t>(height), ~0u),
      nullptr);
  if (reply == nullptr) return {};
  QImage image;
  // 24- and 32-bit TrueColor windows: 4 bytes per pixel, BGRX in memory on little-endian X servers.
  if ((depth == 24 || depth == 32) && xcb_get_image_data_length(reply) >= width * height * 4) {
    image = QImage(xcb_get_image_data(reply), width, height, width * 4, QImage::Format_RGB32).copy();
  }
  std::free(reply);
  return image;
}

}  // namespace ms::gui
