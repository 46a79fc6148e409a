#pragma once
// A telemetry frame as the JSON object of /state.json and /frames.json
// (docs/monitor.md): field names follow the flight log's CSV columns, codes
// are names ("armed", "stale_pose", ...; unknown codes "code N").
#include <nlohmann/json.hpp>

#include "flight/telemetry/telemetry_codec.hpp"

namespace momav::monitor {

nlohmann::json frame_to_json(const flight::TelemetryFrame& f);
// Angles of a wxyz quaternion as roll, pitch, yaw (R = Rz(yaw) Ry(pitch) Rx(roll)), degrees.
std::array<double, 3> rpy_deg(const std::array<float, 4>& wxyz);

}  // namespace momav::monitor
