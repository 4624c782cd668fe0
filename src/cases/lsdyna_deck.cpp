#include "cases/lsdyna_deck.hpp"

#include "cases/lsdyna_rigid_shells.hpp"
#include "io/lsdyna_card.hpp"
#include "io/lsdyna_tags.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>
#include <stdexcept>

namespace dermadyn::cases {
namespace {

using tensor::Vec3;

/// Section ids: one-point solids (ELFORM 1), selectively reduced solids (ELFORM 2), rigid
/// shells; one hourglass card.
constexpr int kOnePointSection = 1;
constexpr int kSelectiveSection = 2;
constexpr int kShellSection = 3;
constexpr int kHourglassId = 1;

/// One solid part: the elements of a block that share a formulation.
struct SolidPart {
  std::string name;
  int block;
  bool selective;
};

/// A rigid body's reference point (centre of mass) and a radius for its rotational inertia
/// (the rotations are held: the inertia only has to be positive).
std::pair<Vec3, double> body_centre(const solver::Shape& shape) {
  if (const auto* s = std::get_if<solver::Sphere>(&shape)) {
    return {s->centre_mm, s->radius_mm};
  }
  if (const auto* c = std::get_if<solver::Cylinder>(&shape)) {
    return {c->face_centre_mm - 0.5 * c->length_mm * c->axis, c->radius_mm};
  }
  if (const auto* p = std::get_if<solver::Plane>(&shape)) {
    return {p->point_mm, 10.0};
  }
  if (const auto* p = std::get_if<solver::HolePlate>(&shape)) {
    return {p->point_mm, p->hole_radius_mm};
  }
  const auto& t = std::get<solver::Tube>(shape);
  return {t.point_mm, t.inner_radius_mm};
}

/// The skin law of `law`, or the Hill-form sub-tissue as the same user material with its
/// damage and erosion off (the same law without them).
material::QlvOgdenDamage as_user_material(const material::OgdenProny& law) {
  const material::OgdenPronyParameters& p = law.parameters();
  return material::QlvOgdenDamage({p.name, p.source, p.density_g_per_mm3, p.ogden, p.prony,
                                   material::StretchDamageParameters{0.0, 0.0, 9.0, 9.5},
                                   material::QlvSwitches{true, false, false}});
}

class DeckWriter {
public:
  DeckWriter(const solver::Model& m, const DeckSource& s)
      : m_(m), s_(s), w_(s.long_format ? 20 : 10), w8_(s.long_format ? 20 : 8) {
    solid_parts();
    for (const solver::RigidBody& b : m_.bodies) {
      shells_.push_back(rigid_shell_mesh(b.shape, m_.mesh.coordinates_mm, kRigidShellThickness));
    }
  }

  std::string write() {
    header();
    controls();
    sections();
    materials();
    parts();
    nodes();
    elements();
    node_sets();
    boundary_conditions();
    rigid_bodies();
    contacts();
    gravity();
    out_ += curves_;
    out_ += "*END\n";
    return out_;
  }

private:
  void line(const std::string& text) { (out_ += text) += '\n'; }

  /// Fields of the deck's format: 10 characters (8 for ids of element and node cards), or 20
  /// for each in long format.
  std::string i10(long v) const { return fmt::format("{:>{}}", v, w_); }
  std::string r10(double v) const { return fmt::format("{:>{}}", io::lsdyna_field(v, w_), w_); }
  std::string i8(long v) const { return fmt::format("{:>{}}", v, w8_); }
  std::string r16(double v) const {
    const std::size_t w = s_.long_format ? 20 : 16;
    return fmt::format("{:>{}}", io::lsdyna_field(v, w), w);
  }

  int rigid_part(std::size_t body) const { return static_cast<int>(parts_.size() + body + 1); }
  int rigid_material(std::size_t body) const {
    return static_cast<int>(m_.materials.size() + body + 1);
  }
  int node_set_id(const std::string& name) {
    const auto [it, added] = set_ids_.try_emplace(name, static_cast<int>(set_ids_.size()) + 1);
    return it->second;
  }

  /// The blocks' elements by formulation: a selectively reduced block's one-point elements
  /// (Controls::one_point_elements) are a part of their own.
  void solid_parts() {
    const std::set<std::size_t> one_point(m_.controls.one_point_elements.begin(),
                                          m_.controls.one_point_elements.end());
    std::size_t e = 0;
    for (std::size_t b = 0; b < m_.mesh.blocks.size(); ++b) {
      const mesh::ElementBlock& block = m_.mesh.blocks[b];
      const bool selective = m_.controls.selective(block.name);
      int full = -1;
      int reduced = -1;
      for (std::size_t k = 0; k < block.elements.size(); ++k, ++e) {
        const bool sr = selective && one_point.count(e) == 0;
        int& pid = sr || !selective ? full : reduced;
        if (pid < 0) {
          parts_.push_back(
              {block.name + (selective && !sr ? "-one-point" : ""), static_cast<int>(b), sr});
          pid = static_cast<int>(parts_.size());
        }
        element_part_.push_back(pid);
      }
    }
  }

  void header() {
    line(s_.long_format ? "*KEYWORD LONG=Y" : "*KEYWORD");
    out_ += io::lsdyna_comment("dermadyn export: a keyword deck of the model built from " +
                               s_.case_file);
    line("$ units: mm, ms, g, N, MPa (consistent: density g/mm^3, velocity mm/ms = m/s,");
    line("$ energy mJ); the skin is user material 41 (dermadyn lsdyna/umat_skin.f).");
    line("$ docs/lsdyna-export.md maps every card to the case and lists what differs.");
    line("*TITLE");
    line(s_.title.substr(0, 80));
  }

  void controls() {
    const solver::Controls& c = m_.controls;
    line("*CONTROL_TERMINATION");
    line("$   ENDTIM    ENDCYC");
    line(r10(c.end_time_ms) + i10(c.end_cycle));
    line("*CONTROL_TIMESTEP");
    line("$   DTINIT    TSSFAC");
    line(r10(0.0) + r10(c.time_step_safety));
    line("*CONTROL_BULK_VISCOSITY");
    line("$       Q1        Q2      TYPE");
    line(r10(c.bulk_viscosity_quadratic) + r10(c.bulk_viscosity_linear) + i10(1));
    line("*CONTROL_HOURGLASS");
    line("$      IHQ        QH");
    line(i10(hourglass_type()) + r10(c.hourglass_coefficient));
    line("*CONTROL_ENERGY");
    line("$     HGEN      RWEN    SLNTEN     RYLEN");
    line(i10(2) + i10(2) + i10(2) + i10(2));
    const double history = c.history_interval_ms;
    for (const char* db :
         {"*DATABASE_GLSTAT", "*DATABASE_MATSUM", "*DATABASE_RCFORC", "*DATABASE_SPCFORC"}) {
      line(db);
      line("$       DT    BINARY");
      line(r10(history) + i10(1));
    }
    line("*DATABASE_BINARY_D3PLOT");
    line("$       DT");
    line(r10(s_.field_interval_ms > 0.0 ? s_.field_interval_ms : c.end_time_ms / 50.0));
  }

  /// Flanagan-Belytschko with exact volume integration: 3 viscous, 5 stiffness.
  int hourglass_type() const {
    return m_.controls.hourglass_form == solver::HourglassForm::viscous ? 3 : 5;
  }

  void sections() {
    line("*SECTION_SOLID");
    line("$    SECID    ELFORM");
    line(i10(kOnePointSection) + i10(1));
    line("*SECTION_SOLID");
    line(i10(kSelectiveSection) + i10(2));
    if (!m_.bodies.empty()) {
      line("*SECTION_SHELL");
      line("$    SECID    ELFORM      SHRF       NIP");
      line(i10(kShellSection) + i10(2) + r10(5.0 / 6.0) + i10(2));
      line("$       T1        T2        T3        T4");
      const std::string t = r10(kRigidShellThickness);
      line(t + t + t + t);
    }
    line("*HOURGLASS");
    line("$     HGID       IHQ        QM       IBQ        Q1        Q2");
    line(i10(kHourglassId) + i10(hourglass_type()) + r10(m_.controls.hourglass_coefficient) +
         i10(0) + r10(m_.controls.bulk_viscosity_quadratic) +
         r10(m_.controls.bulk_viscosity_linear));
  }

  void materials() {
    for (std::size_t i = 0; i < m_.materials.size(); ++i) {
      const int mid = static_cast<int>(i + 1);
      std::visit([&](const auto& law) { material(law, mid); }, m_.materials[i]);
    }
  }

  void material(const material::QlvOgdenDamage& law, int mid) {
    out_ += io::lsdyna_user_material_card(law, mid, w_);
  }

  void material(const material::OgdenProny& law, int mid) {
    const material::OgdenPronyParameters& p = law.parameters();
    if (p.volumetric == material::Volumetric::hill) {
      out_ +=
          io::lsdyna_comment(p.name + ": the Hill-form Ogden-Prony law is the skin's user material "
                                      "without damage (LS-DYNA's Ogden rubber has the decoupled "
                                      "volumetric term)");
      material(as_user_material(law), mid);
      return;
    }
    ogden_rubber(law, mid);
  }

  /// MAT_077_O: the hyperelastic part is the long-time response (LS-DYNA adds the Prony
  /// stresses to it), so its mu_j are g_inf mu_j and each G_i = g_i G0; PR is chosen so that
  /// LS-DYNA's bulk modulus from PR and g_inf G0 is dermadyn's K.
  void ogden_rubber(const material::OgdenProny& law, int mid) {
    const material::OgdenPronyParameters& p = law.parameters();
    if (p.ogden.terms.size() > 8 || p.prony.terms.size() > 12) {
      throw std::invalid_argument(fmt::format(
          "{}: expected at most 8 Ogden and 12 Prony terms for *MAT_OGDEN_RUBBER, found {} and {}",
          p.name, p.ogden.terms.size(), p.prony.terms.size()));
    }
    const material::OgdenHill elastic(p.ogden);
    const double g0 = elastic.shear_modulus_MPa();
    const double k = elastic.bulk_modulus_MPa();
    double g_inf = 1.0;
    for (const material::PronyTerm& t : p.prony.terms) {
      g_inf -= t.g;
    }
    const double g_long = g_inf * g0;
    const double nu = (3.0 * k - 2.0 * g_long) / (2.0 * (3.0 * k + g_long));
    out_ +=
        io::lsdyna_comment(fmt::format("{} (dermadyn decoupled Ogden-Prony): G0 = {:g} MPa, K = "
                                       "{:g} MPa, g_inf = {:g}",
                                       p.name, g0, k, g_inf));
    line("*MAT_OGDEN_RUBBER");
    std::vector<double> exact{p.ogden.poisson_ratio, static_cast<double>(p.ogden.terms.size())};
    for (const material::OgdenTerm& t : p.ogden.terms) {
      exact.insert(exact.end(), {t.mu_MPa, t.alpha});
    }
    exact.push_back(static_cast<double>(p.prony.terms.size()));
    for (const material::PronyTerm& t : p.prony.terms) {
      exact.insert(exact.end(), {t.g, t.beta_per_ms});
    }
    for (const std::string& tag : io::tag_lines(io::kLawTag, "decoupled-ogden-prony", exact)) {
      line("$" + tag); // dermadyn's own parameters, which the card holds to rounding
    }
    line("$      MID        RO        PR         N        NV");
    line(i10(mid) + r10(p.density_g_per_mm3) + r10(nu) + i10(0) +
         i10(static_cast<long>(p.prony.terms.size())));
    std::string mu;
    std::string alpha;
    for (std::size_t j = 0; j < 8; ++j) {
      const bool has = j < p.ogden.terms.size();
      mu += r10(has ? g_inf * p.ogden.terms[j].mu_MPa : 0.0);
      alpha += r10(has ? p.ogden.terms[j].alpha : 0.0);
    }
    line("$      MU1 ... MU8 (MPa)");
    line(mu);
    line("$   ALPHA1 ... ALPHA8");
    line(alpha);
    line("$       GI     BETAI (MPa, 1/ms)");
    for (const material::PronyTerm& t : p.prony.terms) {
      line(r10(t.g * g0) + r10(t.beta_per_ms));
    }
  }

  void material(const material::LinearViscoelastic& law, int mid) {
    const material::LinearViscoelasticParameters& p = law.parameters();
    line("*MAT_VISCOELASTIC");
    line("$      MID        RO      BULK        G0        GI      BETA");
    line(i10(mid) + r10(p.density_g_per_mm3) + r10(p.bulk_modulus_MPa) +
         r10(p.short_time_shear_modulus_MPa) + r10(p.long_time_shear_modulus_MPa) +
         r10(p.decay_per_ms));
  }

  void parts() {
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const SolidPart& p = parts_[i];
      line("*PART");
      line(p.name);
      for (const std::string& tag : io::tag_lines(
               io::kBlockTag, m_.mesh.blocks[static_cast<std::size_t>(p.block)].name, {})) {
        line("$" + tag); // the block a one-point part of a selective block belongs to
      }
      line("$      PID     SECID       MID     EOSID      HGID");
      const int mid = m_.mesh.blocks[static_cast<std::size_t>(p.block)].material + 1;
      line(i10(static_cast<long>(i + 1)) + i10(p.selective ? kSelectiveSection : kOnePointSection) +
           i10(mid) + i10(0) + i10(p.selective ? 0 : kHourglassId));
    }
  }

  void nodes() {
    line("*NODE");
    line("$    NID               X               Y               Z      TC      RC");
    int id = 1;
    const auto node = [&](const Vec3& x) {
      line(i8(id++) + r16(x(0)) + r16(x(1)) + r16(x(2)) + i8(0) + i8(0));
    };
    for (const Vec3& x : m_.mesh.coordinates_mm) {
      node(x);
    }
    for (const ShellMesh& s : shells_) {
      for (const Vec3& x : s.nodes_mm) {
        node(x);
      }
    }
  }

  void elements() {
    line("*ELEMENT_SOLID");
    line("$    EID     PID      N1      N2      N3      N4      N5      N6      N7      N8");
    long eid = 1;
    for (const mesh::ElementBlock& block : m_.mesh.blocks) {
      for (const mesh::Hex8& h : block.elements) {
        std::string text = i8(eid) + i8(element_part_[static_cast<std::size_t>(eid - 1)]);
        for (const int n : h) {
          text += i8(n + 1);
        }
        line(text);
        ++eid;
      }
    }
    if (shells_.empty()) {
      return;
    }
    line("*ELEMENT_SHELL");
    line("$    EID     PID      N1      N2      N3      N4");
    long first_node = m_.mesh.node_count() + 1;
    for (std::size_t b = 0; b < shells_.size(); ++b) {
      for (const std::array<int, 4>& q : shells_[b].shells) {
        std::string text = i8(eid++) + i8(rigid_part(b));
        for (const int n : q) {
          text += i8(first_node + n);
        }
        line(text);
      }
      first_node += static_cast<long>(shells_[b].nodes_mm.size());
    }
  }

  /// Every node set the conditions and contacts name, in the order they first appear.
  void node_sets() {
    for (const solver::FixedBc& f : m_.fixed) {
      node_set_id(f.node_set);
    }
    for (const solver::VelocityBc& v : m_.velocities) {
      node_set_id(v.node_set);
    }
    for (const solver::DisplacementBc& d : m_.displacements) {
      node_set_id(d.node_set);
    }
    for (const solver::InitialVelocity& v : m_.initial_velocities) {
      node_set_id(v.node_set);
    }
    for (const solver::Contact& c : m_.contacts) {
      node_set_id(c.node_set);
    }
    std::vector<std::pair<int, std::string>> by_id;
    for (const auto& [name, sid] : set_ids_) {
      by_id.emplace_back(sid, name);
    }
    std::sort(by_id.begin(), by_id.end());
    for (const auto& [sid, name] : by_id) {
      line("*SET_NODE_LIST_TITLE");
      line(name);
      line("$      SID");
      line(i10(sid));
      const std::vector<int>& nodes = m_.mesh.node_set(name).nodes;
      for (std::size_t i = 0; i < nodes.size(); i += 8) {
        std::string text;
        for (std::size_t k = i; k < std::min(i + 8, nodes.size()); ++k) {
          text += i10(nodes[k] + 1);
        }
        line(text);
      }
    }
  }

  /// A *DEFINE_CURVE (written at the end of the deck) of `c`, held at its end values over
  /// [0, end time] as dermadyn's curves are; returns its id.
  int curve(const std::vector<std::pair<double, double>>& points, const std::string& title) {
    std::vector<std::pair<double, double>> p = points;
    if (p.front().first > 0.0) {
      p.insert(p.begin(), {0.0, p.front().second});
    }
    if (p.back().first < m_.controls.end_time_ms) {
      p.emplace_back(m_.controls.end_time_ms, p.back().second);
    }
    const int lcid = next_curve_++;
    curves_ += "*DEFINE_CURVE_TITLE\n" + title.substr(0, 80) + "\n";
    curves_ += "$     LCID      SIDR       SFA       SFO\n";
    curves_ += i10(lcid) + i10(0) + r10(1.0) + r10(1.0) + "\n";
    for (const auto& [t, v] : p) {
      curves_ += fmt::format("{:>20}{:>20}\n", io::lsdyna_field(t, 20), io::lsdyna_field(v, 20));
    }
    return lcid;
  }

  int constant_curve(double value, const std::string& title) {
    return curve({{0.0, value}, {m_.controls.end_time_ms, value}}, title);
  }

  void boundary_conditions() {
    for (const solver::FixedBc& f : m_.fixed) {
      line("*BOUNDARY_SPC_SET");
      line("$     NSID       CID      DOFX      DOFY      DOFZ");
      line(i10(node_set_id(f.node_set)) + i10(0) + i10(f.dofs[0] ? 1 : 0) + i10(f.dofs[1] ? 1 : 0) +
           i10(f.dofs[2] ? 1 : 0));
    }
    const auto motion = [&](const std::string& set, int dof, int vad, int lcid) {
      line("*BOUNDARY_PRESCRIBED_MOTION_SET");
      line("$     NSID       DOF       VAD      LCID        SF");
      line(i10(node_set_id(set)) + i10(dof + 1) + i10(vad) + i10(lcid) + r10(1.0));
    };
    for (const solver::VelocityBc& v : m_.velocities) {
      motion(v.node_set, v.dof, 0,
             curve(v.velocity_mm_per_ms.points(), v.node_set + " velocity (mm/ms)"));
    }
    for (const solver::DisplacementBc& d : m_.displacements) {
      motion(d.node_set, d.dof, 2,
             curve(d.displacement_mm.points(), d.node_set + " displacement (mm)"));
    }
    for (const solver::InitialVelocity& v : m_.initial_velocities) {
      line("*INITIAL_VELOCITY");
      line("$     NSID    NSIDEX     BOXID    IRIGID");
      line(i10(node_set_id(v.node_set)) + i10(0) + i10(0) + i10(0));
      line("$       VX        VY        VZ");
      line(r10(v.velocity_mm_per_ms(0)) + r10(v.velocity_mm_per_ms(1)) +
           r10(v.velocity_mm_per_ms(2)));
    }
  }

  /// Each body: *MAT_RIGID (rotations held; translations held where dermadyn holds them at a
  /// zero velocity), its part (*PART_INERTIA with mass and initial velocity for a free body),
  /// and prescribed motions (driven directions, and held directions moving at a non-zero
  /// initial velocity).
  void rigid_bodies() {
    for (std::size_t b = 0; b < m_.bodies.size(); ++b) {
      rigid_body(b);
    }
  }

  void rigid_body(std::size_t b) {
    using Kind = solver::RigidBody::Motion::Kind;
    const solver::RigidBody& body = m_.bodies[b];
    const bool held = body.mass_g == 0.0 && body.motions.empty();
    std::array<bool, 3> driven{};
    for (const solver::RigidBody::Motion& mo : body.motions) {
      driven[static_cast<std::size_t>(mo.dof)] = true;
    }
    std::array<bool, 3> still{};    // held at zero velocity: a constraint of the material card
    std::array<bool, 3> constant{}; // kept at a non-zero initial velocity: a prescribed motion
    for (std::size_t d = 0; d < 3; ++d) {
      const bool kinematic = !body.motions.empty() || body.fixed_dofs[d];
      const bool moving = body.initial_velocity_mm_per_ms(static_cast<int>(d)) != 0.0;
      still[d] = !driven[d] && (held || (kinematic && !moving));
      constant[d] = !driven[d] && !still[d] && kinematic;
    }
    rigid_material(b, still);
    rigid_part_card(b);
    for (const solver::RigidBody::Motion& mo : body.motions) {
      const bool velocity = mo.kind == Kind::velocity;
      const std::string title = fmt::format("{} {} ({})", body.name, "xyz"[mo.dof],
                                            velocity ? "velocity, mm/ms" : "displacement, mm");
      prescribed_rigid(b, mo.dof, velocity ? 0 : 2, curve(mo.curve.points(), title));
    }
    for (int d = 0; d < 3; ++d) {
      if (constant[static_cast<std::size_t>(d)]) {
        const std::string title = fmt::format("{} {} (velocity, mm/ms)", body.name, "xyz"[d]);
        prescribed_rigid(b, d, 0, constant_curve(body.initial_velocity_mm_per_ms(d), title));
      }
    }
  }

  void rigid_material(std::size_t b, const std::array<bool, 3>& still) {
    out_ += io::lsdyna_comment("rigid body " + m_.bodies[b].name + " (" +
                               solver::shape_kind(m_.bodies[b].shape) + ")");
    line("*MAT_RIGID");
    line("$      MID        RO         E        PR");
    line(i10(rigid_material(b)) + r10(2.7e-3) + r10(7.0e4) + r10(0.3));
    line("$      CMO      CON1      CON2");
    line(r10(1.0) + i10(io::translation_code(still)) + i10(7));
    line("$ LCO or A1");
    line(r10(0.0));
  }

  void rigid_part_card(std::size_t b) {
    const solver::RigidBody& body = m_.bodies[b];
    const bool free = body.mass_g > 0.0 && body.motions.empty();
    line(free ? "*PART_INERTIA" : "*PART");
    line(body.name);
    for (const std::string& tag : shape_tag(body.shape)) { // the exact surface, for dermadyn import
      line("$" + tag);
    }
    line("$      PID     SECID       MID");
    line(i10(rigid_part(b)) + i10(kShellSection) + i10(rigid_material(b)));
    if (!free) {
      return;
    }
    const auto [centre, radius] = body_centre(body.shape);
    const double inertia = 0.4 * body.mass_g * radius * radius;
    line("$       XC        YC        ZC        TM");
    line(r10(centre(0)) + r10(centre(1)) + r10(centre(2)) + r10(body.mass_g));
    line("$      IXX       IXY       IXZ       IYY       IYZ       IZZ");
    line(r10(inertia) + r10(0.0) + r10(0.0) + r10(inertia) + r10(0.0) + r10(inertia));
    const Vec3& v = body.initial_velocity_mm_per_ms;
    line("$      VTX       VTY       VTZ");
    line(r10(v(0)) + r10(v(1)) + r10(v(2)));
  }

  void prescribed_rigid(std::size_t b, int dof, int vad, int lcid) {
    line("*BOUNDARY_PRESCRIBED_MOTION_RIGID");
    line("$      PID       DOF       VAD      LCID        SF");
    line(i10(rigid_part(b)) + i10(dof + 1) + i10(vad) + i10(lcid) + r10(1.0));
  }

  void contacts() {
    for (const solver::Contact& c : m_.contacts) {
      out_ += io::lsdyna_comment("contact: node set " + c.node_set + " on rigid body " +
                                 m_.bodies[static_cast<std::size_t>(c.body)].name);
      line("*CONTACT_AUTOMATIC_NODES_TO_SURFACE");
      line("$     SSID      MSID     SSTYP     MSTYP");
      line(i10(node_set_id(c.node_set)) + i10(rigid_part(static_cast<std::size_t>(c.body))) +
           i10(4) + i10(3));
      line("$       FS        FD        DC        VC       VDC    PENCHK        BT        DT");
      line(r10(c.static_friction) + r10(c.dynamic_friction) + r10(c.friction_decay_ms_per_mm) +
           r10(0.0) + r10(0.0) + i10(0) + r10(0.0) + r10(1.0e20));
      line("$      SFS       SFM       SST       MST");
      line(r10(1.0) + r10(1.0) + r10(0.0) + r10(kRigidShellThickness));
      line("$     SOFT    SOFSCL");
      line(i10(1) + r10(c.penalty_scale));
    }
  }

  /// LS-DYNA's body load is the acceleration of the frame: gravity g along an axis is a body
  /// load of -g there.
  void gravity() {
    for (int d = 0; d < 3; ++d) {
      const double g = m_.controls.gravity_mm_per_ms2(d);
      if (g == 0.0) {
        continue;
      }
      line(std::string("*LOAD_BODY_") + "XYZ"[d]);
      line("$     LCID        SF");
      line(i10(constant_curve(1.0, "gravity")) + r10(-g));
    }
  }

  const solver::Model& m_;
  const DeckSource& s_;
  const int w_;
  const int w8_;
  std::string out_;
  std::string curves_;
  int next_curve_ = 1;
  std::vector<SolidPart> parts_;
  std::vector<int> element_part_; ///< part id of each element, in block order
  std::vector<ShellMesh> shells_; ///< one per rigid body
  std::map<std::string, int> set_ids_;
};

} // namespace

std::string lsdyna_deck(const solver::Model& model, const DeckSource& source) {
  return DeckWriter(model, source).write();
}

} // namespace dermadyn::cases
