#include "timeseries/extendible.hpp"

#include "orbita/core/errors.hpp"

namespace orbita::io {

ExtendibleDataset::ExtendibleDataset(const h5::Group& g, const std::string& name,
                                     std::vector<hsize_t> inner, const std::string& units,
                                     const std::string& description)
    : inner_(std::move(inner)), name_(name), file_(g.file()) {
  for (hsize_t d : inner_) row_ *= d;
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED},
      chunk{std::max<hsize_t>(1, 8192 / std::max<std::size_t>(row_, 1))};
  for (hsize_t d : inner_) {
    dims.push_back(d);
    maxdims.push_back(d);
    chunk.push_back(d);
  }
  h5::Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()),
                   H5Sclose);
  h5::Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_chunk(dcpl.id(), static_cast<int>(chunk.size()), chunk.data());
  d_ = h5::Handle(H5Dcreate2(g.id(), name.c_str(), H5T_NATIVE_DOUBLE, space.id(), H5P_DEFAULT,
                             dcpl.id(), H5P_DEFAULT),
                  H5Dclose);
  if (!d_) g.fail("cannot create dataset " + name);
  g.dataset_attr(name, "units", units);
  g.dataset_attr(name, "description", description);
}

ExtendibleDataset::ExtendibleDataset(const h5::Group& g, const std::string& name)
    : name_(name), file_(g.file()) {
  d_ = h5::Handle(H5Dopen2(g.id(), name.c_str(), H5P_DEFAULT), H5Dclose);
  if (!d_) g.fail("missing dataset " + name);
  h5::Handle sp(H5Dget_space(d_.id()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(sp.id());
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(sp.id(), dims.data(), nullptr);
  rows_ = dims[0];
  inner_.assign(dims.begin() + 1, dims.end());
  for (hsize_t d : inner_) row_ *= d;
}

void ExtendibleDataset::append(const double* data, std::size_t n) {
  if (n == 0) return;
  std::vector<hsize_t> dims{rows_ + n}, start{rows_}, count{n};
  for (hsize_t d : inner_) {
    dims.push_back(d);
    start.push_back(0);
    count.push_back(d);
  }
  if (H5Dset_extent(d_.id(), dims.data()) < 0)
    throw FileError(file_ + ": cannot extend dataset " + name_);
  h5::Handle fs(H5Dget_space(d_.id()), H5Sclose);
  H5Sselect_hyperslab(fs.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  h5::Handle ms(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  if (H5Dwrite(d_.id(), H5T_NATIVE_DOUBLE, ms.id(), fs.id(), H5P_DEFAULT, data) < 0)
    throw FileError(file_ + ": cannot write dataset " + name_);
  rows_ += n;
}

void ExtendibleDataset::truncate(hsize_t rows) {
  if (rows >= rows_) return;
  std::vector<hsize_t> dims{rows};
  for (hsize_t d : inner_) dims.push_back(d);
  if (H5Dset_extent(d_.id(), dims.data()) < 0)
    throw FileError(file_ + ": cannot truncate dataset " + name_);
  rows_ = rows;
}

}  // namespace orbita::io
