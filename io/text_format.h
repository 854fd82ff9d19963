// Numbers and strings written as text: the shortest round-trip form of a double, JSON string literals and XML
// (or HTML) escapes. The one place each is written; the URDF writer, scene files, pose logs and the CLI use them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace io {

/// The most characters writeShortest writes ("-2.2250738585072014e-308" is 24).
inline constexpr std::size_t kMaxShortestChars = 32;

/// Writes the shortest text that reads back as exactly `v` ("1.7", "1.5707963267948966", "1e-09") at `out`, which
/// has room for kMaxShortestChars; -0 and 0 as "0", NaN as "nan", infinities as "inf" and "-inf". Returns the end.
/// Allocates nothing.
char* writeShortest(char* out, double v);

/// writeShortest's text as a string.
std::string formatShortest(double v);

/// The most characters writeJsonString writes for `size` bytes of text: every byte as a \u00XX escape, and quotes.
inline constexpr std::size_t maxJsonStringChars(std::size_t size) { return 6 * size + 2; }

/// Writes `text` as a JSON string literal, quotes included, at `out` (room for maxJsonStringChars(text.size())):
/// '"' and '\\' escaped, control characters as \n, \t, \r or \u00XX, other bytes (UTF-8) as they are. Returns the
/// end. Allocates nothing.
char* writeJsonString(char* out, std::string_view text);

/// Appends `text` as a JSON string literal (writeJsonString).
void appendJsonString(std::string& out, std::string_view text);

/// `text` with the characters XML and HTML reserve written as entities (&amp; &lt; &gt; &quot; &apos;): safe in
/// element text and in attribute values of either quote.
std::string escapeXml(std::string_view text);

}  // namespace io
