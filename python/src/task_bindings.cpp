// Manipulation tasks from Python: the list, a task's parameters, and a batch of seeds run as the task command
// runs it (tasks::runTaskBatch), its report returned as a dict.
#include <cstdio>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/shard_spec.h"
#include "python/src/bindings.h"
#include "tasks/task_batch.h"

namespace pyrobosandbox {
namespace {

const tasks::TaskDef& taskArg(const std::string& name) {
  const tasks::TaskDef* t = tasks::findTask(name);
  if (!t) throw py::value_error("task: no task '" + name + "' (robosandbox.task_names())");
  return *t;
}

py::object jsonToPython(const nlohmann::json& j) {
  return py::module_::import("json").attr("loads")(j.dump());
}

}  // namespace

void bindTasks(py::module_& m) {
  m.def("task_names", [] {
    std::vector<std::string> out;
    for (const tasks::TaskDef& t : tasks::taskList()) out.push_back(t.name);
    return out;
  }, "The tasks' names, as robosandbox task --list prints them.");
  m.def(
      "task_params",
      [](const std::string& name) {
        py::dict out;
        const tasks::TaskParams defaults = taskArg(name).defaults();  // kept alive while its entries are read
        for (const tasks::TaskParam& p : defaults.all()) {
          py::dict d;
          d["value"] = p.value, d["unit"] = p.unit, d["help"] = p.help, d["min"] = p.min, d["max"] = p.max;
          out[py::str(p.name)] = d;
        }
        return out;
      },
      py::arg("name"), "A task's parameters: name -> {value (the default), unit, help, min, max}.");
  m.def(
      "run_task",
      [](const std::string& name, std::shared_ptr<PyModel> model, const std::string& tool_link,
         const std::string& finger_joint, long seed_begin, long seed_end, const py::dict& params, const std::string& out,
         int jobs, const std::string& shard, bool resume, bool log, int fps) {
        const tasks::TaskDef& task = taskArg(name);
        try {
          tasks::TaskParams p = task.defaults();
          for (const auto& [k, v] : params) p.set(py::str(k).cast<std::string>() + "=" + py::str(v).cast<std::string>());
          tasks::TaskBatchDef def;
          def.seeds = tasks::parseSeedRange(std::to_string(seed_begin) + ":" + std::to_string(seed_end));
          const std::optional<io::ShardSpec> s = io::parseShardSpec(shard);
          if (!s) throw py::value_error("shard: expected 'K/N' with 1 <= K <= N, got '" + shard + "'");
          def.shard = s->k, def.shards = s->n;
          if (jobs < 1) throw py::value_error("jobs: expected at least 1, got " + std::to_string(jobs));
          def.threads = jobs;
          def.resume = resume;
          def.folder = out + "/" + task.name;
          const PyModel& py_model = *modelArg(model, "run_task: model");
          if (log) {
            if (py_model.source.empty() || py_model.folder.empty())
              throw py::value_error("log: the episodes' summaries name the robot's URDF file, and this model was "
                                    "not loaded from one");
            if (fps < 1 || fps > 240) throw py::value_error("fps: expected 1 to 240, got " + std::to_string(fps));
            def.log = true;
            def.log_every = std::max(1, static_cast<int>(std::lround(1.0 / (fps * p["timestep"]))));
            def.robot = std::filesystem::absolute(py_model.source).lexically_normal().string();
          }
          const robot::Model& robot = *py_model.model;
          const tasks::TaskRobot arm = tasks::gripperArm(robot, tool_link, finger_joint);
          {
            py::gil_scoped_release release;
            tasks::runTaskBatch(task, arm, p, def);
          }
          std::ifstream in(def.folder + "/report.json");
          return jsonToPython(nlohmann::json::parse(in));
        } catch (const tasks::TaskError& e) {
          throw py::value_error(e.what());
        }
      },
      py::arg("name"), py::arg("model"), py::arg("tool_link") = "panda_hand_tcp",
      py::arg("finger_joint") = "panda_finger_joint1", py::arg("seed_begin") = 0, py::arg("seed_end") = 100,
      py::arg("params") = py::dict(), py::arg("out") = "out", py::arg("jobs") = 1, py::arg("shard") = "1/1",
      py::arg("resume") = false, py::arg("log") = false, py::arg("fps") = 30,
      "Runs task `name`'s scripted solution with `model` (an arm with a two-finger gripper, e.g. load_urdf of "
      "example-robot-data's panda) over seeds [seed_begin, seed_end) on `jobs` threads (the GIL released), "
      "writing OUT/NAME/SEED/outcome.json and OUT/NAME/report.json as `robosandbox task` does, and returns the "
      "report as a dict (task, seeds, episodes, successes, success_rate, ci95, params, outcomes, failures). "
      "params: {name: number}. log: also each episode's logs and summary.json in OUT/NAME/SEED, fps states a "
      "second, which `robosandbox replay` and `view` read. ValueError for a bad name, seed range, parameter, shard "
      "or link.");
}

}  // namespace pyrobosandbox
