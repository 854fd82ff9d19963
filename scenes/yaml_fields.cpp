#include "scenes/yaml_fields.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>

#include "io/text_format.h"
#include "scenes/scene_loader.h"
#include "io/value_expression.h"

namespace scenes::yaml_fields {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// optimal string alignment distance: insertions, deletions, substitutions and swaps of neighbours
std::size_t editDistance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[n][m];
}

// the text of a scalar, or a failure naming what was found instead of `expected`
const std::string& scalarText(const Field& field, const std::string& expected) {
  if (!field.node.IsScalar()) field.fail("expected " + expected + ", got " + describe(field.node));
  return field.node.Scalar();
}

bool isNonFiniteSpelling(const std::string& s) {
  const std::string t = lower(s);
  return t == ".nan" || t == "nan" || t == ".inf" || t == "+.inf" || t == "-.inf" || t == "inf" || t == "+inf" ||
         t == "-inf" || t == "infinity" || t == "-infinity";
}

}  // namespace

void Reader::fail(SourceMark at, const std::string& message) const { throw SceneError(source_, at, message); }

void Reader::fail(SourceMark at, const std::string& element, const std::string& message) const {
  throw SceneError(source_, at, message, element);
}

void Reader::count(SourceMark at) {
  if (++values_read_ > kMaxValuesRead)
    fail(at, "the scene expands to more than " + std::to_string(kMaxValuesRead) + " values (through aliases)");
}

SourceMark markOf(const YAML::Node& node, SourceMark fallback) {
  const YAML::Mark m = node.Mark();
  if (m.line < 0 || m.column < 0) return fallback;
  return SourceMark{m.line + 1, m.column + 1};
}

void Field::fail(const std::string& message) const { reader->fail(mark, key, message); }

std::string quoted(const std::string& text) {
  return "'" + (text.size() > 40 ? text.substr(0, 37) + "..." : text) + "'";
}

std::string describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Scalar:
      return quoted(node.Scalar());
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    default:
      return "nothing";
  }
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& known) {
  if (word.size() > 64) return "";  // not a typo of a short name; and the distance table stays small
  const std::string w = lower(word);
  const std::size_t allowed = std::max<std::size_t>(1, std::min<std::size_t>(3, w.size() / 3));
  std::string best;
  std::size_t best_distance = allowed + 1;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(w, lower(k));
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& known) {
  const std::string match = closestMatch(word, known);
  return match.empty() ? "" : " (did you mean '" + match + "'?)";
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

Mapping::Mapping(const Field& field, const std::string& what, const std::vector<std::string>& known)
    : self_(field), what_(what) {
  if (!field.node.IsMap()) field.fail("expected a mapping, got " + describe(field.node));
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const SourceMark key_mark = markOf(it->first, field.mark);
    field.reader->count(key_mark);
    if (!it->first.IsScalar()) field.reader->fail(key_mark, "expected a key name, got " + describe(it->first));
    const std::string key = it->first.Scalar();
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      const std::string hint = didYouMean(key, known);
      field.reader->fail(key_mark,
                         "unknown key " + quoted(key) +
                             (hint.empty() ? " in " + what + " (known keys: " + joinNames(known) + ")" : hint));
    }
    if (find(key) != nullptr) field.reader->fail(key_mark, "duplicate key '" + key + "' in " + what);
    // yaml-cpp marks an empty value at the next token; its key is where the user looks
    const SourceMark value_mark = it->second.IsNull() ? key_mark : markOf(it->second, key_mark);
    entries_.push_back(Entry{key, key_mark, Field{field.reader, it->second, value_mark, key}});
  }
}

std::vector<NamedField> readNamedEntries(const Field& field) {
  if (!field.node.IsMap()) field.fail("expected a mapping of names to values, got " + describe(field.node));
  std::vector<NamedField> out;
  for (auto it = field.node.begin(); it != field.node.end(); ++it) {
    const SourceMark key_mark = markOf(it->first, field.mark);
    field.reader->count(key_mark);
    if (!it->first.IsScalar()) field.reader->fail(key_mark, "expected a name, got " + describe(it->first));
    const std::string name = it->first.Scalar();
    for (const NamedField& e : out)
      if (e.name == name)
        field.reader->fail(key_mark, field.key + ": " + quoted(name) + " is given twice (first at line " +
                                         std::to_string(e.name_mark.line) + ")");
    const SourceMark value_mark = it->second.IsNull() ? key_mark : markOf(it->second, key_mark);
    out.push_back(NamedField{name, key_mark, Field{field.reader, it->second, value_mark, field.key + "." + name}});
  }
  return out;
}

const Mapping::Entry* Mapping::find(const std::string& key) const {
  for (const Entry& e : entries_)
    if (e.key == key) return &e;
  return nullptr;
}

std::optional<Field> Mapping::get(const std::string& key) const {
  const Entry* e = find(key);
  if (e == nullptr) return std::nullopt;
  return e->value;
}

Field Mapping::require(const std::string& key) const {
  const Entry* e = find(key);
  if (e == nullptr) self_.reader->fail(self_.mark, "missing required key '" + key + "' in " + what_);
  return e->value;
}

SourceMark Mapping::keyMark(const std::string& key) const {
  const Entry* e = find(key);
  return e == nullptr ? self_.mark : e->key_mark;
}

double readNumber(const Field& field) {
  const std::string& text = scalarText(field, "a number");
  if (isNonFiniteSpelling(text)) field.fail("expected a finite number, got " + quoted(text));
  try {
    return io::evaluateValueExpression(text);
  } catch (const io::ExpressionError& e) {
    const std::string why = e.what();
    if (why.find("finite") != std::string::npos) field.fail("expected a finite number, got " + quoted(text));
    const bool whole_text_wrong = why == "expected a number at " + quoted(text);
    field.fail("expected a number, got " + describe(field.node) + (whole_text_wrong ? "" : " (" + why + ")"));
  }
}

double readPositive(const Field& field) {
  const double v = readNumber(field);
  if (!(v > 0.0)) field.fail("must be positive, got " + io::formatShortest(v));
  return v;
}

double readNonNegative(const Field& field) {
  const double v = readNumber(field);
  if (v < 0.0) field.fail("must not be negative, got " + io::formatShortest(v));
  return v;
}

double readInRange(const Field& field, double lo, double hi) {
  const double v = readNumber(field);
  if (v < lo || v > hi)
    field.fail("must be in [" + io::formatShortest(lo) + ", " + io::formatShortest(hi) + "], got " + io::formatShortest(v));
  return v;
}

namespace {

// a whole number in [lo, hi]; `range` starts the message for one outside it ("must be in [1, 10], got ")
long readWhole(const Field& field, long lo, long hi, const std::string& range) {
  const std::string& text = scalarText(field, "a whole number");
  long v = 0;
  const char* begin = text.data() + (text.size() > 1 && text[0] == '+' ? 1 : 0);
  const auto [end, ec] = std::from_chars(begin, text.data() + text.size(), v);
  if (ec == std::errc::result_out_of_range) field.fail(range + quoted(text));
  if (ec != std::errc() || end != text.data() + text.size() || text.empty())
    field.fail("expected a whole number, got " + quoted(text));
  if (v < lo || v > hi) field.fail(range + std::to_string(v));
  return v;
}

}  // namespace

long readInteger(const Field& field, long lo, long hi) {
  return readWhole(field, lo, hi, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got ");
}

long readCount(const Field& field, long lo, long hi, const std::string& unit) {
  return readWhole(field, lo, hi,
                   "expected " + std::to_string(lo) + " to " + std::to_string(hi) + " " + unit + ", got ");
}

bool readBool(const Field& field) {
  const std::string& text = scalarText(field, "true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  field.fail("expected true or false, got " + quoted(text));
}

std::string readText(const Field& field) { return scalarText(field, "a text"); }

std::string nameProblem(const std::string& name) {
  if (name.empty()) return "a name must not be empty";
  if (name.size() > 128) return "a name must be at most 128 characters long";
  if (name[0] == '.') return quoted(name) + " is not a valid name: it must not start with '.'";
  for (const char c : name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      return quoted(name) + " is not a valid name: use letters, digits, '_', '-' and '.'";
  }
  return "";
}

std::string readName(const Field& field) {
  const std::string& text = scalarText(field, "a name");
  const std::string problem = nameProblem(text);
  if (!problem.empty()) field.fail(problem);
  return text;
}

int readChoice(const Field& field, const std::vector<std::string>& choices) {
  const std::string& text = scalarText(field, "one of " + joinNames(choices));
  for (std::size_t i = 0; i < choices.size(); ++i)
    if (text == choices[i]) return static_cast<int>(i);
  field.failPlain("unknown " + field.key + " " + quoted(text) + didYouMean(text, choices) + "; expected one of " +
                  joinNames(choices));
}

std::vector<Field> readSequence(const Field& field) {
  if (!field.node.IsSequence()) field.fail("expected a sequence, got " + describe(field.node));
  std::vector<Field> items;
  items.reserve(field.node.size());
  for (const YAML::Node& item : field.node) {
    const SourceMark m = item.IsNull() ? field.mark : markOf(item, field.mark);
    field.reader->count(m);
    items.push_back(Field{field.reader, item, m, field.key});
  }
  return items;
}

Eigen::VectorXd readNumbers(const Field& field, std::vector<SourceMark>* marks) {
  if (!field.node.IsSequence()) field.fail("expected a sequence of numbers, got " + describe(field.node));
  const std::vector<Field> items = readSequence(field);
  Eigen::VectorXd v(static_cast<Eigen::Index>(items.size()));
  if (marks != nullptr) marks->clear();
  for (std::size_t i = 0; i < items.size(); ++i) {
    v[static_cast<Eigen::Index>(i)] = readNumber(items[i]);
    if (marks != nullptr) marks->push_back(items[i].mark);
  }
  return v;
}

Eigen::VectorXd readFixedNumbers(const Field& field, int n) {
  const std::string expected = "expected " + std::to_string(n) + " numbers";
  if (!field.node.IsSequence()) field.fail(expected + ", got " + describe(field.node));
  if (field.node.size() != static_cast<std::size_t>(n))
    field.fail(expected + ", got " + std::to_string(field.node.size()));
  return readNumbers(field);
}

Eigen::Vector3d readVector3(const Field& field) { return readFixedNumbers(field, 3); }

}  // namespace scenes::yaml_fields
