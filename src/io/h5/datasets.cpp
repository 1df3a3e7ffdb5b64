// HDF5 datasets: fixed-size numeric arrays (chunked + compressed when large) and string lists.
#include <numeric>

#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::h5 {

namespace {

constexpr hsize_t kCompressAbove = 4096;  // elements; small datasets stay contiguous

hid_t write_numeric(const Group& g, const std::string& name, const std::vector<hsize_t>& dims,
                    hid_t type, const void* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const hsize_t n = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (n > kCompressAbove) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t row = n / dims[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], 65536 / std::max<hsize_t>(row, 1)));
    H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.id());
    H5Pset_deflate(dcpl.id(), 4);
  }
  if (H5Lexists(g.id(), name.c_str(), H5P_DEFAULT) > 0)
    H5Ldelete(g.id(), name.c_str(), H5P_DEFAULT);
  Handle d(H5Dcreate2(g.id(), name.c_str(), type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT),
           H5Dclose);
  if (!d) g.fail("cannot create dataset " + name);
  if (n > 0 && H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    g.fail("cannot write dataset " + name);
  return 0;
}

// Refuses a dataset that claims more elements than its file could hold: a damaged or hostile
// file can declare 2^40 rows of unwritten chunks in a few kilobytes. Deflate expands at most
// ~1000:1, so anything past 1024 times the file's size (and past 1 GiB) is not real data.
void check_claimed_size(const Group& g, const Handle& d, const std::string& name, hsize_t n) {
  hsize_t file_bytes = 0;
  Handle file(H5Iget_file_id(d.id()), H5Fclose);
  if (file) H5Fget_filesize(file.id(), &file_bytes);
  const double claimed = 8.0 * static_cast<double>(n);
  if (claimed > std::max(1073741824.0, 1024.0 * static_cast<double>(file_bytes)))
    g.fail("dataset " + name + " claims " + std::to_string(n) + " elements, more than a file of " +
           std::to_string(file_bytes) + " bytes can hold");
}

std::vector<hsize_t> shape(const Handle& d) {
  Handle sp(H5Dget_space(d.id()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(sp.id());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(sp.id(), dims.data(), nullptr);
  return dims;
}

}  // namespace

Handle open_dataset(const Group& g, const std::string& name) {
  if (H5Lexists(g.id(), name.c_str(), H5P_DEFAULT) <= 0) g.fail("missing dataset " + name);
  Handle d(H5Dopen2(g.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d) g.fail("cannot open dataset " + name);
  return d;
}

hid_t Group::write(const std::string& name, const std::vector<hsize_t>& dims,
                   const double* data) const {
  return write_numeric(*this, name, dims, H5T_NATIVE_DOUBLE, data);
}

hid_t Group::write(const std::string& name, const std::vector<hsize_t>& dims,
                   const std::uint64_t* data) const {
  return write_numeric(*this, name, dims, H5T_NATIVE_UINT64, data);
}

void Group::write_strings(const std::string& name, const std::vector<std::string>& v) const {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.id(), H5T_VARIABLE);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  const hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle d(
      H5Dcreate2(id(), name.c_str(), t.id(), space.id(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!d) fail("cannot create dataset " + name);
  std::vector<const char*> ptrs;
  for (const auto& s : v) ptrs.push_back(s.c_str());
  if (n > 0 && H5Dwrite(d.id(), t.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    fail("cannot write dataset " + name);
}

std::vector<double> Group::read_doubles(const std::string& name, std::vector<hsize_t>* dims) const {
  Handle d = open_dataset(*this, name);
  const auto s = shape(d);
  if (dims) *dims = s;
  const hsize_t n = std::accumulate(s.begin(), s.end(), hsize_t{1}, std::multiplies<>());
  check_claimed_size(*this, d, name, n);
  std::vector<double> v(static_cast<std::size_t>(s.empty() ? 1 : n));
  if (!v.empty() && H5Dread(d.id(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("cannot read dataset " + name);
  return v;
}

std::vector<std::uint64_t> Group::read_u64(const std::string& name) const {
  Handle d = open_dataset(*this, name);
  const auto s = shape(d);
  const hsize_t n = std::accumulate(s.begin(), s.end(), hsize_t{1}, std::multiplies<>());
  check_claimed_size(*this, d, name, n);
  std::vector<std::uint64_t> v(static_cast<std::size_t>(n));
  if (!v.empty() && H5Dread(d.id(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    fail("cannot read dataset " + name);
  return v;
}

std::vector<std::string> Group::read_strings(const std::string& name) const {
  Handle d = open_dataset(*this, name);
  const auto s = shape(d);
  const std::size_t n = s.empty() ? 0 : static_cast<std::size_t>(s[0]);
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.id(), H5T_VARIABLE);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  std::vector<char*> ptrs(n, nullptr);
  if (n > 0 && H5Dread(d.id(), t.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, ptrs.data()) < 0)
    fail("cannot read dataset " + name);
  std::vector<std::string> out;
  for (char* p : ptrs) {
    out.emplace_back(p ? p : "");
    H5free_memory(p);
  }
  return out;
}

}  // namespace orbita::io::h5
