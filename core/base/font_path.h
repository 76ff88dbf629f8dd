// Where the TrueType font comes from: the overlay (ui/font.h) and the charts drawn into images
// (core/image/text.h) both use this one. No font code here, so that both layers can include it.
#pragma once

namespace specula {

// Debian's fonts-dejavu-core DejaVu Sans, unless the build set -DSPECULA_FONT_PATH=...
// (core/CMakeLists.txt). A path, not loaded here.
const char* defaultFontPath();

}  // namespace specula
