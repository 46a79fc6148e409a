#pragma once
// Tables and JSON for the motor commands (momav motor fit / compare).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sizing/motor_compare.hpp"
#include "sizing/motor_model.hpp"
#include "sizing/throttle_steps.hpp"

namespace momav::sizing {

std::string steps_table(const std::vector<StepAverage>& steps);
nlohmann::json steps_json(const std::vector<StepAverage>& steps);
std::string motor_summary(const MotorModel& m);
nlohmann::json motor_json(const MotorModel& m);
std::string comparison_table(const MotorComparison& c, const std::string& a, const std::string& b);
nlohmann::json comparison_json(const MotorComparison& c);

}  // namespace momav::sizing
