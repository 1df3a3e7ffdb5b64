#include "orbita/render/vtk_export.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLImageDataWriter.h>
#include <vtkXMLPolyDataWriter.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <fstream>
#include <iomanip>

#include "orbita/core/errors.hpp"
#include "orbita/io/atomic_file.hpp"

namespace orbita::render {
namespace {

// Binary appended data, zlib-compressed: the compact form ParaView reads fastest.
template <class Writer>
void configure_and_write(Writer* w, const std::filesystem::path& path) {
  io::AtomicFile out(path);
  w->SetFileName(out.temp_path().string().c_str());
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1 || w->GetErrorCode() != 0)
    throw FileError("cannot write VTK file " + path.string());
  out.commit();
}

void add_string(vtkFieldData* fd, const char* name, const std::string& value) {
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(std::string(name) + "=" + value);
  fd->AddArray(a);
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const ParticleGroupView& group) {
  const FieldView* coords = group.find("Coordinates");
  if (!coords || coords->components != 3)
    throw InputError("write_vtu: particle group '" + group.kind + "' has no 3-vector Coordinates");
  const auto n = vtkIdType(group.count);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  for (vtkIdType i = 0; i < n; ++i)
    points->SetPoint(i, coords->at(i, 0), coords->at(i, 1), coords->at(i, 2));
  vtkNew<vtkUnstructuredGrid> ug;
  ug->SetPoints(points);
  // One vertex cell per particle, so readers show the points without a glyph filter.
  vtkNew<vtkIdTypeArray> offsets, conn;
  offsets->SetNumberOfValues(n + 1);
  conn->SetNumberOfValues(n);
  for (vtkIdType i = 0; i <= n; ++i) offsets->SetValue(i, i);
  for (vtkIdType i = 0; i < n; ++i) conn->SetValue(i, i);
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, conn);
  ug->SetCells(VTK_VERTEX, cells);

  for (const FieldView& f : group.fields) {
    if (f.info.name == "Coordinates") continue;
    vtkNew<vtkDoubleArray> a;
    a->SetName(f.info.name.c_str());
    a->SetNumberOfComponents(f.components);
    a->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
      for (int c = 0; c < f.components; ++c) a->SetComponent(i, c, f.at(i, c));
    ug->GetPointData()->AddArray(a);
  }
  if (group.ids) {
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("ParticleIDs");
    ids->SetNumberOfValues(n);
    for (vtkIdType i = 0; i < n; ++i) ids->SetValue(i, vtkIdType(group.ids[i]));
    ug->GetPointData()->AddArray(ids);
  }
  vtkNew<vtkXMLUnstructuredGridWriter> w;
  w->SetInputData(ug);
  configure_and_write(w.Get(), path);
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  io::AtomicFile file(path);
  std::ofstream out(file.temp_path());
  if (!out) throw FileError("cannot write " + path.string());
  out << "<?xml version=\"1.0\"?>\n"
      << "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "  <Collection>\n";
  out << std::setprecision(17);
  for (const auto& e : entries)
    out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part << "\" file=\""
        << e.file << "\"/>\n";
  out << "  </Collection>\n</VTKFile>\n";
  out.close();
  if (!out) throw FileError("error writing " + path.string());
  file.commit();
}

void write_orbits_vtp(const std::filesystem::path& path, const io::Timeseries& ts) {
  const std::size_t rows = ts.position.size();
  const std::size_t bodies = ts.body_names.size();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> time;
  time->SetName("Time");
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> body_index;
  body_index->SetName("BodyIndex");
  for (std::size_t b = 0; b < bodies; ++b) {
    lines->InsertNextCell(vtkIdType(rows));
    for (std::size_t r = 0; r < rows; ++r) {
      const Vec3& x = ts.position[r][b];
      lines->InsertCellPoint(points->InsertNextPoint(x[0], x[1], x[2]));
      time->InsertNextValue(r < ts.orbit_time.size() ? ts.orbit_time[r] : 0.0);
    }
    body_index->InsertNextValue(int(b));
  }
  vtkNew<vtkPolyData> pd;
  pd->SetPoints(points);
  pd->SetLines(lines);
  pd->GetPointData()->AddArray(time);
  pd->GetCellData()->AddArray(body_index);
  vtkNew<vtkStringArray> names;
  names->SetName("BodyNames");
  for (const auto& s : ts.body_names) names->InsertNextValue(s);
  pd->GetFieldData()->AddArray(names);
  vtkNew<vtkXMLPolyDataWriter> w;
  w->SetInputData(pd);
  configure_and_write(w.Get(), path);
}

void write_vti(const std::filesystem::path& path, const maps::Grid3D& g, const std::string& name) {
  vtkNew<vtkImageData> img;
  img->SetDimensions(g.n[0], g.n[1], g.n[2]);
  img->SetSpacing(g.spacing(0), g.spacing(1), g.spacing(2));
  img->SetOrigin(g.lo[0] + 0.5 * g.spacing(0), g.lo[1] + 0.5 * g.spacing(1),
                 g.lo[2] + 0.5 * g.spacing(2));
  vtkNew<vtkDoubleArray> a;
  a->SetName(name.c_str());
  a->SetNumberOfValues(vtkIdType(g.v.size()));
  // VTK's point order (x fastest, then y, then z) is the Grid3D order.
  for (std::size_t k = 0; k < g.v.size(); ++k) a->SetValue(vtkIdType(k), g.v[k]);
  img->GetPointData()->SetScalars(a);
  vtkNew<vtkXMLImageDataWriter> w;
  w->SetInputData(img);
  configure_and_write(w.Get(), path);
}

void write_map_vti(const std::filesystem::path& path, const io::MapFile& m) {
  if (m.nx <= 0 || m.ny <= 0 || m.values.size() != std::size_t(m.nx) * std::size_t(m.ny))
    throw InputError("write_map_vti " + path.string() + ": values do not fill the pixels");
  // Axis indices of the image plane (u, v) and the line of sight w.
  auto index = [](const std::string& a) { return a == "x" ? 0 : a == "y" ? 1 : 2; };
  const int u = index(m.plane_axes[0]), v = index(m.plane_axes[1]), w = 3 - u - v;
  const double du = (m.extent[1] - m.extent[0]) / m.nx, dv = (m.extent[3] - m.extent[2]) / m.ny;
  int dims[3];
  double origin[3], spacing[3];
  dims[u] = m.nx + 1, dims[v] = m.ny + 1, dims[w] = 1;
  origin[u] = m.extent[0], origin[v] = m.extent[2], origin[w] = m.plane_position;
  spacing[u] = du, spacing[v] = dv, spacing[w] = std::max(du, dv);
  vtkNew<vtkImageData> img;
  img->SetDimensions(dims);
  img->SetOrigin(origin);
  img->SetSpacing(spacing);
  vtkNew<vtkDoubleArray> a;
  a->SetName(m.field.c_str());
  a->SetNumberOfValues(vtkIdType(m.values.size()));
  // VTK's cell order runs along the lowest axis first: u before v whatever the line of sight,
  // which is the map's row order (value (i, j) at j nx + i).
  for (std::size_t k = 0; k < m.values.size(); ++k) a->SetValue(vtkIdType(k), m.values[k]);
  img->GetCellData()->SetScalars(a);
  vtkFieldData* fd = img->GetFieldData();
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(m.time);
  fd->AddArray(time);
  add_string(fd, "Quantity", m.quantity);
  add_string(fd, "Units", m.units.label(m.dim));
  add_string(fd, "Kind", m.kind);
  add_string(fd, "ProjectionAxis", m.projection_axis);
  add_string(fd, "LengthUnit", m.units.label(dim::length));
  add_string(fd, "TimeUnit", m.units.label(dim::time));
  vtkNew<vtkXMLImageDataWriter> writer;
  writer->SetInputData(img);
  configure_and_write(writer.Get(), path);
}

}  // namespace orbita::render
