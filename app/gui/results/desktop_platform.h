#pragma once
// Which Qt platform plugin the program uses on the desktop it starts on.
//
// The 3D view hands a native X11 window id to VTK, whose Debian 12 build renders through GLX only
// (docs/gui.md, "Desktops"). Under Qt's wayland plugin a widget's winId() is not an X window, so
// VTK would fail to attach (or draw nowhere) on a Wayland session (the default of current Debian
// and Ubuntu GNOME). The robust choice is to run the whole program on Qt's xcb plugin through
// XWayland there: every widget, dialog and the 3D view then share one X connection, and the GL
// context stays VTK's own. This must happen before QApplication is constructed.
#include <string>

namespace ms::gui {

struct PlatformChoice {
  bool forceXcb = false;  // set QT_QPA_PLATFORM=xcb before QApplication
  std::string reason;     // one sentence, for --help-like diagnostics and the log
};

// Pure decision from the environment's values ("" = unset): xcb when a Wayland display is set and
// the user has not chosen a platform.
PlatformChoice choosePlatform(const std::string& waylandDisplay, const std::string& qtQpaPlatform);

// Applies choosePlatform() to this process's environment (call first thing in main()).
PlatformChoice applyPlatformChoice();

}  // namespace ms::gui
