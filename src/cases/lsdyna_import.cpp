#include "cases/lsdyna_import.hpp"

#include "cases/lsdyna_rigid_shells.hpp"
#include "io/lsdyna_card.hpp"
#include "io/lsdyna_tags.hpp"
#include "solver/element_physics.hpp"
#include "solver/hex8.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>

namespace dermadyn::cases {
namespace {

using deck::Where;
using tensor::Vec3;

/// One side of a contact: a rigid body, or nodes of the deformable mesh.
struct Side {
  int body = -1;
  std::string node_set;
};

class ModelBuilder {
public:
  ModelBuilder(const io::DeckText& text, deck::Tables tables) : d_(text), t_(std::move(tables)) {}

  ImportedDeck build() {
    out_.title = t_.title;
    out_.files = d_.files;
    out_.unsupported = t_.unsupported;
    out_.field_interval_ms = t_.field_interval_ms.value_or(0.0);
    classify_parts();
    materials();
    mesh();
    node_sets();
    fixed();
    bodies();
    motions();
    initial_velocities();
    contacts();
    controls();
    try {
      out_.model.mesh.validate();
    } catch (const std::invalid_argument& e) {
      fail({0, 0}, "*ELEMENT_SOLID", "elements the solver takes", e.what());
    }
    return std::move(out_);
  }

private:
  [[noreturn]] void fail(Where w, const std::string& key, const std::string& expected,
                         const std::string& found) const {
    throw io::InputError(d_.files[static_cast<std::size_t>(w.file)], w.line, key, expected, found);
  }

  const deck::Part& part(long pid, Where w, const char* key) const {
    const auto it = part_index_.find(pid);
    if (it == part_index_.end()) {
      fail(w, key, "a part defined by *PART", fmt::format("{}", pid));
    }
    return t_.parts[it->second];
  }

  bool rigid(const deck::Part& p) const {
    return std::holds_alternative<deck::Rigid>(t_.materials.at(p.mid).law);
  }

  std::size_t node(long id, Where w, const char* key) const {
    const auto it = t_.node_index.find(id);
    if (it == t_.node_index.end()) {
      fail(w, key, "a node defined by *NODE", fmt::format("{}", id));
    }
    return it->second;
  }

  std::string unique_name(std::string name, std::set<std::string>& taken) {
    std::string n = name;
    for (int k = 2; !taken.insert(n).second; ++k) {
      n = fmt::format("{}-{}", name, k);
    }
    return n;
  }

  void classify_parts() {
    for (std::size_t i = 0; i < t_.parts.size(); ++i) {
      const deck::Part& p = t_.parts[i];
      part_index_[p.pid] = i;
      if (t_.materials.count(p.mid) == 0) {
        fail(p.where, "*PART MID", "a material defined by a supported *MAT card",
             fmt::format("{}", p.mid));
      }
    }
    for (const deck::Element& e : t_.solids) {
      part(e.pid, e.where, "*ELEMENT_SOLID PID");
    }
    for (const deck::Element& e : t_.shells) {
      if (!rigid(part(e.pid, e.where, "*ELEMENT_SHELL PID"))) {
        fail(e.where, "*ELEMENT_SHELL PID", "a rigid part (deformable shells are not supported)",
             fmt::format("{}", e.pid));
      }
    }
  }

  void materials() {
    for (const deck::Part& p : t_.parts) {
      if (!rigid(p) && material_of_.count(p.mid) == 0) {
        material_of_[p.mid] = 0; // numbered below in mid order
      }
    }
    int i = 0;
    for (auto& [mid, index] : material_of_) {
      index = i++;
      const deck::Material& mat = t_.materials.at(mid);
      out_.model.materials.push_back(std::get<material::Material>(mat.law));
      if (!mat.note.empty()) {
        out_.notes.push_back(mat.note);
      }
    }
  }

  /// The block a deformable part's elements join: the exporter's dermadyn-block comment (a
  /// selectively reduced block's one-point part goes back to its block), else its own.
  std::string block_name(const deck::Part& p) const {
    try {
      if (const std::optional<io::CommentTag> tag = io::read_tag(p.comments, io::kBlockTag);
          tag && !tag->kind.empty()) {
        return tag->kind;
      }
    } catch (const std::invalid_argument& e) {
      fail(p.where, "*PART dermadyn-block", "a tag that reads", e.what());
    }
    return {};
  }

  /// Elements of one block, in deck order, and its parts.
  struct Group {
    std::string name;
    int material;
    std::vector<const deck::Part*> parts;
    std::vector<const deck::Element*> elements;
  };

  std::vector<Group> groups() {
    std::vector<Group> out;
    std::map<std::string, std::size_t> by_tag;
    std::map<long, std::size_t> by_pid;
    std::set<std::string> names;
    for (const deck::Part& p : t_.parts) {
      if (rigid(p)) {
        continue;
      }
      const std::string tag = block_name(p);
      const auto it = tag.empty() ? by_tag.end() : by_tag.find(tag);
      if (it != by_tag.end() && out[it->second].material == material_of_.at(p.mid)) {
        by_pid[p.pid] = it->second;
        out[it->second].parts.push_back(&p);
        continue;
      }
      const std::string title = tag.empty() ? p.title : tag;
      by_pid[p.pid] = out.size();
      by_tag.emplace(tag, out.size());
      out.push_back({unique_name(title.empty() ? fmt::format("part-{}", p.pid) : title, names),
                     material_of_.at(p.mid),
                     {&p},
                     {}});
    }
    for (const deck::Element& e : t_.solids) {
      const auto it = by_pid.find(e.pid);
      if (it != by_pid.end()) {
        out[it->second].elements.push_back(&e);
      }
    }
    return out;
  }

  /// Nodes of the deformable solids (in deck order) and their blocks.
  void mesh() {
    mesh_node_.assign(t_.nodes.size(), -1);
    const std::vector<Group> blocks = groups();
    for (const Group& g : blocks) {
      for (const deck::Element* e : g.elements) {
        for (const long n : e->nodes) {
          mesh_node_[node(n, e->where, "*ELEMENT_SOLID N")] = 0;
        }
      }
    }
    mesh::Mesh& m = out_.model.mesh;
    for (std::size_t i = 0; i < t_.nodes.size(); ++i) {
      if (mesh_node_[i] == 0) {
        mesh_node_[i] = m.node_count();
        m.coordinates_mm.push_back(t_.nodes[i].x_mm);
      }
    }
    std::size_t base = 0;
    for (const Group& g : blocks) {
      if (g.elements.empty()) {
        continue;
      }
      std::map<long, int> elform;
      for (const deck::Part* p : g.parts) {
        elform[p->pid] = formulation(*p, g.name);
      }
      const bool selective =
          std::any_of(elform.begin(), elform.end(), [](const auto& f) { return f.second == 2; });
      mesh::ElementBlock block{g.name, g.material, {}};
      block.elements.reserve(g.elements.size());
      for (const deck::Element* e : g.elements) {
        if (selective && elform.at(e->pid) == 1) {
          out_.model.controls.one_point_elements.push_back(base + block.elements.size());
        }
        mesh::Hex8 h{};
        for (std::size_t j = 0; j < 8; ++j) {
          h[j] = mesh_node_[t_.node_index.at(e->nodes[j])];
        }
        block.elements.push_back(h);
      }
      base += block.elements.size();
      m.blocks.push_back(std::move(block));
    }
    if (m.blocks.empty()) {
      fail({0, 0}, "*ELEMENT_SOLID", "solids of a deformable part", "none");
    }
  }

  /// The part's ELFORM (1 one-point, 2 selectively reduced) and hourglass card, which must
  /// agree across the one-point parts (dermadyn has one hourglass control).
  int formulation(const deck::Part& p, const std::string& block) {
    const auto s = t_.solid_sections.find(p.secid);
    if (s == t_.solid_sections.end()) {
      fail(p.where, "*PART SECID", "a section defined by *SECTION_SOLID",
           fmt::format("{}", p.secid));
    }
    if (s->second != 1 && s->second != 2) {
      fail(p.where, "*SECTION_SOLID ELFORM",
           "1 (one-point hexahedron) or 2 (selectively reduced hexahedron)",
           fmt::format("{} (part {})", s->second, p.pid));
    }
    solver::Controls& c = out_.model.controls;
    if (s->second == 2) {
      c.element_formulation = solver::ElementFormulation::selective_reduced;
      if (std::find(c.formulation_blocks.begin(), c.formulation_blocks.end(), block) ==
          c.formulation_blocks.end()) {
        c.formulation_blocks.push_back(block);
      }
      return 2;
    }
    int ihq = t_.control_ihq.value_or(1);
    double qm = t_.control_qh.value_or(0.1);
    const auto h = t_.hourglass.find(p.hgid);
    if (p.hgid != 0 && h == t_.hourglass.end()) {
      fail(p.where, "*PART HGID", "an *HOURGLASS card", fmt::format("{}", p.hgid));
    }
    if (h != t_.hourglass.end()) {
      ihq = h->second.ihq == 0 ? ihq : h->second.ihq;
      qm = h->second.qm;
    }
    if (ihq < 1 || ihq > 5) {
      fail(h != t_.hourglass.end() ? h->second.where : p.where, "*HOURGLASS IHQ",
           "1, 2, 3 (viscous) or 4, 5 (stiffness)", fmt::format("{}", ihq));
    }
    const auto form = ihq <= 3 ? solver::HourglassForm::viscous : solver::HourglassForm::stiffness;
    if (hourglass_set_ && (form != c.hourglass_form || qm != c.hourglass_coefficient)) {
      fail(p.where, "*PART HGID", "the same hourglass control on every one-point part",
           fmt::format("IHQ {} QM {} on part {}", ihq, qm, p.pid));
    }
    hourglass_set_ = true;
    c.hourglass_form = form;
    c.hourglass_coefficient = qm;
    if (h != t_.hourglass.end() && h->second.q1 && h->second.q2 && !t_.bulk_q1) {
      c.bulk_viscosity_quadratic = *h->second.q1;
      c.bulk_viscosity_linear = *h->second.q2;
    }
    return 1;
  }

  /// A set of mesh nodes, added to the model; returns its name.
  std::string add_set(const std::string& name, std::vector<int> nodes) {
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    const std::string n = unique_name(name, set_names_);
    out_.model.mesh.node_sets.push_back({n, std::move(nodes)});
    return n;
  }

  /// The mesh nodes of deck node ids (those of rigid parts left out).
  std::vector<int> mesh_nodes(const std::vector<long>& ids, Where w, const char* key) const {
    std::vector<int> out;
    out.reserve(ids.size());
    for (const long id : ids) {
      const int m = mesh_node_[node(id, w, key)];
      if (m >= 0) {
        out.push_back(m);
      }
    }
    return out;
  }

  void node_sets() {
    for (const auto& [sid, s] : t_.node_sets) {
      set_of_[sid] = add_set(s.title, mesh_nodes(s.nodes, {0, 0}, "*SET_NODE_LIST"));
    }
  }

  const std::string& node_set(long sid, Where w, const char* key) const {
    const auto it = set_of_.find(sid);
    if (it == set_of_.end()) {
      fail(w, key, "a node set defined by *SET_NODE_LIST", fmt::format("{}", sid));
    }
    return it->second;
  }

  std::string single_node_set(long nid, Where w, const char* key) {
    const int m = mesh_node_[node(nid, w, key)];
    if (m < 0) {
      fail(w, key, "a node of a deformable solid", fmt::format("{}", nid));
    }
    return add_set(fmt::format("node-{}", nid), {m});
  }

  void fixed() {
    for (const auto& s : t_.spcs) {
      const std::string name = s.node ? single_node_set(s.id, {0, 0}, "*BOUNDARY_SPC_NODE NID")
                                      : node_set(s.id, {0, 0}, "*BOUNDARY_SPC_SET NSID");
      out_.model.fixed.push_back({name, s.dofs});
    }
    std::map<int, std::vector<int>> by_code;
    for (std::size_t i = 0; i < t_.nodes.size(); ++i) {
      if (t_.nodes[i].tc != 0 && mesh_node_[i] >= 0) {
        by_code[t_.nodes[i].tc].push_back(mesh_node_[i]);
      }
    }
    for (auto& [code, nodes] : by_code) {
      out_.model.fixed.push_back(
          {add_set(fmt::format("tc-{}", code), nodes), io::held_translations(code)});
    }
  }

  /// A curve in dermadyn's units: times, and values times `scale`.
  solver::Curve curve(long lcid, double scale, Where w, const char* key) const {
    const auto it = t_.curves.find(lcid);
    if (it == t_.curves.end()) {
      fail(w, key, "a curve defined by *DEFINE_CURVE", fmt::format("{}", lcid));
    }
    std::vector<std::pair<double, double>> p;
    for (const auto& [a, o] : it->second.points) {
      p.emplace_back(a * t_.units->time_ms, o * scale);
    }
    try {
      return solver::Curve(std::move(p));
    } catch (const std::invalid_argument& e) {
      fail(it->second.where, "*DEFINE_CURVE A1", "times that increase", e.what());
    }
  }

  void bodies() {
    std::set<std::string> names;
    for (const deck::Part& p : t_.parts) {
      if (rigid(p)) {
        body(p, names);
      }
    }
  }

  /// The nodes and elements of rigid part `pid`, its mass from the elements (shell area times
  /// thickness, or solid volume, times density) and its shell half thickness.
  struct RigidGeometry {
    std::vector<Vec3> nodes;
    std::vector<std::size_t> node_ids;
    double element_mass_g = 0.0;
    double half_thickness_mm = 0.0;
    bool any = false;
  };

  RigidGeometry geometry(const deck::Part& p, double density) const {
    RigidGeometry g;
    std::set<std::size_t> nodes;
    const auto x = [&](const deck::Element& e, std::size_t j) {
      return t_.nodes[node(e.nodes[j], e.where, "*ELEMENT N")].x_mm;
    };
    const auto st = t_.shell_sections.find(p.secid);
    const double thickness = st == t_.shell_sections.end() ? 0.0 : st->second;
    for (const deck::Element& e : t_.shells) {
      if (e.pid != p.pid) {
        continue;
      }
      g.any = true;
      const double area =
          0.5 * ((x(e, 2) - x(e, 0)).cross(x(e, 3) - x(e, 1))).norm(); // a quad's or triangle's
      g.element_mass_g += area * thickness * density;
      for (std::size_t j = 0; j < 4; ++j) {
        nodes.insert(node(e.nodes[j], e.where, "*ELEMENT_SHELL N"));
      }
      g.half_thickness_mm = 0.5 * thickness;
    }
    for (const deck::Element& e : t_.solids) {
      if (e.pid != p.pid) {
        continue;
      }
      g.any = true;
      solver::Nodes8 corners;
      for (std::size_t j = 0; j < 8; ++j) {
        corners[j] = x(e, j);
      }
      const double volume = solver::hex8_gradient(corners).volume_mm3; // FB's exact volume
      g.element_mass_g += density * std::abs(volume);
      for (std::size_t j = 0; j < 8; ++j) {
        nodes.insert(node(e.nodes[j], e.where, "*ELEMENT_SOLID N"));
      }
    }
    for (const std::size_t n : nodes) {
      g.nodes.push_back(t_.nodes[n].x_mm);
      g.node_ids.push_back(n);
    }
    return g;
  }

  solver::Shape shape(const deck::Part& p, const deck::Rigid& r, const RigidGeometry& g) {
    for (const auto* comments : {&p.comments, &r.comments}) {
      try {
        if (auto s = parse_shape_tag(*comments, t_.units->length_mm)) {
          return *s;
        }
      } catch (const std::invalid_argument& e) {
        fail(p.where, "*PART dermadyn-shape", "a shape tag that reads", e.what());
      }
    }
    Vec3 towards = Vec3::Zero();
    for (const Vec3& x : out_.model.mesh.coordinates_mm) {
      towards += x;
    }
    towards /= std::max(1, out_.model.mesh.node_count());
    try {
      solver::Shape s = deck::fit_rigid_shape(g.nodes, g.half_thickness_mm, towards);
      std::string what = solver::shape_kind(s);
      if (const auto* ball = std::get_if<solver::Sphere>(&s)) {
        what +=
            fmt::format(" of radius {:.6g} mm about ({:.6g}, {:.6g}, {:.6g}) mm", ball->radius_mm,
                        ball->centre_mm(0), ball->centre_mm(1), ball->centre_mm(2));
      } else if (const auto* plane = std::get_if<solver::Plane>(&s)) {
        what += fmt::format(" through ({:.6g}, {:.6g}, {:.6g}) mm facing ({:.3g}, {:.3g}, {:.3g})",
                            plane->point_mm(0), plane->point_mm(1), plane->point_mm(2),
                            plane->normal(0), plane->normal(1), plane->normal(2));
      }
      out_.notes.push_back(fmt::format("rigid part {} ({}): surface fitted to its {} nodes "
                                       "(with half its shells' thickness): a {}",
                                       p.pid, p.title, g.nodes.size(), what));
      return s;
    } catch (const std::invalid_argument& e) {
      fail(p.where, "*PART (rigid)", "a surface dermadyn can model", e.what());
    }
  }

  void body(const deck::Part& p, std::set<std::string>& names) {
    const auto& r = std::get<deck::Rigid>(t_.materials.at(p.mid).law);
    const RigidGeometry g = geometry(p, r.density_g_per_mm3);
    if (!g.any) {
      return; // a rigid material no element uses
    }
    solver::RigidBody b;
    b.name = unique_name(p.title.empty() ? fmt::format("part-{}", p.pid) : p.title, names);
    b.shape = shape(p, r, g);
    b.fixed_dofs = io::held_translations(r.con1);
    b.initial_velocity_mm_per_ms = p.velocity_mm_per_ms;
    const int index = static_cast<int>(out_.model.bodies.size());
    for (const std::size_t n : g.node_ids) {
      body_of_node_[n] = index;
    }
    body_of_part_[p.pid] = index;
    for (const deck::Motion& m : t_.motions) {
      if (m.on == deck::Motion::On::rigid && m.id == p.pid) {
        const bool velocity = m.vad == 0;
        const double scale = m.sf * (velocity ? t_.units->velocity() : t_.units->length_mm);
        b.motions.push_back(
            {velocity ? solver::RigidBody::Motion::Kind::velocity
                      : solver::RigidBody::Motion::Kind::displacement,
             m.dof, curve(m.lcid, scale, m.where, "*BOUNDARY_PRESCRIBED_MOTION_RIGID LCID")});
        b.fixed_dofs[static_cast<std::size_t>(m.dof)] = false;
      }
    }
    if (r.con1 == 7 && b.motions.empty()) {
      b.mass_g = 0.0; // held in place
      b.fixed_dofs = {false, false, false};
    } else if (p.mass_g) {
      b.mass_g = *p.mass_g;
    } else if (b.motions.empty()) {
      b.mass_g = g.element_mass_g;
      out_.notes.push_back(fmt::format("rigid part {} ({}): mass {:.6g} g from its elements", p.pid,
                                       p.title, b.mass_g));
    }
    out_.model.bodies.push_back(std::move(b));
  }

  void motions() {
    for (const deck::Motion& m : t_.motions) {
      if (m.on == deck::Motion::On::rigid) {
        part(m.id, m.where, "*BOUNDARY_PRESCRIBED_MOTION_RIGID PID");
        continue;
      }
      const char* key = m.on == deck::Motion::On::set ? "*BOUNDARY_PRESCRIBED_MOTION_SET NSID"
                                                      : "*BOUNDARY_PRESCRIBED_MOTION_NODE NID";
      const std::string set = m.on == deck::Motion::On::set ? node_set(m.id, m.where, key)
                                                            : single_node_set(m.id, m.where, key);
      if (m.vad == 0) {
        out_.model.velocities.push_back(
            {set, m.dof, curve(m.lcid, m.sf * t_.units->velocity(), m.where, key)});
      } else {
        out_.model.displacements.push_back(
            {set, m.dof, curve(m.lcid, m.sf * t_.units->length_mm, m.where, key)});
      }
    }
  }

  void initial_velocities() {
    for (const auto& v : t_.initial_velocities) {
      std::vector<long> pids;
      if (v.styp == 2) {
        pids = {v.id};
      } else if (v.styp == 1) {
        const auto it = t_.part_sets.find(v.id);
        if (it == t_.part_sets.end()) {
          fail(v.where, "*INITIAL_VELOCITY_GENERATION ID", "a part set", fmt::format("{}", v.id));
        }
        pids = it->second;
      }
      if (v.styp == 0 || v.styp == 3) {
        const std::string set = v.styp == 0 ? add_set("all-nodes", all_mesh_nodes())
                                            : node_set(v.id, v.where, "*INITIAL_VELOCITY NSID");
        out_.model.initial_velocities.push_back({set, v.v_mm_per_ms});
        continue;
      }
      for (const long pid : pids) {
        const deck::Part& p = part(pid, v.where, "*INITIAL_VELOCITY_GENERATION ID");
        if (rigid(p)) {
          out_.model.bodies[static_cast<std::size_t>(body_of_part_.at(pid))]
              .initial_velocity_mm_per_ms = v.v_mm_per_ms;
        } else {
          out_.model.initial_velocities.push_back(
              {add_set(p.title + "-nodes", part_nodes(pid, false)), v.v_mm_per_ms});
        }
      }
    }
  }

  std::vector<int> all_mesh_nodes() const {
    std::vector<int> all(static_cast<std::size_t>(out_.model.mesh.node_count()));
    for (std::size_t i = 0; i < all.size(); ++i) {
      all[i] = static_cast<int>(i);
    }
    return all;
  }

  /// The mesh nodes of a deformable part; `surface`: only those on faces no other solid of the
  /// part shares (the nodes a contact needs).
  std::vector<int> part_nodes(long pid, bool surface) const {
    std::map<std::array<int, 4>, int> faces;
    std::vector<int> nodes;
    for (const deck::Element& e : t_.solids) {
      if (e.pid != pid) {
        continue;
      }
      std::array<int, 8> m{};
      for (std::size_t j = 0; j < 8; ++j) {
        m[j] = mesh_node_[t_.node_index.at(e.nodes[j])];
      }
      if (!surface) {
        nodes.insert(nodes.end(), m.begin(), m.end());
        continue;
      }
      for (const auto& f : solver::kHexFaces) {
        std::array<int, 4> key{m[f[0]], m[f[1]], m[f[2]], m[f[3]]};
        std::sort(key.begin(), key.end());
        ++faces[key];
      }
    }
    for (const auto& [key, count] : faces) {
      if (count == 1) {
        nodes.insert(nodes.end(), key.begin(), key.end());
      }
    }
    return nodes;
  }

  Side side(long id, int type, Where w) {
    const char* key = "*CONTACT SSID/MSID";
    std::vector<long> pids;
    if (type == 3) {
      pids = {id};
    } else if (type == 2) {
      const auto it = t_.part_sets.find(id);
      if (it == t_.part_sets.end()) {
        fail(w, key, "a part set defined by *SET_PART", fmt::format("{}", id));
      }
      pids = it->second;
    } else if (type == 4 || type == 0) {
      const std::vector<long>* ids = nullptr;
      if (type == 4) {
        const auto it = t_.node_sets.find(id);
        ids = it == t_.node_sets.end() ? nullptr : &it->second.nodes;
      } else {
        const auto it = t_.segment_sets.find(id);
        ids = it == t_.segment_sets.end() ? nullptr : &it->second;
      }
      if (ids == nullptr) {
        fail(w, key, type == 4 ? "a node set" : "a segment set", fmt::format("{}", id));
      }
      const int body = ids->empty() ? -1 : body_of(node(ids->front(), w, key));
      if (body >= 0) {
        return {body, {}};
      }
      return {-1, type == 4 ? node_set(id, w, key)
                            : add_set(fmt::format("segments-{}", id), mesh_nodes(*ids, w, key))};
    } else {
      fail(w, "*CONTACT SSTYP/MSTYP", "0 (segment set), 2 (part set), 3 (part) or 4 (node set)",
           fmt::format("{}", type));
    }
    std::vector<int> nodes;
    std::string name;
    for (const long pid : pids) {
      const deck::Part& p = part(pid, w, key);
      if (rigid(p)) {
        if (pids.size() != 1) {
          fail(w, key, "one rigid part as a contact's rigid side", "a set with several parts");
        }
        return {body_of_part_.at(pid), {}};
      }
      const std::vector<int> n = part_nodes(pid, true);
      nodes.insert(nodes.end(), n.begin(), n.end());
      name += (name.empty() ? "" : "+") + p.title;
    }
    return {-1, add_set(name + "-surface", nodes)};
  }

  int body_of(std::size_t deck_node) const {
    const auto it = body_of_node_.find(deck_node);
    return it == body_of_node_.end() ? -1 : it->second;
  }

  void contacts() {
    for (const deck::Contact& c : t_.contacts) {
      Side slave = side(c.ssid, c.sstyp, c.where);
      Side master = side(c.msid, c.mstyp, c.where);
      if (slave.body >= 0 && master.body < 0) {
        std::swap(slave, master);
      }
      if (slave.body >= 0 || master.body < 0) {
        fail(c.where, "*CONTACT SSID/MSID", "deformable nodes against one rigid part",
             slave.body >= 0 ? "two rigid sides" : "two deformable sides");
      }
      solver::Contact k;
      k.node_set = slave.node_set;
      k.body = master.body;
      k.static_friction = c.fs;
      k.dynamic_friction = c.fd;
      k.friction_decay_ms_per_mm = c.dc_ms_per_mm;
      if (c.sofscl) {
        k.penalty_scale = *c.sofscl;
      } else {
        out_.notes.push_back(fmt::format("contact at {}:{}: no SOFT = 1 card; penalty scale "
                                         "{:g} (dermadyn's default)",
                                         d_.files[static_cast<std::size_t>(c.where.file)],
                                         c.where.line, k.penalty_scale));
      }
      out_.model.contacts.push_back(k);
    }
  }

  void controls() {
    solver::Controls& c = out_.model.controls;
    if (!t_.end_time_ms) {
      fail({0, 0}, "*CONTROL_TERMINATION", "an end time ENDTIM", "no such card");
    }
    c.end_time_ms = *t_.end_time_ms;
    c.end_cycle = t_.end_cycle;
    c.time_step_safety = t_.tssfac.value_or(c.time_step_safety);
    c.bulk_viscosity_quadratic = t_.bulk_q1.value_or(c.bulk_viscosity_quadratic);
    c.bulk_viscosity_linear = t_.bulk_q2.value_or(c.bulk_viscosity_linear);
    if (t_.history_interval_ms) {
      c.history_interval_ms = *t_.history_interval_ms;
    } else {
      out_.notes.push_back(
          fmt::format("no *DATABASE_GLSTAT: history every {:g} ms", c.history_interval_ms));
    }
    for (const auto& load : t_.body_loads) {
      const solver::Curve g =
          curve(load.lcid, load.sf * t_.units->acceleration(), load.where, "*LOAD_BODY LCID");
      for (const auto& [time, value] : g.points()) {
        if (value != g.points().front().second) {
          fail(load.where, "*LOAD_BODY LCID", "a constant body load (gravity)",
               fmt::format("{} at t = {} ms", value, time));
        }
      }
      c.gravity_mm_per_ms2(load.axis) -= g.points().front().second; // the frame's acceleration
    }
  }

  const io::DeckText& d_;
  deck::Tables t_;
  ImportedDeck out_;
  std::map<long, std::size_t> part_index_;
  std::map<long, int> material_of_;
  std::vector<int> mesh_node_; ///< per deck node: its mesh index, -1 off the deformable mesh
  std::set<std::string> set_names_;
  std::map<long, std::string> set_of_;
  std::map<std::size_t, int> body_of_node_;
  std::map<long, int> body_of_part_;
  bool hourglass_set_ = false;
};

} // namespace

ImportedDeck import_lsdyna(const std::filesystem::path& path, const io::DeckUnits& units) {
  const io::DeckText text = io::read_keywords(path);
  return ModelBuilder(text, deck::read_tables(text, units)).build();
}

std::vector<std::string> unsupported_lines(const ImportedDeck& deck) {
  std::vector<std::string> lines;
  for (const deck::Keyword& k : deck.unsupported) {
    lines.push_back(
        fmt::format("*{}: {} time(s), first at {}:{} ({})", k.name, k.count,
                    deck.files[static_cast<std::size_t>(k.first.file)], k.first.line,
                    k.mechanical ? "refused: changes the mechanics" : "ignored: no mechanics"));
  }
  return lines;
}

void refuse_unsupported(const ImportedDeck& deck) {
  const auto first = std::find_if(deck.unsupported.begin(), deck.unsupported.end(),
                                  [](const deck::Keyword& k) { return k.mechanical; });
  if (first == deck.unsupported.end()) {
    return;
  }
  std::string list;
  for (const deck::Keyword& k : deck.unsupported) {
    if (k.mechanical) {
      list += fmt::format("{}*{} ({} time(s))", list.empty() ? "" : ", ", k.name, k.count);
    }
  }
  throw io::InputError(deck.files[static_cast<std::size_t>(first->first.file)], first->first.line,
                       "*" + first->name,
                       "keywords dermadyn supports (docs/lsdyna-import.md; dermadyn import lists "
                       "each with its line)",
                       "some that change the mechanics: " + list);
}

} // namespace dermadyn::cases
