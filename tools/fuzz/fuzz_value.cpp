// libFuzzer target: the value grammar of the command line and the scenes (numbers with pi, + - * / and
// parentheses, io/value_expression.h). Any text either gives a finite number or is refused with
// io::ExpressionError; a non-finite result, another exception, a crash or a sanitizer report is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "io/value_expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const double v = io::evaluateValueExpression(text);
    if (!std::isfinite(v)) std::abort();  // a non-finite number must be refused, never returned
  } catch (const io::ExpressionError&) {
  }
  return 0;
}
