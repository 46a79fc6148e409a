#pragma once
// Error types shared by every layer. The CLI maps them to exit codes
// (docs/conventions.md): InputError -> 2, everything unexpected -> 1.
#include <stdexcept>
#include <string>

namespace momav {

// Exit status of the CLI (docs/conventions.md).
enum ExitStatus : int {
  kExitOk = 0,
  kExitFailure = 1,     // unexpected internal failure
  kExitBadInput = 2,    // bad command line or input file
  kExitAnswerNo = 3,    // a valid answer that is "no" (e.g. infeasible)
  kExitInterrupted = 130,
};

// Bad input: a file, a field or a command-line value a user wrote.
// what() is one line: "<file>: <field>: <problem>" (file or field may be empty).
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(compose(file, field, problem)), file_(file), field_(field) {}
  explicit InputError(const std::string& problem) : std::runtime_error(problem) {}
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }

 private:
  static std::string compose(const std::string& file, const std::string& field,
                             const std::string& problem) {
    std::string s;
    if (!file.empty()) s += file + ": ";
    if (!field.empty()) s += field + ": ";
    return s + problem;
  }
  std::string file_, field_;
};

// A long run was interrupted (SIGINT/SIGTERM); nothing half-written was left behind.
class Interrupted : public std::runtime_error {
 public:
  Interrupted() : std::runtime_error("interrupted") {}
};

}  // namespace momav
