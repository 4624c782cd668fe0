#pragma once
/// @file field_writer.hpp
/// Fields for ParaView: one VTU file per frame written with VTK (vtkXMLUnstructuredGridWriter)
/// and a PVD series that lists them, rewritten after every frame so that a run that stops
/// early leaves a readable series.

#include "solver/explicit_solver.hpp"

#include <filesystem>
#include <utility>
#include <vector>

namespace dermadyn::io {

class FieldWriter {
public:
  /// Frames go to DIR/fields/frame_NNNNN.vtu and DIR/fields.pvd (made at the first frame).
  explicit FieldWriter(std::filesystem::path dir);
  /// Writes the current state: point data displacement_mm, velocity_mm_per_ms; cell data
  /// cauchy_stress_MPa (9 components), max_principal_stretch, damage, eroded. Throws
  /// OutputError naming the file when it cannot be written.
  void write(const solver::ExplicitSolver& solver);
  [[nodiscard]] int frames() const { return static_cast<int>(frames_.size()); }

private:
  void write_series() const;

  std::filesystem::path dir_;
  std::vector<std::pair<double, std::string>> frames_;
};

} // namespace dermadyn::io
