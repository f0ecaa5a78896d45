#include "app/gui/results/desktop_platform.h"

#include <cstdlib>

namespace ms::gui {
namespace {

std::string environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? value : "";
}

}  // namespace

PlatformChoice choosePlatform(const std::string& waylandDisplay, const std::string& qtQpaPlatform) {
  if (!qtQpaPlatform.empty()) return {false, "QT_QPA_PLATFORM=" + qtQpaPlatform + " was chosen by the user."};
  if (waylandDisplay.empty()) return {false, "No Wayland display: Qt's default platform."};
  return {true, "Wayland session (WAYLAND_DISPLAY=" + waylandDisplay +
                    "): running on Qt's xcb platform through XWayland, because the 3D view renders into a native "
                    "X11 window (GLX)."};
}

PlatformChoice applyPlatformChoice() {
  PlatformChoice choice = choosePlatform(environment("WAYLAND_DISPLAY"), environment("QT_QPA_PLATFORM"));
  if (choice.forceXcb) setenv("QT_QPA_PLATFORM", "xcb", /*overwrite=*/0);
  return choice;
}

}  // namespace ms::gui
