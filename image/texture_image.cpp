#include "image/texture_image.h"

#include <cstddef>  // jpeglib.h needs size_t and FILE declared before it
#include <cstdio>
#include <jpeglib.h>

#include <csetjmp>
#include <fstream>
#include <iterator>

#include "image/png.h"

namespace image {
namespace {

void checkSize(const std::string& path, long w, long h) {
  if (w < 1 || h < 1 || w > kMaxTextureSide || h > kMaxTextureSide)
    throw ImageError("texture " + path + ": expected 1 to " + std::to_string(kMaxTextureSide) + " pixels a side, got " +
                      std::to_string(w) + " x " + std::to_string(h));
}

RgbImage fromPng(const std::string& path, const std::string& bytes) {
  image::DecodedPng png;
  try {
    png = image::decodePng(bytes);
  } catch (const image::ImageError& e) {
    throw ImageError("texture " + path + ": " + e.what());
  }
  checkSize(path, png.width, png.height);
  RgbImage img;
  img.resize(png.width, png.height);
  const int grey = png.channels <= 2;
  for (int y = 0; y < png.height; ++y)
    for (int x = 0; x < png.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const std::uint16_t v = png.at(x, y, grey ? 0 : c);
        img.pixels[(static_cast<std::size_t>(y) * png.width + x) * 3 + c] =
            static_cast<std::uint8_t>(png.bit_depth == 16 ? (v + 128) / 257 : v);
      }
  return img;
}

// libjpeg reports errors through a callback that must not return: it jumps back here
struct JpegError {
  jpeg_error_mgr mgr;
  std::jmp_buf jump;
  char message[JMSG_LENGTH_MAX];
};

void onJpegError(j_common_ptr info) {
  auto* e = reinterpret_cast<JpegError*>(info->err);
  (*info->err->format_message)(info, e->message);
  std::longjmp(e->jump, 1);
}

RgbImage fromJpeg(const std::string& path, const std::string& bytes) {
  jpeg_decompress_struct info{};
  JpegError err{};
  info.err = jpeg_std_error(&err.mgr);
  err.mgr.error_exit = onJpegError;
  RgbImage img;
  std::string why;
  if (setjmp(err.jump) == 0) {
    jpeg_create_decompress(&info);
    jpeg_mem_src(&info, reinterpret_cast<const unsigned char*>(bytes.data()), static_cast<unsigned long>(bytes.size()));
    jpeg_read_header(&info, TRUE);
    info.out_color_space = JCS_RGB;
    jpeg_start_decompress(&info);
    if (info.output_width < 1 || info.output_height < 1 || info.output_width > kMaxTextureSide ||
        info.output_height > kMaxTextureSide) {
      why = "size";
    } else {
      img.resize(static_cast<int>(info.output_width), static_cast<int>(info.output_height));
      while (info.output_scanline < info.output_height) {
        JSAMPROW row = img.pixels.data() + static_cast<std::size_t>(info.output_scanline) * info.output_width * 3;
        jpeg_read_scanlines(&info, &row, 1);
      }
      jpeg_finish_decompress(&info);
    }
  } else {
    why = err.message;
  }
  jpeg_destroy_decompress(&info);
  if (why == "size") checkSize(path, info.output_width, info.output_height);
  if (!why.empty()) throw ImageError("texture " + path + ": not a readable JPEG: " + why);
  return img;
}

bool isPng(const std::string& bytes) { return bytes.size() >= 8 && bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0; }

bool isJpeg(const std::string& bytes) {
  return bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xFF && static_cast<unsigned char>(bytes[1]) == 0xD8;
}

}  // namespace

bool isPngOrJpeg(const std::string& bytes) { return isPng(bytes) || isJpeg(bytes); }

RgbImage decodeTextureImage(const std::string& bytes, const std::string& what) {
  if (isPng(bytes)) return fromPng(what, bytes);
  if (isJpeg(bytes)) return fromJpeg(what, bytes);
  throw ImageError("texture " + what + ": not a PNG or JPEG image");
}

RgbImage readTextureImage(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError("texture " + path + ": cannot read");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return decodeTextureImage(bytes, path);
}

}  // namespace image
