// The compressed image data of a PNG (its IDAT payload) for rows filtered with SUB, deflated in independent
// segments on several threads and joined into one zlib stream, as pigz does: at level 1 by FastDeflate, at the
// other levels by zlib.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace render {

/// The zlib stream of `height` rows of `row_bytes` bytes each at `data`, every row prefixed with PNG filter
/// type 1 (SUB) and filtered with `bytes_per_pixel`; `swap16` first turns 16-bit samples big-endian. Large images
/// are cut into a fixed number of segments, so that the bytes do not depend on the number of cores.
/// `level` is the zlib level, 0 to 9; level 1 is FastDeflate's (some 7% smaller than zlib's, twice as fast).
/// The stream is appended to `out`.
void appendSubFilteredZlibStream(const std::uint8_t* data, int height, std::size_t row_bytes, int bytes_per_pixel,
                                 bool swap16, int level, std::string& out);

}  // namespace render
