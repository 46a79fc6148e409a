#include "firmware_host/firmware_rig.hpp"

#include <cerrno>
#include <cmath>

#include "io/errors.hpp"

namespace momav::fw {

FirmwareRig::FirmwareRig(FirmwareRigOptions o) : o_(std::move(o)) {
  if (!(o_.loop_period_s >= 1e-6 && o_.loop_period_s <= 1e-3))
    throw InputError("", "loop_period_s", "must be within 1 us .. 1 ms");
  period_us_ = std::uint64_t(std::llround(o_.loop_period_s * 1e6));
  clock_us_ = std::uint64_t(std::llround(std::max(o_.start_s, 1e-6) * 1e6));
  for (auto& e : escs_) e = SimEsc(o_.esc);
  for (auto& b : servos_)
    for (auto& s : b) s.motor = DcGearMotor(o_.arm_motor);
  for (int k = 0; k < kBoards; ++k) {
    Board& b = boards_[k];
    b.rig = this;
    b.index = k;
    b.address = k == 0 ? o_.motor_address : o_.arm_addresses[k - 1];
    if (!o_.present[k]) continue;
    if (o_.firmware_dir.empty())
      throw InputError("", "FirmwareRigOptions.firmware_dir", "this build has no board firmware (configure with -DMOMAV_FIRMWARE_DIR)");
    b.object = std::make_unique<FirmwareBoard>(firmware_object(o_.firmware_dir, k == 0 ? "mcu_esc" : "mcu_servo"));
    b.host = {&b, host_master_write, host_master_read, host_dshot_frame};
    const momav_fw_board_api& api = b.object->api();
    api.set_clock(&clock_us_);
    api.set_host(&b.host);
    if (k > 0)
      for (int s = 0; s < 2; ++s) {
        Servo& sv = servos_[k - 1][s];
        api.servo_pins(s, &sv.pin1, &sv.pin2, &sv.bus);
      }
  }
  for (Board& b : boards_)
    if (b.object) b.object->api().setup();
}

FirmwareRig::~FirmwareRig() = default;

FirmwareRig::Board* FirmwareRig::board_at(std::uint8_t addr) {
  for (Board& b : boards_)
    if (b.object && b.address == addr) return &b;
  return nullptr;
}

int FirmwareRig::host_master_write(void* ctx, int bus, int addr, const std::uint8_t* d, int n) {
  Board& b = *static_cast<Board*>(ctx);
  if (b.index == 0 || addr != As5600::kAddress) return 2;
  for (Servo& s : b.rig->servos_[b.index - 1])
    if (s.bus == bus) {
      s.encoder.on_write(d, n);
      return 0;
    }
  return 2;
}

int FirmwareRig::host_master_read(void* ctx, int bus, int addr, std::uint8_t* d, int n) {
  Board& b = *static_cast<Board*>(ctx);
  if (b.index == 0 || addr != As5600::kAddress) return 0;
  for (Servo& s : b.rig->servos_[b.index - 1])
    if (s.bus == bus) return s.encoder.on_read(d, n);
  return 0;
}

void FirmwareRig::host_dshot_frame(void* ctx, int esc, int value, int telemetry, int checksum_ok) {
  Board& b = *static_cast<Board*>(ctx);
  FirmwareRig& r = *b.rig;
  if (b.index != 0 || esc < 0 || esc >= kEscs) return;
  if (r.escs_[esc].on_frame(r.time_s(), value, telemetry != 0, checksum_ok != 0)) {
    const KissFrame f = encode_kiss_telemetry(r.esc_meas_[esc], r.escs_[esc].params().motor_poles);
    const momav_fw_board_api& api = b.object->api();
    api.uart_receive(api.esc_uart_bus(esc), f.data(), int(f.size()));
  }
}

void FirmwareRig::step_once() {
  for (auto& row : servos_)
    for (Servo& s : row) s.encoder.set_angle(s.motor.angle());
  for (Board& b : boards_)
    if (b.object && clock_us_ >= b.stalled_until_us) b.object->api().loop();
  const double dt = double(period_us_) * 1e-6;
  for (int k = 0; k < 3; ++k) {
    const Board& b = boards_[k + 1];
    for (Servo& s : servos_[k]) {
      s.duty = b.object ? h_bridge_duty(b.object->api().pin_value(s.pin1), b.object->api().pin_value(s.pin2)) : 0.0;
      if (!s.jammed) s.motor.step(s.duty, dt);
    }
  }
  clock_us_ += period_us_;
  for (SimEsc& e : escs_) e.advance(time_s());
}

void FirmwareRig::advance(double dt_s) {
  carry_s_ += dt_s;
  const double p = double(period_us_) * 1e-6;
  while (carry_s_ >= p - 1e-12) {
    step_once();
    carry_s_ -= p;
  }
}

void FirmwareRig::stall_board(int board, double seconds) {
  boards_.at(std::size_t(board)).stalled_until_us = clock_us_ + std::uint64_t(std::llround(seconds * 1e6));
}

float FirmwareRig::firmware_esc_throttle(int slot) const {
  if (!boards_[0].object) return 0;
  float t;
  unsigned long k;
  boards_[0].object->api().esc_state(slot, &t, &k);
  return t;
}

unsigned long FirmwareRig::firmware_esc_frames(int slot) const {
  if (!boards_[0].object) return 0;
  float t;
  unsigned long k;
  boards_[0].object->api().esc_state(slot, &t, &k);
  return k;
}

int FirmwareRig::write(std::uint8_t addr, const std::uint8_t* data, int n) {
  ++transfers_;
  Board* b = board_at(addr);
  if (!b) return -ENXIO;
  b->object->api().slave_write(data, n);
  return n;
}

int FirmwareRig::read(std::uint8_t addr, std::uint8_t* data, int n) {
  ++transfers_;
  Board* b = board_at(addr);
  if (!b) return -ENXIO;
  b->object->api().slave_read(data, n);
  return n;  // the master clocks n bytes; bytes the sketch did not write read 0xFF
}

bool FirmwareRig::probe(std::uint8_t addr) {
  Board* b = board_at(addr);
  if (!b) return false;
  b->object->api().slave_write(nullptr, 0);  // SMBus quick write: address, STOP
  return true;
}

}  // namespace momav::fw
