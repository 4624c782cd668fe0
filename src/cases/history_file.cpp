#include "cases/history_file.hpp"

#include "io/output_file.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <set>

namespace dermadyn::cases {
namespace {

std::vector<std::string> reaction_columns(const solver::Model& m) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& set, const std::string& kind) {
    for (const char axis : {'x', 'y', 'z'}) {
      names.push_back(fmt::format("reaction_{}_{}_{}_N", kind, set, axis));
    }
  };
  for (const solver::FixedBc& bc : m.fixed) {
    add(bc.node_set, "fixed");
  }
  for (const solver::VelocityBc& bc : m.velocities) {
    add(bc.node_set, "velocity");
  }
  for (const solver::DisplacementBc& bc : m.displacements) {
    add(bc.node_set, "displacement");
  }
  return names;
}

/// Per rigid body: displacement, velocity and the contact force on it; per contact pair the
/// force on its body (LS-DYNA's RCFORC).
std::vector<std::string> body_columns(const solver::Model& m) {
  std::vector<std::string> names;
  for (const solver::RigidBody& b : m.bodies) {
    for (const char* quantity : {"u_{}_mm", "v_{}_mm_per_ms", "force_{}_N"}) {
      for (const char axis : {'x', 'y', 'z'}) {
        names.push_back(b.name + "_" + fmt::format(fmt::runtime(quantity), axis));
      }
    }
  }
  for (const solver::Contact& c : m.contacts) {
    const std::string& body = m.bodies[static_cast<std::size_t>(c.body)].name;
    for (const char axis : {'x', 'y', 'z'}) {
      names.push_back(fmt::format("contact_{}_{}_{}_N", c.node_set, body, axis));
    }
    names.push_back(fmt::format("contact_{}_{}_nodes", c.node_set, body));
  }
  return names;
}

} // namespace

HistoryFile::HistoryFile(io::RunFolder& folder, const solver::Model& model,
                         const std::vector<std::string>& probe_columns)
    : path_(folder.dir() / "history.csv") {
  folder.record("history.csv");
  out_.open(path_);
  io::check_written(out_, path_);
  std::vector<std::string> names = {"time_ms",         "time_step_ms",     "cycle",
                                    "kinetic_mJ",      "internal_mJ",      "hourglass_mJ",
                                    "bulk_viscous_mJ", "external_work_mJ", "eroded_mJ",
                                    "contact_mJ",      "friction_mJ",      "energy_balance_error",
                                    "eroded_elements", "max_damage"};
  for (const std::vector<std::string>& more : {reaction_columns(model), body_columns(model)}) {
    names.insert(names.end(), more.begin(), more.end());
  }
  // Every name once (pandas and MATLAB's readtable refuse repeats).
  std::set<std::string> written(names.begin(), names.end());
  for (const std::string& c : probe_columns) {
    probe_written_.push_back(written.insert(c).second);
    if (probe_written_.back()) {
      names.push_back(c);
    }
  }
  out_ << fmt::format("{}\n", fmt::join(names, ","));
}

void HistoryFile::write(const solver::HistoryRow& row, const std::vector<double>& probe) {
  const solver::Energy& e = row.energy;
  out_ << fmt::format("{:.9g},{:.6g},{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                      "{:.3g},{},{:.6g}",
                      row.time_ms, row.time_step_ms, row.cycle, e.kinetic, e.internal, e.hourglass,
                      e.bulk_viscous, e.external_work, e.eroded, e.contact, e.friction,
                      e.balance_error(), row.eroded_elements, row.max_damage);
  const auto vec = [&](const tensor::Vec3& r) {
    out_ << fmt::format(",{:.9g},{:.9g},{:.9g}", r(0), r(1), r(2));
  };
  for (const tensor::Vec3& r : row.reaction_N) {
    vec(r);
  }
  for (const solver::HistoryRow::Body& b : row.bodies) {
    vec(b.displacement_mm);
    vec(b.velocity_mm_per_ms);
    vec(b.contact_force_N);
  }
  for (std::size_t p = 0; p < row.contact_force_N.size(); ++p) {
    vec(row.contact_force_N[p]);
    out_ << ',' << row.contact_nodes[p];
  }
  for (std::size_t i = 0; i < probe.size(); ++i) {
    if (probe_written_[i]) {
      out_ << fmt::format(",{:.9g}", probe[i]);
    }
  }
  out_ << '\n';
  io::check_written(out_, path_); // flushed: a log read while it grows, or kept on a crash
}

} // namespace dermadyn::cases
