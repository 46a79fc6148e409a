#pragma once
// Shared by the libFuzzer targets (tests/fuzz/fuzz_<name>.cpp, docs/reliability.md).
// A target passes when the parser returns a value or throws momav::InputError;
// anything else (another exception, a crash, a leak, a hang, undefined
// behaviour caught by the sanitizers, a failed MOMAV_FUZZ_CHECK) is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "io/errors.hpp"

namespace momav::fuzz {

inline std::string text(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void finding(const char* what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what);
  std::fflush(stderr);
  std::abort();
}

// Runs `parse()`; InputError is the accepted way to reject an input.
template <class F>
void expect_value_or_input_error(F&& parse) {
  try {
    parse();
  } catch (const momav::InputError&) {
  } catch (const std::exception& e) {
    const std::string msg = std::string("unexpected exception ") + typeid(e).name() + ": " + e.what();
    finding(msg.c_str());
  } catch (...) {
    finding("unexpected non-std exception");
  }
}

}  // namespace momav::fuzz

// A property the parsed value must have (a finding when false).
#define MOMAV_FUZZ_CHECK(cond) \
  do {                         \
    if (!(cond)) ::momav::fuzz::finding("check failed: " #cond " (" __FILE__ ")"); \
  } while (0)
