#pragma once
// The real app under test on an X server of its own: an Xvfb that picks a free display number
// itself (-displayfd), so app tests that run in parallel never race for one (as `xvfb-run -a`
// does) and never share a server.

#include "support/test_paths.h"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace skein::testing {

// An Xvfb server (one 1600 x 1000 x 24 screen, no TCP) for this object's lifetime; display() is
// empty when it did not start.
class Xvfb {
 public:
  Xvfb() {
    int fds[2];
    if (::pipe(fds) != 0) {
      return;
    }
    pid_ = ::fork();
    if (pid_ == 0) {
      ::close(fds[0]);
      const int null = ::open("/dev/null", O_WRONLY);
      ::dup2(null, 1);
      ::dup2(null, 2);
      const std::string fd = std::to_string(fds[1]);
      ::execlp("Xvfb", "Xvfb", "-displayfd", fd.c_str(), "-screen", "0", "1600x1000x24",
               "-nolisten", "tcp", static_cast<char*>(nullptr));
      ::_exit(127);
    }
    ::close(fds[1]);
    char c = 0;
    while (::read(fds[0], &c, 1) == 1 && c != '\n') {
      display_ += c;
    }
    ::close(fds[0]);
    if (!display_.empty()) {
      display_ = ":" + display_;
    }
  }
  ~Xvfb() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
  }
  Xvfb(const Xvfb&) = delete;
  Xvfb& operator=(const Xvfb&) = delete;
  Xvfb(Xvfb&&) = delete;
  Xvfb& operator=(Xvfb&&) = delete;
  // ":N", or empty when the server did not start.
  const std::string& display() const { return display_; }

 private:
  pid_t pid_ = -1;
  std::string display_;
};

struct AppRun {
  int exitCode = -1;  // -1: did not exit normally (or no X server)
  std::string log;    // its stdout and stderr
};

// Starts `skein ARGS...` in `dir` on `display` without waiting for it; its stdout and stderr go
// to dir/log.txt. Returns its pid (-1 when it could not fork).
inline pid_t startAppIn(const std::filesystem::path& dir, const std::string& display,
                        std::vector<std::string> args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) {
      ::_exit(126);
    }
    ::setenv("DISPLAY", display.c_str(), 1);
    const int log = ::open("log.txt", O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(log, 1);
    ::dup2(log, 2);
    std::vector<char*> argv{const_cast<char*>("skein")};
    for (std::string& a : args) {
      argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    ::execv(skeinExe(), argv.data());
    ::_exit(127);
  }
  return pid;
}

// Runs `skein ARGS` (a shell command line's arguments) in `dir` on an Xvfb server of its own,
// with `env` ("VAR=value ...", shell words) added to its environment; stdout and stderr go to
// dir/log.txt and into the result.
inline AppRun runAppIn(const std::filesystem::path& dir, const std::string& args,
                       const std::string& env = "") {
  const Xvfb server;
  if (server.display().empty()) {
    return {-1, "Xvfb did not start (is it installed? scripts/install_deps.sh)"};
  }
  const std::string command = "cd " + dir.string() + " && DISPLAY=" + server.display() + " " + env +
                              " " + skeinExe() + " " + args + " > " + (dir / "log.txt").string() +
                              " 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream logFile(dir / "log.txt");
  AppRun r;
  r.log.assign(std::istreambuf_iterator<char>(logFile), std::istreambuf_iterator<char>());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace skein::testing
