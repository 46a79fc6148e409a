// Thrust-stand logs (sizing/thrust_stand_log.hpp) and what `momav motor fit`
// does with a parsed log: steps, their reliability, the fitted model.
// fuzz-sources: sizing/thrust_stand_log.cpp sizing/throttle_steps.cpp sizing/step_reliability.cpp sizing/motor_fit.cpp sizing/motor_model.cpp sizing/motor_model_yaml.cpp sizing/monotone_cubic.cpp sizing/lowpass_filter.cpp
#include "fuzz_support.hpp"
#include "sizing/motor_fit.hpp"
#include "sizing/thrust_stand_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace momav::sizing;
  momav::fuzz::expect_value_or_input_error([&] {
    const ThrustStandLog log = parse_thrust_stand_log(momav::fuzz::text(data, size), "fuzz.csv");
    MotorFitOptions opt;
    std::vector<StepAverage> steps = average_steps(log, opt.steps);
    flag_unreliable_steps(steps, opt.reliability);
    fit_motor_model(steps, opt);
  });
  return 0;
}
