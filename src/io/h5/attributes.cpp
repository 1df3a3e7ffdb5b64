// HDF5 attributes on groups and datasets.
#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::h5 {

namespace {

void write_attr(const Group& g, hid_t obj, const std::string& name, hid_t type, hid_t space,
                const void* data) {
  if (H5Aexists(obj, name.c_str()) > 0) H5Adelete(obj, name.c_str());
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!a || H5Awrite(a.id(), type, data) < 0) g.fail("cannot write attribute " + name);
}

Handle scalar_space() {
  return Handle(H5Screate(H5S_SCALAR), H5Sclose);
}

Handle string_type(std::size_t n) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.id(), n == 0 ? 1 : n);
  H5Tset_strpad(t.id(), H5T_STR_NULLTERM);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  return t;
}

void write_string_attr(const Group& g, hid_t obj, const std::string& name, const std::string& v) {
  Handle t = string_type(v.size() + 1);
  Handle s = scalar_space();
  write_attr(g, obj, name, t.id(), s.id(), v.c_str());
}

Handle open_attr(const Group& g, hid_t obj, const std::string& name) {
  if (H5Aexists(obj, name.c_str()) <= 0) g.fail("missing attribute " + name);
  Handle a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!a) g.fail("cannot open attribute " + name);
  return a;
}

std::string read_string_attr(const Group& g, hid_t obj, const std::string& name) {
  Handle a = open_attr(g, obj, name);
  Handle ft(H5Aget_type(a.id()), H5Tclose);
  if (H5Tget_class(ft.id()) != H5T_STRING) g.fail("attribute " + name + " is not a string");
  {
    Handle sp(H5Aget_space(a.id()), H5Sclose);
    if (H5Sget_simple_extent_npoints(sp.id()) != 1)
      g.fail("attribute " + name + " is not a single string");
  }
  if (H5Tis_variable_str(ft.id()) > 0) {
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt.id(), H5T_VARIABLE);
    H5Tset_cset(mt.id(), H5Tget_cset(ft.id()));
    char* buf = nullptr;
    if (H5Aread(a.id(), mt.id(), &buf) < 0) g.fail("cannot read attribute " + name);
    std::string s = buf ? buf : "";
    H5free_memory(buf);
    return s;
  }
  const std::size_t n = H5Tget_size(ft.id());
  std::string s(n, '\0');
  Handle mt = string_type(n);
  H5Tset_cset(mt.id(), H5Tget_cset(ft.id()));
  if (H5Aread(a.id(), mt.id(), s.data()) < 0) g.fail("cannot read attribute " + name);
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

std::vector<double> read_double_attr(const Group& g, hid_t obj, const std::string& name) {
  Handle a = open_attr(g, obj, name);
  Handle sp(H5Aget_space(a.id()), H5Sclose);
  const hssize_t n = H5Sget_simple_extent_npoints(sp.id());
  std::vector<double> v(static_cast<std::size_t>(n));
  if (H5Aread(a.id(), H5T_NATIVE_DOUBLE, v.data()) < 0) g.fail("cannot read attribute " + name);
  return v;
}

}  // namespace

void Group::attr(const std::string& name, double v) const {
  Handle s = scalar_space();
  write_attr(*this, id(), name, H5T_NATIVE_DOUBLE, s.id(), &v);
}

void Group::attr(const std::string& name, std::int64_t v) const {
  Handle s = scalar_space();
  write_attr(*this, id(), name, H5T_NATIVE_INT64, s.id(), &v);
}

void Group::attr_i32(const std::string& name, std::int32_t v) const {
  Handle s = scalar_space();
  write_attr(*this, id(), name, H5T_NATIVE_INT32, s.id(), &v);
}

void Group::attr(const std::string& name, const std::string& v) const {
  write_string_attr(*this, id(), name, v);
}

void Group::attr(const std::string& name, const std::vector<double>& v) const {
  const hsize_t n = v.size();
  Handle s(H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr(*this, id(), name, H5T_NATIVE_DOUBLE, s.id(), v.data());
}

void Group::attr_u32(const std::string& name, const std::vector<std::uint32_t>& v) const {
  const hsize_t n = v.size();
  Handle s(H5Screate_simple(1, &n, nullptr), H5Sclose);
  write_attr(*this, id(), name, H5T_NATIVE_UINT32, s.id(), v.data());
}

double Group::attr_double(const std::string& name) const {
  auto v = read_double_attr(*this, id(), name);
  if (v.empty()) fail("attribute " + name + " is empty");
  return v.front();
}

std::int64_t Group::attr_int(const std::string& name) const {
  Handle a = open_attr(*this, id(), name);
  Handle sp(H5Aget_space(a.id()), H5Sclose);
  if (H5Sget_simple_extent_npoints(sp.id()) != 1)
    fail("attribute " + name + " is not a single integer");
  std::int64_t v = 0;
  if (H5Aread(a.id(), H5T_NATIVE_INT64, &v) < 0) fail("cannot read attribute " + name);
  return v;
}

std::string Group::attr_string(const std::string& name) const {
  return read_string_attr(*this, id(), name);
}

std::vector<double> Group::attr_doubles(const std::string& name) const {
  return read_double_attr(*this, id(), name);
}

bool Group::has_attr(const std::string& name) const {
  return H5Aexists(id(), name.c_str()) > 0;
}

std::vector<std::string> Group::attr_names() const {
  std::vector<std::string> out;
  H5Aiterate2(
      id(), H5_INDEX_CRT_ORDER, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &out);
  if (out.empty())
    H5Aiterate2(
        id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
        [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
          static_cast<std::vector<std::string>*>(data)->push_back(name);
          return 0;
        },
        &out);
  return out;
}

void Group::dataset_attr(const std::string& dataset, const std::string& name,
                         const std::string& v) const {
  Handle d = open_dataset(*this, dataset);
  write_string_attr(*this, d.id(), name, v);
}

void Group::dataset_attr(const std::string& dataset, const std::string& name, double v) const {
  Handle d = open_dataset(*this, dataset);
  Handle s = scalar_space();
  write_attr(*this, d.id(), name, H5T_NATIVE_DOUBLE, s.id(), &v);
}

std::string Group::dataset_attr_string(const std::string& dataset, const std::string& name) const {
  Handle d = open_dataset(*this, dataset);
  return read_string_attr(*this, d.id(), name);
}

double Group::dataset_attr_double(const std::string& dataset, const std::string& name) const {
  Handle d = open_dataset(*this, dataset);
  auto v = read_double_attr(*this, d.id(), name);
  if (v.empty()) fail("attribute " + name + " of " + dataset + " is empty");
  return v.front();
}

}  // namespace orbita::io::h5
