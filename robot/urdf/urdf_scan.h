// The reading of a URDF text that runs before urdfdom: what urdfdom hides (file order, line numbers, element
// counts, names, colours at full precision) and what it would accept silently, refused naming the element at fault;
// and the texts urdfdom is given. Internal to robot/.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace robot {

struct UrdfWarning;

/// Where error messages come from: throws ModelError "SOURCE:LINE: message" or "SOURCE: message"; and where
/// warnings go.
struct UrdfErrors {
  std::string source;                           ///< names the text in every message
  bool strict = false;                          ///< warnings are errors
  std::vector<UrdfWarning>* warnings = nullptr;  ///< where warnings are added; null: dropped

  /// Throws "SOURCE:LINE: message" (line > 0) or "SOURCE: message", with line breaks and tabs made spaces.
  [[noreturn]] void fail(int line, std::string message) const;
  /// Throws "SOURCE:LINE:COLUMN: message" (line and column > 0; else as fail(line, message)).
  [[noreturn]] void fail(int line, int column, std::string message) const;
  /// Records the warning "FINDING; FALLBACK" once the fallback has been taken, or throws "FINDING" when strict.
  void warn(int line, const std::string& finding, const std::string& fallback, bool changes_physics = false) const;
};

/// `s` in single quotes, as messages quote names.
std::string quoted(const std::string& s);

/// A top-level <material> element.
struct ScannedMaterial {
  int line = 0;                     ///< line of the element
  std::optional<std::string> name;  ///< its name attribute, if it has one
};

/// A <visual> or <collision> element of a link.
struct ScannedShape {
  int line = 0;                         ///< line of the element
  std::string label;                    ///< how messages name it: "link 'a' visual 0"
  std::optional<Eigen::Vector4d> rgba;  ///< resolved colour in double precision (urdfdom keeps floats)
  bool capsule = false;                 ///< PyBullet's <capsule>, given to urdfdom as a cylinder of its size
};

/// A <link> element.
struct ScannedLink {
  std::string name;                      ///< its name, never empty
  int line = 0;                          ///< line of the element
  std::optional<int> inertial_line;      ///< line of its <inertial>, if it has one
  std::vector<ScannedShape> visuals;     ///< its visuals, in file order
  std::vector<ScannedShape> collisions;  ///< its collisions, in file order
};

/// A <joint> element.
struct ScannedJoint {
  std::string name;    ///< its name, never empty
  int line = 0;        ///< line of the element
  std::string parent;  ///< the parent link's name
  std::string child;   ///< the child link's name
};

/// A part of the file that urdfdom can be given on its own, to find the one it refuses.
enum class UrdfPart {
  Material,   ///< a top-level material, alone with one empty link
  Inertial,   ///< a link's inertial, in a link of that name, after the top-level materials
  Visual,     ///< a link's visual, in a link of that name, after the top-level materials
  Collision,  ///< a link's collision, in a link of that name, after the top-level materials
  Link,       ///< a whole link, after the top-level materials
  Joint,      ///< a joint, after the top-level materials and empty links of its parent and child
};

/// A URDF text parsed as urdfdom parses it, checked element by element, and kept for building urdfdom's input.
class UrdfScan {
 public:
  /// Parses `xml` and checks the tree: one <robot> root with a name, named links and joints declared once, at most
  /// one of each single child, one shape per geometry, finite numbers, defined materials, supported joint types,
  /// joints between existing links forming one tree.
  /// @throws ModelError through `err`, naming the element at fault and its line.
  UrdfScan(const std::string& xml, const UrdfErrors& err);
  /// Frees the parsed document.
  ~UrdfScan();
  /// Not copyable: the scan keeps the parsed document it read.
  UrdfScan(const UrdfScan&) = delete;
  /// Not assignable, for the same reason.
  UrdfScan& operator=(const UrdfScan&) = delete;

  /// The robot's name attribute.
  const std::string& robotName() const;
  /// The line of the <robot> element.
  int robotLine() const;
  /// The top-level materials, in file order.
  const std::vector<ScannedMaterial>& materials() const;
  /// The links, in file order.
  const std::vector<ScannedLink>& links() const;
  /// The joints, in file order.
  const std::vector<ScannedJoint>& joints() const;

  /// `s` as urdfdom sees it. urdfdom 3.0 hands some messages that quote the file to console_bridge as printf
  /// formats ("%s" there crashes, "%n" writes memory), so it is only ever given text in which every '%' is a
  /// placeholder character the document does not contain.
  std::string hide(const std::string& s) const;
  /// A string read back from urdfdom, with its '%' restored.
  std::string restore(const std::string& s) const;
  /// The text urdfdom is given for the whole document: `xml`, the text scanned, when it has no '%' to hide;
  /// otherwise the document reprinted with every '%' hidden.
  std::string urdfdomText(const std::string& xml) const;
  /// The text urdfdom is given to parse one part alone, '%' hidden: the material, link or joint `index` in file
  /// order, or for Inertial, Visual and Collision the part `shape` (its index among the link's visuals or
  /// collisions) of link `index`.
  /// @throws std::out_of_range for a part the file does not have.
  std::string urdfdomText(UrdfPart part, std::size_t index, std::size_t shape = 0) const;

 private:
  /// The parsed document, the '%' placeholder and what the scan found.
  struct Impl;
  /// Never null.
  std::unique_ptr<Impl> impl_;
};

}  // namespace robot
