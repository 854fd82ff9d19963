// readRobotFile and checkXmlNesting: bounded reading and a linear pre-scan that keeps TinyXML's recursive parser
// away from input it would overflow its stack on or read past the end of.
#include "robot/urdf/xml_guard.h"

#include <cstdint>
#include <cstring>

#include "io/bounded_read.h"
#include "robot/model/model.h"

namespace robot {
namespace {

bool isSpace(unsigned char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }
// TinyXML's name characters: ASCII letters or '_' to start, then also digits, '-', '.', ':'; any byte >= 0x80
bool isNameStart(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80; }
bool isNameChar(unsigned char c) {
  return isNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == ':';
}

// The scanner: every byte is consumed through step(), which counts lines the way TinyXML does ("\r\n", "\n\r"
// and a lone '\r' are one line break) and validates NUL bytes and UTF-8 sequences exactly once.
class XmlScanner {
 public:
  XmlScanner(const std::string& text, const std::string& source, int max_depth)
      : t_(text), source_(source), max_depth_(max_depth) {}

  void run() {
    if (t_.compare(0, 3, "\xEF\xBB\xBF") == 0) i_ = 3;  // a UTF-8 byte order mark, skipped by TinyXML too
    while (!eof()) {
      if (cur() == '<') {
        markup();
      } else {
        text();
      }
    }
  }

 private:
  // a place in the text: its line and its column (1-based, in bytes from the line's start)
  struct Where {
    int line, column;
  };
  Where here() const { return {line_, static_cast<int>(i_ - line_start_) + 1}; }

  [[noreturn]] void fail(Where at, const std::string& what) const {
    throw ModelError(io::Location{source_, at.line, at.column, ""}, "XML error: " + what);
  }

  bool eof() const { return i_ >= t_.size(); }
  unsigned char cur() const { return static_cast<unsigned char>(t_[i_]); }
  bool startsWith(const char* s) const { return t_.compare(i_, std::strlen(s), s) == 0; }

  void step() {
    const unsigned char c = cur();
    if (c == 0) fail(here(), "NUL byte in the text");
    if (c == '\n' || c == '\r') {
      ++line_;
      ++i_;
      if (!eof() && (cur() == '\n' || cur() == '\r') && cur() != c) ++i_;
      line_start_ = i_;
      return;
    }
    if (c < 0x80) {
      ++i_;
      return;
    }
    // UTF-8: the lead byte gives the length; continuation bytes are 0x80..0xBF; no overlong forms, no
    // surrogates, nothing above U+10FFFF
    size_t n = 0;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c >= 0xC2 && c <= 0xDF) {
      n = 2;
    } else if (c >= 0xE0 && c <= 0xEF) {
      n = 3;
      if (c == 0xE0) lo = 0xA0;
      if (c == 0xED) hi = 0x9F;
    } else if (c >= 0xF0 && c <= 0xF4) {
      n = 4;
      if (c == 0xF0) lo = 0x90;
      if (c == 0xF4) hi = 0x8F;
    } else {
      fail(here(), "malformed UTF-8 sequence");
    }
    if (i_ + n > t_.size()) fail(here(), "truncated UTF-8 sequence at the end of the text");
    for (size_t k = 1; k < n; ++k) {
      const unsigned char b = static_cast<unsigned char>(t_[i_ + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) fail(here(), "malformed UTF-8 sequence");
    }
    i_ += n;
  }

  void skipSpace() {
    while (!eof() && isSpace(cur())) step();
  }
  void skip(size_t n) {
    for (size_t k = 0; k < n && !eof(); ++k) step();
  }
  // consumes up to and including `end`; fails with `what` at `at` if the text ends first
  void skipPast(const char* end, Where at, const char* what) {
    while (!eof() && !startsWith(end)) step();
    if (eof()) fail(at, what);
    skip(std::strlen(end));
  }
  std::string name() {
    const size_t start = i_;
    while (!eof() && isNameChar(cur())) step();
    return t_.substr(start, i_ - start);
  }

  // "&#" must start a well-formed character reference: "&#ddd;" or "&#xhhh;" naming a code point TinyXML can
  // encode (1..U+10FFFF, no surrogates)
  void reference() {
    const Where at = here();
    step();  // '&'
    if (eof() || cur() != '#') {
      // "&name;": XML's named entities (ones TinyXML does not know stay literal text); a bare '&' is no entity,
      // and TinyXML would drop it: "a & b" would read as "a  b"
      size_t j = i_;
      if (j < t_.size() && isNameStart(static_cast<unsigned char>(t_[j])))
        while (++j < t_.size() && isNameChar(static_cast<unsigned char>(t_[j]))) {
        }
      if (j > i_ && j < t_.size() && t_[j] == ';') return;
      fail(at, "'&' that starts no entity (write &amp; for an '&', or &lt; &gt; &quot; &apos;)");
    }
    step();
    const bool hex = !eof() && cur() == 'x';
    if (hex) step();
    unsigned long value = 0;
    int digits = 0;
    while (!eof()) {
      const unsigned char c = cur();
      int d = -1;
      if (c >= '0' && c <= '9')
        d = c - '0';
      else if (hex && c >= 'a' && c <= 'f')
        d = c - 'a' + 10;
      else if (hex && c >= 'A' && c <= 'F')
        d = c - 'A' + 10;
      if (d < 0) break;
      value = value * (hex ? 16 : 10) + static_cast<unsigned long>(d);
      if (value > 0x10FFFF) fail(at, "malformed character reference");
      ++digits;
      step();
    }
    if (digits == 0 || eof() || cur() != ';' || value == 0 || (value >= 0xD800 && value <= 0xDFFF))
      fail(at, "malformed character reference");
    step();
  }

  void text() {
    // outside the root element TinyXML stops at the first non-space text and silently ignores the rest
    if (depth_ == 0) {
      skipSpace();
      if (!eof() && cur() != '<') fail(here(), "text outside the root element");
      return;
    }
    while (!eof() && cur() != '<') {
      if (cur() == '&') {
        reference();
      } else {
        step();
      }
    }
  }

  void markup() {
    const Where at = here();
    if (startsWith("<!--")) {
      skip(4);
      skipPast("-->", at, "unterminated comment");
    } else if (startsWith("<![CDATA[")) {
      skip(9);
      skipPast("]]>", at, "unterminated CDATA section");
    } else if ((startsWith("<?xml ") || startsWith("<?xml?") || startsWith("<?xml\t") || startsWith("<?xml\n") ||
                startsWith("<?xml\r")) &&
               i_ != 0 && !(i_ == 3 && t_.compare(0, 3, "\xEF\xBB\xBF") == 0)) {
      // TinyXML reads a second declaration as a processing instruction: two files pasted into one would load
      fail(at, "an XML declaration (<?xml ...?>) may only open the file");
    } else if (startsWith("<!") || startsWith("<?")) {
      // TinyXML ends declarations, processing instructions and <!DOCTYPE ...> at the first '>', so a DOCTYPE
      // internal subset holding markup would let it parse that markup as elements the scan never saw
      const bool doctype = startsWith("<!DOCTYPE");
      skip(2);
      bool in_subset = false;
      while (!eof() && cur() != '>') {
        if (doctype && cur() == '[') in_subset = true;
        if (doctype && cur() == ']') in_subset = false;
        step();
      }
      if (eof()) fail(at, "unterminated declaration");
      if (in_subset) fail(at, "<!DOCTYPE> internal subsets with markup declarations are not supported");
      step();
    } else if (startsWith("</")) {
      skip(2);
      const std::string tag = name();
      skipSpace();
      if (tag.empty() || eof() || cur() != '>') fail(at, "malformed end tag </" + tag);
      step();
      if (depth_ == 0) fail(at, "end tag </" + tag + "> without a start tag");
      --depth_;
    } else {
      startTag(at);
    }
  }

  void startTag(Where at) {
    step();  // '<'
    if (eof() || !isNameStart(cur())) fail(at, "malformed tag");
    const std::string tag = name();
    if (depth_ + 1 > max_depth_)
      throw ModelError(io::Location{source_, at.line, 0, ""},
                       "XML elements nested deeper than " + std::to_string(max_depth_) + " levels");
    int attributes = 0;
    for (;;) {
      const bool spaced = !eof() && isSpace(cur());
      skipSpace();
      if (eof()) fail(at, "unterminated tag <" + tag);
      if (cur() == '>') {
        step();
        ++depth_;
        return;
      }
      if (cur() == '/') {
        step();
        if (eof() || cur() != '>') fail(at, "malformed tag <" + tag);
        step();
        return;
      }
      // an attribute: name = "value" or name = 'value', separated from what precedes it by white space
      if (!spaced || !isNameStart(cur())) fail(here(), "malformed tag <" + tag);
      if (++attributes > 1000) fail(at, "element <" + tag + "> has more than 1000 attributes");
      name();
      skipSpace();
      if (eof() || cur() != '=') fail(here(), "malformed attribute in tag <" + tag);
      step();
      skipSpace();
      if (eof() || (cur() != '"' && cur() != '\'')) fail(here(), "attribute value in tag <" + tag + "> is not quoted");
      const unsigned char quote = cur();
      const Where value_at = here();
      step();
      while (!eof() && cur() != quote) {
        if (cur() == '&') {
          reference();
        } else {
          step();
        }
      }
      if (eof()) fail(value_at, "unterminated attribute value in tag <" + tag);
      step();
    }
  }

  const std::string& t_;
  const std::string& source_;
  const int max_depth_;
  size_t i_ = 0;
  int line_ = 1;
  size_t line_start_ = 0;  // where line_ starts in t_
  int depth_ = 0;
};

}  // namespace

std::string readRobotFile(const std::string& path, std::size_t max_bytes) {
  try {
    return io::readBoundedFile(path, max_bytes, "robot file");
  } catch (const io::ReadError& e) {
    throw ModelError(io::Location{path, 0, 0, ""}, e.what());
  }
}

void checkXmlNesting(const std::string& text, const std::string& source, int max_depth) {
  XmlScanner(text, source, max_depth).run();
}

}  // namespace robot
