// Examples and docs pages at the end of each command's --help (cli/command_help.hpp).
#include "cli/command_help.hpp"

namespace momav::cli {

const std::vector<CommandHelp>& command_help_table() {
  static const std::vector<CommandHelp> t = {
      {"", {"momav efficiency oct_rot --plot", "momav fly --sim --fast --trajectory orientation-sweep --log f.csv"},
       "README.md"},
      {"efficiency",
       {"momav efficiency oct_rot --grid paper:5 --plot --out results",
        "momav efficiency --airframe momav --max-thrust 13 --mass 2.5 --json"},
       "docs/efficiency.md"},
      {"feasibility",
       {"momav feasibility momav --mass 2.5 --max-thrust 5.5 --grid paper:6",
        "momav feasibility --airframe oct_fix --unidirectional --mass 1 --max-thrust 4.5 --json"},
       "docs/feasibility.md"},
      {"faults",
       {"momav faults momav --out results", "momav faults --airframe momav --max-thrust 13 --failures 2 --json"},
       "docs/faults.md"},
      {"worst-case",
       {"momav worst-case oct_rot --metric X2", "momav worst-case --airframe hex_fix --metric X1 --json"},
       "docs/feasibility.md"},
      {"family", {"momav family tilted-polygon --arms 6 --list", "momav family tilted-polygon --arms 6 --param tilt_deg=30 --out t.yaml"},
       "docs/design.md"},
      {"sweep", {"momav sweep tilted-polygon --arms 6 --param tilt_deg=0:60:5"}, "docs/design.md"},
      {"design",
       {"momav design --arms 6 --arm-type rotating --evaluations 2000",
        "mpirun -np 2 momav design --arms 6 --objective minmax   (as root: mpirun --allow-run-as-root ...)"},
       "docs/design.md"},
      {"plot",
       {"momav plot results/efficiency_oct_rot.csv --sphere --scale auto", "momav plot f.csv   (a flight log: f.png beside it)"},
       "docs/figures.md"},
      {"render", {"momav render oct_rot momav --out results", "momav render --airframe momav --orientation 30,20,0 -o m.png"},
       "docs/figures.md"},
      {"motor fit",
       {"momav motor fit ../shared/reference/thrust-stand/no-slipring.csv --voltage 23.1 --out configs/motors/m.yaml"},
       "docs/sizing.md"},
      {"motor compare",
       {"momav motor compare ../shared/reference/thrust-stand/no-slipring.csv "
        "../shared/reference/thrust-stand/slipring-after-esc.csv --voltage 23.1"},
       "docs/sizing.md"},
      {"size",
       {"momav size --airframe momav --mass 2.5 --motor tmotor_f100_8331",
        "momav size --geometry momav --mass 2.5 --motor tmotor_f100_8331 --survive-failures 1 --json"},
       "docs/sizing.md"},
      {"allocate",
       {"momav allocate --airframe momav --orientation 30,20,0 --force 0,0,24.5 --torque 0,0,0",
        "momav allocate --sweep --json"},
       "docs/allocator.md"},
      {"validate", {"momav validate momav --grid paper:10", "momav validate --airframe momav --json"},
       "docs/allocator.md"},
      {"fly",
       {"momav fly --sim --fast --trajectory orientation-sweep --log f.csv && momav plot f.csv",
        "momav fly --bus /dev/i2c-1 --remote /dev/ttyUSB0 --airframe momav"},
       "docs/flight.md"},
      {"remote", {"momav remote --device /dev/ttyUSB0"}, "docs/flight.md"},
      {"monitor",
       {"momav monitor --listen 9870 --http 8080 --airframe momav", "momav monitor --replay f.csv --http 8080"},
       "docs/monitor.md"},
      {"bench", {"momav bench efficiency", "momav bench robustness --flights 1 --json"}, "README.md"},
      {"bench efficiency", {"momav bench efficiency --repeat 3", "momav bench efficiency --threads 1 --json"},
       "docs/efficiency.md"},
      {"bench feasibility", {"momav bench feasibility", "momav bench feasibility --json"}, "docs/feasibility.md"},
      {"bench allocator", {"momav bench allocator", "momav bench allocator --airframe momav --rates 250,1000 --json"},
       "docs/allocator.md"},
      {"bench fly", {"momav bench fly", "momav bench fly --inject motor-out:2@20 --json"}, "docs/flight.md"},
      {"bench design",
       {"momav bench design --skip-mpi", "momav bench design --np 2 --json   (as root the MPI part runs mpirun --allow-run-as-root)"},
       "docs/design.md"},
      {"bench faults", {"momav bench faults", "momav bench faults --airframe momav --json"}, "docs/faults.md"},
      {"bench sitl", {"momav bench sitl", "momav bench sitl --duration 20 --nice 0 --json"}, "docs/sitl.md"},
      {"bench robustness",
       {"momav bench robustness", "momav bench robustness --flights 1 --trajectory position-sweep --json"},
       "docs/flight.md"},
      {"bench safety",
       {"momav bench safety", "momav bench safety --flights 22 --seed 3 --trajectory position-sweep --json"},
       "docs/flight.md"},
      {"motor", {"momav motor fit LOG.csv --voltage 23.1", "momav motor compare A.csv B.csv"}, "docs/sizing.md"},
      {"motor catalog",
       {"momav motor catalog ../shared/reference/thrust-stand-catalog/rawdata --out build/catalog"},
       "docs/sizing.md"},
      {"world", {"momav world --airframe momav --natnet udp://127.0.0.1:1511 --i2c /tmp/momav-i2c.sock"}, "docs/sitl.md"},
      {"sitl", {"momav sitl --remote-script hover.csv"}, "docs/sitl.md"},
      {"arm-fit", {"momav arm-fit --log ../shared/reference/arm-actuator/steps-and-chirps.csv"}, "docs/sitl.md"},
  };
  return t;
}

std::string help_footer(const std::string& path) {
  for (const CommandHelp& h : command_help_table()) {
    if (path != h.path) continue;
    std::string s = h.examples.size() == 1 ? "Example:\n" : "Examples:\n";
    for (const char* e : h.examples) s += std::string("  ") + e + "\n";
    return s + "Docs: " + h.docs;
  }
  return "";
}

namespace {
void set_footers(CLI::App& app, const std::string& path) {
  const std::string footer = help_footer(path);
  if (!footer.empty()) app.footer("\n" + footer);
  for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    set_footers(*sub, path.empty() ? sub->get_name() : path + " " + sub->get_name());
}
}  // namespace

void apply_command_help(CLI::App& app) { set_footers(app, ""); }

}  // namespace momav::cli
