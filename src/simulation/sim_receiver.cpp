#include "simulation/sim_receiver.hpp"

#include <algorithm>
#include <cmath>

#include "hardware/crsf_decoder.hpp"
#include "hardware/sbus_decoder.hpp"

namespace momav::simulation {
using namespace momav::core;
using namespace momav::flight;

SimReceiver::SimReceiver(const RemoteScript& script, const RemoteConfig& c) : s_(script), c_(c), stream_(c) {}

bool SimReceiver::add_fault(const Injection& f) {
  if (!is_radio_fault(f.kind) || n_faults_ == kMaxFaults) return false;
  faults_[std::size_t(n_faults_++)] = f;
  return true;
}

void SimReceiver::poll(double now, RemoteInput& in) {
  const auto& rows = s_.rows;
  if (rows.empty() || now < rows.front().t_s) return;
  while (row_ + 1 < rows.size() && rows[row_ + 1].t_s <= now + 1e-9) ++row_;
  if (now + 1e-9 < next_frame_t_) return;
  next_frame_t_ = (next_frame_t_ < now - c_.frame_period_s) ? now + c_.frame_period_s : next_frame_t_ + c_.frame_period_s;
  const RemoteScriptRow& r = rows[row_];
  bool link = r.link;
  std::array<double, 16> value = r.ch;
  for (int k = 0; k < n_faults_; ++k) {
    const Injection& f = faults_[std::size_t(k)];
    if (!f.active(now)) continue;
    if (f.kind == InjectionKind::RadioLoss) link = false;
    if (f.kind == InjectionKind::RadioChannel) value[std::size_t(f.channel)] = f.value;
  }
  if (link) {
    lost_since_ = -1;
    held_ = value;
    send(now, in, value, false, false);
    return;
  }
  if (lost_since_ < 0) lost_since_ = now;
  if (c_.protocol == hw::RadioProtocol::Sbus)
    send(now, in, held_, true, now - lost_since_ >= kSbusFailsafeAfterS);
}

void SimReceiver::send(double now, RemoteInput& in, const std::array<double, 16>& value, bool frame_lost,
                       bool failsafe) {
  std::array<std::uint16_t, 16> raw{};
  for (int k = 0; k < 16; ++k) {
    const double v = std::clamp(value[std::size_t(k)], 0.0, 1.0);
    raw[std::size_t(k)] = std::uint16_t(std::clamp(std::lround(c_.raw_min + v * (c_.raw_max - c_.raw_min)), 0L, 2047L));
  }
  ++frames_;
  if (c_.protocol == hw::RadioProtocol::Sbus) {
    hw::SbusFrame f;
    f.channels = raw;
    f.frame_lost = frame_lost;
    f.failsafe = failsafe;
    const hw::SbusBytes b = hw::encode_sbus_frame(f);
    bytes_ += long(b.size());
    stream_.push(now, in, b.data(), b.size());
  } else {
    const auto b = hw::encode_crsf_channels(raw);
    bytes_ += long(b.size());
    stream_.push(now, in, b.data(), b.size());
  }
}

}  // namespace momav::simulation
