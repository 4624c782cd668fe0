#pragma once
/// @file lsdyna_tables.hpp
/// The supported keywords of a deck read into tables by id, converted to dermadyn's units as
/// they are read (lsdyna_import.hpp assembles the model from them). Each record keeps the card
/// it came from, for the messages that refer to it later.

#include "io/lsdyna_keywords.hpp"
#include "io/lsdyna_units.hpp"
#include "material/material.hpp"
#include "solver/rigid_surface.hpp"

#include <array>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

namespace dermadyn::cases::deck {

struct Where {
  int file = 0;
  int line = 0;
};

struct Node {
  long id;
  tensor::Vec3 x_mm;
  int tc; ///< translational constraint code 0-7
};

struct Element {
  long id;
  long pid;
  std::array<long, 8> nodes; ///< a shell's last four repeat its first four's ends
  int count;                 ///< 8 for a solid, 4 (or 3) for a shell
  Where where;
};

struct Part {
  long pid;
  std::string title;
  long secid;
  long mid;
  long hgid;
  Where where;
  std::vector<std::string_view> comments;
  /// *PART_INERTIA: mass, centre and translational velocity.
  std::optional<double> mass_g;
  tensor::Vec3 velocity_mm_per_ms = tensor::Vec3::Zero();
};

struct Rigid {
  double density_g_per_mm3;
  int con1; ///< translations held (0-7)
  int con2; ///< rotations held (0-7)
  std::vector<std::string_view> comments;
};

struct Material {
  std::variant<material::Material, Rigid> law;
  std::string keyword;
  Where where;
  std::string note = {}; ///< how it was read, where that needs saying
};

struct Hourglass {
  int ihq;
  double qm;
  std::optional<double> q1, q2;
  Where where;
};

struct Motion {
  enum class On { set, node, rigid } on;
  long id;
  int dof; ///< 0, 1, 2
  int vad; ///< 0 velocity, 2 displacement
  long lcid;
  double sf;
  Where where;
};

struct Contact {
  long ssid, msid;
  int sstyp, mstyp;
  double fs, fd, dc_ms_per_mm;
  std::optional<double> sofscl;
  Where where;
};

struct Curve {
  std::string title;
  std::vector<std::pair<double, double>> points; ///< deck units, SFA/SFO/OFFA/OFFO applied
  Where where;
};

struct Keyword {
  std::string name;
  Where first;
  int count = 0;
  bool mechanical = false;
};

struct Tables {
  const io::DeckUnits* units = nullptr;
  std::string title;
  std::vector<Node> nodes;
  std::unordered_map<long, std::size_t> node_index; ///< id -> index into nodes
  std::vector<Element> solids, shells;
  std::vector<Part> parts;               ///< in deck order
  std::map<long, int> solid_sections;    ///< secid -> ELFORM
  std::map<long, double> shell_sections; ///< secid -> T1 (mm)
  std::map<long, Hourglass> hourglass;
  std::map<long, Material> materials;
  struct NodeSet {
    std::string title;
    std::vector<long> nodes;
  };
  std::map<long, NodeSet> node_sets;
  std::map<long, std::vector<long>> part_sets;
  std::map<long, std::vector<long>> segment_sets; ///< the nodes of the segments
  struct Spc {
    long id;
    bool node; ///< on a node, else on a node set
    std::array<bool, 3> dofs;
  };
  std::vector<Spc> spcs;
  std::vector<Motion> motions;
  struct InitialVelocity {
    long id;
    int styp; ///< 1 part set, 2 part, 3 node set (and 0: every node)
    tensor::Vec3 v_mm_per_ms;
    Where where;
  };
  std::vector<InitialVelocity> initial_velocities;
  std::vector<Contact> contacts;
  std::map<long, Curve> curves;
  struct BodyLoad {
    int axis;
    long lcid;
    double sf;
    Where where;
  };
  std::vector<BodyLoad> body_loads;
  std::optional<double> end_time_ms, history_interval_ms, field_interval_ms;
  long end_cycle = 0;
  std::optional<double> tssfac;
  std::optional<double> bulk_q1, bulk_q2;
  std::optional<int> control_ihq;
  std::optional<double> control_qh;
  std::vector<Keyword> unsupported;
};

/// Reads every keyword of `deck` into tables (io::InputError for a bad card, an unsupported option
/// of a supported keyword that changes the mechanics, a repeated id).
[[nodiscard]] Tables read_tables(const io::DeckText& deck, const io::DeckUnits& units);

/// A supported material card's law (lsdyna_materials.cpp): *MAT_OGDEN_RUBBER, *MAT_ELASTIC,
/// *MAT_VISCOELASTIC, *MAT_RIGID and the skin's user material 41; nullopt for another *MAT.
[[nodiscard]] std::optional<Material> read_material(const io::DeckText& deck,
                                                    const io::DeckKeyword& k,
                                                    const io::DeckUnits& units, long& mid);

} // namespace dermadyn::cases::deck

namespace dermadyn::cases::deck {

/// A sphere or a plane through `nodes` (a rigid part's surface nodes) within 0.1 % of its
/// size, grown by `half_thickness_mm` (a shell's contact surface lies half its thickness out);
/// a plane's normal points towards `towards_mm` (the deformable mesh). Throws
/// std::invalid_argument when neither fits.
[[nodiscard]] solver::Shape fit_rigid_shape(std::span<const tensor::Vec3> nodes,
                                            double half_thickness_mm,
                                            const tensor::Vec3& towards_mm);

} // namespace dermadyn::cases::deck
