#include "study/study_file.hpp"

#include "cases/case_file.hpp"
#include "io/yaml_reader.hpp"
#include "setups/setup.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <set>
#include <sstream>

namespace dermadyn::study {
namespace {

using KeyValues = std::vector<std::pair<std::string, std::string>>;

/// The finest threshold tolerance, as a share of the highest velocity: 1e-9 of 200 m/s is
/// 0.2 µm/s, far under any launcher's repeatability and far over a double's spacing.
constexpr double kFinestToleranceShare = 1e-9;

/// The most velocities a matrix may hold per configuration and mass: the source's ch. 8 study
/// has 30, a dense one a few hundred; a million only comes from a mistyped step.
constexpr double kMaxMatrixVelocities = 1e5;

const setups::Setup& impact_setup() {
  return setups::find_setup("sam-impact");
}

/// Keys the study sets per case, never a configuration.
bool set_by_study(std::string_view key) {
  return key == "setup" || key == "impactor_mass_g" || key == "velocity_m_s";
}

const setups::CaseKey* find_key(std::string_view key) {
  static const std::vector<setups::CaseKey> keys = setups::all_keys(impact_setup());
  const auto it = std::find_if(keys.begin(), keys.end(),
                               [&](const setups::CaseKey& k) { return k.key == key; });
  return it == keys.end() || set_by_study(key) ? nullptr : &*it;
}

/// Checks one sam-impact key and value; returns "expected ..." or "" when it is good.
std::pair<std::string, std::string> check_case_key(const std::string& key,
                                                   const std::string& text) {
  const setups::CaseKey* k = find_key(key);
  if (!k) {
    return {set_by_study(key) ? "a sam-impact key the study does not set itself (masses_g and "
                                "the velocity keys set the mass and velocity)"
                              : "a key of set-up sam-impact (dermadyn new sam-impact lists them)",
            fmt::format("'{}'", key)};
  }
  auto parsed = setups::parse_value(*k, text);
  if (const auto* expected = std::get_if<std::string>(&parsed)) {
    return {*expected, "'" + text + "'"};
  }
  return {};
}

/// A sam-impact key's text: the configuration's, else the study's `case` value, else the
/// set-up's default.
std::string value_of(const KeyValues& config, const KeyValues& common, std::string_view key) {
  for (const KeyValues* kv : {&config, &common}) {
    for (const auto& [k, value] : *kv) {
      if (k == key) {
        return value;
      }
    }
  }
  const setups::CaseKey* k = find_key(key);
  if (k == nullptr) {
    throw std::logic_error(
        fmt::format("study: {} is not a sam-impact key of a configuration", key));
  }
  return std::string(k->default_value);
}

double radius_of(const KeyValues& config, const KeyValues& common) {
  return std::stod(value_of(config, common, "impactor_radius_mm"));
}

/// Reads a map of sam-impact keys (the `case` map or a configuration).
KeyValues case_keys(const io::YamlFile& file, const YAML::Node& map, const std::string& where,
                    const std::filesystem::path& base) {
  KeyValues out;
  for (const auto& entry : map) {
    const std::string key = entry.first.Scalar();
    if (key == "name") {
      continue;
    }
    const std::string path = where + "." + key;
    if (!entry.second.IsScalar()) {
      file.fail(entry.second, path, "a single value", io::describe(entry.second));
    }
    std::string text = entry.second.Scalar();
    const auto [expected, found] = check_case_key(key, text);
    if (!expected.empty()) {
      file.fail(expected.starts_with("a key") || expected.starts_with("a sam") ? entry.first
                                                                               : entry.second,
                path, expected, found);
    }
    if (find_key(key)->kind == setups::KeyKind::material &&
        (text.ends_with(".yaml") || text.ends_with(".yml")) &&
        std::filesystem::path(text).is_relative()) {
      text = std::filesystem::absolute(base / text).lexically_normal().string();
    }
    out.emplace_back(key, text);
  }
  return out;
}

void check_positive(const io::YamlFile& file, const std::string& key, double v) {
  if (!(v > 0.0)) {
    file.fail(file.line_of(key), key, "a positive number", fmt::format("{}", v));
  }
}

Mode mode_of(const std::string& text, const std::function<void()>& fail) {
  if (text == "matrix") {
    return Mode::matrix;
  }
  if (text != "threshold") {
    fail();
  }
  return Mode::threshold;
}

SearchMethod search_of(const std::string& text, const std::function<void()>& fail) {
  if (text == "bisection") {
    return SearchMethod::bisection;
  }
  if (text != "secant") {
    fail();
  }
  return SearchMethod::secant;
}

} // namespace

StudyDefinition read_study(const std::string& path) {
  const io::YamlFile file(path);
  const io::YamlMap root = file.root();
  root.allow_only({"mode", "masses_g", "velocity_min_m_s", "velocity_max_m_s", "velocity_step_m_s",
                   "threshold_tolerance_m_s", "threshold_search", "case", "configurations"});
  StudyDefinition s;
  s.source = path;
  const std::string mode = root.text("mode");
  s.mode = mode_of(mode, [&] { root.fail("mode", "matrix or threshold", "'" + mode + "'"); });
  s.masses_g = root.numbers("masses_g");
  if (s.masses_g.empty()) {
    root.fail("masses_g", "at least one mass", "an empty list");
  }
  std::set<double> seen;
  for (std::size_t i = 0; i < s.masses_g.size(); ++i) {
    const std::string key = fmt::format("masses_g[{}]", i);
    check_positive(file, key, s.masses_g[i]);
    if (!seen.insert(s.masses_g[i]).second) {
      file.fail(file.line_of(key), key, "distinct masses", fmt::format("{} twice", s.masses_g[i]));
    }
  }
  for (const char* key :
       {"velocity_min_m_s", "velocity_max_m_s", "velocity_step_m_s", "threshold_tolerance_m_s"}) {
    check_positive(file, key, root.number(key));
  }
  s.velocity_min_m_s = root.number("velocity_min_m_s");
  s.velocity_max_m_s = root.number("velocity_max_m_s");
  s.velocity_step_m_s = root.number("velocity_step_m_s");
  s.tolerance_m_s = root.number("threshold_tolerance_m_s");
  if (root.has("threshold_search")) {
    const std::string method = root.text("threshold_search");
    s.search = search_of(
        method, [&] { root.fail("threshold_search", "secant or bisection", "'" + method + "'"); });
  }
  if (!(s.velocity_max_m_s > s.velocity_min_m_s)) {
    root.fail("velocity_max_m_s",
              fmt::format("more than velocity_min_m_s ({})", s.velocity_min_m_s),
              fmt::format("{}", s.velocity_max_m_s));
  }
  const double velocities =
      std::floor((s.velocity_max_m_s - s.velocity_min_m_s) / s.velocity_step_m_s) + 1.0;
  if (s.mode == Mode::matrix && velocities > kMaxMatrixVelocities) {
    root.fail("velocity_step_m_s",
              fmt::format("a step that gives at most {:g} velocities from {} to {} m/s",
                          kMaxMatrixVelocities, s.velocity_min_m_s, s.velocity_max_m_s),
              fmt::format("{:g} ({:g} velocities)", s.velocity_step_m_s, velocities));
  }
  // A bisection ends when its bracket is narrower than the tolerance; a tolerance under the
  // velocities' resolution would ask for ever finer brackets that are no longer impacts anyone
  // can set (and, below a double's spacing, for the same velocity again).
  const double finest = kFinestToleranceShare * s.velocity_max_m_s;
  if (s.tolerance_m_s < finest) {
    root.fail(
        "threshold_tolerance_m_s",
        fmt::format("at least {:g} m/s ({:g} of velocity_max_m_s)", finest, kFinestToleranceShare),
        fmt::format("{:g}", s.tolerance_m_s));
  }
  const std::filesystem::path base = std::filesystem::path(path).parent_path();
  if (root.has("case")) {
    const YAML::Node node = file.document()["case"];
    if (!node.IsMap()) {
      file.fail(node, "case", "a map of sam-impact keys", io::describe(node));
    }
    s.case_keys = case_keys(file, node, "case", base);
  }
  const YAML::Node list = file.document()["configurations"];
  if (!list || !list.IsSequence() || list.size() == 0) {
    file.fail(list ? file.line_of("configurations") : 1, "configurations",
              "a list of configurations, each a map with a name and sam-impact keys",
              list ? io::describe(list) : "it missing");
  }
  std::set<std::string> names;
  std::size_t i = 0;
  for (const YAML::Node& c : list) {
    const std::string where = fmt::format("configurations[{}]", i);
    if (!c.IsMap()) {
      file.fail(c, where, "a map with a name and sam-impact keys", io::describe(c));
    }
    const YAML::Node name = c["name"];
    const std::string n = name && name.IsScalar() ? name.Scalar() : "";
    const bool good = !n.empty() && std::all_of(n.begin(), n.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
    });
    if (!good) {
      file.fail(name ? name : c, where + ".name",
                "a name of letters, digits, '-' and '_' (it names the case folders)",
                name ? io::describe(name) : "it missing");
    }
    if (!names.insert(n).second) {
      file.fail(name, where + ".name", "a name no other configuration has", "'" + n + "' again");
    }
    KeyValues keys = case_keys(file, c, where, base);
    const double radius = radius_of(keys, s.case_keys);
    s.configurations.push_back({n, std::move(keys), radius, file.line_of(where)});
    ++i;
  }
  return s;
}

std::string configuration_value(const StudyDefinition& study, int configuration,
                                std::string_view key) {
  return value_of(study.configurations.at(std::size_t(configuration)).case_keys, study.case_keys,
                  key);
}

std::string case_file_text(const StudyDefinition& study, const CaseSpec& c) {
  KeyValues overrides = study.case_keys;
  const Configuration& config = study.configurations.at(std::size_t(c.configuration));
  overrides.insert(overrides.end(), config.case_keys.begin(), config.case_keys.end());
  overrides.emplace_back("impactor_mass_g", fmt::format("{}", c.mass_g));
  overrides.emplace_back("velocity_m_s", fmt::format("{}", c.velocity_m_s));
  return cases::case_yaml(impact_setup(), overrides);
}

namespace {

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string part; std::getline(in, part, ',');) {
    out.push_back(part);
  }
  return out;
}

std::string numbers_text(const std::vector<std::string>& parts) {
  for (const std::string& p : parts) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), v);
    if (ec != std::errc() || ptr != p.data() + p.size() || !(v > 0.0)) {
      throw io::InputError("command line", 0, "masses_g", "comma-separated positive masses",
                           "'" + p + "'");
    }
  }
  return fmt::format("[{}]", fmt::join(parts, ", "));
}

} // namespace

std::string study_yaml(const KeyValues& assignments) {
  std::vector<std::string> configs = {"baseline"};
  std::string mode = "threshold";
  std::string method = "secant";
  std::string masses = fmt::format("[{}]", fmt::join(source_masses_g(), ", "));
  std::map<std::string, std::string> numbers = {{"velocity_min_m_s", "5"},
                                                {"velocity_max_m_s", "150"},
                                                {"velocity_step_m_s", "5"},
                                                {"threshold_tolerance_m_s", "1"}};
  KeyValues common = study_case_defaults();
  for (const auto& assignment : assignments) {
    const std::string& key = assignment.first; // not a binding: clang 14 cannot capture one
    const std::string& value = assignment.second;
    if (key == "configurations") {
      configs = value == "all" ? builtin_configuration_names() : split(value);
      for (const std::string& c : configs) {
        try {
          (void)builtin_configuration(c);
        } catch (const std::invalid_argument& e) {
          throw io::InputError("command line", 0, key, e.what(), "'" + c + "'");
        }
      }
    } else if (key == "mode") {
      mode_of(value, [&] {
        throw io::InputError("command line", 0, key, "matrix or threshold", "'" + value + "'");
      });
      mode = value;
    } else if (key == "threshold_search") {
      search_of(value, [&] {
        throw io::InputError("command line", 0, key, "secant or bisection", "'" + value + "'");
      });
      method = value;
    } else if (key == "masses_g") {
      masses = numbers_text(split(value));
    } else if (numbers.count(key)) {
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
      if (ec != std::errc() || ptr != value.data() + value.size() || !(v > 0.0)) {
        throw io::InputError("command line", 0, key, "a positive number", "'" + value + "'");
      }
      numbers[key] = value;
    } else {
      const auto [expected, found] = check_case_key(key, value);
      if (!expected.empty()) {
        throw io::InputError("command line", 0, key,
                             "a study key (configurations, mode, masses_g, velocity_min_m_s, "
                             "velocity_max_m_s, velocity_step_m_s, threshold_tolerance_m_s, "
                             "threshold_search) or " +
                                 expected,
                             found);
      }
      std::erase_if(common, [&](const auto& kv) { return kv.first == key; });
      common.emplace_back(key, value);
    }
  }
  std::ostringstream out;
  out << "# dermadyn impact study (source ch. 8): configurations x masses x velocities.\n"
         "# Run: dermadyn study FILE.yaml --out DIR   (mpirun -np N dermadyn study ... on a "
         "cluster)\n"
         "# Report: dermadyn report DIR\n";
  out << fmt::format("mode: {}  # matrix: every mass x velocity; threshold: per mass, a search on "
                     "velocity between the bounds\n",
                     mode);
  out << fmt::format("masses_g: {}  # impactor masses [g]\n", masses);
  out << fmt::format("velocity_min_m_s: {}  # lowest velocity, and lower bound of the search "
                     "[m/s]\n",
                     numbers["velocity_min_m_s"]);
  out << fmt::format("velocity_max_m_s: {}  # highest velocity, and upper bound of the search "
                     "[m/s]\n",
                     numbers["velocity_max_m_s"]);
  out << fmt::format("velocity_step_m_s: {}  # matrix velocity step [m/s]\n",
                     numbers["velocity_step_m_s"]);
  out << fmt::format("threshold_tolerance_m_s: {}  # threshold mode: the search stops when the "
                     "bracket is this narrow [m/s]\n",
                     numbers["threshold_tolerance_m_s"]);
  out << fmt::format("threshold_search: {}  # threshold mode: bisection (the bracket's midpoint) "
                     "or secant (aims at an estimate from the runs' damage and impact energy: "
                     "fewer runs for heavy, slow impactors)\n",
                     method);
  out << "case:  # sam-impact keys for every configuration (dermadyn new sam-impact lists them)\n";
  for (const auto& [key, value] : common) {
    const setups::CaseKey* k = find_key(key);
    const std::string unit = k->unit == "-" ? "" : fmt::format(" [{}]", k->unit);
    out << fmt::format("  {}: {}  # {}{}\n", key, value, k->meaning, unit);
  }
  out << "configurations:  # name, then the sam-impact keys that differ from case:\n";
  for (const std::string& name : configs) {
    const Configuration c = builtin_configuration(name);
    out << fmt::format("  - name: {}\n", c.name);
    for (const auto& [key, value] : c.case_keys) {
      out << fmt::format("    {}: {}\n", key, value);
    }
  }
  return out.str();
}

} // namespace dermadyn::study
