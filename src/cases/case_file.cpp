#include "cases/case_file.hpp"

#include "io/material_file.hpp"
#include "io/yaml_reader.hpp"
#include "mesh/size_limit.hpp"
#include "solver/run_estimate.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <sstream>

namespace dermadyn::cases {
namespace {

/// The file's text for a key: scalars only.
std::string scalar(const io::YamlFile& file, const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) {
    file.fail(node, key, "a single value", io::describe(node));
  }
  return node.Scalar();
}

} // namespace

LoadedCase load_case(const std::string& path, CaseStage stage) {
  const io::YamlFile file(path);
  const YAML::Node& root = file.document();
  LoadedCase out{path, nullptr, {}, {}, {}, {}};
  const io::YamlMap map = file.root();
  const std::string name = map.text("setup");
  try {
    out.setup = &setups::find_setup(name);
  } catch (const std::invalid_argument&) {
    std::vector<std::string_view> names;
    for (const setups::Setup& s : setups::setups()) {
      names.push_back(s.name);
    }
    throw io::InputError(path, file.line_of("setup"), "setup",
                         fmt::format("a set-up: one of {}", fmt::join(names, ", ")),
                         "'" + name + "'");
  }
  const std::vector<setups::CaseKey> keys = setups::all_keys(*out.setup);
  for (const auto& entry : root) {
    const std::string key = entry.first.Scalar();
    const bool known = std::any_of(keys.begin(), keys.end(),
                                   [&](const setups::CaseKey& k) { return k.key == key; });
    if (!known) {
      file.fail(entry.first, key, fmt::format("a key of set-up {} (dermadyn new {})", name, name),
                fmt::format("unknown key '{}'", key));
    }
  }
  for (const setups::CaseKey& k : keys) {
    const std::string key(k.key);
    if (!root[key]) {
      throw io::InputError(path, 1, key, fmt::format("this key ({})", setups::expected_text(k)),
                           "it missing");
    }
    const std::string text = scalar(file, root[key], key);
    auto parsed = setups::parse_value(k, text);
    if (const auto* expected = std::get_if<std::string>(&parsed)) {
      file.fail(root[key], key, *expected, "'" + text + "'");
    }
    out.values.set(key, std::get<setups::CaseValue>(parsed));
  }
  // A built-in set, or a material file relative to the case file.
  const auto resolve = [&](const std::string& key) {
    const std::string& name = out.values.text(key);
    std::string material_path = name;
    if (material_path.ends_with(".yaml") || material_path.ends_with(".yml")) {
      const std::filesystem::path p(material_path);
      if (p.is_relative()) {
        material_path = (std::filesystem::path(path).parent_path() / p).string();
      }
    }
    try {
      return io::resolve_material(material_path);
    } catch (const io::InputError& e) {
      if (e.file() == "--material") { // an unknown built-in: report it at the case's line
        throw io::InputError(path, file.line_of(key), key,
                             fmt::format("a built-in set ({}) or a .yaml file",
                                         fmt::join(material::builtin_names(), ", ")),
                             "'" + name + "'");
      }
      throw;
    }
  };
  out.material_name = out.values.text("material");
  out.common = setups::common_keys(out.values);
  material::Material law = resolve("material");
  for (const setups::CaseKey& k : keys) {
    if (k.kind == setups::KeyKind::material) {
      out.values.set_material(std::string(k.key), resolve(std::string(k.key)));
    }
  }
  if (stage == CaseStage::values) {
    return out;
  }
  // A model too large for the memory is refused at the key that sizes it, before the solver
  // allocates its state (and, inside the generators, before the mesh is allocated).
  const bool meshed = std::any_of(keys.begin(), keys.end(),
                                  [](const setups::CaseKey& k) { return k.key == "mesh_size_mm"; });
  const std::string size_key = meshed ? "mesh_size_mm" : "setup";
  try {
    out.run = out.setup->build(out.values, std::move(law));
    setups::check_controls(out.run.model);
    solver::check_memory(solver::estimate_run(out.run.model),
                         fmt::format("{} model", out.setup->name));
  } catch (const mesh::TooLarge& e) {
    throw io::InputError(path, file.line_of(size_key), size_key, mesh::TooLarge::expected(),
                         e.found());
  } catch (const material::InvalidParameter& e) {
    throw io::InputError(path, file.line_of(e.key()), e.key(), e.expected(), e.found());
  }
  return out;
}

std::string case_yaml(const setups::Setup& setup,
                      const std::vector<std::pair<std::string, std::string>>& overrides) {
  const std::vector<setups::CaseKey> keys = setups::all_keys(setup);
  std::vector<std::string> values;
  for (const setups::CaseKey& k : keys) {
    values.emplace_back(k.default_value);
  }
  for (const auto& override_pair : overrides) {
    const std::string& key = override_pair.first; // not a binding: clang 14 cannot capture one
    const std::string& text = override_pair.second;
    const auto it = std::find_if(keys.begin(), keys.end(),
                                 [&](const setups::CaseKey& k) { return k.key == key; });
    if (it == keys.end() || key == "setup") {
      throw io::InputError(
          "command line", 0, key,
          fmt::format("a key of set-up {} (see dermadyn new {})", setup.name, setup.name),
          fmt::format("unknown key '{}'", key));
    }
    auto parsed = setups::parse_value(*it, text);
    if (const auto* expected = std::get_if<std::string>(&parsed)) {
      throw io::InputError("command line", 0, key, *expected, "'" + text + "'");
    }
    values[static_cast<std::size_t>(it - keys.begin())] = text;
  }
  std::ostringstream out;
  out << fmt::format("# dermadyn case: {}\n# {}\n# Reproduces: {}\n# Run: dermadyn run FILE.yaml "
                     "--out DIR\n",
                     setup.name, setup.description, setup.reference);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const setups::CaseKey& k = keys[i];
    const std::string unit = k.unit == "-" ? "" : fmt::format(" [{}]", k.unit);
    out << fmt::format("{}: {}  # {}{}; {}\n", k.key, values[i], k.meaning, unit,
                       setups::expected_text(k));
  }
  return out.str();
}

} // namespace dermadyn::cases
