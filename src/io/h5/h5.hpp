#pragma once
// Small RAII wrappers over the HDF5 C API, private to orbita_io (the public headers never include
// hdf5.h; tests reach these through orbita::io_internal). Every failing call throws FileError
// naming the file and the object. The wrappers take a file-access property list so the same code
// can later open files with the MPI-IO driver (parallel HDF5) without changes to callers.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace orbita::io::h5 {

// Owns one hid_t and closes it with the right H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer c) : id_(id), close_(c) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  hid_t id() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  // Forgets the id without closing it (for objects of a file that libhdf5 cannot close).
  void abandon() { id_ = H5I_INVALID_HID; }
  void reset() {
    if (id_ >= 0 && close_) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

class File {
 public:
  // Truncates. `sealed`: with the user block that h5::seal fills once the file is closed.
  static File create(const std::filesystem::path& path, bool sealed = false);
  static File open_read(const std::filesystem::path& path);
  static File open_write(const std::filesystem::path& path);  // existing file, read-write
  hid_t id() const { return h_.id(); }
  const std::string& name() const { return name_; }
  void flush() const;
  void close() { h_.reset(); }
  void abandon() { h_.abandon(); }  // leaves the file open: see Handle::abandon

 private:
  // Opens or creates with the shared file-access list (where an MPI-IO driver would be set).
  static File open_with(const std::filesystem::path& path, hid_t (*opener)(const char*, hid_t),
                        const char* failure);
  Handle h_;
  std::string name_;
};

// A group or the file root, with the file name kept for messages.
class Group {
 public:
  Group(const File& f);  // the root group
  Group(Handle h, std::string file, std::string path)
      : h_(std::move(h)), file_(std::move(file)), path_(std::move(path)) {}
  hid_t id() const { return h_.id(); }
  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }

  Group create_group(const std::string& name) const;
  Group open_group(const std::string& name) const;
  bool has(const std::string& name) const;
  std::vector<std::string> children() const;

  // Attributes on this group.
  void attr(const std::string& name, double v) const;
  void attr(const std::string& name, std::int64_t v) const;
  void attr(const std::string& name, const std::string& v) const;
  void attr(const std::string& name, const std::vector<double>& v) const;
  void attr_u32(const std::string& name, const std::vector<std::uint32_t>& v) const;
  void attr_i32(const std::string& name, std::int32_t v) const;
  double attr_double(const std::string& name) const;
  std::int64_t attr_int(const std::string& name) const;
  std::string attr_string(const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& name) const;
  bool has_attr(const std::string& name) const;
  std::vector<std::string> attr_names() const;

  // Datasets. `dims` gives the shape; data is row-major. Larger datasets are chunked and
  // compressed (shuffle + deflate).
  hid_t write(const std::string& name, const std::vector<hsize_t>& dims, const double* data) const;
  hid_t write(const std::string& name, const std::vector<hsize_t>& dims,
              const std::uint64_t* data) const;
  // The same dataset written in blocks of whole chunks, without the array in memory:
  // rows(first, count, out) puts rows [first, first + count) (row-major, dims[1..] per row) into
  // out. The file holds the same values, chunking and compression as write() of the whole array.
  using DoubleRows = std::function<void(hsize_t first, hsize_t count, double* out)>;
  using U64Rows = std::function<void(hsize_t first, hsize_t count, std::uint64_t* out)>;
  void write_rows(const std::string& name, const std::vector<hsize_t>& dims,
                  const DoubleRows& rows) const;
  void write_rows(const std::string& name, const std::vector<hsize_t>& dims,
                  const U64Rows& rows) const;
  void write_strings(const std::string& name, const std::vector<std::string>& v) const;
  // A virtual dataset of the sources' rows one after another (virtual.cpp); `dims` are the
  // dimensions after the first (the rows), as in every source.
  struct VirtualSource {
    std::string file;     // relative to this file's directory
    std::string dataset;  // its path inside that file
    std::uint64_t rows = 0;
  };
  void write_virtual(const std::string& name, std::vector<hsize_t> dims, bool u64,
                     const std::vector<VirtualSource>& sources) const;
  std::vector<double> read_doubles(const std::string& name,
                                   std::vector<hsize_t>* dims = nullptr) const;
  std::vector<std::uint64_t> read_u64(const std::string& name) const;
  std::vector<std::string> read_strings(const std::string& name) const;

  // String/double attributes on a dataset of this group.
  void dataset_attr(const std::string& dataset, const std::string& name,
                    const std::string& v) const;
  void dataset_attr(const std::string& dataset, const std::string& name, double v) const;
  std::string dataset_attr_string(const std::string& dataset, const std::string& name) const;
  double dataset_attr_double(const std::string& dataset, const std::string& name) const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  Handle h_;
  std::string file_;
  std::string path_;
};

// A new creation property list of `plist_class` (H5P_DATASET_CREATE, H5P_GROUP_CREATE) that
// stores no access and modification times in the object: a file written twice from the same
// data has the same bytes.
Handle untimed(hid_t plist_class);

// Opens g/name; throws FileError naming the file and path when it is missing or cannot be opened.
Handle open_dataset(const Group& g, const std::string& name);

// The files a virtual dataset reads (none for an ordinary one), resolved against the directory
// of `file`, the file that holds the dataset (virtual.cpp).
std::vector<std::filesystem::path> virtual_sources(const Handle& dataset,
                                                   const std::filesystem::path& file);

// Disables HDF5's own error printing for the calling thread's error stack; errors become
// exceptions instead. Called by File's constructors.
void silence_errors();

}  // namespace orbita::io::h5
