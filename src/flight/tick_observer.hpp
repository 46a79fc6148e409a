#pragma once
// An optional observer of the flight loop (FlightLoop::set_tick_observer),
// called once at the end of every tick with that tick's log row; the
// telemetry sender (flight/telemetry/telemetry_sender.hpp) is one. on_tick() runs inside
// the control loop: it must not block and must not allocate.
#include <cstdint>

#include "flight/arming_state.hpp"
#include "flight/flight_log.hpp"

namespace momav::flight {

struct FlightTick {
  const FlightLogRow& row;  // this tick's row (not yet appended to the log)
  Fault fault;              // the latched fault (Fault::None when none)
  const FlightLog& log;     // for the events so far (events(), event_text())
  std::uint8_t radio_link = 0;  // TelemetryRadioLink (flight/telemetry/telemetry_codec.hpp); 0 = no remote in use
};

class TickObserver {
 public:
  virtual ~TickObserver() = default;
  virtual void on_tick(const FlightTick& tick) = 0;
};

}  // namespace momav::flight
