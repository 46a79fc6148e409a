#pragma once
// Subcommands register themselves here from their own file (cmd_*.cpp), so
// adding a command touches no other file:
//   MOMAV_COMMAND("", setup_efficiency);        // momav efficiency ...
//   MOMAV_COMMAND("bench", setup_bench_fly);    // momav bench fly ...
// A setup function adds its CLI11 subcommand to `parent` and a callback that
// does the work; the callback reports its exit status with set_exit_status().
#include <CLI/CLI.hpp>

namespace momav::cli {

using SetupFn = void (*)(CLI::App& parent);
int register_command(const char* parent, SetupFn fn);
void set_exit_status(int status);
int exit_status();

}  // namespace momav::cli

#define MOMAV_CONCAT_INNER(a, b) a##b
#define MOMAV_CONCAT(a, b) MOMAV_CONCAT_INNER(a, b)
#define MOMAV_COMMAND(parent, fn) \
  static const int MOMAV_CONCAT(momav_command_registered_, __LINE__) = ::momav::cli::register_command(parent, fn)
