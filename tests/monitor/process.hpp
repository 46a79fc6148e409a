#pragma once
// Child processes for the monitor tests: `momav fly`, `momav monitor` and
// chromium run as a user would run them, with stdout/stderr in files, and
// stopped by pid (SIGTERM, then SIGKILL) when the test ends.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace momav::test {

class Child {
 public:
  // argv[0] is the program path. extra_fds: pairs (fd in child, fd in parent) dup2'ed before exec.
  Child(const std::vector<std::string>& argv, const std::string& out_path, const std::string& err_path,
        const std::vector<std::pair<int, int>>& extra_fds = {}) {
    pid_ = ::fork();
    if (pid_ == 0) {
      const int o = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(o, 1);
      ::dup2(e, 2);
      const int devnull = ::open("/dev/null", O_RDONLY);
      ::dup2(devnull, 0);
      for (auto [child_fd, parent_fd] : extra_fds) ::dup2(parent_fd, child_fd);
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
  }
  ~Child() { stop(); }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // Exit status once exited (-1 while running; 128+N when killed by signal N).
  int poll() {
    if (status_ >= 0 || pid_ <= 0) return status_;
    int st = 0;
    if (::waitpid(pid_, &st, WNOHANG) == pid_) status_ = WIFEXITED(st) ? WEXITSTATUS(st) : 128 + WTERMSIG(st);
    return status_;
  }
  int wait(double timeout_s) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (poll() < 0 && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    return status_;
  }
  // SIGTERM, then SIGKILL after 3 s; returns the exit status.
  int stop() {
    if (pid_ <= 0 || poll() >= 0) return status_;
    ::kill(pid_, SIGTERM);
    if (wait(3.0) < 0) {
      ::kill(pid_, SIGKILL);
      wait(3.0);
    }
    return status_;
  }

 private:
  pid_t pid_ = -1;
  int status_ = -1;
};

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Waits until `path` contains a match of `re`; returns the first capture group ("" on timeout).
inline std::string wait_for_match(const std::string& path, const std::regex& re, double timeout_s) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  std::smatch m;
  while (std::chrono::steady_clock::now() < end) {
    const std::string text = read_text(path);
    if (std::regex_search(text, m, re)) return m[1].str();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return "";
}

// `momav monitor ARGS` on free ports; fills the UDP and HTTP ports from its start-up line.
struct MonitorProcess {
  std::unique_ptr<Child> child;
  int udp = 0, http = 0;
  std::string err;
  MonitorProcess(const std::string& dir, const std::vector<std::string>& extra) {
    err = dir + "/monitor.err";
    std::vector<std::string> argv = {MOMAV_EXE, "monitor", "--http", "0"};
    argv.insert(argv.end(), extra.begin(), extra.end());
    child = std::make_unique<Child>(argv, dir + "/monitor.out", err);
    const std::string h = wait_for_match(err, std::regex("page at http://127\\.0\\.0\\.1:([0-9]+)/"), 20.0);
    http = h.empty() ? 0 : std::stoi(h);
    const std::string u = wait_for_match(err, std::regex("udp [0-9.]+:([0-9]+);"), 0.1);
    udp = u.empty() ? 0 : std::stoi(u);
  }
};

}  // namespace momav::test
