// The arm controllers: robosandbox.Controller drives a World's arm by ManiSkill's actions at a control rate
// (control::ArmController), each action's steps taken with the GIL released.
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "control/arm_controller.h"
#include "python/src/py_world.h"

namespace pyrobosandbox {
namespace {

struct PyController {
  py::object world_object;  // keeps the World alive
  PyWorld* world = nullptr;
  std::unique_ptr<control::ArmController> controller;
};

}  // namespace

void bindControl(py::module_& m) {
  m.def("control_modes", [] { return control::controlModeNames(); },
        "The control modes a Controller takes: pd_joint_pos, pd_joint_delta_pos, pd_ee_delta_pose.");
  py::class_<PyController>(m, "Controller",
                           "ManiSkill's controllers of an arm with a two-finger gripper: one action every "
                           "1/control_rate s sets the joints' spring-damper drive targets, and step() advances "
                           "the World until the next (docs/tasks.md, Controllers).")
      .def(py::init([](const py::object& world, const std::string& mode, const py::object& tool_link,
                       const py::object& finger_joint, double control_rate) {
             auto c = std::make_unique<PyController>();
             c->world_object = world;
             c->world = &world.cast<PyWorld&>();
             sim::World& w = c->world->get();
             control::ControllerDef def;
             try {
               def.mode = control::controlModeNamed(mode);
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
             def.control_rate = control_rate;
             if (!tool_link.is_none()) def.tool_link = linkIndex(w.model(), tool_link);
             if (!finger_joint.is_none()) def.finger = qIndex(w.model(), finger_joint);
             try {
               c->controller = std::make_unique<control::ArmController>(w, def);
             } catch (const std::invalid_argument& e) {
               throw py::value_error(e.what());
             }
             return c;
           }),
           py::arg("world"), py::arg("mode") = "pd_joint_delta_pos", py::arg("tool_link") = py::none(),
           py::arg("finger_joint") = py::none(), py::arg("control_rate") = 20.0,
           "A controller of `world`'s arm: mode pd_joint_pos, pd_joint_delta_pos or pd_ee_delta_pose; tool_link "
           "the end effector (name or index; needed by pd_ee_delta_pose); finger_joint the gripper's (its mimic "
           "joints follow; None: no gripper); control_rate in Hz, dividing the World's rate into whole steps. "
           "The arm joints (all but the finger) get stiffness 1e3, damping 1e2, force limit 100 with gravity "
           "compensated; the finger 1e3, 1e2, 100. ValueError naming what is wrong.")
      .def_property_readonly("action_size", [](PyController& c) {
                               c.world->get();  // not while another thread steps it
                               return c.controller->actionSize();
                             },
                             "Values an action has: the arm joints (or 6 for pd_ee_delta_pose), plus 1 with a gripper.")
      .def_property_readonly("action_low", [](PyController& c) {
                               c.world->get();  // not while another thread steps it
                               return c.controller->actionLow();
                             },
                             "The smallest value of each action entry (float64).")
      .def_property_readonly("action_high", [](PyController& c) {
                               c.world->get();  // not while another thread steps it
                               return c.controller->actionHigh();
                             },
                             "The largest value of each action entry (float64).")
      .def_property_readonly("steps_per_action", [](PyController& c) {
                               c.world->get();  // not while another thread steps it
                               return c.controller->stepsPerAction();
                             },
                             "World steps an action lasts.")
      .def_property_readonly("targets", [](PyController& c) {
                               c.world->get();  // not while another thread steps it
                               return c.controller->targets();
                             },
                             "The drive targets the last action set (the World's q order).")
      .def(
          "step",
          [](PyController& c, const Eigen::VectorXd& action) {
            sim::World& w = c.world->get();
            sim::StepStatus s;
            {
              PyWorld::Stepping busy(c.world->stepping);
              py::gil_scoped_release release;
              try {
                s = c.controller->step(action);
              } catch (const std::invalid_argument& e) {
                py::gil_scoped_acquire acquire;
                throw py::value_error(e.what());
              }
            }
            if (s != sim::StepStatus::Ok) raiseSimulationError("the simulation diverged: " + w.divergence());
          },
          py::arg("action"),
          "Applies one action (clipped into [action_low, action_high]) and steps the World steps_per_action "
          "times, with the GIL released. ValueError for a wrong size or a value that is not finite; "
          "SimulationError when the state leaves the finite numbers.");
}

}  // namespace pyrobosandbox
