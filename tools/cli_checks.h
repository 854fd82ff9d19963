// Checks of single command-line values, as CLI11 validators whose messages say what was expected and what came:
// "--tolerance: expected a positive number, got 'nan'".
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>

namespace tools {

/// A finite number greater than zero.
CLI::Validator positiveNumber();
/// A whole number in [lo, hi] (no fraction, no exponent).
CLI::Validator wholeNumber(std::int64_t lo, std::int64_t hi);
/// Any text but the empty one, e.g. a file or folder name: `what` says which ("a folder name").
CLI::Validator nonEmpty(const std::string& what);

}  // namespace tools
