#include "cases/body_surface.hpp"

#include "solver/rigid_surface.hpp"

#include <algorithm>
#include <cmath>
#include <vtkAppendPolyData.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

namespace dermadyn::cases {
namespace {

struct Box {
  tensor::Vec3 lo;
  tensor::Vec3 hi;
};

/// The model's reference bounding box, grown by 10 % of its diagonal on every side.
Box model_box(const mesh::Mesh& mesh) {
  Box b{mesh.coordinates_mm.front(), mesh.coordinates_mm.front()};
  for (const tensor::Vec3& x : mesh.coordinates_mm) {
    b.lo = b.lo.cwiseMin(x);
    b.hi = b.hi.cwiseMax(x);
  }
  const double margin = 0.1 * (b.hi - b.lo).norm();
  b.lo.array() -= margin;
  b.hi.array() += margin;
  return b;
}

/// A box around the shape at its reference place; the model's box for the infinite shapes.
Box shape_box(const solver::Shape& shape, const Box& around_model) {
  if (const auto* s = std::get_if<solver::Sphere>(&shape)) {
    const double r = 1.05 * s->radius_mm;
    return {s->centre_mm.array() - r, s->centre_mm.array() + r};
  }
  if (const auto* c = std::get_if<solver::Cylinder>(&shape)) {
    const tensor::Vec3 back = c->face_centre_mm - c->length_mm * c->axis;
    Box b{c->face_centre_mm.cwiseMin(back), c->face_centre_mm.cwiseMax(back)};
    for (int i = 0; i < 3; ++i) {
      // A disc of radius r about the axis reaches r sqrt(1 - a_i^2) along axis i.
      const double reach =
          1.05 * c->radius_mm * std::sqrt(std::max(0.0, 1.0 - c->axis(i) * c->axis(i)));
      b.lo(i) -= reach + 0.05 * c->radius_mm;
      b.hi(i) += reach + 0.05 * c->radius_mm;
    }
    return b;
  }
  return around_model;
}

vtkSmartPointer<vtkPolyData> surface(const solver::Shape& shape, const tensor::Vec3& offset,
                                     const Box& box, int id) {
  const int n = kBodySurfaceSamples;
  const tensor::Vec3 lo = box.lo + offset;
  const tensor::Vec3 step = (box.hi - box.lo) / (n - 1);
  vtkNew<vtkImageData> grid;
  grid->SetDimensions(n, n, n);
  grid->SetOrigin(lo(0), lo(1), lo(2));
  grid->SetSpacing(step(0), step(1), step(2));
  vtkNew<vtkDoubleArray> distance;
  distance->SetName("distance_mm");
  distance->SetNumberOfTuples(vtkIdType(n) * n * n);
  for (int k = 0; k < n; ++k) {
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const tensor::Vec3 x = lo + tensor::Vec3(i * step(0), j * step(1), k * step(2));
        distance->SetValue(i + vtkIdType(n) * (j + vtkIdType(n) * k),
                           solver::distance(shape, x, offset).distance_mm);
      }
    }
  }
  grid->GetPointData()->SetScalars(distance);
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOn();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> out = contour->GetOutput();
  vtkNew<vtkIntArray> ids;
  ids->SetName("body_id");
  ids->SetNumberOfTuples(out->GetNumberOfCells());
  ids->FillValue(id);
  out->GetCellData()->AddArray(ids);
  return out;
}

} // namespace

vtkSmartPointer<vtkPolyData> body_surfaces(const solver::Model& model,
                                           const std::vector<tensor::Vec3>& displacement_mm) {
  const Box around = model_box(model.mesh);
  vtkNew<vtkAppendPolyData> all;
  for (std::size_t b = 0; b < model.bodies.size(); ++b) {
    const solver::Shape& shape = model.bodies[b].shape;
    all->AddInputData(surface(shape, displacement_mm[b], shape_box(shape, around), int(b) + 1));
  }
  all->Update();
  return all->GetOutput();
}

} // namespace dermadyn::cases
