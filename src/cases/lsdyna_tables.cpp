#include "cases/lsdyna_tables.hpp"

#include <fmt/format.h>
#include <functional>

namespace dermadyn::cases::deck {
namespace {

using tensor::Vec3;

bool is(const std::string& name, std::string_view base) {
  return name == base || name == std::string(base) + "_TITLE" || name == std::string(base) + "_ID";
}

/// Cards after the title or id card a *_TITLE or *_ID keyword starts with.
std::size_t skip(const io::DeckKeyword& k) {
  return k.name.ends_with("_TITLE") || k.name.ends_with("_ID") ? 1 : 0;
}

std::string trimmed(std::string_view s) {
  const auto a = s.find_first_not_of(' ');
  const auto b = s.find_last_not_of(' ');
  return a == std::string_view::npos ? std::string() : std::string(s.substr(a, b - a + 1));
}

/// Keywords that carry no mechanics: read past (outputs) or their values taken elsewhere.
bool harmless(const std::string& name) {
  return name.starts_with("DATABASE_") || name == "TITLE" || name == "COMMENT" ||
         name == "CONTROL_ENERGY" || name == "CONTROL_OUTPUT" || name == "CONTROL_CPU" ||
         name == "CONTROL_SHELL" || name == "PARAMETER";
}

class TableReader {
public:
  TableReader(const io::DeckText& deck, const io::DeckUnits& units) : d_(deck), u_(units) {
    t_.units = &units;
  }

  Tables read() {
    for (const io::DeckKeyword& k : d_.keywords) {
      if (!keyword(k)) {
        unsupported(k);
      }
    }
    return std::move(t_);
  }

private:
  Where at(const io::DeckCard& c) const { return {c.file, c.line}; }

  void unsupported(const io::DeckKeyword& k) {
    for (Keyword& u : t_.unsupported) {
      if (u.name == k.name) {
        ++u.count;
        return;
      }
    }
    t_.unsupported.push_back({k.name, {k.file, k.line}, 1, !harmless(k.name)});
  }

  /// Reads `k` if it is supported; false if not.
  bool keyword(const io::DeckKeyword& k) {
    const std::string& n = k.name;
    if (n == "NODE") {
      nodes(k);
    } else if (n == "ELEMENT_SOLID") {
      solids(k);
    } else if (n == "ELEMENT_SHELL") {
      shells(k);
    } else if (n == "PART" || n == "PART_INERTIA") {
      parts(k, n == "PART_INERTIA");
    } else if (is(n, "SECTION_SOLID")) {
      const io::CardFields f(d_, k, skip(k), io::kTenWide);
      t_.solid_sections[f.integer(0, "SECID")] = static_cast<int>(f.integer(1, "ELFORM", 1));
    } else if (is(n, "SECTION_SHELL")) {
      const io::CardFields f(d_, k, skip(k), io::kTenWide);
      const io::CardFields g(d_, k, skip(k) + 1, io::kTenWide);
      t_.shell_sections[f.integer(0, "SECID")] = g.real(0, "T1", 0.0) * u_.length_mm;
    } else if (is(n, "HOURGLASS")) {
      const io::CardFields f(d_, k, skip(k), io::kTenWide);
      Hourglass h{static_cast<int>(f.integer(1, "IHQ", 0)),
                  f.real(2, "QM", 0.1),
                  {},
                  {},
                  at(k.cards[skip(k)])};
      if (!f.blank(4)) {
        h.q1 = f.real(4, "Q1");
      }
      if (!f.blank(5)) {
        h.q2 = f.real(5, "Q2");
      }
      t_.hourglass[f.integer(0, "HGID")] = h;
    } else if (n.starts_with("MAT_")) {
      long mid = 0;
      std::optional<Material> m = read_material(d_, k, u_, mid);
      if (!m) {
        return false;
      }
      unique(t_.materials.count(mid) == 0, k, "MID", mid);
      t_.materials.emplace(mid, std::move(*m));
    } else {
      return sets(k) || conditions(k) || controls(k);
    }
    return true;
  }

  void unique(bool fresh, const io::DeckKeyword& k, std::string_view field, long id) const {
    if (!fresh) {
      throw io::InputError(d_.files[static_cast<std::size_t>(k.file)], k.line,
                           fmt::format("*{} {}", k.name, field), "an id defined once",
                           fmt::format("{} again", id));
    }
  }

  void nodes(const io::DeckKeyword& k) {
    t_.nodes.reserve(t_.nodes.size() + k.cards.size());
    for (const io::DeckCard& c : k.cards) {
      const io::CardFields f(d_, k, c, io::kNodeWidths);
      const long id = f.integer(0, "NID");
      const Vec3 x(f.real(1, "X", 0.0), f.real(2, "Y", 0.0), f.real(3, "Z", 0.0));
      const long tc = f.integer(4, "TC", 0);
      if (tc < 0 || tc > 7) {
        f.fail(4, "TC", "a translation code 0 to 7", f.text(4));
      }
      if (!t_.node_index.emplace(id, t_.nodes.size()).second) {
        f.fail(0, "NID", "a node id defined once", fmt::format("{} again", id));
      }
      t_.nodes.push_back({id, x * u_.length_mm, static_cast<int>(tc)});
    }
  }

  /// One- or two-line solids: EID PID N1..N8, or EID PID then N1..N10 on the next card.
  void solids(const io::DeckKeyword& k) {
    t_.solids.reserve(t_.solids.size() + k.cards.size());
    for (std::size_t i = 0; i < k.cards.size(); ++i) {
      const io::CardFields f(d_, k, k.cards[i], io::kElementWidths);
      Element e{f.integer(0, "EID"), f.integer(1, "PID"), {}, 8, at(k.cards[i])};
      const bool two_line = f.blank(2) && f.blank(3);
      if (two_line && i + 1 == k.cards.size()) {
        f.fail(2, "N1", "the element's nodes on this card or the next", "no further card");
      }
      const io::CardFields g =
          two_line ? io::CardFields(d_, k, k.cards[++i], io::kElementWidths) : f;
      const std::size_t first = two_line ? 0 : 2;
      for (std::size_t j = 0; j < 8; ++j) {
        e.nodes[j] = g.integer(first + j, fmt::format("N{}", j + 1));
      }
      t_.solids.push_back(e);
    }
  }

  void shells(const io::DeckKeyword& k) {
    for (const io::DeckCard& c : k.cards) {
      const io::CardFields f(d_, k, c, io::kElementWidths);
      Element e{f.integer(0, "EID"), f.integer(1, "PID"), {}, 4, at(c)};
      for (std::size_t j = 0; j < 4; ++j) {
        e.nodes[j] = e.nodes[j + 4] = f.integer(2 + j, fmt::format("N{}", j + 1));
      }
      t_.shells.push_back(e);
    }
  }

  void parts(const io::DeckKeyword& k, bool inertia) {
    const std::size_t step = inertia ? 5 : 2;
    for (std::size_t i = 0; i + 1 < k.cards.size() || i == 0; i += step) {
      const io::CardFields f(d_, k, i + 1, io::kTenWide);
      Part p{f.integer(0, "PID"),
             trimmed(k.cards[i].text),
             f.integer(1, "SECID", 0),
             f.integer(2, "MID"),
             f.integer(4, "HGID", 0),
             at(k.cards[i + 1]),
             k.comments,
             std::nullopt,
             Vec3::Zero()};
      if (inertia) {
        const io::CardFields c(d_, k, i + 2, io::kTenWide);
        if (c.integer(4, "IRCS", 0) != 0) {
          c.fail(4, "IRCS", "0 (the inertia in the global axes)", c.text(4));
        }
        p.mass_g = c.real(3, "TM") * u_.mass_g;
        const io::CardFields v(d_, k, i + 4, io::kTenWide);
        p.velocity_mm_per_ms =
            Vec3(v.real(0, "VTX", 0.0), v.real(1, "VTY", 0.0), v.real(2, "VTZ", 0.0)) *
            u_.velocity();
      }
      for (const Part& q : t_.parts) {
        unique(q.pid != p.pid, k, "PID", p.pid);
      }
      t_.parts.push_back(std::move(p));
    }
  }

  /// Ids, eight to a card, after a set's first card.
  std::vector<long> ids(const io::DeckKeyword& k, std::size_t from) const {
    std::vector<long> out;
    for (std::size_t i = from; i < k.cards.size(); ++i) {
      const io::CardFields f(d_, k, k.cards[i], io::kTenWide);
      for (std::size_t j = 0; j < 8; ++j) {
        if (!f.blank(j)) {
          out.push_back(f.integer(j, fmt::format("ID{}", j + 1)));
        }
      }
    }
    return out;
  }

  bool sets(const io::DeckKeyword& k) {
    const std::string& n = k.name;
    const std::size_t s = skip(k);
    const auto sid = [&] { return io::CardFields(d_, k, s, io::kTenWide).integer(0, "SID"); };
    if (is(n, "SET_NODE_LIST") || is(n, "SET_NODE")) {
      const long id = sid();
      unique(t_.node_sets.count(id) == 0, k, "SID", id);
      const std::string title = s == 1 ? trimmed(k.cards[0].text) : fmt::format("set-{}", id);
      t_.node_sets[id] = {title.empty() ? fmt::format("set-{}", id) : title, ids(k, s + 1)};
    } else if (is(n, "SET_PART_LIST") || is(n, "SET_PART")) {
      t_.part_sets[sid()] = ids(k, s + 1);
    } else if (is(n, "SET_SEGMENT")) {
      std::vector<long> nodes;
      for (std::size_t i = s + 1; i < k.cards.size(); ++i) {
        const io::CardFields f(d_, k, k.cards[i], io::kTenWide);
        for (std::size_t j = 0; j < 4; ++j) {
          nodes.push_back(f.integer(j, fmt::format("N{}", j + 1), j == 3 ? f.integer(2, "N3") : 0));
        }
      }
      t_.segment_sets[sid()] = nodes;
    } else {
      return false;
    }
    return true;
  }

  bool conditions(const io::DeckKeyword& k) {
    const std::string& n = k.name;
    const std::size_t s = skip(k);
    if (is(n, "BOUNDARY_SPC_SET") || is(n, "BOUNDARY_SPC_NODE")) {
      for (std::size_t i = s; i < k.cards.size(); ++i) {
        const io::CardFields f(d_, k, k.cards[i], io::kTenWide);
        if (f.integer(1, "CID", 0) != 0) {
          f.fail(1, "CID", "0 (the global axes)", f.text(1));
        }
        t_.spcs.push_back({f.integer(0, "ID"),
                           n.starts_with("BOUNDARY_SPC_NODE"),
                           {f.integer(2, "DOFX", 0) != 0, f.integer(3, "DOFY", 0) != 0,
                            f.integer(4, "DOFZ", 0) != 0}});
      }
    } else if (is(n, "BOUNDARY_PRESCRIBED_MOTION_SET") ||
               is(n, "BOUNDARY_PRESCRIBED_MOTION_NODE") ||
               is(n, "BOUNDARY_PRESCRIBED_MOTION_RIGID")) {
      const Motion::On on = n.find("_SET") != std::string::npos    ? Motion::On::set
                            : n.find("_NODE") != std::string::npos ? Motion::On::node
                                                                   : Motion::On::rigid;
      for (std::size_t i = s; i < k.cards.size(); ++i) {
        motion(k, k.cards[i], on);
      }
    } else if (n == "INITIAL_VELOCITY") {
      for (std::size_t i = 0; i + 1 < k.cards.size(); i += 2) {
        const io::CardFields f(d_, k, k.cards[i], io::kTenWide);
        if (f.integer(1, "NSIDEX", 0) != 0 || f.integer(2, "BOXID", 0) != 0) {
          f.fail(1, "NSIDEX", "0 (no exempted set or box)", f.text(1) + f.text(2));
        }
        const io::CardFields v(d_, k, k.cards[i + 1], io::kTenWide);
        const long id = f.integer(0, "NSID", 0);
        t_.initial_velocities.push_back(
            {id, id == 0 ? 0 : 3, velocity(v, 0, "VX"), at(k.cards[i])});
      }
    } else if (n == "INITIAL_VELOCITY_GENERATION") {
      for (std::size_t i = 0; i + 1 < k.cards.size(); i += 2) {
        const io::CardFields f(d_, k, k.cards[i], io::kTenWide);
        if (f.real(2, "OMEGA", 0.0) != 0.0) {
          f.fail(2, "OMEGA", "0 (translation only)", f.text(2));
        }
        const int styp = static_cast<int>(f.integer(1, "STYP"));
        if (styp < 1 || styp > 3) {
          f.fail(1, "STYP", "1 (part set), 2 (part) or 3 (node set)", f.text(1));
        }
        t_.initial_velocities.push_back(
            {f.integer(0, "ID"), styp, velocity(f, 3, "VX"), at(k.cards[i])});
      }
    } else if (n.starts_with("CONTACT_AUTOMATIC_SURFACE_TO_SURFACE") ||
               n.starts_with("CONTACT_AUTOMATIC_NODES_TO_SURFACE")) {
      contact(k);
    } else if (is(n, "DEFINE_CURVE")) {
      curve(k);
    } else if (n == "LOAD_BODY_X" || n == "LOAD_BODY_Y" || n == "LOAD_BODY_Z") {
      const io::CardFields f(d_, k, 0, io::kTenWide);
      t_.body_loads.push_back(
          {n.back() - 'X', f.integer(0, "LCID"), f.real(1, "SF", 1.0), at(k.cards[0])});
    } else {
      return false;
    }
    return true;
  }

  Vec3 velocity(const io::CardFields& f, std::size_t i, std::string_view) const {
    return Vec3(f.real(i, "VX", 0.0), f.real(i + 1, "VY", 0.0), f.real(i + 2, "VZ", 0.0)) *
           u_.velocity();
  }

  void motion(const io::DeckKeyword& k, const io::DeckCard& c, Motion::On on) {
    const io::CardFields f(d_, k, c, io::kTenWide);
    const long dof = f.integer(1, "DOF");
    if (dof < 1 || dof > 3) {
      f.fail(1, "DOF", "1, 2 or 3 (a translation along x, y or z)", f.text(1));
    }
    const long vad = f.integer(2, "VAD", 0);
    if (vad != 0 && vad != 2) {
      f.fail(2, "VAD", "0 (velocity) or 2 (displacement)", f.text(2));
    }
    if (f.real(6, "DEATH", 1e28) < 1e27 || f.real(7, "BIRTH", 0.0) != 0.0) {
      f.fail(6, "DEATH", "no birth or death time", f.text(6) + " " + f.text(7));
    }
    t_.motions.push_back({on, f.integer(0, "ID"), static_cast<int>(dof - 1), static_cast<int>(vad),
                          f.integer(3, "LCID"), f.real(4, "SF", 1.0), at(c)});
  }

  void contact(const io::DeckKeyword& k) {
    const std::size_t s = k.name.ends_with("_ID") || k.name.ends_with("_TITLE") ? 1 : 0;
    const io::CardFields a(d_, k, s, io::kTenWide);
    Contact c{a.integer(0, "SSID"),
              a.integer(1, "MSID"),
              static_cast<int>(a.integer(2, "SSTYP", 0)),
              static_cast<int>(a.integer(3, "MSTYP", 0)),
              0.0,
              0.0,
              0.0,
              std::nullopt,
              at(k.cards[s])};
    if (k.cards.size() > s + 1) {
      const io::CardFields b(d_, k, s + 1, io::kTenWide);
      c.fs = b.real(0, "FS", 0.0);
      c.fd = b.real(1, "FD", 0.0);
      c.dc_ms_per_mm = b.real(2, "DC", 0.0) * u_.time_ms / u_.length_mm;
    }
    if (k.cards.size() > s + 3) {
      const io::CardFields o(d_, k, s + 3, io::kTenWide);
      if (o.integer(0, "SOFT", 0) == 1) {
        c.sofscl = o.real(1, "SOFSCL", 0.1);
      }
    }
    t_.contacts.push_back(c);
  }

  void curve(const io::DeckKeyword& k) {
    const std::size_t s = skip(k);
    const io::CardFields f(d_, k, s, io::kTenWide);
    const long id = f.integer(0, "LCID");
    unique(t_.curves.count(id) == 0, k, "LCID", id);
    const double sfa = f.real(2, "SFA", 1.0);
    const double sfo = f.real(3, "SFO", 1.0);
    const double offa = f.real(4, "OFFA", 0.0);
    const double offo = f.real(5, "OFFO", 0.0);
    Curve c{s == 1 ? trimmed(k.cards[0].text) : fmt::format("curve {}", id), {}, at(k.cards[s])};
    for (std::size_t i = s + 1; i < k.cards.size(); ++i) {
      const io::CardFields p(d_, k, k.cards[i], io::kCurvePointWidths);
      c.points.emplace_back(sfa * (p.real(0, "A1") + offa), sfo * (p.real(1, "O1") + offo));
    }
    if (c.points.empty()) {
      f.fail(0, "LCID", "a curve with at least one point", "none");
    }
    t_.curves.emplace(id, std::move(c));
  }

  bool controls(const io::DeckKeyword& k) {
    const std::string& n = k.name;
    const auto card = [&] { return io::CardFields(d_, k, 0, io::kTenWide); };
    if (n == "PARAMETER" || n == "INCLUDE") {
      return true; // read with the keywords
    }
    if (n == "TITLE") {
      t_.title = k.cards.empty() ? std::string() : trimmed(k.cards[0].text);
      return true;
    }
    if (n == "CONTROL_TERMINATION") {
      const io::CardFields f = card();
      t_.end_time_ms = f.real(0, "ENDTIM") * u_.time_ms;
      t_.end_cycle = f.integer(1, "ENDCYC", 0);
    } else if (n == "CONTROL_TIMESTEP") {
      const io::CardFields f = card();
      if (!f.blank(1)) {
        t_.tssfac = f.real(1, "TSSFAC");
      }
      if (f.real(4, "DT2MS", 0.0) != 0.0) {
        f.fail(4, "DT2MS", "0 (no mass scaling: it changes the mechanics)", f.text(4));
      }
      if (f.integer(5, "LCTM", 0) != 0) {
        f.fail(5, "LCTM", "0 (no time-step curve)", f.text(5));
      }
    } else if (n == "CONTROL_BULK_VISCOSITY") {
      const io::CardFields f = card();
      t_.bulk_q1 = f.real(0, "Q1", 1.5);
      t_.bulk_q2 = f.real(1, "Q2", 0.06);
    } else if (n == "CONTROL_HOURGLASS") {
      const io::CardFields f = card();
      t_.control_ihq = static_cast<int>(f.integer(0, "IHQ", 1));
      t_.control_qh = f.real(1, "QH", 0.1);
    } else if (n == "DATABASE_GLSTAT") {
      t_.history_interval_ms = card().real(0, "DT") * u_.time_ms;
    } else if (n == "DATABASE_BINARY_D3PLOT") {
      t_.field_interval_ms = card().real(0, "DT") * u_.time_ms;
    } else {
      return false; // listed; refused unless harmless()
    }
    return true;
  }

  const io::DeckText& d_;
  const io::DeckUnits& u_;
  Tables t_;
};

} // namespace

Tables read_tables(const io::DeckText& deck, const io::DeckUnits& units) {
  return TableReader(deck, units).read();
}

} // namespace dermadyn::cases::deck
