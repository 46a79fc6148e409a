#pragma once
// Reading a whole user file for a from-text parser: one place for the
// "is a directory" and "cannot open" errors (InputError naming the path).
// `what` names the kind of file in the message, e.g. "motor file".
#include <string>

namespace momav::io {

std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace momav::io
