#include "cases/field_writer.hpp"

#include "cases/body_surface.hpp"
#include "io/output_file.hpp"

#include <cmath>
#include <fmt/format.h>
#include <stdexcept>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDataSetAttributes.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

namespace dermadyn::cases {
namespace {

vtkNew<vtkDoubleArray> array(const char* name, int components, vtkIdType tuples) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(tuples);
  return a;
}

vtkNew<vtkIntArray> int_array(const char* name, vtkIdType tuples) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(tuples);
  return a;
}

/// Von Mises equivalent stress sqrt(3/2 s:s) of a Cauchy stress, s its deviator, MPa.
double von_mises(const tensor::Mat3& sigma) {
  const tensor::Mat3 s = sigma - sigma.trace() / 3.0 * tensor::Mat3::Identity();
  return std::sqrt(1.5 * s.cwiseProduct(s).sum());
}

/// A ParaView script that opens the series and reflects a symmetric model into the whole
/// specimen: `paraview --script=DIR/fields.py`.
std::string paraview_script(const std::filesystem::path& dir, const std::vector<int>& axes,
                            bool bodies) {
  std::string text = fmt::format(
      "# Opens {}/fields.pvd{} in ParaView, reflected about the model's symmetry planes.\n"
      "# Run: paraview --script={}/fields.py (or View > Python Shell > Run Script)\n"
      "from paraview.simple import *\n"
      "def whole(source):\n",
      dir.string(), bodies ? " and bodies.pvd" : "", dir.string());
  text += "    for plane in [";
  for (std::size_t i = 0; i < axes.size(); ++i) {
    text += fmt::format("{}'{} Min'", i ? ", " : "", "XYZ"[axes[i]]);
  }
  text += "]:\n"
          "        source = Reflect(Input=source, Plane=plane, CopyInput=1)\n"
          "    return source\n";
  text += fmt::format("tissue = whole(PVDReader(FileName=r'{}'))\n", (dir / "fields.pvd").string());
  text += "view = GetActiveViewOrCreate('RenderView')\n"
          "display = Show(tissue, view)\n"
          "ColorBy(display, ('CELLS', 'damage'))\n";
  if (bodies) {
    text += fmt::format("Show(whole(PVDReader(FileName=r'{}')), view)\n",
                        (dir / "bodies.pvd").string());
  }
  text += "view.ResetCamera()\nRender()\n";
  return text;
}

/// The nodes at their current place, with node_id, displacement_mm and velocity_mm_per_ms.
void add_points(vtkUnstructuredGrid* grid, const solver::ExplicitSolver& solver) {
  const mesh::Mesh& mesh = solver.model().mesh;
  const auto& u = solver.displacement_mm();
  const auto& v = solver.velocity_mm_per_ms();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(mesh.node_count());
  auto node_id = int_array("node_id", mesh.node_count());
  auto displacement = array("displacement_mm", 3, mesh.node_count());
  auto velocity = array("velocity_mm_per_ms", 3, mesh.node_count());
  for (int n = 0; n < mesh.node_count(); ++n) {
    const auto i = static_cast<std::size_t>(n);
    const tensor::Vec3 x = mesh.coordinates_mm[i] + u[i];
    points->SetPoint(n, x(0), x(1), x(2));
    node_id->SetValue(n, n + 1);
    displacement->SetTuple3(n, u[i](0), u[i](1), u[i](2));
    velocity->SetTuple3(n, v[i](0), v[i](1), v[i](2));
  }
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(node_id);
  grid->GetPointData()->AddArray(displacement);
  grid->GetPointData()->AddArray(velocity);
}

/// The hexahedra with block_id, element_id, the Cauchy stress, von Mises, pressure, the largest
/// stretch, damage, eroded (and hidden: vtkGhostType) and, for a law with one, the normal.
void add_cells(vtkUnstructuredGrid* grid, const solver::ExplicitSolver& solver) {
  const mesh::Mesh& mesh = solver.model().mesh;
  vtkNew<vtkCellArray> cells;
  const auto elements = static_cast<vtkIdType>(solver.cauchy_MPa().size());
  auto block_id = int_array("block_id", elements);
  vtkIdType cell = 0;
  for (std::size_t b = 0; b < mesh.blocks.size(); ++b) {
    const mesh::ElementBlock& block = mesh.blocks[b];
    for (const mesh::Hex8& e : block.elements) {
      block_id->SetValue(cell++, static_cast<int>(b) + 1);
      const vtkIdType ids[8] = {e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7]};
      cells->InsertNextCell(8, ids); // VTK_HEXAHEDRON uses the same node order
    }
  }
  auto element_id = int_array("element_id", elements);
  auto stress = array("cauchy_stress_MPa", 9, elements);
  auto mises = array("von_mises_MPa", 1, elements);
  auto pressure = array("pressure_MPa", 1, elements);
  auto stretch = array("max_principal_stretch", 1, elements);
  auto damage = array("damage", 1, elements);
  vtkNew<vtkUnsignedCharArray> eroded;
  eroded->SetName("eroded");
  eroded->SetNumberOfTuples(elements);
  // Eroded cells hidden the way VTK marks them (ParaView draws the wound without a filter).
  vtkNew<vtkUnsignedCharArray> ghost;
  ghost->SetName(vtkDataSetAttributes::GhostArrayName());
  ghost->SetNumberOfTuples(elements);
  for (vtkIdType e = 0; e < elements; ++e) {
    const auto i = static_cast<std::size_t>(e);
    const tensor::Mat3& s = solver.cauchy_MPa()[i];
    stress->SetTuple9(e, s(0, 0), s(0, 1), s(0, 2), s(1, 0), s(1, 1), s(1, 2), s(2, 0), s(2, 1),
                      s(2, 2));
    element_id->SetValue(e, static_cast<int>(e) + 1);
    mises->SetValue(e, von_mises(s));
    pressure->SetValue(e, -s.trace() / 3.0);
    stretch->SetValue(e, solver.max_stretch()[i]);
    damage->SetValue(e, solver.damage()[i]);
    eroded->SetValue(e, solver.eroded()[i] != 0 ? 1 : 0);
    ghost->SetValue(e, solver.eroded()[i] != 0 ? vtkDataSetAttributes::HIDDENCELL : 0);
  }
  grid->SetCells(VTK_HEXAHEDRON, cells);
  grid->GetCellData()->AddArray(block_id);
  grid->GetCellData()->AddArray(element_id);
  grid->GetCellData()->AddArray(stress);
  grid->GetCellData()->AddArray(mises);
  grid->GetCellData()->AddArray(pressure);
  grid->GetCellData()->AddArray(stretch);
  grid->GetCellData()->AddArray(damage);
  grid->GetCellData()->AddArray(eroded);
  grid->GetCellData()->AddArray(ghost);
  if (const auto& normals = solver.material_normals(); !normals.empty()) {
    auto normal = array("material_normal", 3, elements); // the skin's N, reference frame
    for (vtkIdType e = 0; e < elements; ++e) {
      const tensor::Vec3& n = normals[static_cast<std::size_t>(e)];
      normal->SetTuple3(e, n(0), n(1), n(2));
    }
    grid->GetCellData()->AddArray(normal);
  }
}

/// The rigid bodies' surfaces of frame `index` (fields/bodies_NNNNN.vtp); returns its name.
std::string write_body_frame(const std::filesystem::path& dir, std::size_t index,
                             const solver::ExplicitSolver& solver) {
  const std::string body_name = fmt::format("fields/bodies_{:05d}.vtp", index);
  vtkNew<vtkXMLPolyDataWriter> body_writer;
  body_writer->SetFileName((dir / body_name).string().c_str());
  body_writer->SetInputData(body_surfaces(solver.model(), solver.body_displacement_mm()));
  body_writer->SetDataModeToAppended();
  if (body_writer->Write() != 1) {
    throw io::OutputError(fmt::format("{}: cannot write (VTK could not write the frame)",
                                      (dir / body_name).string()));
  }
  return body_name;
}

} // namespace

FieldWriter::FieldWriter(std::filesystem::path dir) : dir_(std::move(dir)) {}

void FieldWriter::write(const solver::ExplicitSolver& solver) {
  if (frames_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir_ / "fields", ec);
    if (ec) {
      throw io::OutputError(
          fmt::format("{}: cannot write ({})", (dir_ / "fields").string(), ec.message()));
    }
  }
  vtkNew<vtkUnstructuredGrid> grid;
  add_points(grid, solver);
  add_cells(grid, solver);

  const std::string name = fmt::format("fields/frame_{:05d}.vtu", frames_.size());
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName((dir_ / name).string().c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  if (writer->Write() != 1) {
    throw io::OutputError(
        fmt::format("{}: cannot write (VTK could not write the frame)", (dir_ / name).string()));
  }
  const bool bodies = !solver.model().bodies.empty();
  if (bodies) {
    body_frames_.emplace_back(solver.time_ms(), write_body_frame(dir_, frames_.size(), solver));
    write_series(dir_ / "bodies.pvd", body_frames_);
  }
  if (frames_.empty()) {
    io::write_file(dir_ / "fields.py",
                   paraview_script(std::filesystem::absolute(dir_),
                                   solver::symmetry_axes(solver.model()), bodies));
  }
  frames_.emplace_back(solver.time_ms(), name);
  write_series(dir_ / "fields.pvd", frames_);
}

void FieldWriter::write_series(const std::filesystem::path& path,
                               const std::vector<std::pair<double, std::string>>& frames) {
  std::string text = "<?xml version=\"1.0\"?>\n"
                     "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
                     "  <Collection>\n";
  for (const auto& [time, file] : frames) {
    text += fmt::format("    <DataSet timestep=\"{:.9g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                        time, file);
  }
  text += "  </Collection>\n</VTKFile>\n";
  io::write_file(path, text); // whole: a viewer never opens half a series
}

} // namespace dermadyn::cases
