#pragma once
// Helpers shared by the Python bindings (python/*_bindings.cpp): running long
// library calls without the GIL and interruptibly, JSON -> Python objects,
// argument checks that raise momav.InputError naming the Python parameter.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <Eigen/Core>
#include <chrono>
#include <exception>
#include <future>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>

#include "core/airframe.hpp"
#include "core/airframe_file.hpp"
#include "core/hover_problem.hpp"
#include "core/orientation_grid.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"

namespace momav::py_bind {

namespace py = pybind11;

// Runs f() on a worker thread with the GIL released, while the calling thread
// checks every 50 ms for a pending Python signal (Ctrl-C). On one it sets the
// library's interrupt flag (io/interrupt.hpp: the sweeps stop at their next
// chunk), waits for the worker, clears the flag and raises the Python error
// (KeyboardInterrupt). Library exceptions are rethrown in the caller, where
// the module's translators turn them into Python exceptions.
template <class F>
auto run_interruptible(F&& f) -> decltype(f()) {
  using R = decltype(f());
  std::packaged_task<R()> task(std::forward<F>(f));
  std::future<R> result = task.get_future();
  bool signalled = false;
  {
    py::gil_scoped_release release;
    std::thread worker(std::move(task));
    while (result.wait_for(std::chrono::milliseconds(50)) != std::future_status::ready) {
      if (signalled) continue;
      py::gil_scoped_acquire gil;
      if (PyErr_CheckSignals() != 0) {  // the Python error (KeyboardInterrupt) is now set
        signalled = true;
        io::set_interrupted(true);
      }
    }
    worker.join();
  }
  if (signalled) {
    io::set_interrupted(false);
    throw py::error_already_set();
  }
  return result.get();
}

// A JSON document as Python objects (dict, list, float, int, str, None):
// the same numbers the CLI prints with --json (round-trip doubles).
py::object to_python(const nlohmann::json& j);

// os.fspath(obj) for str and os.PathLike arguments.
std::string fspath(const py::handle& obj);

// A finite, > 0 value; InputError("", name, ...) otherwise.
double require_positive(double v, const char* name);
// Exactly three finite numbers, normalized when `unit` (InputError names `name`).
Eigen::Vector3d vec3(const py::handle& obj, const char* name, bool unit = false);

core::HoverObjective parse_objective(const std::string& s);
core::HoverSolver parse_solver(const std::string& s, bool closed_form_allowed);
std::string objective_name(core::HoverObjective o);

// An uninitialized float64 numpy array of the given shape, and a pointer to its data.
py::array_t<double> new_array(std::initializer_list<py::ssize_t> shape);

}  // namespace momav::py_bind

namespace momav::py_bind {
// A 1-D numpy array of fixed-width unicode strings (dtype <U{width}), e.g. statuses.
py::array string_array(const std::vector<const char*>& values);
}  // namespace momav::py_bind

namespace momav::py_bind {
// A grid and its coordinate arrays (roll, pitch, yaw in degrees (k,), up (k x 3)),
// made once per spec and shared by the results (the arrays are read-only).
struct GridArrays {
  std::shared_ptr<const core::OrientationGrid> grid;
  py::array_t<double> roll, pitch, yaw, up;
};
// make_grid(spec) through a small cache (the GIL must be held; the copy keeps the grid alive).
GridArrays grid_arrays(const std::string& spec);

// The fields every map result shares (EfficiencyResult, FeasibilityResult):
// airframe name and file, grid spec and shape, per-orientation angle arrays.
template <class Result>
void set_grid_fields(Result& res, const core::Airframe& af, const GridArrays& ga) {
  const core::OrientationGrid& grid = *ga.grid;
  res.name = af.name;
  res.file = af.source_file;
  res.grid = grid.spec;
  if (grid.kind == core::OrientationGrid::Kind::RollPitch) res.rows = grid.rows, res.cols = grid.cols;
  res.roll_deg = ga.roll;
  res.pitch_deg = ga.pitch;
  res.yaw_deg = ga.yaw;
  res.up = ga.up;
}
// An airframe file read once (core/airframe_file.hpp): the model Python sees,
// sharing ownership with the parsed document, so that other bindings
// (momav.Allocator) take their section from the document instead of reading
// the file again.
std::shared_ptr<core::Airframe> load_airframe_document(const std::string& path);
// The document `af` was read from by load_airframe_document, or nullptr.
std::shared_ptr<const core::AirframeFile> airframe_document(const core::Airframe& af);

}  // namespace momav::py_bind
