#pragma once
// Structural damage to a copy of a snapshot, through the HDF5 C API: each call opens the file
// read-write, makes one change and closes it; a failing call throws std::runtime_error.
#include <hdf5.h>

#include <filesystem>
#include <string>
#include <vector>

namespace orbita_fuzz::h5edit {

struct Object {
  std::string path;  // "/PartType0/Masses"
  bool group = false;
  std::vector<hsize_t> dims;  // datasets
  bool numeric = false;       // datasets of integer or float type
};
struct Attribute {
  std::string object;  // "/Header"
  std::string name;
  bool is_string = false;
  hssize_t points = 1;
};
struct Layout {
  std::vector<Object> objects;
  std::vector<Attribute> attributes;
};

Layout scan(const std::filesystem::path& file);

void unlink(const std::filesystem::path& file, const std::string& path);
void delete_attribute(const std::filesystem::path& file, const std::string& object,
                      const std::string& name);
void attribute_doubles(const std::filesystem::path& file, const std::string& object,
                       const std::string& name, const std::vector<double>& v, bool scalar);
void attribute_string(const std::filesystem::path& file, const std::string& object,
                      const std::string& name, const std::string& v, hsize_t points = 0);
void attribute_null(const std::filesystem::path& file, const std::string& object,
                    const std::string& name);

// Replaces the dataset at `path` by one of `type` and `dims` (with `max` as maximal dims when
// given: chunked, nothing written, so huge extents cost no disk), keeping its attributes. `data`
// may be null (fill values).
void replace_dataset(const std::filesystem::path& file, const std::string& path, hid_t type,
                     const std::vector<hsize_t>& dims, const void* data, bool unlimited = false);
// Reads a numeric dataset as doubles, lets `edit` change the values (not the count), writes back.
template <class Edit>
void edit_values(const std::filesystem::path& file, const std::string& path, Edit edit);
std::vector<double> read_values(const std::filesystem::path& file, const std::string& path);
void write_values(const std::filesystem::path& file, const std::string& path,
                  const std::vector<double>& v);

void soft_link(const std::filesystem::path& file, const std::string& path,
               const std::string& target);
void hard_link(const std::filesystem::path& file, const std::string& path,
               const std::string& target);
void external_link(const std::filesystem::path& file, const std::string& path,
                   const std::string& other_file, const std::string& target);
// Puts a string dataset (or a group) where a dataset or group was.
void replace_with_strings(const std::filesystem::path& file, const std::string& path);
void replace_with_group(const std::filesystem::path& file, const std::string& path);

template <class Edit>
void edit_values(const std::filesystem::path& file, const std::string& path, Edit edit) {
  std::vector<double> v = read_values(file, path);
  edit(v);
  write_values(file, path, v);
}

}  // namespace orbita_fuzz::h5edit
