#include "image/png.h"

#include <libdeflate.h>
#include <png.h>

#include <array>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <memory>

namespace image {
namespace {

void appendBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* out = static_cast<std::string*>(png_get_io_ptr(png));
  out->append(reinterpret_cast<const char*>(data), length);
}

void noFlush(png_structp) {}

// libpng's errors end in a longjmp back to the setjmp of the call; the message is kept for the exception
thread_local char g_png_message[200];

void onError(png_structp png, png_const_charp message) {
  std::snprintf(g_png_message, sizeof g_png_message, "%s", message ? message : "unknown error");
  png_longjmp(png, 1);
}

void onWarning(png_structp, png_const_charp) {}

struct Reader {
  const std::string* bytes;
  std::size_t offset;
};

void readBytes(png_structp png, png_bytep data, png_size_t length) {
  auto* r = static_cast<Reader*>(png_get_io_ptr(png));
  if (r->offset + length > r->bytes->size()) png_error(png, "truncated");
  std::memcpy(data, r->bytes->data() + r->offset, length);
  r->offset += length;
}

void checkImage(int width, int height, std::size_t values, std::size_t per_pixel, const PngOptions& o) {
  if (width < 1 || height < 1 || values != static_cast<std::size_t>(width) * height * per_pixel)
    throw ImageError("png: expected a non-empty image with width * height pixels, got " + std::to_string(width) +
                     "x" + std::to_string(height) + " and " + std::to_string(values) + " values");
  const int top = o.deflater == PngOptions::Deflater::zlib ? 9 : 12;
  if (o.compression_level < 0 || o.compression_level > top)
    throw ImageError("png compression_level: expected 0 to " + std::to_string(top) + ", got " +
                     std::to_string(o.compression_level));
}

// What one thread keeps between images, so that repeated images allocate nothing: a libdeflate compressor per
// level (each holds some hundreds of KB of hash tables) and the filtered and compressed image data.
struct Scratch {
  struct FreeCompressor {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
  };
  std::array<std::unique_ptr<libdeflate_compressor, FreeCompressor>, 13> compressors;
  std::vector<std::uint8_t> filtered;
  std::vector<std::uint8_t> compressed;
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

bool littleEndian() {
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  return first == 1;
}

// The rows as PNG's filtered image data with filter type 0 (none) on every row, 16-bit samples in PNG's
// big-endian order. No filter: on rendered frames, whose flat sky and ground libdeflate's matches cover well,
// it compresses faster and smaller than SUB or UP (docs/benchmarks.md, "PNG").
void filterRows(const std::uint8_t* data, int height, std::size_t row_bytes, bool swap16,
                std::vector<std::uint8_t>& out) {
  out.resize((row_bytes + 1) * static_cast<std::size_t>(height));
  std::uint8_t* o = out.data();
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* row = data + static_cast<std::size_t>(y) * row_bytes;
    *o++ = 0;
    if (swap16) {
      for (std::size_t i = 0; i < row_bytes; i += 2) {
        o[i] = row[i + 1];
        o[i + 1] = row[i];
      }
    } else {
      std::memcpy(o, row, row_bytes);
    }
    o += row_bytes;
  }
}

void appendBigEndian32(std::string& out, std::uint32_t v) {
  for (int shift : {24, 16, 8, 0}) out += static_cast<char>((v >> shift) & 0xff);
}

// The image data as one IDAT chunk (length, type, data, CRC), compressed by libdeflate in one call.
void appendLibdeflateIdat(const std::uint8_t* data, int height, std::size_t row_bytes, bool swap16, int level,
                          std::string& out) {
  Scratch& s = scratch();
  filterRows(data, height, row_bytes, swap16, s.filtered);
  auto& compressor = s.compressors[static_cast<std::size_t>(level)];
  if (!compressor) compressor.reset(libdeflate_alloc_compressor(level));
  if (!compressor) throw ImageError("png: out of memory");
  s.compressed.resize(libdeflate_zlib_compress_bound(compressor.get(), s.filtered.size()));
  const std::size_t length = libdeflate_zlib_compress(compressor.get(), s.filtered.data(), s.filtered.size(),
                                                      s.compressed.data(), s.compressed.size());
  if (length == 0 || length > 0x7fffffffu) throw ImageError("png: image data too large to compress");
  appendBigEndian32(out, static_cast<std::uint32_t>(length));
  const std::size_t type_at = out.size();
  out.append("IDAT", 4);
  out.append(reinterpret_cast<const char*>(s.compressed.data()), length);
  appendBigEndian32(out, libdeflate_crc32(0, out.data() + type_at, length + 4));
}

// Encodes rows in PNG sample order (but for 16-bit endianness, which is swapped here) into `out`, replacing its
// contents and keeping its capacity.
//
// Why libdeflate and not libpng's zlib for the image data: on rendered frames libdeflate's level 1 is faster and
// smaller (BM_PngEncodeRgb640x480 against BM_PngEncodeRgb640x480Zlib; figures in docs/benchmarks.md). libpng
// offers no way to hand it a compressor, so the IDAT chunk is framed here and libpng writes the header and the end.
void encode(const std::uint8_t* data, int width, int height, int colour_type, int bit_depth, std::size_t row_bytes,
            const PngOptions& o, std::string& out) {
  out.clear();
  const bool use_zlib = o.deflater == PngOptions::Deflater::zlib;
  std::vector<png_bytep> rows(use_zlib ? static_cast<std::size_t>(height) : 0);
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = const_cast<png_bytep>(data + y * row_bytes);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw ImageError("png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw ImageError(std::string("png: encoding failed: ") + g_png_message);
  }
  png_set_write_fn(png, &out, appendBytes, noFlush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const bool swap16 = bit_depth == 16 && littleEndian();  // PNG is big-endian
  if (use_zlib) {
    png_set_compression_level(png, o.compression_level);
    png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
    png_write_info(png, info);
    if (swap16) png_set_swap(png);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  } else {
    png_write_info(png, info);
    try {
      appendLibdeflateIdat(data, height, row_bytes, swap16, o.compression_level, out);
    } catch (...) {
      png_destroy_write_struct(&png, &info);
      throw;
    }
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  }
  png_destroy_write_struct(&png, &info);
}

}  // namespace

void encodePng(const RgbImage& image, std::string& out, const PngOptions& options) {
  checkImage(image.width, image.height, image.pixels.size(), 3, options);
  encode(image.pixels.data(), image.width, image.height, PNG_COLOR_TYPE_RGB, 8,
         static_cast<std::size_t>(image.width) * 3, options, out);
}

void encodePng(const Image16& image, std::string& out, const PngOptions& options) {
  checkImage(image.width, image.height, image.pixels.size(), 1, options);
  encode(reinterpret_cast<const std::uint8_t*>(image.pixels.data()), image.width, image.height, PNG_COLOR_TYPE_GRAY,
         16, static_cast<std::size_t>(image.width) * 2, options, out);
}

std::string encodePng(const RgbImage& image, const PngOptions& options) {
  std::string out;
  encodePng(image, out, options);
  return out;
}

std::string encodePng(const Image16& image, const PngOptions& options) {
  std::string out;
  encodePng(image, out, options);
  return out;
}

DecodedPng decodePng(const std::string& bytes) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8) != 0)
    throw ImageError("not a PNG: bad signature");
  DecodedPng d;
  std::vector<std::uint8_t> raw;
  std::vector<png_bytep> rows;
  Reader reader{&bytes, 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw ImageError("png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw ImageError(std::string("not a PNG: ") + g_png_message);
  }
  png_set_read_fn(png, &reader, readBytes);
  png_read_info(png, info);
  d.width = static_cast<int>(png_get_image_width(png, info));
  d.height = static_cast<int>(png_get_image_height(png, info));
  d.bit_depth = png_get_bit_depth(png, info);
  if (png_get_color_type(png, info) == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (d.bit_depth < 8) png_set_packing(png);
  png_read_update_info(png, info);
  d.channels = png_get_channels(png, info);
  const int depth = png_get_bit_depth(png, info);
  const std::size_t row_bytes = png_get_rowbytes(png, info);
  raw.resize(row_bytes * static_cast<std::size_t>(d.height));
  rows.resize(static_cast<std::size_t>(d.height));
  for (int y = 0; y < d.height; ++y) rows[static_cast<std::size_t>(y)] = raw.data() + row_bytes * static_cast<std::size_t>(y);
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  png_destroy_read_struct(&png, &info, nullptr);
  const std::size_t n = static_cast<std::size_t>(d.width) * static_cast<std::size_t>(d.height) *
                        static_cast<std::size_t>(d.channels);
  d.samples.resize(n);
  for (std::size_t i = 0; i < n; ++i)
    d.samples[i] = depth == 16 ? static_cast<std::uint16_t>((raw[2 * i] << 8) | raw[2 * i + 1]) : raw[i];
  return d;
}

}  // namespace image
