#pragma once
// JSON and text output of momav size (fields in docs/sizing.md).
#include <nlohmann/json.hpp>
#include <string>

#include "sizing/sizing.hpp"

namespace momav::sizing {

nlohmann::json sizing_json(const SizingResult& r, const SizingInput& in);
std::string sizing_text(const SizingResult& r, const SizingInput& in);

}  // namespace momav::sizing
