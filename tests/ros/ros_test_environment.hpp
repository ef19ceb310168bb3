// A private ROS master for one test: rosmaster on 127.0.0.1 and a free port, ROS_HOME and ROS_LOG_DIR in a
// temporary folder, and every process a test starts stopped when the test ends: by the destructors when a test
// fails, and by the kernel (PR_SET_PDEATHSIG) when the test process itself dies. Each child leads a process group
// of its own, and is stopped with that group, so that what it started without a session of its own goes too.
// Children inherit no descriptor beyond stdin, stdout and stderr: a master that held the test's copy of the build
// lock would block every build.
// The ROS tools are Python scripts: they run through the system's python3, whatever python3 comes first on PATH.
// The programs' paths are VSNAV_PROGRAM_* (tests/CMakeLists.txt, vsnav_test_program).
#pragma once

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

extern char** environ;

namespace vsnav::testutil {

inline constexpr const char* kSystemPython = VSNAV_PROGRAM_SYSTEM_PYTHON;

/// A TCP port on 127.0.0.1 that nothing listens on now (the kernel's choice for port 0).
inline int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t size = sizeof(address);
  int port = -1;
  if (fd >= 0 && ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
      ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &size) == 0) {
    port = ntohs(address.sin_port);
  }
  if (fd >= 0) {
    ::close(fd);
  }
  return port;
}

/// A child process in a process group of its own, the group stopped (SIGINT, then SIGKILL after 5 s) when the
/// object goes; the child is killed when this process dies.
class ChildProcess {
 public:
  explicit ChildProcess(const std::vector<std::string>& argv) {
    std::vector<char*> args;
    for (const std::string& arg : argv) {
      args.push_back(const_cast<char*>(arg.c_str()));
    }
    args.push_back(nullptr);
    const pid_t parent = ::getpid();
    pid_ = ::fork();
    if (pid_ == 0) {
      ::prctl(PR_SET_PDEATHSIG, SIGKILL);
      if (::getppid() != parent) {
        ::_exit(127);  // the test died between fork and prctl
      }
      ::setpgid(0, 0);
      ::syscall(SYS_close_range, 3U, ~0U, 0U);
      ::execve(args[0], args.data(), environ);
      ::_exit(127);
    }
    if (pid_ > 0) {
      ::setpgid(pid_, pid_);  // also here: stop() may signal the group before the child has made it
    }
  }
  ~ChildProcess() { stop(); }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  bool started() const { return pid_ > 0; }

  /// The exit code once the process ended by itself within `timeout`; nothing while it runs.
  std::optional<int> wait_exit(std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (pid_ > 0 && std::chrono::steady_clock::now() < end) {
      int status = 0;
      if (::waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return std::nullopt;
  }

  void stop() {
    if (pid_ <= 0) {
      return;
    }
    const pid_t group = pid_;
    ::kill(-group, SIGINT);  // roscpp, rosmaster and roslaunch shut down cleanly on SIGINT
    if (!wait_exit(std::chrono::seconds(5))) {
      ::kill(-group, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
    ::kill(-group, SIGKILL);  // whatever of the group outlived its leader
  }

 private:
  pid_t pid_ = -1;
};

/// rosmaster on 127.0.0.1:<free port>, with this process's environment pointed at it (ROS_MASTER_URI, ROS_IP,
/// ROS_HOME, ROS_LOG_DIR), so that roscpp in the test and every node it starts use it and only loopback.
class PrivateRosMaster {
 public:
  PrivateRosMaster() {
    std::string pattern = (std::filesystem::temp_directory_path() / "vsnav_ros_test_XXXXXX").string();
    home_ = ::mkdtemp(pattern.data()) != nullptr ? std::filesystem::path(pattern) : std::filesystem::path();
    std::filesystem::create_directories(home_ / "log");
    port_ = free_loopback_port();
    uri_ = "http://127.0.0.1:" + std::to_string(port_) + "/";
    ::setenv("ROS_MASTER_URI", uri_.c_str(), 1);
    ::setenv("ROS_IP", "127.0.0.1", 1);
    ::unsetenv("ROS_HOSTNAME");
    ::setenv("ROS_HOME", home_.c_str(), 1);
    ::setenv("ROS_LOG_DIR", (home_ / "log").c_str(), 1);
    master_.emplace(std::vector<std::string>{kSystemPython, VSNAV_PROGRAM_ROSMASTER, "--core", "-p",
                                             std::to_string(port_), "-w", "2"});
  }
  ~PrivateRosMaster() {
    master_.reset();
    std::error_code ignored;
    std::filesystem::remove_all(home_, ignored);
  }

  bool started() const { return !home_.empty() && port_ > 0 && master_ && master_->started(); }
  const std::string& uri() const { return uri_; }
  const std::filesystem::path& home() const { return home_; }

 private:
  std::filesystem::path home_;
  int port_ = -1;
  std::string uri_;
  std::optional<ChildProcess> master_;
};

}  // namespace vsnav::testutil
