#include "validate/validate.hpp"

#include "io/material_file.hpp"
#include "material/material.hpp"
#include "validate/fe_experiments.hpp"
#include "validate/literature.hpp"
#include "validate/point_experiments.hpp"

#include <atomic>
#include <chrono>
#include <ctime>
#include <fmt/chrono.h>
#include <fmt/format.h>
#include <mutex>
#include <set>
#include <thread>

namespace dermadyn::validate {
namespace {

std::string utc_now() {
  return fmt::format("{:%Y-%m-%d %H:%M} UTC", fmt::gmtime(std::time(nullptr)));
}

/// A folder name for a material: its set name, or the file's stem.
std::string folder_name(const std::string& material) {
  const std::filesystem::path p(material);
  return p.has_extension() ? p.stem().string() : material;
}

/// Runs the tasks on `jobs` threads; the rows come back in task order whatever the timing.
std::vector<Row> run_tasks(const std::vector<Task>& tasks, int jobs, std::ostream& progress) {
  std::vector<std::vector<Row>> out(tasks.size());
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex lock;
  const auto work = [&] {
    for (std::size_t i = next++; i < tasks.size(); i = next++) {
      try {
        out[i] = tasks[i]();
      } catch (const std::exception& e) {
        Row r;
        r.experiment = "task " + std::to_string(i);
        r.verdict = Verdict::run_failed;
        r.note = e.what();
        out[i] = {r};
      }
      const std::lock_guard<std::mutex> g(lock);
      progress << fmt::format("validate: experiment {} done ({} of {})\n", i + 1, ++done,
                              tasks.size())
               << std::flush;
    }
  };
  std::vector<std::thread> threads;
  for (int j = 1; j < std::max(1, jobs); ++j) {
    threads.emplace_back(work);
  }
  work();
  for (std::thread& t : threads) {
    t.join();
  }
  std::vector<Row> rows;
  for (std::vector<Row>& r : out) {
    rows.insert(rows.end(), std::make_move_iterator(r.begin()), std::make_move_iterator(r.end()));
  }
  return rows;
}

} // namespace

std::vector<std::string> material_labels(const std::vector<std::string>& materials) {
  std::vector<std::string> labels;
  std::set<std::string> taken;
  for (const std::string& m : materials) {
    std::string label = folder_name(m);
    for (int k = 2; taken.contains(label); ++k) {
      label = fmt::format("{}-{}", folder_name(m), k);
    }
    taken.insert(label);
    labels.push_back(label);
  }
  return labels;
}

std::vector<std::string> resolve_materials(const ValidateOptions& o) {
  std::vector<std::string> names = o.materials;
  if (names.empty()) {
    names = o.quick ? std::vector<std::string>{"skin-average"}
                    : std::vector<std::string>{"skin-average", "skin-upper", "skin-lower"};
  }
  if (o.quick) {
    names.resize(1);
  }
  for (std::string& n : names) {
    const material::Material m = io::resolve_material(n); // throws naming the file or set
    if (std::holds_alternative<material::OgdenProny>(m)) {
      throw std::invalid_argument(fmt::format(
          "--material {}: expected a skin law (qlv-ogden-damage or linear-viscoelastic), found "
          "ogden-prony",
          n));
    }
    const std::filesystem::path p(n);
    if (p.has_extension()) {
      n = std::filesystem::absolute(p).lexically_normal().string();
    }
  }
  return names;
}

Scoreboard run_validation(const ValidateOptions& o, std::ostream& progress) {
  const auto t0 = std::chrono::steady_clock::now();
  Scoreboard board;
  board.date_utc = utc_now();
  board.version = "dermadyn 0.1.0";
  board.quick = o.quick;
  board.materials = resolve_materials(o);
  std::string muscle = o.muscle;
  if (!std::holds_alternative<material::OgdenProny>(io::resolve_material(muscle))) {
    throw std::invalid_argument(
        fmt::format("--muscle {}: expected an ogden-prony material", muscle));
  }
  if (std::filesystem::path(muscle).has_extension()) {
    muscle = std::filesystem::absolute(muscle).lexically_normal().string();
  }
  board.muscle = muscle;
  std::filesystem::create_directories(o.out);
  std::vector<Task> tasks;
  board.labels = material_labels(board.materials);
  for (std::size_t i = 0; i < board.materials.size(); ++i) {
    const std::string& name = board.materials[i];
    const std::string& label = board.labels[i];
    const std::filesystem::path dir = o.out / label;
    std::filesystem::create_directories(dir);
    const material::Material m = io::resolve_material(name);
    tasks.emplace_back([m, label, dir] {
      std::vector<Row> rows = tension_rows(m, label, dir);
      for (Row& r : relaxation_rows(m, label, dir)) {
        rows.push_back(std::move(r));
      }
      return rows;
    });
    for (Task& t : fe_tasks({name, label, muscle, dir, o.quick, o.threads})) {
      tasks.push_back(std::move(t));
    }
  }
  board.rows = run_tasks(tasks, o.jobs, progress);
  if (!o.study_dir.empty()) {
    try {
      for (Row& r : literature_rows(o.study_dir)) {
        board.rows.push_back(std::move(r));
      }
    } catch (const std::exception& e) {
      Row r;
      r.material = "study";
      r.experiment = "literature thresholds";
      r.verdict = Verdict::run_failed;
      r.note = e.what();
      board.rows.push_back(std::move(r));
    }
  }
  board.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_scoreboard(o.out, board);
  return board;
}

} // namespace dermadyn::validate
