// The one error type of input files: a problem at a place in a file (robot files, scenes, pose logs, meshes), its
// place held as fields and its one-line message formatted once, "FILE:LINE:COLUMN: ELEMENT: what".
#pragma once

#include <stdexcept>
#include <string>

namespace io {

/// Where in an input a problem lies. Line and column are 1-based; 0 when not known (a problem with the file as a
/// whole, or a place known only to its line).
struct Location {
  std::string file;     ///< the file as the user named it (or a name such as "<built-in>"); may be empty
  int line = 0;         ///< 1-based line, 0 if unknown
  int column = 0;       ///< 1-based column, 0 if unknown (or when the line is unknown)
  std::string element;  ///< what is at fault there: a key ("cases[2].q"), an XML element ("<joint name=\"j1\">"),
                        ///< or empty
};

/// "FILE:LINE:COLUMN: ELEMENT: what", leaving out each part that is unknown ("FILE: what" for a file as a whole,
/// "what" with no file). The one formatter of located messages.
std::string formatLocated(const Location& at, const std::string& what);

/// A problem at a place in an input file. what() is formatLocated(location(), message()); subclasses name the kind
/// of input (robot::ModelError, scenes::SceneError, ...) for the exit code a tool maps them to.
class LocatedError : public std::runtime_error {
 public:
  /// A problem `what` (without its place) at `at`.
  LocatedError(Location at, const std::string& what);
  /// A problem whose place is unknown or already part of `what` (messages from libraries such as urdfdom).
  explicit LocatedError(const std::string& what) : std::runtime_error(what), message_(what) {}

  /// Where the problem is.
  const Location& location() const { return at_; }
  /// The problem without its place.
  const std::string& message() const { return message_; }

 private:
  Location at_;
  std::string message_;
};

}  // namespace io
