#pragma once
/// @file plot_script.hpp
/// Running one of scripts/plot_*.py (matplotlib, Debian's python3) after a command has
/// written its tables: `validate`, `report` and `fit qlv` draw their PNGs this way.

#include <string>
#include <vector>

namespace dermadyn::apps {

/// Runs `python` on DERMADYN_SCRIPTS_DIR/`script` with `arguments` (each quoted), stdout
/// flushed first so that the command's own lines come before the script's. On a non-zero exit
/// prints "dermadyn: error: the plots failed (COMMAND exited with status N: its message is
/// above); `written` are written. The script needs Debian's python3-matplotlib
/// (scripts/install-deps.sh)" and returns false.
[[nodiscard]] bool run_plot_script(const std::string& python, const std::string& script,
                                   const std::vector<std::string>& arguments,
                                   const std::string& written);

} // namespace dermadyn::apps
