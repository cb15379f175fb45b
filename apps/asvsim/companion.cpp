#include "companion.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace asvsim::cli {

std::string findCompanionProgram(const char* name, const char* env_var) {
  if (const char* env = std::getenv(env_var); env && *env) return env;
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const std::filesystem::path beside = self.parent_path() / name;
    if (::access(beside.c_str(), X_OK) == 0) return beside.string();
  }
  if (const char* path = std::getenv("PATH")) {
    const std::string p = path;
    std::size_t start = 0;
    while (start <= p.size()) {
      const std::size_t end = std::min(p.find(':', start), p.size());
      const std::filesystem::path cand = std::filesystem::path(p.substr(start, end - start)) / name;
      if (::access(cand.c_str(), X_OK) == 0) return cand.string();
      start = end + 1;
    }
  }
  return "";
}

int execServeProgram(char** argv) {
  const std::string program = findCompanionProgram("asvsim-serve", "ASVSIM_SERVE");
  if (program.empty()) {
    std::fprintf(stderr, "asvsim: error: serve: cannot find asvsim-serve (beside asvsim, on PATH or in $ASVSIM_SERVE); "
                         "build it (cmake --build --preset release --target asvsim-serve) or install it\n");
    return 1;
  }
  // argv[0] stays the user's: usage and messages read "asvsim serve"
  ::execv(program.c_str(), argv);
  std::fprintf(stderr, "asvsim: error: serve: cannot start %s: %s\n", program.c_str(), std::strerror(errno));
  return 1;
}

}  // namespace asvsim::cli
