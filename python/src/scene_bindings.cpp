// Scenes: a scene file loaded and checked against its robot as `robosandbox run` does (SceneError with file, line
// and column), and batches of scenes run with the CLI's runner (jobs, out, resume), their reports returned as
// dicts. Ctrl-C stops a batch as SIGINT stops the CLI: finished scenes stay complete, the rest write nothing.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "python/src/bindings.h"
#include "scenes/batch_loading.h"
#include "scenes/batch_runner.h"
#include "drawing/scene_plots.h"
#include "drawing/scene_snapshots.h"
#include "drawing/scene_video.h"
#include "scenes/robot_source.h"
#include "scenes/scene_loader.h"

namespace pyrobosandbox {
namespace {

struct PyScene {
  scenes::SceneDef scene;
  std::shared_ptr<PyModel> model;
};

PyScene loadScene(const std::string& path) {
  scenes::LoadOptions options;
  scenes::PreparedScene p = scenes::prepareScene(scenes::SceneSource{path, ""}, options);
  PyScene s;
  s.scene = std::move(p.scene);
  std::string folder;
  if (!scenes::isBuiltinRobot(s.scene.robot)) folder = std::filesystem::path(s.scene.robot).parent_path().string();
  s.model = wrapModel(std::move(*p.model), folder, s.scene.robot, s.scene.robot_warnings);
  return s;
}

py::dict caseDict(const scenes::CaseDef& c) {
  py::dict d;
  d["name"] = c.name;
  d["mode"] = scenes::caseModeName(c.mode);
  d["steps"] = c.steps;
  d["q"] = c.q;
  d["log_every"] = c.log_every;
  d["tolerance"] = c.tolerance;
  return d;
}

py::dict reportDict(const scenes::SceneReport& r, const std::string& out_dir) {
  py::dict d;
  d["source"] = r.source;
  d["name"] = r.name;
  d["status"] = scenes::sceneStatusName(r.status);
  d["error"] = r.error;
  d["note"] = r.note;
  d["cases"] = r.cases;
  d["steps"] = r.steps;
  d["links_checked"] = r.links_checked;
  d["position_error"] = r.position_error;
  d["rotation_error"] = r.rotation_error;
  d["dynamics_error"] = r.dynamics_error;
  d["wall_time"] = r.wall_time;
  d["files"] = r.files;
  d["case_lines"] = r.case_lines;
  d["warnings"] = r.warnings;
  d["folder"] = r.name.empty() ? py::none() : py::object(py::str((std::filesystem::path(out_dir) / r.name).string()));
  // the summary as written, parsed by Python's json (None when the scene wrote none)
  const std::filesystem::path summary = std::filesystem::path(out_dir) / r.name / "summary.json";
  std::error_code ec;
  if (!r.name.empty() && std::filesystem::is_regular_file(summary, ec)) {
    py::object open = py::module_::import("builtins").attr("open");
    py::object f = open(summary.string(), "r");
    d["summary"] = py::module_::import("json").attr("load")(f);
    f.attr("close")();
  } else {
    d["summary"] = py::none();
  }
  // summary.json's contents at the top level, over the report's own keys of the same name ("cases", "steps");
  // a scene that wrote none has not passed
  if (py::isinstance<py::dict>(d["summary"]))
    for (const auto& item : d["summary"].cast<py::dict>()) d[item.first] = item.second;
  if (!d.contains("passed")) d["passed"] = false;
  return d;
}

py::list runScenes(const std::vector<std::string>& paths, const std::string& out, int jobs, bool resume,
                   const std::optional<double>& tolerance, bool allow_large, bool video) {
  if (jobs < 0) throw py::value_error("jobs: expected 0 (one per core) or more, got " + std::to_string(jobs));
  if (tolerance && !(*tolerance > 0)) throw py::value_error("tolerance: expected a positive number");
  if (out.empty()) throw py::value_error("out: expected a folder name");
  std::vector<scenes::SceneSource> sources;
  for (const std::string& p : paths) sources.push_back({p, ""});
  std::atomic<bool> stop{false};
  scenes::BatchOptions options;
  options.out_dir = out;
  options.jobs = jobs;
  options.resume = resume;
  options.tolerance = tolerance ? *tolerance : -1;
  options.allow_large = allow_large;
  options.stop = &stop;
  options.snapshots = &drawing::makeSnapshotWriter;
  options.videos = &drawing::makeVideoWriter;
  options.plots = &drawing::writeScenePlots;
  options.video_every_case = video;
  scenes::BatchReport report;
  std::exception_ptr failure;
  std::atomic<bool> done{false};
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        report = scenes::runBatch(sources, options);
      } catch (...) {
        failure = std::current_exception();
      }
      done.store(true);
    });
    // the batch runs in its own thread so that this one can watch for Ctrl-C (Python's signal handlers run here)
    bool interrupted = false;
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      py::gil_scoped_acquire acquire;
      if (!interrupted && PyErr_CheckSignals() != 0) {
        interrupted = true;
        stop.store(true);
        PyErr_Clear();
      }
    }
    worker.join();
    if (interrupted) {
      py::gil_scoped_acquire acquire;
      PyErr_SetNone(PyExc_KeyboardInterrupt);
      throw py::error_already_set();
    }
  }
  if (failure) std::rethrow_exception(failure);
  py::list result;
  for (const scenes::SceneReport& r : report.scenes) result.append(reportDict(r, out));
  return result;
}

}  // namespace

void bindScenes(py::module_& m) {
  py::class_<PyScene>(m, "Scene", "A scene file loaded and checked against its robot.")
      .def_property_readonly("name", [](const PyScene& s) { return s.scene.name; }, "The scene's name (its folder).")
      .def_property_readonly("source", [](const PyScene& s) { return s.scene.source; }, "The scene file.")
      .def_property_readonly("robot", [](const PyScene& s) { return s.scene.robot; },
                             "The robot: a built-in name or the URDF's path.")
      .def_property_readonly("model", [](const PyScene& s) { return s.model; }, "The robot's Model.")
      .def_property_readonly("timestep", [](const PyScene& s) { return s.scene.world.timestep; }, "s.")
      .def_property_readonly(
          "cases",
          [](const PyScene& s) {
            py::list l;
            for (const scenes::CaseDef& c : s.scene.cases) l.append(caseDict(c));
            return l;
          },
          "The cases as dicts: name, mode, steps, q, log_every, tolerance.")
      .def_property_readonly(
          "cameras",
          [](const PyScene& s) {
            std::vector<std::string> names;
            for (const world::CameraDef& c : s.scene.cameras) names.push_back(c.name);
            return names;
          },
          "The cameras' names.")
      .def_property_readonly("warnings", [](const PyScene& s) { return s.scene.robot_warnings; },
                             "The robot loader's warnings.")
      .def("__repr__", [](const PyScene& s) {
        return "<robosandbox.Scene '" + s.scene.name + "': " + std::to_string(s.scene.cases.size()) + " cases>";
      });
  m.def("load_scene", &loadScene, py::arg("path"),
        "Loads a scene file and checks it against its robot as `robosandbox run` does. Raises SceneError "
        "('FILE:LINE:COLUMN: what', with path, line and column).");
  m.def("run_scenes", &runScenes, py::arg("paths"), py::arg("out") = "out", py::arg("jobs") = 0,
        py::arg("resume") = false, py::arg("tolerance") = py::none(), py::arg("allow_large") = false,
        py::arg("video") = false,
        "Runs scene files as `robosandbox run` does: outputs in out/<scene>/ (poses.csv, poses.jsonl, "
        "joints.csv, summary.json, snapshots), `jobs` scenes at once (0: one per core), `resume` skipping scenes "
        "complete from before, `video` a video of every case (CASE_CAMERA.mp4). Returns one dict per scene: "
        "summary.json's contents at the top level (passed, scene, cases, ...; passed is False for a scene that "
        "wrote none), beside the report's source, name, status ('PASS', 'FAIL', 'ERROR', 'SKIPPED', 'STOPPED'), "
        "error, position_error, rotation_error, dynamics_error, files, folder and summary (summary.json "
        "parsed). A bad scene is reported, not raised. Ctrl-C stops the batch "
        "and raises KeyboardInterrupt.");
}

}  // namespace pyrobosandbox
