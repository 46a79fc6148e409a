#pragma once
// Reads a flight log CSV (`momav fly --log`, columns in docs/flight.md) back
// into telemetry frames for replay. Columns are found by their header names;
// the log has no fault codes or event texts, so events are made from the
// changes of its `state` column ("armed", "disarmed", "faulted").
#include <string>
#include <vector>

#include "flight/telemetry/telemetry_codec.hpp"

namespace momav::monitor {

// Throws InputError naming the file and the column or line on any problem
// (missing column, wrong field count, not a number, time going back, no rows).
std::vector<flight::TelemetryFrame> read_flight_log_csv(const std::string& path);

}  // namespace momav::monitor
