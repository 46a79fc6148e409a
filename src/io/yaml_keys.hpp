#pragma once
// Key checks shared by the YAML readers of every layer: a map's keys must be
// plain names (a complex key such as `? [a]` is an InputError, not a yaml-cpp
// exception; fuzz_allocator_settings) and, where the format is closed, known
// ones (a misspelt field is an error, never a silent default).
// Header-only: it needs yaml-cpp, which the layers that read YAML link and
// momav_io itself does not.
#include <yaml-cpp/yaml.h>

#include <set>
#include <string>

#include "io/errors.hpp"

namespace momav::io {

// The key of a map entry as a plain name; InputError on `where` otherwise.
inline std::string yaml_key(const YAML::Node& key, const std::string& file, const std::string& where) {
  if (!key.IsScalar()) throw InputError(file, where, "a key is not a plain name");
  return key.Scalar();
}

// Every key of `map` is a plain name in `allowed`; else an InputError naming
// `where.key` (just `key` at the top level, where == "") as an unknown field.
inline void check_yaml_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& file,
                            const std::string& where) {
  for (const auto& kv : map) {
    const std::string key = yaml_key(kv.first, file, where);
    if (!allowed.count(key)) throw InputError(file, where.empty() ? key : where + "." + key, "unknown field");
  }
}

}  // namespace momav::io
