// Errors as Python exceptions: RobotFileError and SceneError (ValueError subclasses with path, line and column),
// SimulationError (RuntimeError) for a simulation that left the finite numbers; the project's other errors map to
// ValueError (bad arguments and definitions), RuntimeError (rendering) and OSError (outputs), each with the CLI's
// one-line message.
#include "io/atomic_file.h"
#include "io/bounded_read.h"
#include "python/src/bindings.h"
#include "render/render_error.h"
#include "scenes/scene_loader.h"
#include "sim/world.h"

namespace pyrobosandbox {
namespace {

// owned for the life of the process: the interpreter may outlive static destructors' order
PyObject* g_robot_file_error = nullptr;
PyObject* g_scene_error = nullptr;
PyObject* g_simulation_error = nullptr;

// raises `type` with `message` and the attributes path, line, column and element of `at` (None when not known)
[[noreturn]] void raiseLocated(PyObject* type, const std::string& message, const io::Location& at) {
  {
    py::object error = py::reinterpret_borrow<py::object>(type)(message);
    error.attr("path") = at.file.empty() ? py::none() : py::object(py::str(at.file));
    error.attr("line") = at.line > 0 ? py::object(py::int_(at.line)) : py::none();
    error.attr("column") = at.column > 0 ? py::object(py::int_(at.column)) : py::none();
    error.attr("element") = at.element.empty() ? py::none() : py::object(py::str(at.element));
    PyErr_SetObject(type, error.ptr());
  }
  throw py::error_already_set();
}

PyObject* newError(py::module_& m, const char* name, PyObject* base, const char* doc) {
  PyObject* type = PyErr_NewExceptionWithDoc((std::string("robosandbox.") + name).c_str(), doc, base, nullptr);
  if (!type) throw py::error_already_set();
  m.attr(name) = py::reinterpret_borrow<py::object>(type);
  return type;
}

}  // namespace

void raiseRobotFileError(const robot::ModelError& e, const std::string& path) {
  io::Location at = e.location();
  if (at.file.empty()) at.file = path;  // a problem urdfdom reported, of the file as a whole
  raiseLocated(g_robot_file_error, e.what(), at);
}

void raiseSceneError(const scenes::SceneError& e) { raiseLocated(g_scene_error, e.what(), e.location()); }

void raiseSimulationError(const std::string& message) {
  PyErr_SetString(g_simulation_error, message.c_str());
  throw py::error_already_set();
}

void bindErrors(py::module_& m) {
  g_robot_file_error = newError(m, "RobotFileError", PyExc_ValueError,
                                "A robot file that cannot be read or built. The message is the CLI's one line, "
                                "'PATH:LINE: what'; the attributes path, line, column and element (None when "
                                "not known) locate it.");
  g_scene_error = newError(m, "SceneError", PyExc_ValueError,
                           "A scene file that cannot be loaded or does not fit its robot: 'PATH:LINE:COLUMN: what', "
                           "with the attributes path, line, column and element (None when not known).");
  g_simulation_error = newError(m, "SimulationError", PyExc_RuntimeError,
                                        "A simulation that left the finite numbers; the message names the body or "
                                        "link and the time.");
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const py::cast_error& e) {
      // a conversion that no argument check of the module's own caught: pybind11's text, less its build hint
      std::string text = e.what();
      const std::size_t hint = text.find(" (#define");
      if (hint != std::string::npos) text.erase(hint);
      PyErr_SetString(PyExc_TypeError, text.c_str());
    } catch (const scenes::SceneError& e) {
      try {
        raiseSceneError(e);
      } catch (py::error_already_set& set) {
        set.restore();
      }
    } catch (const robot::ModelError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const sim::SimError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const render::RenderError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    } catch (const io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const io::ReadError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    } catch (const std::domain_error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

}  // namespace pyrobosandbox
