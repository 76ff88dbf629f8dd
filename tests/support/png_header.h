// Small PNG files whose header claims another size (a decompression-bomb stand-in): written
// whole at 2x2, then IHDR's width and height and its CRC patched. No GL.
#pragma once

#include <string>

namespace specula::test {

// Writes a valid 2x2 PNG to `path` whose IHDR then says `width` x `height` (the pixel data
// stays 2x2, so it is a few hundred bytes). Returns `path`.
std::string writePngClaimingSize(const std::string& path, unsigned width, unsigned height);

}  // namespace specula::test
