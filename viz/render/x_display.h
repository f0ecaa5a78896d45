#pragma once
// Internal to viz/render: an X display connection that a SceneView owns and hands to each of its
// VTK render windows. Owning it (instead of letting every VTK window open and close its own) keeps
// an X server without other clients from resetting between two renders; a reset makes the next
// connection attempt fail and VTK would then abort the process.
#include <memory>
#include <string>

namespace ms::viz::detail {

// The connection as an opaque Display*, closed when the last owner lets go; null when no display
// can be reached, with the reason in `whyNot`. Retries briefly, as a server may be mid-reset.
std::shared_ptr<void> openXDisplay(std::string* whyNot);

// `display` itself when already open, else opens it; throws ms::Error with the reason when no
// display can be reached. Returns the opaque Display*.
void* requireXDisplay(std::shared_ptr<void>& display);

// Waits until the X server has processed every request sent on `display` (e.g. a swapped frame),
// so that another client reading the window back sees the frame just rendered.
void syncXDisplay(void* display);

}  // namespace ms::viz::detail
