// Reading typed values out of a yaml-cpp tree with the file, line and column of each in every error: numbers
// (with pi expressions), whole numbers, booleans, names, fixed-length vectors and mappings checked against the
// keys they may hold. Used by the scene loader only; every failure throws SceneError.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "io/text_format.h"
#include "scenes/scene_def.h"

namespace scenes::yaml_fields {

/// The most values one scene may expand to when aliases repeat parts of it.
inline constexpr long kMaxValuesRead = 1000000;

/// What every read of one scene shares: the scene's name in messages and a budget of values read.
class Reader {
 public:
  /// `source` names the scene in messages (a path or "<built-in>").
  explicit Reader(std::string source) : source_(std::move(source)) {}
  /// The scene's name in messages.
  const std::string& source() const { return source_; }
  /// Throws SceneError "SOURCE:LINE:COLUMN: message" (or "SOURCE: message" when `at` is unknown).
  [[noreturn]] void fail(SourceMark at, const std::string& message) const;
  /// Throws SceneError at `at` about `element` (the key at fault, "" for none), "SOURCE:LINE:COLUMN: KEY: message".
  [[noreturn]] void fail(SourceMark at, const std::string& element, const std::string& message) const;
  /// Counts one value read; fails at `at` once the scene has expanded past kMaxValuesRead values.
  void count(SourceMark at);

 private:
  std::string source_;
  long values_read_ = 0;
};

/// The 1-based mark of a node, or `fallback` when yaml-cpp knows none.
SourceMark markOf(const YAML::Node& node, SourceMark fallback = {});

/// One value of the scene: its node, where it is, and the key it was given under (for messages).
struct Field {
  Reader* reader = nullptr;
  YAML::Node node;
  SourceMark mark;  ///< the value's position; its key's when the value is empty (yaml-cpp marks those badly)
  std::string key;  ///< the key it was given under, "" for the document itself
  /// Throws SceneError at the value: "KEY: message" (the message alone for the document itself).
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws SceneError at the value with the message alone.
  [[noreturn]] void failPlain(const std::string& message) const { reader->fail(mark, message); }
  /// True for an empty value, `~` or `null`.
  bool isNull() const { return node.IsNull(); }
};

/// `text` in quotes for a message, cut to 40 characters ("'abc'", "'aaaa...'").
std::string quoted(const std::string& text);
/// How a node reads in a message: 'text' for a scalar, "a sequence", "a mapping" or "nothing".
std::string describe(const YAML::Node& node);
/// The entry of `known` closest to `word` by edit distance (letter case ignored, swapped neighbours counting
/// as one edit) when it is close enough to be a likely typo; "" otherwise.
std::string closestMatch(const std::string& word, const std::vector<std::string>& known);
/// " (did you mean 'X'?)" for the closest match of `word` among `known`, or "".
std::string didYouMean(const std::string& word, const std::vector<std::string>& known);
/// The names joined by ", ".
std::string joinNames(const std::vector<std::string>& names);

/// A mapping whose keys have been checked: unknown keys (with the closest known one suggested), duplicate
/// keys and keys that are not plain names are refused where they are written.
class Mapping {
 public:
  /// Fails unless `field` is a mapping whose keys are all in `known`; `what` names it in messages ("world").
  Mapping(const Field& field, const std::string& what, const std::vector<std::string>& known);
  /// The mapping itself.
  const Field& self() const { return self_; }
  /// True if `key` was written.
  bool has(const std::string& key) const { return find(key) != nullptr; }
  /// The value of `key`, if written.
  std::optional<Field> get(const std::string& key) const;
  /// The value of `key`; fails at the mapping "missing required key 'KEY' in WHAT" if it was not written.
  Field require(const std::string& key) const;
  /// Where `key` itself was written (the mapping's position if it was not).
  SourceMark keyMark(const std::string& key) const;

 private:
  struct Entry {
    std::string key;
    SourceMark key_mark;
    Field value;
  };
  const Entry* find(const std::string& key) const;
  Field self_;
  std::string what_;
  std::vector<Entry> entries_;
};

/// One entry of a mapping whose keys are names the file chooses (joint names, say).
struct NamedField {
  std::string name;      ///< the key
  SourceMark name_mark;  ///< where the key was written
  Field value;           ///< its value
};
/// The entries of a mapping with free-form keys, in file order; keys must be scalars, written once each.
std::vector<NamedField> readNamedEntries(const Field& field);

/// A number: a plain or quoted scalar holding a decimal or a pi expression (see evaluateValueExpression).
/// Fails "expected a number, got 'abc'" or "expected a finite number, got '.nan'".
double readNumber(const Field& field);
/// A number > 0 ("must be positive, got -1").
double readPositive(const Field& field);
/// A number >= 0 ("must not be negative, got -0.5").
double readNonNegative(const Field& field);
/// A number in [lo, hi] ("must be in [0, 1], got 2").
double readInRange(const Field& field, double lo, double hi);
/// A whole number written in decimal digits, in [lo, hi].
long readInteger(const Field& field, long lo, long hi);
/// A whole number of `unit` ("pixels") written in decimal digits, in [lo, hi]; outside it fails as the renderer
/// words it, "expected 1 to 8192 pixels, got 8193".
long readCount(const Field& field, long lo, long hi, const std::string& unit);
/// true or false (also True, TRUE, False, FALSE).
bool readBool(const Field& field);
/// A scalar's text.
std::string readText(const Field& field);
/// A name used in output paths and logs: letters, digits, '_', '-' and '.', not starting with '.', at most 128.
std::string readName(const Field& field);
/// Checks that `name` is a valid name as readName does; "" if it is, the reason if not.
std::string nameProblem(const std::string& name);
/// One of `choices` (for enumerations); fails naming the choices and the closest one. Returns its index.
int readChoice(const Field& field, const std::vector<std::string>& choices);
/// The items of a sequence, each a Field under the same key.
std::vector<Field> readSequence(const Field& field);
/// A sequence of numbers of any length; `marks`, if given, receives where each was written.
Eigen::VectorXd readNumbers(const Field& field, std::vector<SourceMark>* marks = nullptr);
/// A sequence of exactly `n` numbers ("expected 3 numbers, got 2").
Eigen::VectorXd readFixedNumbers(const Field& field, int n);
/// A sequence of exactly three numbers.
Eigen::Vector3d readVector3(const Field& field);

}  // namespace scenes::yaml_fields
