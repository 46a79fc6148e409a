#pragma once
// Settings of the flight allocators: the `allocator:` section of an airframe
// file (geometries/momav.yaml; values from ../shared/reference/momav-airframe.md,
// paper Eqs. O, G, alpha and Alg. 1). Units are in the key names where they
// have one; throttles are fractions of full throttle.
#include <string>

namespace YAML {
class Node;
}

namespace momav::core {
struct AirframeFile;
}

namespace momav::flight {

// Which SQP iteration is run (docs/allocator.md says what "guarded" changes).
enum class SqpVariant {
  Paper,    // Alg. 1 as written: full Newton step scaled by alpha (Eq. alpha)
  Guarded,  // Alg. 1 plus the safeguards of docs/allocator.md (the default)
};
// The names in files, on the command line and in Python: "paper" | "guarded".
const char* to_string(SqpVariant v);
// The variant of a name; InputError(file, field, "expected paper or guarded, got '...'") otherwise.
SqpVariant parse_sqp_variant(const std::string& name, const std::string& field, const std::string& file = "");

struct AllocatorSettings {
  double uw = 1.0;           // weight of sum u_i^2
  double upw = 1.0e4;        // weight of the quadratic penalty outside [upl, uph]
  double upl = 0.05;         // throttle band lower edge
  double uph = 0.95;         // throttle band upper edge
  bool lower_band_penalty = true;  // false: no penalty below upl (validate run (a))
  double aw = 5.0e-6;        // weight of sum (da_i/dt)^2
  double apw = 5.0e-4;       // weight of the penalty on |da_i/dt| above aph
  double aph_rad_s = 3.14;   // arm speed bound
  double du_max = 0.05;      // largest throttle change per iteration
  double da_max_rad = 0.05;  // largest arm-angle change per iteration
  double tol_G = 1.0e-3;     // stop when ||G|| < tol_G ...
  double tol_O = 1.0e-3;     // ... and |O - O_prev| / O < tol_O
  int max_iter = 16;         // iterations before a solve counts as failed
  int max_fail = 4;          // consecutive failures before the throttles are cut
  SqpVariant variant = SqpVariant::Guarded;
};

// The `allocator:` section of an airframe file (`node`: that section, an
// undefined node when absent); keys that are absent keep the defaults above
// (the flight software's values). Throws InputError(origin,
// "allocator.<key>", problem) for unknown keys, non-numbers, out-of-range
// values (negative weights, upl >= uph, tolerances <= 0 ...).
AllocatorSettings parse_allocator_section(const YAML::Node& node, const std::string& origin);
// The section of an airframe file already read (core/airframe_file.hpp).
AllocatorSettings allocator_settings(const core::AirframeFile& file);
// Same from YAML text (`origin` names it in messages; fuzz_allocator_settings).
AllocatorSettings parse_allocator_settings(const std::string& yaml_text, const std::string& origin);
// Same from a file that holds the section (a settings file of its own, or an
// airframe file read for nothing else).
AllocatorSettings load_allocator_settings(const std::string& path);
// Range checks shared by the loader and programmatic use; throws InputError.
void validate_allocator_settings(const AllocatorSettings& s, const std::string& origin = "");

}  // namespace momav::flight
