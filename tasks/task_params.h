// The parameters of a task: named numbers with defaults, units and a line of help, set from the command line as
// KEY=VALUE and checked once before any episode runs.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace tasks {

/// Thrown for a task, a parameter or a seed range that cannot run; the message names the argument.
class TaskError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One parameter of a task.
struct TaskParam {
  std::string name;   ///< snake_case key of --param
  double value = 0;   ///< the default until set
  std::string unit;   ///< "m", "kg", "N", "rad", "" (a plain number)
  std::string help;   ///< what it sets
  double min = 0;     ///< the smallest value accepted
  double max = 1e9;   ///< the largest value accepted
};

/// A task's parameters, in the order its help lists them.
class TaskParams {
 public:
  explicit TaskParams(std::vector<TaskParam> params) : params_(std::move(params)) {}
  /// The value of `name`. @throws std::logic_error for a name the task does not have (a programming error).
  double operator[](const std::string& name) const;
  /// Sets one parameter from "KEY=VALUE" (VALUE a finite number within its range).
  /// @throws TaskError "--param KEY=VALUE: ..." naming what is wrong.
  void set(const std::string& key_value);
  /// Every parameter, in order.
  const std::vector<TaskParam>& all() const { return params_; }

 private:
  std::vector<TaskParam> params_;
};

}  // namespace tasks
