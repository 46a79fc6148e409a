#include "io/interrupt.hpp"

#include <csignal>

#include "io/errors.hpp"

namespace momav::io {
namespace {
std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig) { g_signal.store(sig); }
}  // namespace

void install_interrupt_handler() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}
bool interrupted() { return g_signal.load(std::memory_order_relaxed) != 0; }
int interrupt_signal() { return g_signal.load(); }
void throw_if_interrupted() {
  if (interrupted()) throw Interrupted();
}
void set_interrupted(bool value) { g_signal.store(value ? SIGINT : 0); }

}  // namespace momav::io
