// Kept apart from the VTK code: Xlib's macros (None, Status, Success, ...) clash with ordinary names.
#include "viz/render/scene_view.h"  // first: Eigen must not see Xlib's macros
#include "viz/render/x_display.h"

#include <chrono>
#include <cstdlib>
#include <thread>

#include "core/common/errors.h"

#include <X11/Xlib.h>

namespace ms::viz {
namespace detail {

std::shared_ptr<void> openXDisplay(std::string* whyNot) {
  const char* name = std::getenv("DISPLAY");
  if (name == nullptr || *name == '\0') {
    if (whyNot) *whyNot = "No X display: the DISPLAY environment variable is not set (run under xvfb-run for headless use).";
    return nullptr;
  }
  constexpr int kAttempts = 40;  // 2 s: an X server resetting after its last client left is back by then
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    if (Display* display = XOpenDisplay(name)) {
      return std::shared_ptr<void>(display, [](void* d) { XCloseDisplay(static_cast<Display*>(d)); });
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (whyNot) *whyNot = std::string("The X display '") + name + "' cannot be opened.";
  return nullptr;
}

void* requireXDisplay(std::shared_ptr<void>& display) {
  if (!display) {
    std::string why;
    display = openXDisplay(&why);
    if (!display) throw Error(why);
  }
  return display.get();
}

void syncXDisplay(void* display) {
  if (display != nullptr) XSync(static_cast<Display*>(display), False);
}

}  // namespace detail

std::string renderingUnavailableReason() {
  std::string why;
  return detail::openXDisplay(&why) ? std::string() : why;
}

}  // namespace ms::viz
