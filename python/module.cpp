// The Python module `momav`: the core, the analysis and the flight allocator
// of this project from Python and numpy. Each *_bindings.cpp binds one area
// and calls the same library functions as the matching src/cli/cmd_*.cpp.
#include <pybind11/eval.h>

#include "binding_support.hpp"

namespace momav::py_bind {
using namespace momav::core;
void bind_airframe(py::module_& m);
void bind_efficiency(py::module_& m);
void bind_feasibility(py::module_& m);
void bind_worst_case(py::module_& m);
void bind_hover(py::module_& m);
void bind_allocator(py::module_& m);
}  // namespace momav::py_bind

namespace {

const char* kInputErrorSource = R"PY(
class InputError(ValueError):
    """Bad input: an airframe or settings file, a field in it, or an argument.

    The project's input errors (the CLI's exit status 2) arrive in Python as
    this exception. ``str(e)`` is the one-line message "<file>: <field>:
    <problem>"; ``e.file`` is the file it is about ("" for an argument) and
    ``e.field`` the field or parameter ("arms[2].position_m", "mass_kg",
    "objective", ...).
    """

    def __init__(self, message, file="", field=""):
        super().__init__(message)
        self.file = file
        self.field = field
)PY";

// Older library errors named command-line options ("--max-thrust");
// from Python the field is the parameter ("max_thrust_N").
// Library option fields ("WorstCaseOptions.direct_evaluations") are the keyword after the struct name.
std::string parameter_name(const std::string& field) {
  const std::size_t dot = field.find('.');
  if (!field.empty() && field[0] >= 'A' && field[0] <= 'Z' && dot != std::string::npos) return field.substr(dot + 1);
  if (field.rfind("--", 0) != 0) return field;
  std::string p = field.substr(2);
  for (char& c : p)
    if (c == '-') c = '_';
  if (p == "mass") return "mass_kg";
  if (p == "max_thrust") return "max_thrust_N";
  return p;
}

}  // namespace

PYBIND11_MODULE(momav, m) {
  namespace py = pybind11;
  using namespace momav::py_bind;
  m.doc() = R"(momav: design and flight analysis of fully-actuated multirotors with rotating arms (MOMAV paper).

The C++ library behind the `momav` command line, from Python and numpy:

  load_airframe(path_or_name) -> Airframe      an airframe file (geometries/*.yaml)
  efficiency(airframe, grid="paper", ...)      X1/X2 maps over orientations (momav efficiency)
  feasibility(airframe, max_thrust_N, ...)     hover within motor limits, control margins (momav feasibility)
  worst_case(airframe, metric="X2", ...)       exact worst orientation (momav worst-case)
  hover(airframe, up_body, ...)                one hover allocation (paper Eq. 1)
  Allocator(airframe).allocate(q, F, M, dt)    the flight allocator (momav allocate)
  InputError                                   bad files and arguments (a ValueError)

Units are SI; angles are in degrees where a name ends in _deg, radians in _rad.
Long computations release the GIL and stop on Ctrl-C (KeyboardInterrupt).
)";
  m.attr("__version__") = "0.1";

  py::dict ns;
  ns["__name__"] = "momav";
  py::exec(kInputErrorSource, ns, ns);
  py::object input_error = ns["InputError"];
  m.attr("InputError") = input_error;
  // Kept for the translator for the life of the process (modules are never unloaded).
  static PyObject* input_error_type = input_error.inc_ref().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const momav::InputError& e) {
      py::object type = py::reinterpret_borrow<py::object>(input_error_type);
      std::string message = e.what(), field = e.field();
      if (e.file().empty() && field != parameter_name(field)) {
        const std::string prefix = field + ": ";
        if (message.rfind(prefix, 0) == 0) message = parameter_name(field) + ": " + message.substr(prefix.size());
        field = parameter_name(field);
      }
      py::object exc = type(message, e.file(), field);
      PyErr_SetObject(input_error_type, exc.ptr());
    } catch (const momav::Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });

  bind_airframe(m);
  bind_efficiency(m);
  bind_feasibility(m);
  bind_worst_case(m);
  bind_hover(m);
  bind_allocator(m);
}
