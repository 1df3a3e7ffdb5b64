// HDF5 files and the root group.
#include "h5/h5.hpp"
#include "h5/seal.hpp"
#include "orbita/core/errors.hpp"

namespace orbita::io::h5 {

void silence_errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

namespace {
Handle fapl() {
  // Latest-format-compatible, default (sec2) driver. A parallel build swaps in H5Pset_fapl_mpio
  // here.
  Handle p(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(p.id(), H5F_LIBVER_V18, H5F_LIBVER_LATEST);
  return p;
}
}  // namespace

Handle untimed(hid_t plist_class) {
  Handle p(H5Pcreate(plist_class), H5Pclose);
  H5Pset_obj_track_times(p.id(), 0);
  return p;
}

File File::create(const std::filesystem::path& path, bool sealed) {
  if (sealed)
    return File::open_with(
        path,
        [](const char* name, hid_t fapl) {
          Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose);
          H5Pset_userblock(fcpl.id(), kSealBytes);
          H5Pset_obj_track_times(fcpl.id(), 0);  // the root group: see untimed()
          return H5Fcreate(name, H5F_ACC_TRUNC, fcpl.id(), fapl);
        },
        "cannot create HDF5 file ");
  return File::open_with(
      path,
      [](const char* name, hid_t fapl) {
        return H5Fcreate(name, H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
      },
      "cannot create HDF5 file ");
}

File File::open_read(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) throw FileError("no such file: " + path.string());
  verify_seal(path);  // before libhdf5 parses a byte of a damaged file
  if (H5Fis_hdf5(path.string().c_str()) <= 0) throw FileError("not an HDF5 file: " + path.string());
  return File::open_with(
      path, [](const char* name, hid_t fapl) { return H5Fopen(name, H5F_ACC_RDONLY, fapl); },
      "cannot open HDF5 file ");
}

File File::open_write(const std::filesystem::path& path) {
  return File::open_with(
      path, [](const char* name, hid_t fapl) { return H5Fopen(name, H5F_ACC_RDWR, fapl); },
      "cannot open HDF5 file for writing: ");
}

File File::open_with(const std::filesystem::path& path, hid_t (*opener)(const char*, hid_t),
                     const char* failure) {
  silence_errors();
  File f;
  f.name_ = path.string();
  Handle p = fapl();
  const hid_t id = opener(f.name_.c_str(), p.id());
  if (id < 0) throw FileError(failure + f.name_);
  f.h_ = Handle(id, H5Fclose);
  return f;
}

void File::flush() const {
  if (H5Fflush(id(), H5F_SCOPE_GLOBAL) < 0) throw FileError("cannot flush " + name_);
}

Group::Group(const File& f) : file_(f.name()), path_("/") {
  hid_t id = H5Gopen2(f.id(), "/", H5P_DEFAULT);
  if (id < 0) throw FileError("cannot open root group of " + f.name());
  h_ = Handle(id, H5Gclose);
}

void Group::fail(const std::string& what) const {
  throw FileError(file_ + ": " + what + " (in " + path_ + ")");
}

Group Group::create_group(const std::string& name) const {
  const Handle gcpl = untimed(H5P_GROUP_CREATE);
  hid_t id = H5Gcreate2(this->id(), name.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT);
  if (id < 0) fail("cannot create group " + name);
  return Group(Handle(id, H5Gclose), file_, path_ == "/" ? "/" + name : path_ + "/" + name);
}

Group Group::open_group(const std::string& name) const {
  if (!has(name)) fail("missing group " + name);
  hid_t id = H5Gopen2(this->id(), name.c_str(), H5P_DEFAULT);
  if (id < 0) fail("cannot open group " + name);
  return Group(Handle(id, H5Gclose), file_, path_ == "/" ? "/" + name : path_ + "/" + name);
}

bool Group::has(const std::string& name) const {
  return H5Lexists(id(), name.c_str(), H5P_DEFAULT) > 0;
}

std::vector<std::string> Group::children() const {
  std::vector<std::string> out;
  H5Literate(
      id(), H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
        static_cast<std::vector<std::string>*>(data)->push_back(name);
        return 0;
      },
      &out);
  return out;
}

}  // namespace orbita::io::h5
