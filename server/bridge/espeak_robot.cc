#include "server/bridge/espeak_robot.h"

#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace gda::bridge {

void EspeakRobot::Say(const std::string& text) {
  inner_.Say(text);
  // "--" so a text starting with '-' is not read as an option.
  std::string dashes = "--";
  char* argv[] = {program_.data(), dashes.data(), const_cast<char*>(text.c_str()), nullptr};
  pid_t pid = 0;
  if (int e = posix_spawnp(&pid, program_.c_str(), nullptr, nullptr, argv, environ); e != 0) {
    spdlog::error("bridge: cannot run {}: {}", program_, std::strerror(e));
    return;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) spdlog::warn("bridge: {} failed (status {})", program_, status);
}

}  // namespace gda::bridge
