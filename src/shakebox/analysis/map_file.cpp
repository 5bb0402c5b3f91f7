// HDF5 output of the space-time density maps through the C API, compressed row chunks so
// that a 2500-s run (thousands of rows) stays small and reads one period at a time.
#include "shakebox/analysis/map_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <stdexcept>

#include "shakebox/io/atomic_file.hpp"

namespace shakebox::analysis {
namespace {

// Closes an HDF5 identifier when it leaves scope.
struct Owned {
  hid_t id;
  herr_t (*close)(hid_t);
  Owned(hid_t i, herr_t (*c)(hid_t)) : id(i), close(c) {}
  Owned(const Owned&) = delete;
  Owned& operator=(const Owned&) = delete;
  ~Owned() { if (id >= 0) close(id); }
};

hid_t check(hid_t id, const std::filesystem::path& file, const std::string& what) {
  if (id < 0) throw std::runtime_error(file.string() + ": cannot " + what);
  return id;
}

void string_attribute(hid_t object, const char* name, const std::string& value, const std::filesystem::path& file) {
  Owned type(check(H5Tcopy(H5T_C_S1), file, "copy string type"), H5Tclose);
  H5Tset_size(type.id, std::max<std::size_t>(value.size(), 1));
  H5Tset_strpad(type.id, H5T_STR_NULLTERM);
  Owned space(check(H5Screate(H5S_SCALAR), file, "create dataspace"), H5Sclose);
  Owned attr(check(H5Acreate2(object, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT), file,
                   std::string("create attribute ") + name),
             H5Aclose);
  if (H5Awrite(attr.id, type.id, value.c_str()) < 0) throw std::runtime_error(file.string() + ": cannot write attribute");
}

void axis(hid_t h5, const char* name, const std::vector<double>& values, const std::string& unit,
          const std::filesystem::path& file) {
  const hsize_t dims[1] = {values.size()};
  Owned space(check(H5Screate_simple(1, dims, nullptr), file, "create dataspace"), H5Sclose);
  Owned set(check(H5Dcreate2(h5, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), file,
                  std::string("create dataset ") + name),
            H5Dclose);
  if (!values.empty() && H5Dwrite(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw std::runtime_error(file.string() + ": cannot write " + name);
  }
  string_attribute(set.id, "unit", unit, file);
}

}  // namespace

void write_space_time_maps(const std::filesystem::path& file, const std::vector<double>& time,
                           const std::vector<double>& x, const std::vector<MapDataset>& maps) {
  for (const auto& m : maps) {
    if (m.values == nullptr || m.values->size() != time.size() * x.size()) {
      throw std::invalid_argument(file.string() + ": map " + m.name + " does not match its axes");
    }
  }
  io::write_atomic(file, [&](const std::filesystem::path& temporary) {
    Owned h5(check(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), file, "create file"),
             H5Fclose);
    axis(h5.id, "time", time, "s", file);
    axis(h5.id, "x", x, "m", file);
    for (const auto& m : maps) {
      const hsize_t dims[2] = {time.size(), x.size()};
      Owned space(check(H5Screate_simple(2, dims, nullptr), file, "create dataspace"), H5Sclose);
      Owned plist(check(H5Pcreate(H5P_DATASET_CREATE), file, "create property list"), H5Pclose);
      if (dims[0] > 0 && dims[1] > 0) {
        const hsize_t chunk[2] = {std::min<hsize_t>(dims[0], 64), dims[1]};
        H5Pset_chunk(plist.id, 2, chunk);
        if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) > 0) H5Pset_deflate(plist.id, 4);
      }
      Owned set(check(H5Dcreate2(h5.id, m.name.c_str(), H5T_IEEE_F32LE, space.id, H5P_DEFAULT, plist.id, H5P_DEFAULT),
                      file, "create dataset " + m.name),
                H5Dclose);
      if (!m.values->empty() &&
          H5Dwrite(set.id, H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, m.values->data()) < 0) {
        throw std::runtime_error(file.string() + ": cannot write " + m.name);
      }
      string_attribute(set.id, "unit", m.unit, file);
      string_attribute(set.id, "description", m.description, file);
    }
  });
}

}  // namespace shakebox::analysis
