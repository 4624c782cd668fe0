#pragma once
/// @file case_file.hpp
/// Case files: one set-up and every one of its keys (`dermadyn new` writes them all). Reading
/// checks each key against its declaration and builds the model; any failure is an io::InputError
/// with file, line, key, expected and found.

#include "io/input_error.hpp"
#include "setups/setup.hpp"

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace dermadyn::cases {

struct LoadedCase {
  std::string path;
  const setups::Setup* setup;
  setups::CaseValues values;
  std::string material_name;
  setups::CommonKeys common; ///< the solver and output keys of every set-up
  setups::SetupRun run;
};

/// How far load_case goes: the checked keys and materials only (`run` left empty: what the
/// reader's fuzz harness exercises), or the model built from them too.
enum class CaseStage { values, model };

/// Reads, checks and builds a case. Material files are found relative to the case file.
[[nodiscard]] LoadedCase load_case(const std::string& path, CaseStage stage = CaseStage::model);

/// The complete case YAML for a set-up with every key, its unit, meaning and range as a
/// comment; `overrides` are key=value pairs from the command line, checked like file values
/// (io::InputError with file "command line").
[[nodiscard]] std::string
case_yaml(const setups::Setup& setup,
          const std::vector<std::pair<std::string, std::string>>& overrides);

} // namespace dermadyn::cases
