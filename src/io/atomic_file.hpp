#pragma once
// Results are written to "<path>.tmp.<pid>" and renamed into place on commit(),
// so an interrupted or failed run never leaves a half-written result file.
#include <fstream>
#include <string>

namespace momav::io {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the temporary file unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, closes and renames into place. Throws std::runtime_error on failure.
  void commit();

 private:
  std::string path_, tmp_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes a whole string atomically.
void write_file_atomic(const std::string& path, const std::string& content);
// Creates a directory (and parents); throws InputError naming it on failure.
void ensure_directory(const std::string& dir);

}  // namespace momav::io
