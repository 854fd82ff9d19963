#include "sim/render/parallel_deflate.h"

#include <zlib.h>

#include <algorithm>
#include <array>
#include <thread>
#include <vector>

#include "sim/render/render_error.h"

namespace sim::render {
namespace {

constexpr int kSegments = 4;                          // fixed, so that the output is the same on any machine
constexpr std::size_t kParallelFrom = 256u << 10;     // filtered bytes from which segments pay off

// Filters rows [first, last) into `o`, (last - first) * (row_bytes + 1) bytes: per row one filter byte (1, SUB),
// then each byte minus the byte one pixel to its left; `swap16` reads 16-bit samples with their bytes swapped.
void filterRows(const std::uint8_t* data, int first, int last, std::size_t row_bytes, int bpp, bool swap16,
                std::uint8_t* o) {
  const auto b = static_cast<std::size_t>(bpp);
  const std::size_t flip = swap16 ? 1 : 0;
  for (int y = first; y < last; ++y) {
    const std::uint8_t* r = data + static_cast<std::size_t>(y) * row_bytes;
    *o++ = 1;
    for (std::size_t i = 0; i < b && i < row_bytes; ++i) *o++ = r[i ^ flip];
    if (flip)
      for (std::size_t i = b; i < row_bytes; ++i) *o++ = static_cast<std::uint8_t>(r[i ^ 1] - r[(i - b) ^ 1]);
    else
      for (std::size_t i = b; i < row_bytes; ++i) *o++ = static_cast<std::uint8_t>(r[i] - r[i - b]);
  }
}

// One segment's filtered rows and their raw deflate, ended by a sync flush (or by the final block when `last`),
// with its Adler-32. Kept from call to call with its zlib stream: allocating them anew costs more than the
// compression on a machine where fresh pages are dear.
struct Segment {
  std::vector<std::uint8_t> filtered;
  std::string deflated;
  uLong adler = 1;
  bool ok = false;
  z_stream z{};
  int level = -1;  // the level the stream was set up for; -1: none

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
  z_stream& z = s.z;
  z.next_in = s.filtered.data();
  z.avail_in = static_cast<uInt>(s.filtered.size());
  z.next_out = reinterpret_cast<Bytef*>(s.deflated.data());
  z.avail_out = static_cast<uInt>(s.deflated.size());
  const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  s.ok = last ? rc == Z_STREAM_END : (rc == Z_OK && z.avail_in == 0);
  s.deflated.resize(z.total_out);
  s.adler = adler32(1, s.filtered.data(), static_cast<uInt>(s.filtered.size()));
}

// every thread's segments, reused by its next image
thread_local std::array<Segment, kSegments> t_segments;

}  // namespace

void appendSubFilteredZlibStream(const std::uint8_t* data, int height, std::size_t row_bytes, int bpp,
                                 bool swap16, int level, std::string& out) {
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
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, n);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) work(i);
    });
  for (int i = 0; i < n; i += threads) work(i);
  for (std::thread& t : pool) t.join();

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

}  // namespace sim::render
