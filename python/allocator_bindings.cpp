// momav.Allocator: the flight allocator (flight/allocation/allocator.hpp: the paper's
// SQP or the pseudoinverse), as `momav allocate` (src/cli/cmd_allocate.cpp).
#include <memory>

#include "binding_support.hpp"
#include "core/airframe.hpp"
#include "core/rotation.hpp"
#include "core/wrench_map.hpp"
#include "flight/allocation/allocator.hpp"
#include "flight/allocation/allocator_settings.hpp"

namespace momav::py_bind {
using namespace momav::core;
using namespace momav::flight;
namespace {

class PyAllocator {
 public:
  PyAllocator(std::shared_ptr<Airframe> af, const std::string& kind, const std::optional<std::string>& variant,
              const py::object& settings_file)
      : af_(std::move(af)) {
    // The airframe's own `allocator:` section from the document read by load_airframe; a
    // settings file given here (or an airframe built otherwise) is read for its section.
    const std::shared_ptr<const core::AirframeFile> doc = airframe_document(*af_);
    AllocatorSettings s = settings_file.is_none() && doc ? allocator_settings(*doc)
                          : load_allocator_settings(settings_file.is_none() ? af_->source_file : fspath(settings_file));
    if (variant) s.variant = parse_sqp_variant(*variant, "variant");
    alloc_ = make_allocator(parse_allocator_kind(kind, "allocator"), *af_, s);
    actuator_map_ = std::make_unique<WrenchMap>(*af_, WrenchMap::Options{true});
  }

  py::dict allocate(const py::object& q, const py::object& force, const py::object& torque, double dt_s) {
    AllocatorInput in;
    in.orientation = orientation(q);
    in.force_world_N = vec3(force, "force_world_N");
    in.torque_world_Nm = vec3(torque, "torque_world_Nm");
    if (!std::isfinite(dt_s) || !(dt_s > 0)) throw InputError("", "dt_s", "must be a finite number > 0");
    in.dt_s = dt_s;
    return output(alloc_->allocate(in), in.orientation);
  }

  void reset(const py::object& angles) {
    if (angles.is_none()) return alloc_->reset();
    py::array_t<double, py::array::c_style | py::array::forcecast> a = py::array_t<double>::ensure(angles);
    if (!a || a.size() != af_->arm_count())
      throw InputError("", "arm_angle_rad", "expected " + std::to_string(af_->arm_count()) + " numbers");
    ArmVector v(af_->arm_count());
    for (int i = 0; i < af_->arm_count(); ++i) v(i) = a.data()[i];
    if (!v.allFinite()) throw InputError("", "arm_angle_rad", "not finite");
    alloc_->reset(v);
  }

  py::dict stats() const {
    const AllocatorStats& s = alloc_->stats();
    py::dict d;
    d["solves"] = s.solves;
    d["fallbacks"] = s.fallbacks;
    d["max_iter_hits"] = s.max_iter_hits;
    d["early_exits"] = s.early_exits;
    d["nonfinite"] = s.nonfinite;
    d["faults"] = s.faults;
    return d;
  }
  std::string name() const { return alloc_->name(); }
  bool fault() const { return alloc_->fault(); }
  std::shared_ptr<Airframe> airframe() const { return af_; }

 private:
  // (w, x, y, z) unit quaternion, normalized; or a 3 x 3 rotation matrix.
  static Eigen::Quaterniond orientation(const py::object& q) {
    py::array_t<double, py::array::c_style | py::array::forcecast> a;
    try {
      a = py::array_t<double>::ensure(q);
    } catch (const py::error_already_set&) {
    }
    if (!a) throw InputError("", "q", "expected a quaternion (w, x, y, z) or a 3 x 3 rotation matrix");
    const double* d = a.data();
    for (py::ssize_t k = 0; k < a.size(); ++k)
      if (!std::isfinite(d[k])) throw InputError("", "q", "not finite");
    if (a.size() == 4) {
      Eigen::Quaterniond out(d[0], d[1], d[2], d[3]);
      if (out.norm() < 1e-9) throw InputError("", "q", "zero quaternion");
      return out.normalized();
    }
    if (a.size() == 9 && a.ndim() == 2) {
      Eigen::Matrix3d R;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) R(i, j) = d[3 * i + j];
      if (!(R.transpose() * R).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || R.determinant() < 0)
        throw InputError("", "q", "not a rotation matrix");
      return Eigen::Quaterniond(R).normalized();
    }
    throw InputError("", "q", "expected a quaternion (w, x, y, z) or a 3 x 3 rotation matrix");
  }

  // The fields of `momav allocate --json`, numbers as numpy arrays.
  py::dict output(const AllocatorOutput& o, const Eigen::Quaterniond& q) const {
    const int n = int(o.throttle.size());
    py::array_t<double> u = new_array({n}), a_rad = new_array({n}), a_deg = new_array({n}), f = new_array({n});
    for (int i = 0; i < n; ++i) {
      u.mutable_data()[i] = o.throttle(i);
      a_rad.mutable_data()[i] = o.arm_angle_rad(i);
      a_deg.mutable_data()[i] = rad2deg(o.arm_angle_rad(i));
      f.mutable_data()[i] = af_->motor.thrust_constant_N * o.throttle(i);
    }
    const Wrench achieved = actuator_map_->actuator_wrench(o.throttle, o.arm_angle_rad);
    const Eigen::Matrix3d R = q.toRotationMatrix();
    const Eigen::Vector3d fw = R * achieved.head<3>(), mw = R * achieved.tail<3>();
    py::dict d;
    d["allocator"] = alloc_->name();
    d["status"] = to_string(o.status);
    d["fault"] = o.fault;
    d["throttle"] = u;
    d["arm_angle_rad"] = a_rad;
    d["arm_angle_deg"] = a_deg;
    d["thrust_N"] = f;
    d["iterations"] = o.iterations;
    d["hit_max_iter"] = o.hit_max_iter;
    d["residual"] = o.residual;
    d["objective"] = o.objective;
    d["consecutive_failures"] = o.consecutive_failures;
    d["force_world_N"] = py::make_tuple(fw.x(), fw.y(), fw.z());
    d["torque_world_Nm"] = py::make_tuple(mw.x(), mw.y(), mw.z());
    return d;
  }

  std::shared_ptr<Airframe> af_;
  std::unique_ptr<Allocator> alloc_;
  std::unique_ptr<WrenchMap> actuator_map_;
};

}  // namespace

void bind_allocator(py::module_& m) {
  py::class_<PyAllocator>(m, "Allocator", R"(The flight allocator: throttles and arm angles for a world-frame force and torque (paper Alg. 1).

Allocator(airframe, allocator="sqp", variant=None, settings_file=None)
airframe: a momav.Airframe whose arms all rotate, with motor constants and spins.
allocator: "sqp" (the paper's SQP, warm-started from the previous output) or
    "pinv" (the pseudoinverse, the SQP's initializer and fallback).
variant: SQP variant "paper" or "guarded" (default: the file's, else guarded).
settings_file: YAML file with the allocator: section (default: the airframe's file).

The allocator is stateful like the flight loop's: each allocate() starts from
the previous output (arm-velocity terms use dt_s); a fresh Allocator, or
reset(), starts from the pseudoinverse, as `momav allocate` does.)")
      .def(py::init<std::shared_ptr<Airframe>, const std::string&, const std::optional<std::string>&,
                    const py::object&>(),
           py::arg("airframe"), py::arg("allocator") = "sqp", py::arg("variant") = py::none(),
           py::arg("settings_file") = py::none())
      .def("allocate", &PyAllocator::allocate, py::arg("q"), py::arg("force_world_N"),
           py::arg("torque_world_Nm") = py::make_tuple(0.0, 0.0, 0.0), py::arg("dt_s") = 0.004,
           R"(One solve -> dict with the fields of `momav allocate --json`.

q: body-to-world orientation, a unit quaternion (w, x, y, z) or a 3 x 3
    rotation matrix (momav.quaternion(roll_deg, pitch_deg, yaw_deg) gives one).
force_world_N, torque_world_Nm: desired world-frame force (N) and torque about
    the body origin (Nm), 3 numbers each.
dt_s: period of the control loop, s (arm velocity = change of angle / dt_s).

Returns {"allocator", "status" ('converged' | 'fallback' | 'fault'), "fault",
"throttle" (n, in [0, 1]), "arm_angle_rad" and "arm_angle_deg" (n, continuous
over revolutions), "thrust_N" (n), "iterations", "hit_max_iter", "residual"
(|G|, body frame), "objective", "consecutive_failures", "force_world_N" and
"torque_world_Nm" (what the output achieves, drag torque included)}.)")
      .def("reset", &PyAllocator::reset, py::arg("arm_angle_rad") = py::none(),
           "Forget the previous solution and clear the fault latch and counters; with arm_angle_rad (n numbers), "
           "use those as the arms' present angles.")
      .def_property_readonly("stats", &PyAllocator::stats,
                             "counters since construction / reset(): solves, fallbacks, max_iter_hits, early_exits, "
                             "nonfinite, faults")
      .def_property_readonly("name", &PyAllocator::name, "'sqp', 'sqp-paper' or 'pinv'")
      .def_property_readonly("fault", &PyAllocator::fault, "the fault latch (throttles cut) is set")
      .def_property_readonly("airframe", &PyAllocator::airframe, "the airframe it allocates for");

  m.def(
      "quaternion",
      [](double roll_deg, double pitch_deg, double yaw_deg) {
        const Eigen::Quaterniond q = quaternion_zyx(deg2rad(roll_deg), deg2rad(pitch_deg), deg2rad(yaw_deg));
        return py::make_tuple(q.w(), q.x(), q.y(), q.z());
      },
      py::arg("roll_deg"), py::arg("pitch_deg"), py::arg("yaw_deg") = 0.0,
      "Body-to-world quaternion (w, x, y, z) of R = Rz(yaw) Ry(pitch) Rx(roll) (docs/conventions.md), angles in degrees.");
  m.def(
      "up_in_body",
      [](double roll_deg, double pitch_deg) {
        const Eigen::Vector3d u = up_in_body(deg2rad(roll_deg), deg2rad(pitch_deg));
        return py::make_tuple(u.x(), u.y(), u.z());
      },
      py::arg("roll_deg"), py::arg("pitch_deg"),
      "The world's up direction in the body frame for roll, pitch in degrees (any yaw): "
      "(-sin pitch, cos pitch sin roll, cos pitch cos roll); gravity in the body frame is its negative.");
}

}  // namespace momav::py_bind
