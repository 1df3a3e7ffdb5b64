// HDF5 datasets: fixed-size numeric arrays (chunked + compressed when large) and string lists.
#include <algorithm>
#include <functional>
#include <numeric>

#include "h5/h5.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::h5 {

namespace {

constexpr hsize_t kCompressAbove = 4096;  // elements; small datasets stay contiguous

// A new dataset g/name (replacing one of that name) of `dims`, chunked and compressed when large;
// `block_rows` is set to the rows of one chunk (all rows when contiguous).
Handle create_numeric(const Group& g, const std::string& name, const std::vector<hsize_t>& dims,
                      hid_t type, hsize_t& block_rows) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  const hsize_t n = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  Handle dcpl = untimed(H5P_DATASET_CREATE);
  block_rows = dims.empty() ? 1 : dims[0];
  if (n > kCompressAbove) {
    std::vector<hsize_t> chunk = dims;
    const hsize_t row = n / dims[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], 65536 / std::max<hsize_t>(row, 1)));
    H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.id());
    H5Pset_deflate(dcpl.id(), 4);
    block_rows = chunk[0];
  }
  if (H5Lexists(g.id(), name.c_str(), H5P_DEFAULT) > 0)
    H5Ldelete(g.id(), name.c_str(), H5P_DEFAULT);
  Handle d(H5Dcreate2(g.id(), name.c_str(), type, space.id(), H5P_DEFAULT, dcpl.id(), H5P_DEFAULT),
           H5Dclose);
  if (!d) g.fail("cannot create dataset " + name);
  return d;
}

hid_t write_numeric(const Group& g, const std::string& name, const std::vector<hsize_t>& dims,
                    hid_t type, const void* data) {
  hsize_t block_rows = 0;
  const Handle d = create_numeric(g, name, dims, type, block_rows);
  const hsize_t n = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  if (n > 0 && H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    g.fail("cannot write dataset " + name);
  return 0;
}

// write_numeric from rows made one chunk at a time (Group::write_rows).
template <class T>
void write_numeric_rows(const Group& g, const std::string& name, const std::vector<hsize_t>& dims,
                        hid_t type, const std::function<void(hsize_t, hsize_t, T*)>& rows) {
  hsize_t block_rows = 0;
  const Handle d = create_numeric(g, name, dims, type, block_rows);
  const hsize_t n = std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<>());
  if (n == 0) return;
  if (dims.empty()) {  // a scalar: one value
    T v{};
    rows(0, 1, &v);
    if (H5Dwrite(d.id(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &v) < 0)
      g.fail("cannot write dataset " + name);
    return;
  }
  const hsize_t row = n / dims[0];
  std::vector<T> buf(static_cast<std::size_t>(block_rows * row));
  Handle file_space(H5Dget_space(d.id()), H5Sclose);
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  for (hsize_t first = 0; first < dims[0]; first += block_rows) {
    start[0] = first;
    count[0] = std::min(block_rows, dims[0] - first);
    rows(first, count[0], buf.data());
    Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr),
                     H5Sclose);
    if (H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(),
                            nullptr) < 0 ||
        H5Dwrite(d.id(), type, mem_space.id(), file_space.id(), H5P_DEFAULT, buf.data()) < 0)
      g.fail("cannot write dataset " + name);
  }
}

// Refuses a dataset that claims more elements than its file could hold: a damaged or hostile
// file can declare 2^40 rows of unwritten chunks in a few kilobytes. Deflate expands at most
// ~1000:1, so anything past 1024 times the file's size (and past 1 GiB) is not real data.
void check_claimed_size(const Group& g, const Handle& d, const std::string& name, hsize_t n) {
  hsize_t file_bytes = 0;
  Handle file(H5Iget_file_id(d.id()), H5Fclose);
  if (file) H5Fget_filesize(file.id(), &file_bytes);
  // A virtual dataset's rows are in its source files: they must all be there (HDF5 would read
  // a missing one as zeros), and they bound what it can hold.
  for (const auto& src : virtual_sources(d, g.file())) {
    std::error_code ec;
    const auto bytes = std::filesystem::file_size(src, ec);
    if (ec)
      g.fail("dataset " + name + " reads its rows from " + src.string() + ", which is missing");
    file_bytes += bytes;
  }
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

void Group::write_rows(const std::string& name, const std::vector<hsize_t>& dims,
                       const DoubleRows& rows) const {
  write_numeric_rows<double>(*this, name, dims, H5T_NATIVE_DOUBLE, rows);
}

void Group::write_rows(const std::string& name, const std::vector<hsize_t>& dims,
                       const U64Rows& rows) const {
  write_numeric_rows<std::uint64_t>(*this, name, dims, H5T_NATIVE_UINT64, rows);
}

void Group::write_strings(const std::string& name, const std::vector<std::string>& v) const {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.id(), H5T_VARIABLE);
  H5Tset_cset(t.id(), H5T_CSET_UTF8);
  const hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle d(H5Dcreate2(id(), name.c_str(), t.id(), space.id(), H5P_DEFAULT,
                      untimed(H5P_DATASET_CREATE).id(), H5P_DEFAULT),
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
