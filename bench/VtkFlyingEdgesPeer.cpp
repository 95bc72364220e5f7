#include "VtkFlyingEdgesPeer.h"

#include <cstring>

#include <vtkFloatArray.h>
#include <vtkFlyingEdges3D.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>
#include <vtkSignedCharArray.h>

namespace oe::bench {

struct VtkFlyingEdgesPeer::Impl {
  vtkNew<vtkImageData> image;
  vtkNew<vtkFlyingEdges3D> filter;
};

VtkFlyingEdgesPeer::VtkFlyingEdgesPeer(const int8_t* samples, int nx, int ny, int nz, double iso,
                                       bool asFloat)
    : impl_(std::make_unique<Impl>()) {
  impl_->image->SetDimensions(nx, ny, nz);
  vtkIdType n = vtkIdType(nx) * ny * nz;
  if (asFloat) {
    vtkNew<vtkFloatArray> a;
    a->SetNumberOfTuples(n);
    float* p = a->GetPointer(0);
    for (vtkIdType i = 0; i < n; ++i) p[i] = float(samples[i]);
    a->SetName("density");
    impl_->image->GetPointData()->SetScalars(a);
  } else {
    vtkNew<vtkSignedCharArray> a;
    a->SetNumberOfTuples(n);
    std::memcpy(a->GetPointer(0), samples, size_t(n));
    a->SetName("density");
    impl_->image->GetPointData()->SetScalars(a);
  }
  impl_->filter->SetInputData(impl_->image);
  impl_->filter->SetValue(0, iso);
  impl_->filter->ComputeNormalsOn();
  impl_->filter->ComputeGradientsOff();
  impl_->filter->ComputeScalarsOff();
}

VtkFlyingEdgesPeer::~VtkFlyingEdgesPeer() = default;

void VtkFlyingEdgesPeer::setThreads(int n) {
  vtkSMPTools::Initialize(n);
}

void VtkFlyingEdgesPeer::run() {
  impl_->filter->Modified();
  impl_->filter->Update();
}

long long VtkFlyingEdgesPeer::triangles() const {
  return impl_->filter->GetOutput()->GetNumberOfCells();
}

}  // namespace oe::bench
