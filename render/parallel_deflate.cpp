#include "render/parallel_deflate.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "render/adler32.h"
#include "render/fast_deflate.h"
#include "render/render_error.h"
#include "render/worker_pool.h"

namespace render {
namespace {

constexpr int kSegments = 4;                          // fixed, so that the output is the same on any machine
constexpr std::size_t kParallelFrom = 256u << 10;     // filtered bytes from which segments pay off
constexpr int kFastLevel = 1;                         // the level FastDeflate stands for

// One row's SUB filter: each byte minus the byte one pixel (B bytes) to its left, the first pixel as it is;
// with kSwap16 the 16-bit samples are read with their two bytes swapped (big-endian out).
template <int B, bool kSwap16>
void filterRow(const std::uint8_t* __restrict r, std::size_t row_bytes, std::uint8_t* __restrict o) {
  const std::size_t head = std::min<std::size_t>(B, row_bytes);
  if constexpr (kSwap16) {
    for (std::size_t i = 0; i < head; ++i) o[i] = r[i ^ 1];
    for (std::size_t i = B; i + 1 < row_bytes; i += 2) {
      o[i] = static_cast<std::uint8_t>(r[i + 1] - r[i + 1 - B]);
      o[i + 1] = static_cast<std::uint8_t>(r[i] - r[i - B]);
    }
  } else {
    for (std::size_t i = 0; i < head; ++i) o[i] = r[i];
    for (std::size_t i = B; i < row_bytes; ++i) o[i] = static_cast<std::uint8_t>(r[i] - r[i - B]);
  }
}

// Filters rows [first, last) into `o`, (last - first) * (row_bytes + 1) bytes: per row one filter byte (1, SUB),
// then the filtered row; `swap16` reads 16-bit samples with their bytes swapped.
void filterRows(const std::uint8_t* data, int first, int last, std::size_t row_bytes, int bpp, bool swap16,
                std::uint8_t* o) {
  for (int y = first; y < last; ++y, o += row_bytes + 1) {
    const std::uint8_t* r = data + static_cast<std::size_t>(y) * row_bytes;
    *o = 1;
    if (swap16 && bpp == 2)
      filterRow<2, true>(r, row_bytes, o + 1);
    else if (bpp == 3)
      filterRow<3, false>(r, row_bytes, o + 1);
    else if (bpp == 2)
      filterRow<2, false>(r, row_bytes, o + 1);
    else if (bpp == 1)
      filterRow<1, false>(r, row_bytes, o + 1);
    else if (bpp == 4)
      filterRow<4, false>(r, row_bytes, o + 1);
    else
      filterRow<6, false>(r, row_bytes, o + 1);  // the only other size appendSubFilteredZlibStream() lets through
  }
}

// One segment's filtered rows and their raw deflate, ended by a sync flush (or by the final block when `last`),
// with its Adler-32. Kept from call to call with its compressor: allocating them anew costs more than the
// compression on a machine where fresh pages are dear. Level 1 uses FastDeflate, the others zlib.
struct Segment {
  std::vector<std::uint8_t> filtered;
  std::string deflated;
  uLong adler = 1;
  bool ok = false;
  bool fast = false;  // FastDeflate rather than zlib
  FastDeflate fast_deflate;
  z_stream z{};
  int level = -1;  // the level the zlib stream was set up for; -1: none

  Segment() = default;
  Segment(const Segment&) = delete;
  Segment& operator=(const Segment&) = delete;
  ~Segment() {
    if (level >= 0) deflateEnd(&z);
  }
};

// Sets up the segment's stream for `level` and its buffers for `filtered_bytes`, in the calling thread, so that
// the memory comes from its heap (see reserveRenderHeap) and the workers only fill it.
void prepare(Segment& s, int level, std::size_t filtered_bytes) {
  s.ok = false;
  s.fast = level == kFastLevel;
  if (s.fast) {
    s.filtered.resize(filtered_bytes);
    s.deflated.reserve(FastDeflate::bound(filtered_bytes));
    s.fast_deflate.reserve(filtered_bytes);
    s.ok = true;
    return;
  }
  if (s.level != level) {
    if (s.level >= 0) deflateEnd(&s.z);
    s.z = z_stream{};
    s.level = -1;
    if (deflateInit2(&s.z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return;
    s.level = level;
  } else if (deflateReset(&s.z) != Z_OK) {
    return;
  }
  s.filtered.resize(filtered_bytes);
  s.deflated.resize(deflateBound(&s.z, static_cast<uLong>(filtered_bytes)) + 64);
  s.ok = true;
}

void compress(Segment& s, bool last) {
  if (!s.ok) return;
  if (s.fast) {
    s.deflated.clear();
    s.fast_deflate.compress(s.filtered.data(), s.filtered.size(), last, s.deflated);
    s.adler = updateAdler32(1, s.filtered.data(), s.filtered.size());
    return;
  }
  z_stream& z = s.z;
  z.next_in = s.filtered.data();
  z.avail_in = static_cast<uInt>(s.filtered.size());
  z.next_out = reinterpret_cast<Bytef*>(s.deflated.data());
  z.avail_out = static_cast<uInt>(s.deflated.size());
  const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  s.ok = last ? rc == Z_STREAM_END : (rc == Z_OK && z.avail_in == 0);
  s.deflated.resize(z.total_out);
  s.adler = updateAdler32(1, s.filtered.data(), s.filtered.size());
}

// every thread's segments, reused by its next image
thread_local std::array<Segment, kSegments> t_segments;

}  // namespace

void appendSubFilteredZlibStream(const std::uint8_t* data, int height, std::size_t row_bytes, int bpp,
                                 bool swap16, int level, std::string& out) {
  // checked here, before any worker runs: the filter has a loop for each of these pixel sizes
  const bool supported = swap16 ? bpp == 2 : (bpp >= 1 && bpp <= 4) || bpp == 6;
  if (!supported)
    throw RenderError("png: unsupported pixel size: expected 1, 2, 3, 4 or 6 bytes, got " + std::to_string(bpp) +
                      (swap16 ? " with 16-bit samples" : ""));
  const std::size_t total = static_cast<std::size_t>(height) * (row_bytes + 1);
  const int n = total >= kParallelFrom ? std::min(kSegments, height) : 1;
  std::array<Segment, kSegments>& segments = t_segments;
  auto rows = [&](int i) { return std::pair(height * i / n, height * (i + 1) / n); };
  for (int i = 0; i < n; ++i) {
    const auto [first, last] = rows(i);
    prepare(segments[static_cast<std::size_t>(i)], level, static_cast<std::size_t>(last - first) * (row_bytes + 1));
  }
  auto work = [&](int i) {
    const auto [first, last] = rows(i);
    Segment& s = segments[static_cast<std::size_t>(i)];
    filterRows(data, first, last, row_bytes, bpp, swap16, s.filtered.data());
    compress(s, i == n - 1);
  };
  using Work = decltype(work);
  // nothing in a segment's work throws: its buffers were sized above
  WorkerPool::shared(kSegments - 1).run(n, [](void* w, int i) noexcept { (*static_cast<Work*>(w))(i); }, &work);

  std::size_t size = out.size() + 6;
  for (int i = 0; i < n; ++i) size += segments[static_cast<std::size_t>(i)].deflated.size();
  out.reserve(size + 16);  // room for the chunk's CRC and the IEND chunk after
  out += '\x78';  // deflate, 32 KiB window, no dictionary
  out += '\x01';
  uLong adler = 1;
  for (int i = 0; i < n; ++i) {
    const Segment& s = segments[static_cast<std::size_t>(i)];
    if (!s.ok) throw RenderError("png: zlib compression failed");
    out += s.deflated;
    adler = adler32_combine(adler, s.adler, static_cast<z_off_t>(s.filtered.size()));
  }
  for (int shift : {24, 16, 8, 0}) out += static_cast<char>((adler >> shift) & 0xff);
}

}  // namespace render
