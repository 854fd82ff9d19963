#include "tools/cli_checks.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string>

namespace tools {

CLI::Validator positiveNumber() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(text.c_str(), &end);
        // (a denormal such as 1e-310 sets ERANGE but is a positive number all the same)
        if (text.empty() || *end != '\0' || !std::isfinite(v) || v <= 0)
          return "expected a positive number, got '" + text + "'";
        return {};
      },
      "POSITIVE");
}

CLI::Validator wholeNumber(std::int64_t lo, std::int64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        char* end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
          return "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got '" +
                 text + "'";
        text = std::to_string(v);  // as read here: CLI11 would take a leading 0 for octal
        return {};
      },
      "INT in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

CLI::Validator nonEmpty(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        return text.empty() ? "expected " + what + ", got an empty one" : std::string();
      },
      "");
}

}  // namespace tools
