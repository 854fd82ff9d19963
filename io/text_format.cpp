// Numbers and strings as text (io/text_format.h): std::to_chars for numbers, table-free escapes for strings.
#include "io/text_format.h"

#include <charconv>
#include <cmath>
#include <cstring>

namespace io {
namespace {

char* put(char* out, const char* text) {
  const std::size_t n = std::strlen(text);
  std::memcpy(out, text, n);
  return out + n;
}

}  // namespace

char* writeShortest(char* out, double v) {
  if (v == 0.0) return put(out, "0");
  if (std::isnan(v)) return put(out, "nan");
  if (std::isinf(v)) return put(out, v > 0 ? "inf" : "-inf");
  // the shortest text that reads back as v, fixed or scientific, whichever is shorter
  return std::to_chars(out, out + kMaxShortestChars, v).ptr;
}

std::string formatShortest(double v) {
  char text[kMaxShortestChars];
  return std::string(text, writeShortest(text, v));
}

char* writeJsonString(char* out, std::string_view text) {
  *out++ = '"';
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && c != '"' && c != '\\') {
      *out++ = c;
      continue;
    }
    *out++ = '\\';
    switch (c) {
      case '"': *out++ = '"'; break;
      case '\\': *out++ = '\\'; break;
      case '\n': *out++ = 'n'; break;
      case '\t': *out++ = 't'; break;
      case '\r': *out++ = 'r'; break;
      default:
        out = put(out, "u00");
        *out++ = "0123456789abcdef"[u >> 4];
        *out++ = "0123456789abcdef"[u & 15];
    }
  }
  *out++ = '"';
  return out;
}

void appendJsonString(std::string& out, std::string_view text) {
  const std::size_t at = out.size();
  out.resize(at + maxJsonStringChars(text.size()));
  char* begin = &out[0];
  out.resize(static_cast<std::size_t>(writeJsonString(begin + at, text) - begin));
}

std::string escapeXml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace io
