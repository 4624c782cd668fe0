#include "solver/explicit_solver.hpp"

#include "material/law_lanes.hpp"
#include "solver/element_physics.hpp"
#include "tensor/fast_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <omp.h>
#include <stdexcept>

namespace dermadyn::solver {
namespace {

/// True when a law of the model has a material normal (the transversely isotropic skin).
bool needs_normals(const Model& model) {
  return std::any_of(model.materials.begin(), model.materials.end(), [](const auto& m) {
    return material::normal_offset(m) != material::kNoNormal;
  });
}

/// Refuses a formulation block name that is not a block of the mesh.
void check_formulation_blocks(const Model& model) {
  const mesh::Mesh& m = model.mesh;
  for (const std::string& name : model.controls.formulation_blocks) {
    if (std::none_of(m.blocks.begin(), m.blocks.end(),
                     [&](const mesh::ElementBlock& b) { return b.name == name; })) {
      std::vector<std::string> names;
      for (const mesh::ElementBlock& b : m.blocks) {
        names.push_back(b.name);
      }
      throw std::invalid_argument(
          fmt::format("element formulation blocks: expected one of {}, found '{}'",
                      fmt::join(names, ", "), name));
    }
  }
}

/// The model's given material normals (one for every element, or one each), unit and checked.
std::vector<tensor::Vec3> given_normals(const Model& model) {
  const auto ne = static_cast<std::size_t>(model.mesh.element_count());
  const bool uniform = model.material_normals.size() == 1;
  if (!uniform && model.material_normals.size() != ne) {
    throw std::invalid_argument(fmt::format("material normals: expected one, or one per "
                                            "element ({}), found {}",
                                            ne, model.material_normals.size()));
  }
  std::vector<tensor::Vec3> unit;
  for (std::size_t e = 0; e < ne; ++e) {
    const tensor::Vec3& n = model.material_normals[uniform ? 0 : e];
    if (!(n.allFinite() && n.norm() > 0.0)) {
      throw std::invalid_argument(
          fmt::format("material normal{}: expected a finite nonzero vector, found ({}, {}, {})",
                      uniform ? "" : fmt::format(" of element {}", e + 1), n(0), n(1), n(2)));
    }
    unit.push_back(n.normalized());
  }
  return unit;
}

} // namespace

namespace {

using tensor::Mat3;
using tensor::Vec3;

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Loops shorter than this run on one thread: below it the fork-join costs more than it saves.
constexpr std::ptrdiff_t kParallelMinimum = 512;

/// Terms per chunk of a deterministic parallel sum.
constexpr std::ptrdiff_t kSumChunk = 2048;

/// sum_{i < count} of N-component terms: `add(i, sum)` adds term i. Each fixed chunk of
/// kSumChunk terms is summed in index order, then the chunk sums in chunk order, so the bits
/// do not depend on the thread count. `add` may also write entries of its own index.
template <std::size_t N, class Add>
std::array<double, N> chunked_sum(std::ptrdiff_t count, const Add& add) {
  const std::ptrdiff_t chunks = (count + kSumChunk - 1) / kSumChunk;
  std::vector<std::array<double, N>> partial(static_cast<std::size_t>(chunks));
#pragma omp parallel for schedule(static) if (count >= kParallelMinimum)
  for (std::ptrdiff_t k = 0; k < chunks; ++k) {
    std::array<double, N> sum{};
    for (std::ptrdiff_t i = k * kSumChunk; i < std::min(count, (k + 1) * kSumChunk); ++i) {
      add(static_cast<std::size_t>(i), sum);
    }
    partial[static_cast<std::size_t>(k)] = sum;
  }
  std::array<double, N> total{};
  for (const std::array<double, N>& p : partial) {
    for (std::size_t c = 0; c < N; ++c) {
      total[c] += p[c];
    }
  }
  return total;
}

} // namespace

double Energy::scale() const {
  return std::max({std::abs(kinetic), std::abs(internal), std::abs(hourglass),
                   std::abs(bulk_viscous), std::abs(external_work), std::abs(eroded),
                   std::abs(contact), std::abs(friction), 1.0e-30});
}

double Energy::balance_error() const {
  return std::abs(kinetic + internal + hourglass + bulk_viscous + eroded + contact + friction -
                  external_work) /
         scale();
}

ExplicitSolver::ExplicitSolver(Model model) : model_(std::move(model)) {
  model_.mesh.validate();
  check_formulation_blocks(model_);
  list_elements();
  start_nodes();
  bodies_ = RigidBodies(model_);
  start_elements();
  reference_geometry();
  start_states();
  build_incidence();
  conditions_ = BoundaryConditions(model_);
}

void ExplicitSolver::list_elements() {
  const mesh::Mesh& m = model_.mesh;
  for (std::size_t b = 0; b < m.blocks.size(); ++b) {
    const mesh::ElementBlock& block = m.blocks[b];
    if (block.material < 0 || block.material >= static_cast<int>(model_.materials.size())) {
      throw std::invalid_argument(fmt::format("block {}: material index {} out of range [0, {})",
                                              block.name, block.material, model_.materials.size()));
    }
    for (const mesh::Hex8& e : block.elements) {
      elements_.push_back({static_cast<int>(b), block.material, e});
    }
  }
  for (const std::size_t e : model_.controls.one_point_elements) {
    if (e >= elements_.size()) {
      throw std::invalid_argument(fmt::format(
          "one-point elements: expected element indices below {}, found {}", elements_.size(), e));
    }
  }
}

void ExplicitSolver::start_nodes() {
  const mesh::Mesh& m = model_.mesh;
  const auto nodes = static_cast<std::size_t>(m.node_count());
  x_ = m.coordinates_mm;
  u_.assign(nodes, Vec3::Zero());
  v_.assign(nodes, Vec3::Zero());
  mass_.assign(nodes, 0.0);
  force_.assign(nodes, Vec3::Zero());
  reaction_.assign(nodes, Vec3::Zero());
  for (const InitialVelocity& iv : model_.initial_velocities) {
    for (const int n : m.node_set(iv.node_set).nodes) {
      v_[static_cast<std::size_t>(n)] = iv.velocity_mm_per_ms;
    }
  }
}

void ExplicitSolver::start_elements() {
  const std::size_t ne = elements_.size();
  element_force_.resize(ne);
  element_hourglass_power_.assign(ne, 0.0);
  element_hourglass_energy_.assign(ne, 0.0);
  element_bulk_power_.assign(ne, 0.0);
  element_energy_.assign(ne, 0.0);
  hourglass_stress_.assign(ne, {});
  stress_.assign(ne, Mat3::Zero());
  damage_.assign(ne, 0.0);
  max_stretch_.assign(ne, 1.0);
  eroded_.assign(ne, 0);
}

void ExplicitSolver::reference_geometry() {
  // Reference gradients, lumped mass (an eighth of the element mass per node), the Gauss
  // points of the selective elements, and the layer normals when a law needs a normal and the
  // model gives none.
  const mesh::Mesh& m = model_.mesh;
  const Controls& controls = model_.controls;
  std::vector<bool> one_point(elements_.size(), false);
  for (const std::size_t e : controls.one_point_elements) {
    one_point[e] = true;
  }
  const bool layer_normals = needs_normals(model_) && model_.material_normals.empty();
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const material::Material& mat =
        model_.materials[static_cast<std::size_t>(elements_[e].material)];
    const std::string& block = m.blocks[static_cast<std::size_t>(elements_[e].block)].name;
    Nodes8 x;
    for (std::size_t a = 0; a < 8; ++a) {
      x[a] = x_[static_cast<std::size_t>(elements_[e].nodes[a])];
    }
    reference_.push_back(hex8_gradient(x));
    if (layer_normals) {
      const Vec3 n = layer_normal(x);
      if (n == Vec3::Zero()) {
        throw std::invalid_argument(
            fmt::format("element {} (block {}): expected a hex8 whose mid-surface has a normal "
                        "(for the skin's material normal), found parallel tangents",
                        e + 1, block));
      }
      normals_.push_back(n.normalized());
    }
    density_.push_back(material::density_g_per_mm3(mat));
    erosion_stretch_.push_back(material::erosion_stretch(mat, std::cbrt(reference_[e].volume_mm3)));
    for (const int n : elements_[e].nodes) {
      mass_[static_cast<std::size_t>(n)] += 0.125 * density_[e] * reference_[e].volume_mm3;
    }
    if (controls.selective(block) && !one_point[e]) {
      add_quadrature(e, x, block);
    }
  }
}

void ExplicitSolver::add_quadrature(std::size_t e, const Nodes8& x, const std::string& block) {
  elements_[e].quadrature = static_cast<int>(quadrature_.size());
  quadrature_.push_back(hex8_quadrature(x));
  LaneQuadrature& lanes = quadrature_lanes_.emplace_back();
  for (std::size_t p = 0; p < 8; ++p) {
    for (std::size_t a = 0; a < 8; ++a) {
      for (std::size_t j = 0; j < 3; ++j) {
        lanes.dN_dX[a][j][p] = quadrature_.back().dN_dX[p][a](static_cast<int>(j));
      }
    }
    lanes.volume_mm3[p] = quadrature_.back().volume_mm3[p];
  }
  for (const double w : quadrature_.back().volume_mm3) {
    if (!(w > 0.0)) {
      throw std::invalid_argument(fmt::format(
          "element {} (block {}): inverted at a Gauss point of the reference mesh", e, block));
    }
  }
}

void ExplicitSolver::start_states() {
  std::vector<ElementStates::Element> layout;
  for (const ElementRef& e : elements_) {
    const material::Material& law = model_.materials[static_cast<std::size_t>(e.material)];
    layout.push_back({material::state_layout(law).size(), e.quadrature >= 0 ? 8 : 1, e.block,
                      material::has_lanes(law)});
  }
  states_ = ElementStates(layout, model_.controls.packed_elements);
  if (needs_normals(model_) && !model_.material_normals.empty()) {
    normals_ = given_normals(model_);
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    const material::Material& law =
        model_.materials[static_cast<std::size_t>(elements_[e].material)];
    const auto& state = material::state_layout(law);
    std::vector<double> initial(state.size());
    state.initialise(initial);
    if (const std::size_t at = material::normal_offset(law); at != material::kNoNormal) {
      std::copy_n(normals_[e].data(), 3, initial.begin() + static_cast<std::ptrdiff_t>(at));
    }
    for (int p = 0; p < (elements_[e].quadrature >= 0 ? 8 : 1); ++p) {
      states_.set(states_.old_states(), e, p, initial);
    }
  }
  states_.start();
}

void ExplicitSolver::build_incidence() {
  // Node-to-element incidence in element order: the fixed order of the force gather.
  const int nodes = model_.mesh.node_count();
  std::vector<int> count(static_cast<std::size_t>(nodes) + 1, 0);
  for (const ElementRef& e : elements_) {
    for (const int n : e.nodes) {
      ++count[static_cast<std::size_t>(n) + 1];
    }
  }
  for (int n = 0; n < nodes; ++n) {
    count[static_cast<std::size_t>(n) + 1] += count[static_cast<std::size_t>(n)];
  }
  incidence_start_ = count;
  incidence_.resize(static_cast<std::size_t>(count.back()));
  std::vector<int> fill(count.begin(), count.end() - 1);
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    for (int a = 0; a < 8; ++a) {
      const auto n = static_cast<std::size_t>(elements_[e].nodes[static_cast<std::size_t>(a)]);
      incidence_[static_cast<std::size_t>(fill[n]++)] = {static_cast<int>(e), a};
    }
  }
}

double ExplicitSolver::element_forces(double material_dt_ms) {
  const auto count = static_cast<std::ptrdiff_t>(elements_.size());
  double stable = kInf;
  std::ptrdiff_t first_bad = count;
  std::string message;
  step_factors_.clear();
  for (const material::Material& m : model_.materials) {
    step_factors_.push_back(material::step_factors(m, material_dt_ms));
  }
  // Every element writes only its own entries; the lowest failing element is reported. The
  // work items are fixed at construction, so each element's arithmetic is the same on any
  // number of threads. Each thread takes one contiguous run of items of about equal cost: the
  // nodes of its elements are then mostly those the static node loops give it, so positions,
  // velocities and element forces stay in its own cache.
  long packed = 0;
#pragma omp parallel reduction(min : stable) reduction(+ : packed) if (count >= kParallelMinimum)
  for (std::size_t i = states_.work_begin(omp_get_thread_num(), omp_get_num_threads()),
                   end = states_.work_begin(omp_get_thread_num() + 1, omp_get_num_threads());
       i < end; ++i) {
    const ElementStates::WorkItem& item = states_.work()[i];
    double item_stable = kInf;
    if (item.packed && packed_forces(item.first, material_dt_ms, item_stable)) {
      stable = std::min(stable, item_stable);
      packed += static_cast<long>(tensor::kLanes);
      continue;
    }
    const std::size_t last = item.first + (item.packed ? tensor::kLanes : 1);
    for (std::size_t e = item.first; e < last; ++e) {
      double element_stable = kInf;
      std::optional<std::string> error = element_force(e, material_dt_ms, element_stable, packed);
      if (error) {
#pragma omp critical(dermadyn_element_error)
        if (static_cast<std::ptrdiff_t>(e) < first_bad) {
          first_bad = static_cast<std::ptrdiff_t>(e);
          message = std::move(*error);
        }
      }
      stable = std::min(stable, element_stable);
    }
  }
  packed_element_cycles_ += packed;
  if (first_bad < count) {
    failure_ = message;
    return 0.0;
  }
  // Energy of the elements that eroded in this cycle, summed in element order.
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    if (eroded_[e] == 2) {
      eroded_[e] = 1;
      energy_.eroded += element_energy_[e];
      first_eroded_ = first_eroded_ < 0 ? static_cast<long>(e) : first_eroded_;
    }
  }
  return stable;
}

std::vector<double> ExplicitSolver::point_state(std::size_t e, int point) const {
  const material::Material& mat =
      model_.materials[static_cast<std::size_t>(elements_.at(e).material)];
  if (point < 0 || point >= (elements_[e].quadrature >= 0 ? 8 : 1)) {
    throw std::out_of_range(fmt::format("element {} has no point {}", e, point));
  }
  std::vector<double> out(material::state_layout(mat).size());
  states_.get(states_.old_states(), e, elements_[e].quadrature >= 0 ? point : -1, out);
  return out;
}

std::optional<std::string> ExplicitSolver::law_update(std::size_t e, int point, const Mat3& F,
                                                      material::Response& r) {
  const ElementRef& ref = elements_[e];
  const material::Material& mat = model_.materials[static_cast<std::size_t>(ref.material)];
  const std::size_t size = material::state_layout(mat).size();
  // Formatted only on an error: this runs for every element (point) every cycle.
  const auto where = [&] {
    return point < 0 ? fmt::format("element {}", e) : fmt::format("element {} point {}", e, point);
  };
  try {
    const material::StepFactors& factors = step_factors_[static_cast<std::size_t>(ref.material)];
    if (states_.storage(e) == ElementStates::Storage::own) {
      const std::size_t offset = states_.own_offset(e, point, size);
      r = material::update(mat, F, factors,
                           std::span<const double>(states_.old_states()).subspan(offset, size),
                           std::span<double>(states_.new_states()).subspan(offset, size));
    } else { // a lane of an interleaved group: through copies (the packed law's fallback)
      thread_local std::vector<double> old_state;
      thread_local std::vector<double> new_state;
      old_state.resize(size);
      new_state.resize(size);
      states_.get(states_.old_states(), e, point, old_state);
      states_.get(states_.new_states(), e, point, new_state);
      r = material::update(mat, F, factors, old_state, new_state);
      states_.set(states_.new_states(), e, point, new_state);
    }
  } catch (const std::domain_error& err) {
    return fmt::format("{}: {} at t = {:.6g} ms", where(), err.what(), t_);
  }
  if (!r.cauchy_MPa.allFinite()) {
    return fmt::format("{}: non-finite stress at t = {:.6g} ms; hint: the time step may be too "
                       "large for this material",
                       where(), t_);
  }
  return std::nullopt;
}

std::optional<std::string> ExplicitSolver::one_point_stress(std::size_t e, const Nodes8& x,
                                                            const Hex8Gradient& g,
                                                            StressForces& out) {
  material::Response r;
  if (std::optional<std::string> error =
          law_update(e, -1, deformation_gradient(x, reference_[e]), r)) {
    return error;
  }
  for (std::size_t a = 0; a < 8; ++a) {
    out.force[a] = r.cauchy_MPa * g.b[a];
  }
  out.cauchy_MPa = r.cauchy_MPa;
  out.damage = r.damage;
  out.max_stretch = r.max_stretch;
  out.failed = r.failed;
  out.wave_speed_mm_per_ms = r.wave_speed_mm_per_ms;
  out.hourglass_wave_speed_mm_per_ms = r.hourglass_wave_speed_mm_per_ms;
  return std::nullopt;
}

std::optional<std::string> ExplicitSolver::selective_stress(std::size_t e, const Nodes8& x,
                                                            const Hex8Gradient& g,
                                                            StressForces& out) {
  if (states_.storage(e) == ElementStates::Storage::point_lanes && packed_selective(e, x, g, out)) {
    return std::nullopt;
  }
  const ElementRef& ref = elements_[e];
  const Hex8Quadrature& quadrature = quadrature_[static_cast<std::size_t>(ref.quadrature)];
  // F-bar (hex8.hpp, selective_forces): each point keeps its isochoric part and takes the
  // element's mean dilatation J_bar = V / V0.
  const double j_bar = g.volume_mm3 / reference_[e].volume_mm3;
  const std::array<Mat3, 8> F = point_deformation_gradients(x, quadrature);
  std::array<Mat3, 8> cauchy;
  out.cauchy_MPa = Mat3::Zero();
  out.damage = 0.0;
  out.max_stretch = 0.0;
  out.failed = false;
  out.wave_speed_mm_per_ms = 0.0;
  out.hourglass_wave_speed_mm_per_ms = 0.0;
  std::array<Mat3, 8> F_bar;
  for (std::size_t p = 0; p < 8; ++p) {
    const double J = F[p].determinant();
    if (!(J > 0.0)) {
      return fmt::format("element {} (block {}) inverted at Gauss point {} (det F {:.3g}) at "
                         "t = {:.6g} ms; hint: refine the mesh or lower the time-step safety "
                         "factor",
                         e, model_.mesh.blocks[static_cast<std::size_t>(ref.block)].name, p, J, t_);
    }
    F_bar[p] = tensor::fast_cbrt(j_bar / J) * F[p];
  }
  out.packed = false;
  for (std::size_t p = 0; p < 8; ++p) {
    material::Response r;
    if (std::optional<std::string> error = law_update(e, static_cast<int>(p), F_bar[p], r)) {
      return error;
    }
    cauchy[p] = r.cauchy_MPa;
    out.damage = std::max(out.damage, r.damage);
    out.max_stretch = std::max(out.max_stretch, r.max_stretch);
    out.failed = out.failed || r.failed;
    out.wave_speed_mm_per_ms = std::max(out.wave_speed_mm_per_ms, r.wave_speed_mm_per_ms);
  }
  for (std::size_t p = 0; p < 8; ++p) {
    out.cauchy_MPa += quadrature.volume_mm3[p] * cauchy[p];
  }
  out.cauchy_MPa /= reference_[e].volume_mm3;
  out.force = selective_forces(F, cauchy, quadrature, g, j_bar);
  return std::nullopt;
}

std::optional<std::string> ExplicitSolver::element_force(std::size_t e, double material_dt_ms,
                                                         double& stable, long& packed) {
  const Controls& c = model_.controls;
  element_hourglass_power_[e] = 0.0;
  element_bulk_power_[e] = 0.0;
  if (eroded_[e] != 0) {
    return std::nullopt;
  }
  const ElementRef& ref = elements_[e];
  Nodes8 x;
  Nodes8 v;
  for (std::size_t a = 0; a < 8; ++a) {
    x[a] = x_[static_cast<std::size_t>(ref.nodes[a])];
    v[a] = v_[static_cast<std::size_t>(ref.nodes[a])];
  }
  const Hex8Gradient g = hex8_gradient(x);
  if (!(g.volume_mm3 > 0.0)) {
    return fmt::format("element {} (block {}) inverted (volume {:.3g} mm^3) at t = {:.6g} ms; "
                       "hint: refine the mesh, raise the hourglass coefficient or lower the "
                       "time-step safety factor",
                       e, model_.mesh.blocks[static_cast<std::size_t>(ref.block)].name,
                       g.volume_mm3, t_);
  }
  StressForces r;
  if (std::optional<std::string> error =
          ref.quadrature >= 0 ? selective_stress(e, x, g, r) : one_point_stress(e, x, g, r)) {
    return error;
  }
  packed += r.packed ? 1 : 0;
  // Linear + quadratic bulk viscosity on compression (LS-DYNA theory manual, section 18).
  double divergence = 0.0;
  for (std::size_t a = 0; a < 8; ++a) {
    divergence += v[a].dot(g.b[a]);
  }
  divergence /= g.volume_mm3;
  double bb = 0.0;
  for (const Vec3& b : g.b) {
    bb += b.squaredNorm();
  }
  const double wave = r.wave_speed_mm_per_ms;
  const bool compressing = compressing_beyond_rest(divergence, wave, g.volume_mm3, bb);
  const double length = compressing ? characteristic_length(x, g.volume_mm3) : 0.0;
  const double rho = density_[e] * reference_[e].volume_mm3 / g.volume_mm3;
  const BulkViscosity bulk = bulk_viscosity(compressing, rho, length, divergence, wave,
                                            c.bulk_viscosity_linear, c.bulk_viscosity_quadratic);
  const double q = bulk.q;
  // Forces accumulate in registers and are stored once (the element's entries alias).
  std::array<Vec3, 8> force;
  double stress_power = 0.0;
  for (std::size_t a = 0; a < 8; ++a) {
    stress_power += v[a].dot(r.force[a]);
    force[a] = r.force[a] - q * g.b[a];
  }
  element_bulk_power_[e] = q * -divergence * g.volume_mm3;

  // Flanagan-Belytschko hourglass control on the modal velocities q_alpha = v . gamma_alpha
  // (the fully integrated element has no hourglass modes).
  if (ref.quadrature < 0) {
    const std::array<Nodal8, 4> gamma = hourglass_shapes(x, g);
    const bool viscous_form = c.hourglass_form == HourglassForm::viscous;
    const double coefficient = hourglass_coefficient(
        viscous_form, c.hourglass_coefficient, rho, r.hourglass_wave_speed_mm_per_ms, wave,
        std::cbrt(g.volume_mm3 * g.volume_mm3), bb, g.volume_mm3, material_dt_ms);
    double hourglass_power = 0.0;
    for (std::size_t m = 0; m < 4; ++m) {
      Vec3 modal = Vec3::Zero();
      for (std::size_t a = 0; a < 8; ++a) {
        modal += gamma[m][a] * v[a];
      }
      Vec3 resisting;
      if (viscous_form) {
        resisting = coefficient * modal;
      } else {
        for (int d = 0; d < 3; ++d) {
          double& h = hourglass_stress_[e][3 * m + static_cast<std::size_t>(d)];
          h += coefficient * modal(d);
          resisting(d) = h;
        }
      }
      // sum_a v_a . gamma_a resisting = modal . resisting
      hourglass_power += modal.dot(resisting);
      for (std::size_t a = 0; a < 8; ++a) {
        force[a] += gamma[m][a] * resisting;
      }
    }
    element_hourglass_power_[e] = hourglass_power;
  }
  element_force_[e] = force;
  element_energy_[e] += material_dt_ms * stress_power;
  stress_[e] = r.cauchy_MPa;
  damage_[e] = r.damage;
  max_stretch_[e] = r.max_stretch;
  if (r.max_stretch >= erosion_stretch_[e]) { // the law's failure test at the element's size
    eroded_[e] = 2; // eroded in this cycle: its energy is booked after the loop
    element_force_[e].fill(Vec3::Zero());
    return std::nullopt;
  }
  stable = stable_step(g.volume_mm3, bb, bulk.speed, wave); // element_physics.hpp
  return std::nullopt;
}

void ExplicitSolver::gather_forces() {
  const auto count = static_cast<std::ptrdiff_t>(force_.size());
#pragma omp parallel for schedule(static) if (count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    Vec3 f = Vec3::Zero();
    for (int k = incidence_start_[n]; k < incidence_start_[n + 1]; ++k) {
      const auto [e, a] = incidence_[static_cast<std::size_t>(k)];
      f += element_force_[static_cast<std::size_t>(e)][static_cast<std::size_t>(a)];
    }
    force_[n] = f;
  }
}

std::vector<ExplicitSolver::BlockEnergy> ExplicitSolver::block_energies() const {
  std::vector<BlockEnergy> out;
  for (const mesh::ElementBlock& b : model_.mesh.blocks) {
    out.push_back({b.name, 0.0, 0.0});
  }
  for (std::size_t e = 0; e < elements_.size(); ++e) {
    BlockEnergy& b = out[static_cast<std::size_t>(elements_[e].block)];
    b.stress_work_mJ += element_energy_[e];
    b.hourglass_mJ += element_hourglass_energy_[e];
  }
  return out;
}

HistoryRow ExplicitSolver::history_row() const {
  HistoryRow row{t_, dt_, cycle_, energy_, {}, 0, 0.0, {}, {}, {}};
  // Work of the element forces, less what hourglass control, bulk viscosity and eroded
  // elements took.
  row.energy.internal = element_work_ - energy_.hourglass - energy_.bulk_viscous - energy_.eroded;
  row.reaction_N = conditions_.reaction_sums(reaction_);
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    row.bodies.push_back(
        {bodies_.displacement_mm(b), bodies_.velocity_mm_per_ms(b), bodies_.force_N(b)});
  }
  for (const PairResult& p : bodies_.pair_results()) {
    row.contact_force_N.push_back(-p.force_on_nodes_N);
    row.contact_nodes.push_back(p.nodes_in_contact);
  }
  for (std::size_t e = 0; e < eroded_.size(); ++e) {
    row.eroded_elements += eroded_[e];
    row.max_damage = std::max(row.max_damage, damage_[e]);
  }
  return row;
}

std::optional<RunEnd::Reason> ExplicitSolver::body_end() const {
  const Controls::BodyEnd& end = model_.controls.end_at_body;
  if (end.when == Controls::BodyEnd::When::never) {
    return std::nullopt;
  }
  const auto b = static_cast<std::size_t>(end.body);
  const double along =
      bodies_.velocity_mm_per_ms(b).dot(model_.bodies[b].initial_velocity_mm_per_ms);
  if (!(along <= 0.0)) {
    return std::nullopt;
  }
  if (end.when == Controls::BodyEnd::When::stops) {
    return RunEnd::Reason::body_stopped;
  }
  return bodies_.touching(b) ? std::nullopt : std::optional(RunEnd::Reason::body_left);
}

long ExplicitSolver::eroded_count() const {
  return std::count(eroded_.begin(), eroded_.end(), std::uint8_t{1});
}

bool ExplicitSolver::start_run(Stepping& s) {
  const Controls& c = model_.controls;
  const double stable = element_forces(0.0);
  if (failure_) {
    return false;
  }
  states_.swap();
  gather_forces();
  s.dt_half = c.time_step_safety * stable;
  dt_ = s.dt_half;
  s.step_cap = bodies_.set_stiffness(mass_, s.dt_half, c.time_step_safety);
  bodies_.contact_forces(x_, v_, 0.0);
  energy_.contact += bodies_.spring_energy_mJ();
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  for (std::size_t n = 0; n < force_.size(); ++n) { // at rest: R = f_int - f_contact - m g
    reaction_[n] = Vec3::Zero();
    for (int d = 0; d < 3; ++d) {
      if (conditions_.held(n, d)) {
        reaction_[n](d) = force_[n](d) - contact_force[n](d) - mass_[n] * c.gravity_mm_per_ms2(d);
      }
    }
  }
  for (std::size_t n = 0; n < v_.size(); ++n) {
    energy_.kinetic += 0.5 * mass_[n] * v_[n].squaredNorm();
  }
  bodies_.add_kinetic_energy(energy_.kinetic);
  energy_.external_work = energy_.kinetic; // the initial kinetic energy counts as work done
  s.next_history = c.history_interval_ms;
  s.v_before.resize(v_.size());
  return true;
}

void ExplicitSolver::advance_velocities(double dt_n, double dt_half, std::vector<Vec3>& v_before) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  bodies_.advance(t_, dt_n, dt_half, gravity);
#pragma omp parallel for schedule(static) if (node_count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < node_count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    v_before[n] = v_[n];
    v_[n] += (dt_n / mass_[n]) * (contact_force[n] - force_[n]) + dt_n * gravity;
    conditions_.hold(n, v_[n]);
  }
  conditions_.drive(t_, dt_half, u_, v_);
}

void ExplicitSolver::book_energies(double dt_n, const std::vector<Vec3>& v_before) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
  const Vec3 gravity = model_.controls.gravity_mm_per_ms2;
  const std::vector<Vec3>& contact_force = bodies_.contact_force_N();
  const std::array<double, 3> node_sums =
      chunked_sum<3>(node_count, [&](std::size_t n, std::array<double, 3>& sum) {
        reaction_[n] = Vec3::Zero();
        for (int d = 0; d < 3; ++d) {
          if (conditions_.held(n, d)) {
            reaction_[n](d) = mass_[n] * ((v_[n](d) - v_before[n](d)) / dt_n - gravity(d)) +
                              force_[n](d) - contact_force[n](d);
          }
        }
        const Vec3 v_mean = 0.5 * (v_before[n] + v_[n]);
        sum[0] += 0.5 * mass_[n] * v_mean.squaredNorm();
        sum[1] += force_[n].dot(v_mean);
        sum[2] += (reaction_[n] + mass_[n] * gravity).dot(v_mean);
      });
  double kinetic = node_sums[0];
  const double internal_power = node_sums[1];
  double external_power = node_sums[2];
  bodies_.add_step_energy(gravity, kinetic, external_power);
  const std::array<double, 2> element_sums =
      chunked_sum<2>(static_cast<std::ptrdiff_t>(elements_.size()),
                     [&](std::size_t e, std::array<double, 2>& sum) {
                       sum[0] += element_hourglass_power_[e];
                       sum[1] += element_bulk_power_[e];
                       element_hourglass_energy_[e] += dt_n * element_hourglass_power_[e];
                     });
  energy_.kinetic = kinetic;
  energy_.contact = bodies_.spring_energy_mJ(); // at t(n), with the kinetic energy
  const double friction_power = bodies_.friction_power_W(v_before, v_);
  energy_.friction -= dt_n * friction_power; // dissipated (and held in the slip springs)
  element_work_ += dt_n * internal_power;
  energy_.external_work += dt_n * external_power;
  energy_.hourglass += dt_n * element_sums[0];
  energy_.bulk_viscous += dt_n * element_sums[1];
}

void ExplicitSolver::advance_positions(double dt_half) {
  const auto node_count = static_cast<std::ptrdiff_t>(v_.size());
#pragma omp parallel for schedule(static) if (node_count >= kParallelMinimum)
  for (std::ptrdiff_t i = 0; i < node_count; ++i) {
    const auto n = static_cast<std::size_t>(i);
    u_[n] += dt_half * v_[n];
    x_[n] = model_.mesh.coordinates_mm[n] + u_[n];
  }
  bodies_.move(dt_half);
  t_ += dt_half;
  ++cycle_;
}

bool ExplicitSolver::next_forces(Stepping& s) {
  const double stable = element_forces(s.dt_half);
  if (failure_) {
    return false;
  }
  states_.swap();
  gather_forces();
  bodies_.contact_forces(x_, v_, s.dt_half);
  s.dt_previous = s.dt_half;
  s.dt_half = std::min(model_.controls.time_step_safety * stable, s.step_cap);
  dt_ = s.dt_half;
  return true;
}

std::optional<RunEnd>
ExplicitSolver::after_cycle(Stepping& s, long eroded_before,
                            const std::function<void(const HistoryRow&)>& on_history,
                            const std::atomic<bool>* stop) {
  const Controls& c = model_.controls;
  s.emitted = false;
  if (t_ >= s.next_history * (1.0 - 1.0e-12)) {
    on_history(history_row());
    s.emitted = true;
    while (s.next_history <= t_ * (1.0 + 1.0e-12)) {
      s.next_history += c.history_interval_ms;
    }
  }
  std::optional<RunEnd> end;
  if (c.end_at_first_erosion && eroded_count() > eroded_before) {
    end = RunEnd{RunEnd::Reason::first_erosion, {}};
  } else if (const auto reason = body_end(); reason) {
    end = RunEnd{*reason, {}};
  } else if (stop != nullptr && stop->load(std::memory_order_relaxed)) {
    end = RunEnd{RunEnd::Reason::interrupted,
                 fmt::format("interrupted at t = {:.6g} ms (cycle {})", t_, cycle_)};
  }
  if (end && !s.emitted) {
    on_history(history_row());
  }
  return end;
}

RunEnd ExplicitSolver::run(const std::function<void(const HistoryRow&)>& on_history,
                           const std::atomic<bool>* stop) {
  const Controls& c = model_.controls;
  const auto fail = [&] { return RunEnd{RunEnd::Reason::failed, *failure_}; };
  Stepping s;
  // 0. Forces, contact, reactions and energies at t = 0, and the first stable step.
  if (!start_run(s)) {
    return fail();
  }
  on_history(history_row());
  while (t_ < c.end_time_ms * (1.0 - 1.0e-12) && (c.end_cycle == 0 || cycle_ < c.end_cycle)) {
    if (!(s.dt_half >= c.min_time_step_ms)) {
      failure_ = fmt::format("stable time step {:.3g} ms below the floor {:.3g} ms at t = {:.6g} "
                             "ms (cycle {}); hint: a badly distorted or nearly failed element",
                             s.dt_half, c.min_time_step_ms, t_, cycle_);
      on_history(history_row());
      return fail();
    }
    s.dt_half = std::min(s.dt_half, c.end_time_ms - t_);
    const double dt_n = cycle_ == 0 ? 0.5 * s.dt_half : 0.5 * (s.dt_previous + s.dt_half);
    // 1. v(n+1/2) = v(n-1/2) + dt(n) (f_contact - f_int + m g) / m, then the boundary
    //    conditions; the rigid bodies likewise.
    advance_velocities(dt_n, s.dt_half, s.v_before);
    // 2. Reactions R = m a + f_int on held dofs; energies at t(n) with v(n) the mean of the
    //    two half-step velocities (trapezoidal work, second order). Chunked sums: one order
    //    whatever the thread count.
    book_energies(dt_n, s.v_before);
    // 3. x(n+1) = x(n) + dt(n+1/2) v(n+1/2); t(n+1).
    advance_positions(s.dt_half);
    // 4. Forces at t(n+1) and the next stable step.
    const long eroded_before = eroded_count();
    if (!next_forces(s)) {
      on_history(history_row());
      return fail();
    }
    // 5. History rows, and the ends: first erosion, the body's end, a stop request.
    if (std::optional<RunEnd> end = after_cycle(s, eroded_before, on_history, stop)) {
      return *end;
    }
  }
  if (!s.emitted) {
    on_history(history_row());
  }
  return {RunEnd::Reason::end_time, {}};
}

} // namespace dermadyn::solver
