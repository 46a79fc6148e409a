// Shared parts of the allocator interface (flight/allocation/allocator.hpp).
#include "flight/allocation/allocator.hpp"

#include "flight/allocation/pinv_allocator.hpp"
#include "flight/allocation/sqp_allocator.hpp"
#include "io/errors.hpp"

namespace momav::flight {
using namespace momav::core;

const char* to_string(AllocatorStatus s) {
  switch (s) {
    case AllocatorStatus::Converged: return "converged";
    case AllocatorStatus::Fallback: return "fallback";
    case AllocatorStatus::Fault: return "fault";
  }
  return "?";
}

AllocatorKind parse_allocator_kind(const std::string& name, const std::string& option) {
  if (name == "sqp") return AllocatorKind::Sqp;
  if (name == "pinv") return AllocatorKind::Pinv;
  throw InputError("", option, "expected sqp or pinv, got '" + name + "'");
}

std::unique_ptr<Allocator> make_allocator(AllocatorKind kind, const Airframe& airframe,
                                          const AllocatorSettings& settings) {
  if (kind == AllocatorKind::Pinv) return std::make_unique<PinvAllocator>(airframe, settings);
  return std::make_unique<SqpAllocator>(airframe, settings);
}

}  // namespace momav::flight
