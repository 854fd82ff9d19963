#include "sim/render/parallel_deflate.h"

#include <zlib.h>

#include <algorithm>
#include <thread>
#include <vector>

#include "sim/render/render_error.h"

namespace sim::render {
namespace {

constexpr int kSegments = 4;                          // fixed, so that the output is the same on any machine
constexpr std::size_t kParallelFrom = 256u << 10;     // filtered bytes from which segments pay off

// Filters rows [first, last) into `out`: one filter byte (1, SUB) then each byte minus the byte one pixel left.
void filterRows(const std::uint8_t* data, int first, int last, std::size_t row_bytes, int bpp, bool swap16,
                std::vector<std::uint8_t>& out) {
  out.resize(static_cast<std::size_t>(last - first) * (row_bytes + 1));
  std::uint8_t* o = out.data();
  std::vector<std::uint8_t> row(swap16 ? row_bytes : 0);
  for (int y = first; y < last; ++y) {
    const std::uint8_t* r = data + static_cast<std::size_t>(y) * row_bytes;
    if (swap16) {
      for (std::size_t i = 0; i + 1 < row_bytes; i += 2) {
        row[i] = r[i + 1];
        row[i + 1] = r[i];
      }
      r = row.data();
    }
    *o++ = 1;
    const auto b = static_cast<std::size_t>(bpp);
    for (std::size_t i = 0; i < b && i < row_bytes; ++i) *o++ = r[i];
    for (std::size_t i = b; i < row_bytes; ++i) *o++ = static_cast<std::uint8_t>(r[i] - r[i - b]);
  }
}

// Raw deflate of one segment, ended by a sync flush (or by the final block when `last`); its Adler-32 too.
struct Segment {
  std::vector<std::uint8_t> filtered;
  std::string deflated;
  uLong adler = 1;
  bool ok = false;
};

void compress(Segment& s, int level, bool last) {
  z_stream z{};
  if (deflateInit2(&z, level, Z_DEFLATED, -15, 8, Z_DEFAULT_STRATEGY) != Z_OK) return;
  s.deflated.resize(deflateBound(&z, static_cast<uLong>(s.filtered.size())) + 64);
  z.next_in = s.filtered.data();
  z.avail_in = static_cast<uInt>(s.filtered.size());
  z.next_out = reinterpret_cast<Bytef*>(s.deflated.data());
  z.avail_out = static_cast<uInt>(s.deflated.size());
  const int rc = deflate(&z, last ? Z_FINISH : Z_SYNC_FLUSH);
  s.ok = last ? rc == Z_STREAM_END : (rc == Z_OK && z.avail_in == 0);
  s.deflated.resize(z.total_out);
  deflateEnd(&z);
  s.adler = adler32(1, s.filtered.data(), static_cast<uInt>(s.filtered.size()));
}

}  // namespace

std::string subFilteredZlibStream(const std::uint8_t* data, int height, std::size_t row_bytes, int bpp,
                                  bool swap16, int level) {
  const std::size_t total = static_cast<std::size_t>(height) * (row_bytes + 1);
  const int n = total >= kParallelFrom ? std::min(kSegments, height) : 1;
  std::vector<Segment> segments(static_cast<std::size_t>(n));
  auto work = [&](int i) {
    const int first = height * i / n, last = height * (i + 1) / n;
    Segment& s = segments[static_cast<std::size_t>(i)];
    filterRows(data, first, last, row_bytes, bpp, swap16, s.filtered);
    compress(s, level, i == n - 1);
  };
  const int threads = std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, n);
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = t; i < n; i += threads) work(i);
    });
  for (int i = 0; i < n; i += threads) work(i);
  for (std::thread& t : pool) t.join();

  std::string out = {'\x78', '\x01'};  // deflate, 32 KiB window, no dictionary
  uLong adler = 1;
  for (const Segment& s : segments) {
    if (!s.ok) throw RenderError("png: zlib compression failed");
    out += s.deflated;
    adler = adler32_combine(adler, s.adler, static_cast<z_off_t>(s.filtered.size()));
  }
  for (int shift : {24, 16, 8, 0}) out += static_cast<char>((adler >> shift) & 0xff);
  return out;
}

}  // namespace sim::render
