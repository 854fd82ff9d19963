#include "tasks/task_params.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "io/text_format.h"

namespace tasks {

double TaskParams::operator[](const std::string& name) const {
  for (const TaskParam& p : params_)
    if (p.name == name) return p.value;
  throw std::logic_error("task parameter '" + name + "' is not defined");
}

void TaskParams::set(const std::string& key_value) {
  const std::string where = "--param " + key_value;
  const std::size_t eq = key_value.find('=');
  if (eq == std::string::npos || eq == 0) throw TaskError(where + ": expected KEY=VALUE");
  const std::string key = key_value.substr(0, eq), text = key_value.substr(eq + 1);
  for (TaskParam& p : params_) {
    if (p.name != key) continue;
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
      throw TaskError(where + ": expected a number, got '" + text + "'");
    if (v < p.min || v > p.max)
      throw TaskError(where + ": expected " + io::formatShortest(p.min) + " to " + io::formatShortest(p.max) +
                      (p.unit.empty() ? "" : " " + p.unit) + ", got " + text);
    p.value = v;
    return;
  }
  std::string names;
  for (const TaskParam& p : params_) names += (names.empty() ? "" : ", ") + p.name;
  throw TaskError(where + ": no parameter '" + key + "' (the task has " + names + ")");
}

}  // namespace tasks
