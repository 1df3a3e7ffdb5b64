#pragma once
// A 1-D-growable HDF5 dataset of shape (rows, inner...), chunked, for time series.
#include <string>
#include <vector>

#include "h5/h5.hpp"

namespace orbita::io {

class ExtendibleDataset {
 public:
  // Creates `name` in `g` with row shape `inner` (empty for scalars per row).
  ExtendibleDataset(const h5::Group& g, const std::string& name, std::vector<hsize_t> inner,
                    const std::string& units, const std::string& description);
  // Opens an existing one (resume).
  ExtendibleDataset(const h5::Group& g, const std::string& name);

  std::size_t row_size() const { return row_; }
  hsize_t rows() const { return rows_; }
  // Appends `n` rows from `data` (n * row_size values).
  void append(const double* data, std::size_t n);
  void truncate(hsize_t rows);

  void abandon() { d_.abandon(); }  // after a failed write: see h5::Handle::abandon

 private:
  h5::Handle d_;
  std::vector<hsize_t> inner_;
  std::size_t row_ = 1;
  hsize_t rows_ = 0;
  std::string name_, file_;
};

}  // namespace orbita::io
