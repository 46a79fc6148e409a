#include "binding_support.hpp"

#include "core/hover_option_names.hpp"

#include <cmath>
#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <map>
#include <mutex>

namespace momav::py_bind {
using namespace momav::core;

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

// The CLI's parsers (core/hover_option_names.hpp), errors naming the keyword argument.
HoverObjective parse_objective(const std::string& s) { return parse_hover_objective(s, "objective"); }
HoverSolver parse_solver(const std::string& s, bool closed_form_allowed) {
  return parse_hover_solver(s, "solver", closed_form_allowed);
}
std::string objective_name(HoverObjective o) { return hover_objective_name(o); }

py::array_t<double> new_array(std::initializer_list<py::ssize_t> shape) {
  return py::array_t<double>(std::vector<py::ssize_t>(shape));
}

}  // namespace momav::py_bind

namespace momav::py_bind {
using namespace momav::core;
py::array string_array(const std::vector<const char*>& values) {
  std::size_t width = 1;
  for (const char* v : values) width = std::max(width, std::strlen(v));
  py::array a(py::dtype("<U" + std::to_string(width)), py::array::ShapeContainer{py::ssize_t(values.size())});
  auto* out = static_cast<char32_t*>(a.mutable_data());
  const char* last = nullptr;
  std::vector<char32_t> code(width);
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (values[k] != last) {  // statuses come from a few static strings: encode each run once
      last = values[k];
      std::fill(code.begin(), code.end(), U'\0');
      for (std::size_t c = 0; last[c]; ++c) code[c] = char32_t(static_cast<unsigned char>(last[c]));
    }
    std::copy(code.begin(), code.end(), out + k * width);
  }
  return a;
}
}  // namespace momav::py_bind

namespace momav::py_bind {
using namespace momav::core;
GridArrays grid_arrays(const std::string& spec) {
  // Guarded by the GIL. A few specs are kept (a notebook uses one or two).
  static std::vector<std::pair<std::string, GridArrays>> cache;
  for (const auto& [s, g] : cache)
    if (s == spec) return g;
  GridArrays g;
  g.grid = std::make_shared<const OrientationGrid>(make_grid(spec));
  const py::ssize_t k = py::ssize_t(g.grid->points.size());
  g.roll = new_array({k});
  g.pitch = new_array({k});
  g.yaw = new_array({k});
  g.up = new_array({k, 3});
  double *r = g.roll.mutable_data(), *p = g.pitch.mutable_data(), *y = g.yaw.mutable_data(), *u = g.up.mutable_data();
  for (py::ssize_t i = 0; i < k; ++i) {
    const Orientation& o = g.grid->points[i];
    r[i] = o.roll_deg;
    p[i] = o.pitch_deg;
    y[i] = o.yaw_deg;
    for (int c = 0; c < 3; ++c) u[3 * i + c] = o.up_body(c);
  }
  for (py::array* a : {(py::array*)&g.roll, (py::array*)&g.pitch, (py::array*)&g.yaw, (py::array*)&g.up})
    a->attr("flags").attr("writeable") = false;
  if (cache.size() >= 4) cache.erase(cache.begin());
  cache.emplace_back(spec, std::move(g));
  return cache.back().second;
}
namespace {
std::mutex documents_mutex;
// Model address -> its document. An entry outlives its document only as an
// expired weak pointer (a later model at that address is registered anew).
std::map<const core::Airframe*, std::weak_ptr<const core::AirframeFile>> documents;
}  // namespace

std::shared_ptr<core::Airframe> load_airframe_document(const std::string& path) {
  auto file = std::make_shared<core::AirframeFile>(core::read_airframe_file(path));
  std::shared_ptr<core::Airframe> model(file, &file->airframe);  // aliasing: the model keeps the document alive
  std::lock_guard<std::mutex> lock(documents_mutex);
  for (auto it = documents.begin(); it != documents.end();) it = it->second.expired() ? documents.erase(it) : ++it;
  documents[model.get()] = file;
  return model;
}

std::shared_ptr<const core::AirframeFile> airframe_document(const core::Airframe& af) {
  std::lock_guard<std::mutex> lock(documents_mutex);
  const auto it = documents.find(&af);
  return it == documents.end() ? nullptr : it->second.lock();
}

}  // namespace momav::py_bind
