#pragma once
// Small helpers shared by the subcommands: parsing "a,b,c" vectors, JSON to
// stdout, output directories.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace momav::cli {

// Parses "x,y,z" (exactly n finite numbers); throws InputError naming the option.
std::vector<double> parse_numbers(const std::string& text, std::size_t n, const std::string& option);
Eigen::Vector3d parse_vec3(const std::string& text, const std::string& option);
// Prints JSON to stdout (the only thing on stdout with --json).
void print_json(const nlohmann::json& j);
// Rejects NaN/inf and non-positive values for an option.
double require_positive(double v, const std::string& option);

}  // namespace momav::cli
