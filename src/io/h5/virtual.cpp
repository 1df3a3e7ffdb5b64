// Virtual datasets (HDF5 1.10 VDS): one dataset whose rows are other files' datasets, one after
// another. A snapshot written by several MPI ranks joins the ranks' part files this way.
#include <numeric>

#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::h5 {

namespace {

Handle simple_space(const std::vector<hsize_t>& dims) {
  return Handle(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
}

}  // namespace

void Group::write_virtual(const std::string& name, std::vector<hsize_t> dims, bool u64,
                          const std::vector<VirtualSource>& sources) const {
  const hsize_t rows = std::accumulate(
      sources.begin(), sources.end(), hsize_t{0},
      [](hsize_t n, const VirtualSource& s) { return n + static_cast<hsize_t>(s.rows); });
  dims.insert(dims.begin(), rows);
  const Handle space = simple_space(dims);
  Handle dcpl = untimed(H5P_DATASET_CREATE);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  for (const VirtualSource& s : sources) {
    count[0] = s.rows;
    if (s.rows == 0) continue;
    std::vector<hsize_t> src_dims = dims;
    src_dims[0] = s.rows;
    const Handle src_space = simple_space(src_dims);
    if (H5Sselect_hyperslab(space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr) < 0 ||
        H5Pset_virtual(dcpl.id(), space.id(), s.file.c_str(), s.dataset.c_str(), src_space.id()) <
            0)
      fail("cannot map " + s.file + ":" + s.dataset + " into virtual dataset " + name);
    start[0] += s.rows;
  }
  H5Sselect_all(space.id());
  const hid_t type = u64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_DOUBLE;
  Handle d(H5Dcreate2(id(), name.c_str(), type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT),
           H5Dclose);
  if (!d) fail("cannot create virtual dataset " + name);
}

std::vector<std::filesystem::path> virtual_sources(const Handle& dataset,
                                                   const std::filesystem::path& file) {
  std::vector<std::filesystem::path> out;
  Handle dcpl(H5Dget_create_plist(dataset.id()), H5Pclose);
  if (!dcpl || H5Pget_layout(dcpl.id()) != H5D_VIRTUAL) return out;
  size_t n = 0;
  H5Pget_virtual_count(dcpl.id(), &n);
  for (size_t k = 0; k < n; ++k) {
    const ssize_t len = H5Pget_virtual_filename(dcpl.id(), k, nullptr, 0);
    if (len < 0) continue;
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Pget_virtual_filename(dcpl.id(), k, name.data(), name.size());
    name.resize(static_cast<std::size_t>(len));
    const std::filesystem::path p(name);
    out.push_back(name == "." ? file : p.is_absolute() ? p : file.parent_path() / p);
  }
  return out;
}

}  // namespace orbita::io::h5
