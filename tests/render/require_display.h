#pragma once
// Tests that render need an X display (the test command runs ctest under xvfb-run). Without one
// they skip with the reason, or fail when MORPHOSPHERE_REQUIRE_DISPLAY=1 so CI cannot pass empty.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "viz/render/scene_view.h"

// Tests need an X display; without one they skip, or fail when MORPHOSPHERE_REQUIRE_DISPLAY=1.
#define REQUIRE_DISPLAY()                                                                  \
  do {                                                                                     \
    const std::string reason = ms::viz::renderingUnavailableReason();                      \
    if (!reason.empty()) {                                                                 \
      const char* required = std::getenv("MORPHOSPHERE_REQUIRE_DISPLAY");                  \
      if (required != nullptr && std::string(required) == "1") FAIL() << reason;          \
      GTEST_SKIP() << reason;                                                              \
    }                                                                                      \
  } while (false)
