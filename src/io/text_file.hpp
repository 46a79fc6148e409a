#pragma once
// Reading a whole user file for a from-text parser: one place for the
// "is a directory" and "cannot open" errors (InputError naming the path).
// `what` names the kind of file in the message, e.g. "motor file".
#include <string>

namespace momav::io {

std::string read_text_file(const std::string& path, const std::string& what);

}  // namespace momav::io

namespace momav::io {

// A line-oriented file (a flight log) whose last line has no '\n' was cut while it was being
// written (a killed process, a full disk): says so in one line on stderr, naming the file and
// the line, which the caller drops.
void report_cut_last_line(const std::string& path, long line_no, const std::string& what);

}  // namespace momav::io
