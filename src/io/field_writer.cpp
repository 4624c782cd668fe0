#include "io/field_writer.hpp"

#include "io/output_file.hpp"

#include <fmt/format.h>
#include <stdexcept>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace dermadyn::io {
namespace {

vtkNew<vtkDoubleArray> array(const char* name, int components, vtkIdType tuples) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

} // namespace

FieldWriter::FieldWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}

void FieldWriter::write(const solver::ExplicitSolver& solver) {
  if (frames_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / "fields", ec);
    if (ec) {
      throw OutputError(
          fmt::format("{}: cannot write ({})", (dir_ / "fields").string(), ec.message()));
    }
  }
  const mesh::Mesh& mesh = solver.model().mesh;
  const auto& u = solver.displacement_mm();
  const auto& v = solver.velocity_mm_per_ms();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(mesh.node_count());
  auto displacement = array("displacement_mm", 3, mesh.node_count());
  auto velocity = array("velocity_mm_per_ms", 3, mesh.node_count());
  for (int n = 0; n < mesh.node_count(); ++n) {
    const auto i = static_cast<std::size_t>(n);
    const tensor::Vec3 x = mesh.coordinates_mm[i] + u[i];
    points->SetPoint(n, x(0), x(1), x(2));
    displacement->SetTuple3(n, u[i](0), u[i](1), u[i](2));
    velocity->SetTuple3(n, v[i](0), v[i](1), v[i](2));
  }
  vtkNew<vtkCellArray> cells;
  for (const mesh::ElementBlock& block : mesh.blocks) {
    for (const mesh::Hex8& e : block.elements) {
      const vtkIdType ids[8] = {e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7]};
      cells->InsertNextCell(8, ids); // VTK_HEXAHEDRON uses the same node order
    }
  }
  const auto elements = static_cast<vtkIdType>(solver.cauchy_MPa().size());
  auto stress = array("cauchy_stress_MPa", 9, elements);
  auto stretch = array("max_principal_stretch", 1, elements);
  auto damage = array("damage", 1, elements);
  vtkNew<vtkUnsignedCharArray> eroded;
  eroded->SetName("eroded");
  eroded->SetNumberOfTuples(elements);
  for (vtkIdType e = 0; e < elements; ++e) {
    const auto i = static_cast<std::size_t>(e);
    const tensor::Mat3& s = solver.cauchy_MPa()[i];
    stress->SetTuple9(e, s(0, 0), s(0, 1), s(0, 2), s(1, 0), s(1, 1), s(1, 2), s(2, 0), s(2, 1),
                      s(2, 2));
    stretch->SetValue(e, solver.max_stretch()[i]);
    damage->SetValue(e, solver.damage()[i]);
    eroded->SetValue(e, solver.eroded()[i] != 0 ? 1 : 0);
  }
  vtkNew<vtkUnstructuredGrid> grid;
  grid->SetPoints(points);
  grid->SetCells(VTK_HEXAHEDRON, cells);
  grid->GetPointData()->AddArray(displacement);
  grid->GetPointData()->AddArray(velocity);
  grid->GetCellData()->AddArray(stress);
  grid->GetCellData()->AddArray(stretch);
  grid->GetCellData()->AddArray(damage);
  grid->GetCellData()->AddArray(eroded);

  const std::string name = fmt::format("fields/frame_{:05d}.vtu", frames_.size());
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName((dir_ / name).string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  if (writer->Write() != 1) {
    throw OutputError(
        fmt::format("{}: cannot write (VTK could not write the frame)", (dir_ / name).string()));
  }
  frames_.emplace_back(solver.time_ms(), name);
  write_series();
}

void FieldWriter::write_series() const {
  std::string text = "<?xml version=\"1.0\"?>\n"
                     "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                     "  <Collection>\n";
  for (const auto& [time, file] : frames_) {
    text += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        time, file);
  }
  text += "  </Collection>\n</VTKFile>\n";
  write_file(dir_ / "fields.pvd", text); // whole: a viewer never opens half a series
}

} // namespace dermadyn::io
