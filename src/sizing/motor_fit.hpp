#pragma once
// Fitting a MotorModel to averaged thrust-stand steps (momav motor fit): the
// reliable steps (averaged over ~30 s each) become the model's table; the
// unreliable ones are kept in the file for reference only.
#include <optional>
#include <string>
#include <vector>

#include "sizing/motor_model.hpp"
#include "sizing/step_reliability.hpp"
#include "sizing/throttle_steps.hpp"

namespace momav::sizing {

struct MotorFitOptions {
  std::string name = "motor";
  // The stand's supply voltage. When set, power = current x this voltage (as
  // the paper did with its 23.1 V regulated supply) and the model refers to
  // it; otherwise power = current x measured esc_volt and the model refers to
  // the mean measured voltage of the reliable steps.
  std::optional<double> voltage_V;
  StepOptions steps;
  ReliabilityOptions reliability;
};

// Reads, averages and flags the steps of each log (flagging is per run).
// Dropped NaN lines are reported in `warnings` (if given).
std::vector<StepAverage> stand_steps(const std::vector<std::string>& logs, const MotorFitOptions& opt,
                                     std::vector<std::string>* warnings = nullptr);
// Builds the model; throws InputError when fewer than 4 reliable steps remain
// or thrust/current do not increase over them. With several runs, steps at
// the same throttle are averaged.
MotorModel fit_motor_model(const std::vector<StepAverage>& steps, const MotorFitOptions& opt);

}  // namespace momav::sizing

namespace momav::sizing {
// A motor file (.yaml/.yml) is loaded; anything else is read as one
// thrust-stand log and fitted with `opt` (name = the file stem).
MotorModel motor_from_file(const std::string& path, MotorFitOptions opt);
}  // namespace momav::sizing
