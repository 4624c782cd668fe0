#include "apps/plot_script.hpp"

#include <cstdio>
#include <cstdlib>
#include <fmt/format.h>
#include <sys/wait.h>

#ifndef DERMADYN_SCRIPTS_DIR
#define DERMADYN_SCRIPTS_DIR "scripts"
#endif

namespace dermadyn::apps {

bool run_plot_script(const std::string& python, const std::string& script,
                     const std::vector<std::string>& arguments, const std::string& written) {
  std::string command = fmt::format("'{}' '{}/{}'", python, DERMADYN_SCRIPTS_DIR, script);
  for (const std::string& a : arguments) {
    command += fmt::format(" '{}'", a);
  }
  std::fflush(stdout);
  if (const int status = std::system(command.c_str()); status != 0) {
    fmt::print(stderr,
               "dermadyn: error: the plots failed ({} exited with status {}: its message is "
               "above); {} are written. The script needs Debian's python3-matplotlib "
               "(scripts/install-deps.sh)\n",
               command, WIFEXITED(status) ? WEXITSTATUS(status) : status, written);
    return false;
  }
  return true;
}

} // namespace dermadyn::apps
