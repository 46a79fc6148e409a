// Efficiency map CSV files read by `momav plot` (analysis/efficiency_csv.hpp).
// fuzz-sources: analysis/efficiency_csv.cpp
#include "analysis/efficiency_csv.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error([&] {
    const momav::analysis::OrientationMap m = momav::analysis::parse_orientation_csv(momav::fuzz::text(data, size), "fuzz.csv");
    for (const auto& name : m.metric_names) MOMAV_FUZZ_CHECK(m.metric(name).size() == m.samples.size());
    if (m.is_grid) MOMAV_FUZZ_CHECK(m.roll_values.size() * m.pitch_values.size() == m.samples.size());
  });
  return 0;
}
