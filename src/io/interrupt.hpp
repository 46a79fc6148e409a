#pragma once
// Cooperative interruption for long sweeps: SIGINT/SIGTERM set a flag that
// loops poll; the CLI then cleans up (temporary files removed) and exits 130.
#include <atomic>

namespace momav::io {

// Installs SIGINT/SIGTERM handlers that only set the flag (idempotent).
void install_interrupt_handler();
bool interrupted();
// Throws momav::Interrupted if a signal arrived.
void throw_if_interrupted();
// For tests: set or clear the flag.
void set_interrupted(bool value);
// The signal number that arrived (0 if none).
int interrupt_signal();

}  // namespace momav::io
