#pragma once
// Problem sizes of the slowest numeric tests under the sanitizers
// (docs/reliability.md, "Sanitizer build of the test suite"). Under ASan + UBSan
// those tests run 15-70x slower (Ipopt, CGAL and the hover solvers allocate and
// loop a lot), so scripts/sanitize.sh sets MOMAV_TEST_SIZE=small and they take a
// smaller size: fewer orientations, airframes or hover points, never a looser
// tolerance or a weaker assertion, and the same independent reference.
// MOMAV_TEST_SIZE=full (or unset) is the normal size.
#include <cstdlib>
#include <cstring>

namespace momav::test {

inline bool small_sizes() {
  static const bool small = [] {
    const char* e = std::getenv("MOMAV_TEST_SIZE");
    return e != nullptr && std::strcmp(e, "small") == 0;
  }();
  return small;
}

// `full` normally, `small` under MOMAV_TEST_SIZE=small.
template <class T>
T sized(T full, T small) {
  return small_sizes() ? small : full;
}

}  // namespace momav::test
