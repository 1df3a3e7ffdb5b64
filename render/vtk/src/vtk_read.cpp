// Reading VTK XML files back (tests, inspection).
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include "orbita/core/errors.hpp"
#include "orbita/render/vtk_export.hpp"

namespace orbita::render {
namespace {

std::vector<VtkArray> arrays(vtkFieldData* fd) {
  std::vector<VtkArray> out;
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a) {
    vtkDataArray* d = fd->GetArray(a);
    if (!d) continue;
    VtkArray v{d->GetName() ? d->GetName() : "", d->GetNumberOfComponents(), {}};
    v.values.reserve(std::size_t(d->GetNumberOfTuples()) * v.components);
    for (vtkIdType t = 0; t < d->GetNumberOfTuples(); ++t)
      for (int c = 0; c < v.components; ++c) v.values.push_back(d->GetComponent(t, c));
    out.push_back(std::move(v));
  }
  return out;
}

template <class Reader>
vtkSmartPointer<vtkDataSet> read(const std::filesystem::path& path) {
  vtkNew<Reader> r;
  if (!r->CanReadFile(path.string().c_str())) throw FileError("VTK cannot read " + path.string());
  r->SetFileName(path.string().c_str());
  r->Update();
  vtkSmartPointer<vtkDataSet> d = vtkDataSet::SafeDownCast(r->GetOutputDataObject(0));
  if (!d) throw FileError("no data set in " + path.string());
  return d;
}

}  // namespace

VtkContents read_vtk_xml(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw FileError("no such file: " + path.string());
  const std::string ext = path.extension().string();
  vtkSmartPointer<vtkDataSet> d;
  VtkContents c;
  if (ext == ".vtu")
    d = read<vtkXMLUnstructuredGridReader>(path), c.type = "UnstructuredGrid";
  else if (ext == ".vtp")
    d = read<vtkXMLPolyDataReader>(path), c.type = "PolyData";
  else if (ext == ".vti")
    d = read<vtkXMLImageDataReader>(path), c.type = "ImageData";
  else
    throw FileError("not a VTK XML data file (.vtu/.vtp/.vti): " + path.string());
  c.points = std::size_t(d->GetNumberOfPoints());
  c.cells = std::size_t(d->GetNumberOfCells());
  if (c.type != "ImageData") {
    c.coordinates.reserve(3 * c.points);
    for (vtkIdType i = 0; i < d->GetNumberOfPoints(); ++i) {
      double x[3];
      d->GetPoint(i, x);
      c.coordinates.insert(c.coordinates.end(), x, x + 3);
    }
  } else {
    vtkImageData* img = vtkImageData::SafeDownCast(d);
    img->GetDimensions(c.dimensions.data());
    img->GetOrigin(c.origin.data());
    img->GetSpacing(c.spacing.data());
  }
  c.point_arrays = arrays(d->GetPointData());
  c.cell_arrays = arrays(d->GetCellData());
  vtkFieldData* fd = d->GetFieldData();
  c.field_arrays = arrays(fd);
  for (int a = 0; a < fd->GetNumberOfArrays(); ++a)
    if (auto* s = vtkStringArray::SafeDownCast(fd->GetAbstractArray(a)))
      for (vtkIdType k = 0; k < s->GetNumberOfValues(); ++k)
        c.field_strings.push_back(s->GetValue(k));
  return c;
}

}  // namespace orbita::render
