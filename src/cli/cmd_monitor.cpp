// momav monitor: the ground monitor. Receives the telemetry stream of
// `momav fly --telemetry udp://HOST:PORT` (or replays a flight log) and serves
// the live page on http://127.0.0.1:HTTP_PORT/ (docs/monitor.md).
#include <chrono>
#include <cstdio>
#include <fmt/format.h>
#include <thread>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "core/airframe.hpp"
#include "io/data_paths.hpp"
#include "io/errors.hpp"
#include "io/interrupt.hpp"
#include "monitor/airframe_json.hpp"
#include "monitor/flight_log_reader.hpp"
#include "monitor/monitor_server.hpp"
#include "monitor/replay_player.hpp"
#include "monitor/telemetry_receiver.hpp"

namespace momav::cli {
using namespace momav::flight;
using namespace momav::core;
namespace {

struct Args {
  int listen = 9870, http = 8080;
  std::string bind = "0.0.0.0", airframe = "momav", replay, session;
  CLI::Option* session_option = nullptr;
  double speed = 1.0;
};

void run(const Args& a) {
  using namespace momav::monitor;
  if (!(a.speed > 0) || !std::isfinite(a.speed)) throw InputError("", "--speed", "must be > 0");
  const Airframe af = load_airframe(io::resolve_data_file(a.airframe, "geometries", ".yaml"));
  const bool replay = !a.replay.empty();
  std::uint64_t follow = 0;
  if (a.session_option->count() > 0 && !parse_session_id(a.session, follow))
    throw InputError("", "--session", "expected a session id of 1-16 hex digits (not 0), as `momav fly --telemetry` "
                     "prints it, got '" + a.session + "'");
  if (replay && follow) throw InputError("", "--session", "a live stream's option (not with --replay)");
  MonitorState state(replay, follow);
  std::unique_ptr<ReplayPlayer> player;
  std::unique_ptr<TelemetryReceiver> rx;
  if (replay) {
    std::vector<TelemetryFrame> frames = read_flight_log_csv(a.replay);
    // The page draws the airframe file's arms with the log's per-arm columns: the counts must agree.
    if (int(frames.front().arm_count) != af.arm_count())
      throw InputError(a.replay, "throttle_*",
                       fmt::format("the log has {} arms, the airframe {} has {} (give the flown airframe with --airframe)",
                                   int(frames.front().arm_count), a.airframe, af.arm_count()));
    player = std::make_unique<ReplayPlayer>(std::move(frames), a.speed, state);
  }
  else
    rx = std::make_unique<TelemetryReceiver>(a.bind, a.listen, state);
  MonitorServerOptions so;
  so.port = a.http;
  so.airframe = airframe_json(af);
  MonitorServer server(so, state, player.get());
  io::install_interrupt_handler();
  server.start();
  if (player) player->start();
  if (rx) rx->start();
  if (replay)
    std::fprintf(stderr, "momav monitor: replaying %s at %gx; page at http://127.0.0.1:%d/ (Ctrl-C stops)\n",
                 a.replay.c_str(), a.speed, server.port());
  else
    std::fprintf(stderr, "momav monitor: telemetry on udp %s:%d; page at http://127.0.0.1:%d/ (Ctrl-C stops)\n",
                 a.bind.c_str(), rx->port(), server.port());
  std::fflush(stderr);
  while (!io::interrupted()) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (rx) rx->stop();
  if (player) player->stop();
  server.stop();
  const MonitorCounters c = state.counters();
  std::fprintf(stderr, "momav monitor: %ld datagrams, %ld accepted, %ld rejected (%ld foreign, %ld wrong version, "
                       "%ld bad length, %ld bad field)\n",
               c.datagrams, c.accepted, c.rejected(), c.foreign, c.wrong_version, c.bad_length, c.bad_field);
  if (!replay) {
    const auto followed = state.session();
    std::fprintf(stderr, "momav monitor: followed session %s; %ld out of order; %ld datagrams of %zu other sessions\n",
                 followed ? format_session_id(*followed).c_str() : "(none heard)", c.out_of_order, c.other_session,
                 state.other_sessions().size());
  }
  set_exit_status(kExitInterrupted);
}

void setup(CLI::App& parent) {
  auto a = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("monitor", "ground monitor: live telemetry (or a flight-log replay) in a local web page");
  c->add_option("--listen", a->listen, "UDP port of the telemetry stream (0: any free port)")->capture_default_str();
  c->add_option("--bind", a->bind, "local address the UDP port is bound to")->capture_default_str();
  c->add_option("--http", a->http, "port of the page on 127.0.0.1 (0: any free port)")->capture_default_str();
  c->add_option("--airframe", a->airframe, "airframe file drawn in the 3D view")->capture_default_str();
  a->session_option = c->add_option("--session", a->session,
                "follow this flight's session id (hex, printed by momav fly --telemetry); default: the first heard");
  c->add_option("--replay", a->replay, "play a flight log CSV (momav fly --log) instead of listening");
  c->add_option("--speed", a->speed, "replay speed (1 = real time)")->capture_default_str();
  c->callback([a] { run(*a); });
}

}  // namespace
MOMAV_COMMAND("", setup);
}  // namespace momav::cli
