// HDF5 C API: the two axes as float64, the map as float32, shapes checked against each other.
#include "shakebox/analysis/long_run_map.hpp"

#include <hdf5.h>

#include <stdexcept>

namespace shakebox::analysis {
namespace {

struct Owned {
  hid_t id;
  herr_t (*close)(hid_t);
  Owned(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() {
    if (id >= 0) close(id);
  }
};

// Silences HDF5's own error stack printing; errors become exceptions here.
struct QuietHdf5 {
  H5E_auto2_t func = nullptr;
  void* data = nullptr;
  QuietHdf5() {
    H5Eget_auto2(H5E_DEFAULT, &func, &data);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5() { H5Eset_auto2(H5E_DEFAULT, func, data); }
  QuietHdf5(const QuietHdf5&) = delete;
  QuietHdf5& operator=(const QuietHdf5&) = delete;
};

std::vector<hsize_t> shape(hid_t set) {
  Owned space(H5Dget_space(set), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> dims(static_cast<std::size_t>(rank > 0 ? rank : 0));
  if (rank > 0) H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  return dims;
}

template <typename T>
std::vector<T> read_all(hid_t file, const std::string& name, hid_t type, std::vector<hsize_t>& dims,
                        const std::filesystem::path& path) {
  Owned set(H5Dopen2(file, name.c_str(), H5P_DEFAULT), H5Dclose);
  if (set.id < 0) throw std::runtime_error(path.string() + ": no dataset /" + name);
  dims = shape(set.id);
  std::size_t n = 1;
  for (hsize_t d : dims) n *= static_cast<std::size_t>(d);
  std::vector<T> out(n);
  if (n > 0 && H5Dread(set.id, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
    throw std::runtime_error(path.string() + ": cannot read /" + name);
  }
  return out;
}

}  // namespace

SpaceTimeMap read_space_time_map(const std::filesystem::path& path, const std::string& dataset) {
  const QuietHdf5 quiet;
  Owned file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (file.id < 0) throw std::runtime_error(path.string() + ": not a readable HDF5 file");
  SpaceTimeMap m;
  std::vector<hsize_t> dims;
  m.time = read_all<double>(file.id, "time", H5T_NATIVE_DOUBLE, dims, path);
  m.x = read_all<double>(file.id, "x", H5T_NATIVE_DOUBLE, dims, path);
  m.value = read_all<float>(file.id, dataset, H5T_NATIVE_FLOAT, dims, path);
  if (dims.size() != 2 || dims[0] != m.time.size() || dims[1] != m.x.size()) {
    throw std::runtime_error(path.string() + ": /" + dataset + " does not match /time and /x");
  }
  return m;
}

}  // namespace shakebox::analysis
