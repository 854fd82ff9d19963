// The shortest text that reads back as the same double, as std::to_chars(first, last, value) writes it, in a
// fraction of its time for the magnitudes a pose log holds.
#pragma once

namespace scenes {

/// The longest text writeShortest() writes ("-2.2250738585072014e-308"), in characters.
constexpr int kShortestDoubleMaxChars = 24;
/// The room writeShortest() needs at its output, in characters: it may write scratch past the text's end.
constexpr int kShortestDoubleBuffer = 64;

/// Writes the shortest decimal text of `v` that reads back as `v` (ties resolved towards the value), in fixed or
/// scientific notation, whichever is shorter (fixed on a tie): byte for byte what std::to_chars(out, end, v)
/// writes, "inf", "-inf", "nan" and "-0" included. `out` needs room for kShortestDoubleBuffer characters, of which at
/// most kShortestDoubleMaxChars are the text; no NUL is written. Returns the end of the text. Finite values from 1e-6 to 2^53 in magnitude take a fast path of
/// exact 128-bit arithmetic; all others are handed to std::to_chars.
char* writeShortest(double v, char* out);

}  // namespace scenes
