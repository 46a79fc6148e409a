// The remote script CSV of `momav fly --sim --remote-script` (flight/operator/remote_script.hpp).
// Accepted rows have increasing finite times and channel values within [0, 1].
// fuzz-sources: flight/operator/remote_script.cpp flight/operator/remote_input.cpp
#include <cmath>

#include "flight/operator/remote_script.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  momav::fuzz::expect_value_or_input_error([&] {
    const momav::flight::RemoteScript s = momav::flight::parse_remote_script(momav::fuzz::text(data, size), "fuzz.csv");
    for (std::size_t i = 0; i < s.rows.size(); ++i) {
      const auto& r = s.rows[i];
      MOMAV_FUZZ_CHECK(std::isfinite(r.t_s));
      if (i > 0) MOMAV_FUZZ_CHECK(r.t_s > s.rows[i - 1].t_s);
      for (double v : r.ch) MOMAV_FUZZ_CHECK(v >= 0.0 && v <= 1.0);
    }
  });
  return 0;
}
