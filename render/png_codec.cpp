#include "render/png_codec.h"

#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstdio>
#include <cstring>

#include "render/parallel_deflate.h"
#include "render/render_error.h"

namespace render {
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
    throw RenderError("png: expected a non-empty image with width * height pixels, got " + std::to_string(width) +
                      "x" + std::to_string(height) + " and " + std::to_string(values) + " values");
  if (o.compression_level < 0 || o.compression_level > 9)
    throw RenderError("png compression_level: expected 0 to 9, got " + std::to_string(o.compression_level));
}

// Encodes rows in PNG sample order (but for 16-bit endianness, which is swapped here) into `out`, replacing its
// contents and keeping its capacity.
void encode(const std::uint8_t* data, int width, int height, int colour_type, int bit_depth, std::size_t row_bytes,
            const PngOptions& o, std::string& out) {
  out.clear();
  std::vector<png_bytep> rows(o.sub_filter_only ? 0 : static_cast<std::size_t>(height));
  for (size_t y = 0; y < rows.size(); ++y) rows[y] = const_cast<png_bytep>(data + y * row_bytes);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, nullptr);
    throw RenderError("png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw RenderError(std::string("png: encoding failed: ") + g_png_message);
  }
  png_set_write_fn(png, &out, appendBytes, noFlush);
  png_set_compression_level(png, o.compression_level);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), bit_depth, colour_type,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  const std::uint16_t probe = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &probe, 1);
  const bool swap16 = bit_depth == 16 && first == 1;  // PNG is big-endian
  if (o.sub_filter_only) {
    // the image data compressed on several threads straight into one IDAT chunk: length, type, data, CRC
    const int bytes_per_pixel = (bit_depth / 8) * (colour_type == PNG_COLOR_TYPE_RGB ? 3 : 1);
    const std::size_t chunk = out.size();
    out.append("\0\0\0\0IDAT", 8);
    appendSubFilteredZlibStream(data, height, row_bytes, bytes_per_pixel, swap16, o.compression_level, out);
    const std::size_t length = out.size() - chunk - 8;
    if (length > 0x7fffffffu) throw RenderError("png: image data over 2 GiB");
    for (std::size_t k = 0; k < 4; ++k) out[chunk + k] = static_cast<char>((length >> (24 - 8 * k)) & 0xff);
    const uLong crc = crc32(crc32(0, nullptr, 0), reinterpret_cast<const Bytef*>(out.data() + chunk + 4),
                            static_cast<uInt>(length + 4));
    for (int shift : {24, 16, 8, 0}) out += static_cast<char>((crc >> shift) & 0xff);
    png_write_chunk(png, reinterpret_cast<png_const_bytep>("IEND"), nullptr, 0);
  } else {
    if (swap16) png_set_swap(png);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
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
    throw RenderError("not a PNG: bad signature");
  DecodedPng d;
  std::vector<std::uint8_t> raw;
  std::vector<png_bytep> rows;
  Reader reader{&bytes, 0};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, onError, onWarning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw RenderError("png: out of memory");
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw RenderError(std::string("not a PNG: ") + g_png_message);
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

}  // namespace render
