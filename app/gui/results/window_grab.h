#pragma once
// The pixels of one top-level X window, read from the window itself. QScreen::grabWindow reads the
// root window at the window's place instead, which under a rootless X server (XWayland on a
// Wayland desktop) holds no content: the grab would be black there although the window is drawn.
#include <QImage>
#include <QWindow>

namespace ms::gui {

// A null image when the platform is not xcb or the X server refuses (the window unmapped).
QImage grabNativeWindow(const QWindow& window);

}  // namespace ms::gui
