// The default font's path (see font_path.h); the build passes SPECULA_FONT_PATH.
#include "core/base/font_path.h"

#ifndef SPECULA_FONT_PATH
#define SPECULA_FONT_PATH "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

namespace specula {

const char* defaultFontPath() { return SPECULA_FONT_PATH; }

}  // namespace specula
