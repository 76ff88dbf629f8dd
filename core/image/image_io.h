// Reading and writing Images through OpenImageIO. PNG is written sRGB-encoded (8 bit), EXR
// linear (half float). Writes are atomic: a temporary file beside the target, then a move that
// never replaces an existing file unless asked (core/base/output_file.h), so a failed,
// interrupted or concurrent write never damages a file the user (or another run) already had.
#pragma once

#include <string>

#include "core/base/output_file.h"
#include "core/base/result.h"
#include "core/image/image.h"

namespace specula {

struct WriteOptions {
  bool overwrite = false;  // false: an existing file is an error ("... exists; use --force"),
                           // also one that appears while the image is written
};

// The format follows the extension: .png (sRGB, 8-bit RGBA) or .exr (linear, half RGBA).
Status writeImage(const std::string& path, const Image& image, const WriteOptions& options = {});

// writeImage's first half: the image written to the temporary ".STEM.tmpPID.EXT" beside `path`
// and read back whole, returned unpublished (PendingFile::publish, or with the command's other
// outputs an OutputSet). Checks the format and that an existing `path` is a regular file; the
// caller checks whether it may be replaced. On an error no temporary stays behind.
Result<PendingFile> writeImageTemporary(const std::string& path, const Image& image);

// The largest image readImage decodes, per side: the largest Specula renders (kMaxImageSize in
// core/render/render_settings.h; app/compare_command.cpp checks that the two agree).
inline constexpr int kMaxReadImageSize = 16384;

// Reads any format OpenImageIO knows. 8-bit formats (PNG, JPEG) are taken as sRGB and decoded to
// linear; float formats (EXR, HDR) are taken as linear. Missing channels: alpha = 1, grey -> RGB;
// channels after the fourth are not read. The header's size is checked before any pixel memory
// is allocated: a side over kMaxReadImageSize, or a volume (depth > 1), is an error
// ("x.png: image is 30000x30000; at most 16384x16384 pixels are read"), and so is running out
// of memory while decoding ("x.png: out of memory reading a 9000x9000 image"). Errors are one
// line starting with `path`.
Result<Image> readImage(const std::string& path);

// True when the extension names a format writeImage supports.
bool isWritableImagePath(const std::string& path);

}  // namespace specula
