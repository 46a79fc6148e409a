#pragma once
// The airframe as the page's 3D view needs it (/airframe.json): per arm its
// kind, position, rotation axis, thrust direction at angle 0 (rotating) or
// fixed thrust direction, all in the body frame.
#include <nlohmann/json.hpp>

#include "core/airframe.hpp"

namespace momav::monitor {

nlohmann::json airframe_json(const core::Airframe& a);

}  // namespace momav::monitor
