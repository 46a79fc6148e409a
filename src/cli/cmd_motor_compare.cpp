// momav motor compare A B: relative thrust efficiency of B against A at equal thrust (paper Fig. 7D).
#include <iostream>

#include "cli/command_registry.hpp"
#include "cli/common.hpp"
#include "io/errors.hpp"
#include "sizing/motor_compare.hpp"
#include "sizing/motor_fit.hpp"
#include "sizing/motor_report.hpp"

namespace momav::cli {
namespace {

struct Args {
  std::string a, b, band = "4.8,5.9";
  double voltage = 0;
  bool json = false;
};

void run(const Args& a) {
  sizing::MotorFitOptions opt;
  if (a.voltage != 0) opt.voltage_V = require_positive(a.voltage, "--voltage");
  const auto band = parse_numbers(a.band, 2, "--band");
  if (!(band[0] > 0 && band[0] <= band[1])) throw InputError("", "--band", "expected 0 < lo <= hi");
  const sizing::MotorModel ma = sizing::motor_from_file(a.a, opt);
  const sizing::MotorModel mb = sizing::motor_from_file(a.b, opt);
  for (const auto* m : {&ma, &mb})
    for (const auto& s : m->steps)
      if (!s.reliable)
        std::cerr << "warning: " << m->name() << ": step at throttle " << s.throttle << " not fitted: " << s.reason
                  << "\n";
  const sizing::MotorComparison c = sizing::compare_motors(ma, mb, {band[0], band[1]});
  if (a.json) {
    nlohmann::json j = sizing::comparison_json(c);
    j["a"] = a.a;
    j["b"] = a.b;
    print_json(j);
  } else {
    std::cout << sizing::comparison_table(c, a.a, a.b);
  }
}

void setup(CLI::App& parent) {
  auto args = std::make_shared<Args>();
  CLI::App* c = parent.add_subcommand("compare", "relative thrust efficiency of run B against run A at equal thrust");
  c->add_option("a", args->a, "reference: thrust-stand log or motor file (.yaml)")->required();
  c->add_option("b", args->b, "compared run: thrust-stand log or motor file (.yaml)")->required();
  c->add_option("--band", args->band, "thrust band lo,hi (N) to average over (default: the paper's hover range)")
      ->capture_default_str();
  c->add_option("--voltage", args->voltage, "stand supply voltage, V (power = current x V)");
  c->add_flag("--json", args->json, "print the comparison as JSON on stdout");
  c->callback([args] { run(*args); });
}

}  // namespace
MOMAV_COMMAND("motor", setup);
}  // namespace momav::cli
