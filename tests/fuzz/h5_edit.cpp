// HDF5 edits for the damaged-snapshot corpus.
#include "h5_edit.hpp"

#include <cstring>
#include <stdexcept>

namespace orbita_fuzz::h5edit {

namespace fs = std::filesystem;

namespace {

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  Id(hid_t i, herr_t (*c)(hid_t), const std::string& what) : id(i), close(c) {
    if (id < 0) throw std::runtime_error("h5edit: " + what);
  }
  ~Id() { close(id); }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
};

Id open_rw(const fs::path& f) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return Id(H5Fopen(f.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose, "open " + f.string());
}

Id open_object(const Id& f, const std::string& path) {
  return Id(H5Oopen(f.id, path.c_str(), H5P_DEFAULT), H5Oclose, "open " + path);
}

void check(herr_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("h5edit: " + what);
}

herr_t visit(hid_t obj, const char* name, const H5O_info_t* info, void* data) {
  auto& layout = *static_cast<Layout*>(data);
  Object o;
  o.path = "/";
  if (std::strcmp(name, ".") != 0) o.path.append(name);
  o.group = info->type == H5O_TYPE_GROUP;
  if (info->type == H5O_TYPE_DATASET) {
    Id d(H5Dopen2(obj, name, H5P_DEFAULT), H5Dclose, name);
    Id sp(H5Dget_space(d.id), H5Sclose, name);
    Id t(H5Dget_type(d.id), H5Tclose, name);
    const int rank = H5Sget_simple_extent_ndims(sp.id);
    o.dims.resize(static_cast<std::size_t>(std::max(rank, 0)));
    if (rank > 0) H5Sget_simple_extent_dims(sp.id, o.dims.data(), nullptr);
    const H5T_class_t c = H5Tget_class(t.id);
    o.numeric = c == H5T_INTEGER || c == H5T_FLOAT;
  }
  Id h(H5Oopen(obj, name, H5P_DEFAULT), H5Oclose, name);
  for (hsize_t i = 0; i < info->num_attrs; ++i) {
    Id a(H5Aopen_by_idx(h.id, ".", H5_INDEX_NAME, H5_ITER_INC, i, H5P_DEFAULT, H5P_DEFAULT),
         H5Aclose, "attribute of " + o.path);
    Id t(H5Aget_type(a.id), H5Tclose, "attribute type");
    Id sp(H5Aget_space(a.id), H5Sclose, "attribute space");
    char buf[1024];
    H5Aget_name(a.id, sizeof buf, buf);
    layout.attributes.push_back(
        {o.path, buf, H5Tget_class(t.id) == H5T_STRING, H5Sget_simple_extent_npoints(sp.id)});
  }
  layout.objects.push_back(o);
  return 0;
}

void write_attribute(const fs::path& file, const std::string& object, const std::string& name,
                     hid_t type, hid_t space, const void* data) {
  Id f = open_rw(file);
  Id o = open_object(f, object);
  if (H5Aexists(o.id, name.c_str()) > 0) check(H5Adelete(o.id, name.c_str()), "delete " + name);
  Id a(H5Acreate2(o.id, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       "create attribute " + name);
  if (data) check(H5Awrite(a.id, type, data), "write attribute " + name);
}

herr_t copy_attribute(hid_t src, const char* name, const H5A_info_t*, void* dst) {
  Id a(H5Aopen(src, name, H5P_DEFAULT), H5Aclose, name);
  Id t(H5Aget_type(a.id), H5Tclose, name);
  Id sp(H5Aget_space(a.id), H5Sclose, name);
  const hssize_t n = std::max<hssize_t>(H5Sget_simple_extent_npoints(sp.id), 1);
  std::vector<char> buf(static_cast<std::size_t>(n) * H5Tget_size(t.id) + 16);
  check(H5Aread(a.id, t.id, buf.data()), name);
  Id b(H5Acreate2(*static_cast<hid_t*>(dst), name, t.id, sp.id, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
       name);
  check(H5Awrite(b.id, t.id, buf.data()), name);
  if (H5Tdetect_class(t.id, H5T_VLEN) > 0 || H5Tis_variable_str(t.id) > 0)
    H5Dvlen_reclaim(t.id, sp.id, H5P_DEFAULT, buf.data());
  return 0;
}

}  // namespace

Layout scan(const fs::path& file) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Id f(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + file.string());
  Layout out;
  check(
      H5Ovisit2(f.id, H5_INDEX_NAME, H5_ITER_INC, visit, &out, H5O_INFO_BASIC | H5O_INFO_NUM_ATTRS),
      "visit");
  return out;
}

void unlink(const fs::path& file, const std::string& path) {
  Id f = open_rw(file);
  check(H5Ldelete(f.id, path.c_str(), H5P_DEFAULT), "delete " + path);
}

void delete_attribute(const fs::path& file, const std::string& object, const std::string& name) {
  Id f = open_rw(file);
  Id o = open_object(f, object);
  check(H5Adelete(o.id, name.c_str()), "delete attribute " + name);
}

void attribute_doubles(const fs::path& file, const std::string& object, const std::string& name,
                       const std::vector<double>& v, bool scalar) {
  const hsize_t n = v.size();
  Id sp(scalar ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose, "space");
  write_attribute(file, object, name, H5T_NATIVE_DOUBLE, sp.id, v.data());
}

void attribute_string(const fs::path& file, const std::string& object, const std::string& name,
                      const std::string& v, hsize_t points) {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose, "type");
  H5Tset_size(t.id, v.size() + 1);
  Id sp(points == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &points, nullptr), H5Sclose,
        "space");
  std::string data;
  for (hsize_t i = 0; i < std::max<hsize_t>(points, 1); ++i) data += v + '\0';
  write_attribute(file, object, name, t.id, sp.id, data.data());
}

void attribute_null(const fs::path& file, const std::string& object, const std::string& name) {
  Id sp(H5Screate(H5S_NULL), H5Sclose, "space");
  write_attribute(file, object, name, H5T_NATIVE_DOUBLE, sp.id, nullptr);
}

void replace_dataset(const fs::path& file, const std::string& path, hid_t type,
                     const std::vector<hsize_t>& dims, const void* data, bool unlimited) {
  Id f = open_rw(file);
  const std::string old = path + "__old";
  check(H5Lmove(f.id, path.c_str(), f.id, old.c_str(), H5P_DEFAULT, H5P_DEFAULT), "move " + path);
  std::vector<hsize_t> max(dims.size(), H5S_UNLIMITED);
  Id sp(dims.empty() ? H5Screate(H5S_SCALAR)
                     : H5Screate_simple(static_cast<int>(dims.size()), dims.data(),
                                        unlimited ? max.data() : nullptr),
        H5Sclose, "space");
  Id dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "dcpl");
  if (unlimited) {
    std::vector<hsize_t> chunk(dims.size(), 1);
    chunk[0] = 1024;
    check(H5Pset_chunk(dcpl.id, static_cast<int>(chunk.size()), chunk.data()), "chunk");
  }
  {
    Id d(H5Dcreate2(f.id, path.c_str(), type, sp.id, H5P_DEFAULT, dcpl.id, H5P_DEFAULT), H5Dclose,
         "create " + path);
    if (data) check(H5Dwrite(d.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write " + path);
    Id o(H5Oopen(f.id, old.c_str(), H5P_DEFAULT), H5Oclose, "open " + old);
    hid_t dst = d.id;
    check(H5Aiterate2(o.id, H5_INDEX_NAME, H5_ITER_INC, nullptr, copy_attribute, &dst),
          "copy attributes");
  }
  check(H5Ldelete(f.id, old.c_str(), H5P_DEFAULT), "delete " + old);
}

std::vector<double> read_values(const fs::path& file, const std::string& path) {
  Id f = open_rw(file);
  Id d(H5Dopen2(f.id, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path);
  Id sp(H5Dget_space(d.id), H5Sclose, "space");
  std::vector<double> v(static_cast<std::size_t>(H5Sget_simple_extent_npoints(sp.id)));
  if (!v.empty())
    check(H5Dread(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "read");
  return v;
}

void write_values(const fs::path& file, const std::string& path, const std::vector<double>& v) {
  Id f = open_rw(file);
  Id d(H5Dopen2(f.id, path.c_str(), H5P_DEFAULT), H5Dclose, "open " + path);
  if (!v.empty())
    check(H5Dwrite(d.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "write");
}

void soft_link(const fs::path& file, const std::string& path, const std::string& target) {
  Id f = open_rw(file);
  if (H5Lexists(f.id, path.c_str(), H5P_DEFAULT) > 0)
    check(H5Ldelete(f.id, path.c_str(), H5P_DEFAULT), path);
  check(H5Lcreate_soft(target.c_str(), f.id, path.c_str(), H5P_DEFAULT, H5P_DEFAULT), "soft link");
}

void hard_link(const fs::path& file, const std::string& path, const std::string& target) {
  Id f = open_rw(file);
  if (H5Lexists(f.id, path.c_str(), H5P_DEFAULT) > 0)
    check(H5Ldelete(f.id, path.c_str(), H5P_DEFAULT), path);
  check(H5Lcreate_hard(f.id, target.c_str(), f.id, path.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "hard link");
}

void external_link(const fs::path& file, const std::string& path, const std::string& other_file,
                   const std::string& target) {
  Id f = open_rw(file);
  if (H5Lexists(f.id, path.c_str(), H5P_DEFAULT) > 0)
    check(H5Ldelete(f.id, path.c_str(), H5P_DEFAULT), path);
  check(H5Lcreate_external(other_file.c_str(), target.c_str(), f.id, path.c_str(), H5P_DEFAULT,
                           H5P_DEFAULT),
        "external link");
}

void replace_with_strings(const fs::path& file, const std::string& path) {
  Id t(H5Tcopy(H5T_C_S1), H5Tclose, "type");
  H5Tset_size(t.id, 8);
  const char data[3][8] = {"one", "two", "three"};
  {
    Id f = open_rw(file);
    if (H5Lexists(f.id, path.c_str(), H5P_DEFAULT) <= 0)
      throw std::runtime_error("h5edit: no " + path);
  }
  replace_dataset(file, path, t.id, {3}, data);
}

void replace_with_group(const fs::path& file, const std::string& path) {
  Id f = open_rw(file);
  check(H5Ldelete(f.id, path.c_str(), H5P_DEFAULT), "delete " + path);
  Id g(H5Gcreate2(f.id, path.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose,
       "create group " + path);
}

}  // namespace orbita_fuzz::h5edit
