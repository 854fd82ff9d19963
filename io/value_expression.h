// Numbers written as text with pi expressions ("pi/4", "0.1pi", "-pi/6", "1/sqrt2"), for joint values and angles
// in scene files. The grammar is the one the command line accepts for joint values.
#pragma once

#include <stdexcept>
#include <string>

namespace io {

/// Thrown by evaluateValueExpression; the message is the reason alone ("division by zero"), without the text.
class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Evaluates one number written as text:
///   expr   := term (('+' | '-') term)*
///   term   := factor (('*' | '/')? factor)*        (two factors side by side multiply: "0.1pi", "2sqrt2")
///   factor := ('+' | '-') factor | decimal | "pi" | "sqrt" (decimal | '(' expr ')') | '(' expr ')'
/// where a decimal is digits with an optional point and exponent ("0.7", ".5", "1e-6"). Spaces between tokens
/// are ignored; nothing else is accepted (no "nan", "inf", hexadecimal or names). Parentheses and signs nest at
/// most 64 deep. @throws ExpressionError for malformed text, division by zero, the square root of a negative
/// number or a result that is not finite.
double evaluateValueExpression(const std::string& text);

}  // namespace io
