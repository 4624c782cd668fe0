#pragma once
/// @file field_writer.hpp
/// Fields for ParaView: one VTU file per frame written with VTK (vtkXMLUnstructuredGridWriter)
/// and a PVD series that lists them, rewritten after every frame so that a run that stops
/// early leaves a readable series.

#include "solver/explicit_solver.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace dermadyn::cases {

class FieldWriter {
public:
  /// Frames go to DIR/fields/frame_NNNNN.vtu and DIR/fields.pvd (made at the first frame).
  explicit FieldWriter(std::filesystem::path dir);
  /// Writes the current state: point data node_id (1-based), displacement_mm,
  /// velocity_mm_per_ms; cell data block_id and element_id (1-based, block order),
  /// cauchy_stress_MPa (9 components), von_mises_MPa, pressure_MPa (-tr sigma / 3),
  /// max_principal_stretch, damage, eroded, vtkGhostType marking eroded cells hidden, and
  /// material_normal (3, the skin's N) when a law has one. The
  /// rigid bodies' surfaces go to DIR/fields/bodies_NNNNN.vtp and DIR/bodies.pvd; the first
  /// frame also writes DIR/fields.py, a ParaView script that opens both reflected about the
  /// model's symmetry planes. Throws io::OutputError naming the file when it cannot be written.
  void write(const solver::ExplicitSolver& solver);
  [[nodiscard]] int frames() const { return static_cast<int>(frames_.size()); }

private:
  static void write_series(const std::filesystem::path& path,
                           const std::vector<std::pair<double, std::string>>& frames);

  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> frames_;
  std::vector<std::pair<double, std::string>> body_frames_;
};

} // namespace dermadyn::cases
