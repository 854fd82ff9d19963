// The Python World's state, shared by the bindings that take a World (the simulation's and the controllers').
#pragma once

#include <atomic>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "python/src/bindings.h"
#include "sim/world.h"

namespace pyrobosandbox {

/// A robosandbox.World: its model kept alive, the sim::World, and whether a thread is stepping it.
struct PyWorld {
  std::shared_ptr<PyModel> model;  ///< the world keeps its model alive
  /// the model with inertials assumed for its kinematics-only links (sim::withSimulatedInertials), if it has any
  std::unique_ptr<robot::Model> simulated;
  std::vector<std::string> assumed;  ///< a warning per such link
  std::unique_ptr<sim::World> world;
  std::atomic<bool> stepping{false};  ///< true while a thread steps it with the GIL released

  /// Marks the world as being stepped while it lives (the GIL is released meanwhile).
  struct Stepping {
    std::atomic<bool>& flag;  ///< the world's `stepping`
    /// Sets the flag.
    explicit Stepping(std::atomic<bool>& f) : flag(f) { flag.store(true); }
    /// Clears it.
    ~Stepping() { flag.store(false); }
  };
  /// The world. @throws std::runtime_error while another thread is stepping it.
  sim::World& get() {
    if (stepping.load()) throw std::runtime_error("World: it is being stepped in another thread");
    return *world;
  }
};

/// The q index of `joint` (a name or an index) of `model`.
/// @throws py::value_error "joint 'X': not a joint of q" or for an index out of range; py::type_error otherwise.
int qIndex(const robot::Model& model, const py::object& joint);

}  // namespace pyrobosandbox
