#include "cli/common.hpp"

#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <iostream>
#include <sstream>

#include "io/errors.hpp"

namespace momav::cli {

std::vector<double> parse_numbers(const std::string& text, std::size_t n, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    char* end = nullptr;
    const double x = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(x))
      throw InputError("", option, fmt::format("'{}' is not a finite number", item));
    v.push_back(x);
  }
  if (v.size() != n) throw InputError("", option, fmt::format("expected {} comma-separated numbers, got '{}'", n, text));
  return v;
}

Eigen::Vector3d parse_vec3(const std::string& text, const std::string& option) {
  const auto v = parse_numbers(text, 3, option);
  return {v[0], v[1], v[2]};
}

void print_json(const nlohmann::json& j) {
  std::cout << j.dump(2) << std::endl;
}

double require_positive(double v, const std::string& option) {
  if (!std::isfinite(v) || !(v > 0)) throw InputError("", option, "must be a finite number > 0");
  return v;
}

}  // namespace momav::cli
