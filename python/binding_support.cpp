#include "binding_support.hpp"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <fmt/format.h>

namespace momav::py_bind {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list l;
      for (const auto& e : j) l.append(to_python(e));
      return std::move(l);
    }
    case nlohmann::json::value_t::object: {
      py::dict d;
      for (const auto& [k, v] : j.items()) d[py::str(k)] = to_python(v);
      return std::move(d);
    }
    default: return py::none();
  }
}

std::string fspath(const py::handle& obj) {
  py::object p = py::module_::import("os").attr("fspath")(obj);
  if (py::isinstance<py::bytes>(p)) return p.cast<std::string>();
  return p.cast<std::string>();
}

double require_positive(double v, const char* name) {
  if (!std::isfinite(v) || !(v > 0)) throw InputError("", name, "must be a finite number > 0");
  return v;
}

Eigen::Vector3d vec3(const py::handle& obj, const char* name, bool unit) {
  Eigen::Vector3d v;
  try {
    py::array_t<double, py::array::c_style | py::array::forcecast> a = py::array_t<double>::ensure(obj);
    if (!a || a.size() != 3) throw InputError("", name, "expected 3 numbers");
    for (int k = 0; k < 3; ++k) v(k) = a.data()[k];
  } catch (const py::error_already_set&) {
    throw InputError("", name, "expected 3 numbers");
  }
  if (!v.allFinite()) throw InputError("", name, "not finite");
  if (unit) {
    if (v.norm() == 0.0) throw InputError("", name, "zero vector");
    v.normalize();
  }
  return v;
}

HoverObjective parse_objective(const std::string& s) {
  if (s == "least-squares") return HoverObjective::LeastSquares;
  if (s == "minmax") return HoverObjective::MinMax;
  throw InputError("", "objective", fmt::format("expected 'least-squares' or 'minmax', got '{}'", s));
}

HoverSolver parse_solver(const std::string& s, bool closed_form_allowed) {
  if (s == "auto") return HoverSolver::Auto;
  if (s == "ipopt") return HoverSolver::Ipopt;
  if (closed_form_allowed && s == "closed-form") return HoverSolver::ClosedForm;
  throw InputError("", "solver",
                   fmt::format("expected 'auto'{} or 'ipopt', got '{}'", closed_form_allowed ? ", 'closed-form'" : "", s));
}

std::string objective_name(HoverObjective o) { return o == HoverObjective::MinMax ? "minmax" : "least-squares"; }

py::array_t<double> new_array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<double>(std::vector<py::ssize_t>(shape));
}

}  // namespace momav::py_bind

namespace momav::py_bind {
py::array string_array(const std::vector<const char*>& values) {
  std::size_t width = 1;
  for (const char* v : values) width = std::max(width, std::strlen(v));
  py::array a(py::dtype("<U" + std::to_string(width)), py::array::ShapeContainer{py::ssize_t(values.size())});
  auto* out = static_cast<char32_t*>(a.mutable_data());
  std::fill(out, out + width * values.size(), U'\0');
  for (std::size_t k = 0; k < values.size(); ++k)
    for (std::size_t c = 0; values[k][c]; ++c) out[k * width + c] = char32_t(static_cast<unsigned char>(values[k][c]));
  return a;
}
}  // namespace momav::py_bind

namespace momav::py_bind {
// The grid coordinates of any orientation map: roll, pitch, yaw (deg) and up (k x 3).
void fill_orientations(const OrientationGrid& grid, py::array_t<double>& roll, py::array_t<double>& pitch,
                       py::array_t<double>& yaw, py::array_t<double>& up) {
  const py::ssize_t k = py::ssize_t(grid.points.size());
  roll = new_array({k});
  pitch = new_array({k});
  yaw = new_array({k});
  up = new_array({k, 3});
  double *r = roll.mutable_data(), *p = pitch.mutable_data(), *y = yaw.mutable_data(), *u = up.mutable_data();
  for (py::ssize_t i = 0; i < k; ++i) {
    const Orientation& o = grid.points[i];
    r[i] = o.roll_deg;
    p[i] = o.pitch_deg;
    y[i] = o.yaw_deg;
    for (int c = 0; c < 3; ++c) u[3 * i + c] = o.up_body(c);
  }
}
}  // namespace momav::py_bind
