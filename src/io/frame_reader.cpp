#include "io/frame_reader.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "core/error.hpp"
#include "io/hdf5_element.hpp"

namespace isph {

namespace {

class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

class FrameFile {
 public:
  FrameFile(hid_t file, std::string name) : file_(file), name_(std::move(name)) {}

  [[noreturn]] void fail(const std::string& what) const { throw IoError(name_ + ": " + what); }

  bool has(const char* dataset) const { return H5Lexists(file_, dataset, H5P_DEFAULT) > 0; }

  /// Read a dataset of `rows` x `columns` (columns 1: a 1-D dataset) into `out` (room for rows x columns values of
  /// `type`), converting to `type`.
  void read(const char* dataset, hid_t type, std::size_t rows, int columns, void* out) const {
    if (!has(dataset)) fail(std::string("dataset '") + dataset + "' is missing");
    Handle d(H5Dopen2(file_, dataset, H5P_DEFAULT), H5Dclose);
    if (!d.ok()) fail(std::string("dataset '") + dataset + "' cannot be opened");
    Handle space(H5Dget_space(d.get()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.get());
    hsize_t dims[2] = {0, 0};
    if (rank != (columns == 1 ? 1 : 2) || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0 ||
        dims[0] != rows || (columns > 1 && dims[1] != static_cast<hsize_t>(columns)))
      fail(std::string("dataset '") + dataset + "' has the wrong shape (expected " + std::to_string(rows) +
           (columns > 1 ? " x " + std::to_string(columns) : std::string()) + ")");
    // Only numeric classes convert; a string or compound dataset under a known name is a corrupt frame.
    Handle file_type(H5Dget_type(d.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(file_type.get());
    if (cls != H5T_INTEGER && cls != H5T_FLOAT) fail(std::string("dataset '") + dataset + "' is not numeric");
    if (rows > 0 && H5Dread(d.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
      fail(std::string("dataset '") + dataset + "' cannot be read");
  }

  std::size_t rows_of(const char* dataset) const {
    if (!has(dataset)) fail(std::string("dataset '") + dataset + "' is missing");
    Handle d(H5Dopen2(file_, dataset, H5P_DEFAULT), H5Dclose);
    Handle space(H5Dget_space(d.get()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    const int rank = H5Sget_simple_extent_ndims(space.get());
    if (!d.ok() || rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) < 0)
      fail(std::string("dataset '") + dataset + "' is unreadable");
    return dims[0];
  }

  template <class T>
  bool attribute(const char* name, hid_t type, T& value, bool required) const {
    if (H5Aexists(file_, name) <= 0) {
      if (required) fail(std::string("root attribute '") + name + "' is missing");
      return false;
    }
    Handle a(H5Aopen(file_, name, H5P_DEFAULT), H5Aclose);
    Handle space(a.ok() ? H5Aget_space(a.get()) : -1, H5Sclose);
    if (!a.ok() || !space.ok() || H5Sget_simple_extent_npoints(space.get()) != 1)
      fail(std::string("root attribute '") + name + "' is not a scalar");
    Handle attr_type(H5Aget_type(a.get()), H5Tclose);
    const H5T_class_t cls = H5Tget_class(attr_type.get());
    if ((cls != H5T_INTEGER && cls != H5T_FLOAT) || H5Aread(a.get(), type, &value) < 0)
      fail(std::string("root attribute '") + name + "' cannot be read as a number");
    return true;
  }

 private:
  hid_t file_;
  std::string name_;
};

template <int Dim>
FrameData<Dim> read_open_frame(hid_t file, const std::string& name) {
  FrameFile f(file, name);
  FrameData<Dim> out;
  std::int32_t dimension = 0;
  f.attribute("dimension", H5T_NATIVE_INT32, dimension, true);
  if (dimension != Dim)
    f.fail("the frame is " + std::to_string(dimension) + "D, the case is " + std::to_string(Dim) + "D");
  f.attribute("time", H5T_NATIVE_DOUBLE, out.state.time, true);
  f.attribute("step", H5T_NATIVE_INT64, out.state.step, true);
  if (!std::isfinite(out.state.time) || out.state.time < 0.0 || out.state.step < 0)
    f.fail("attributes time or step are negative or not finite");

  const std::size_t n = f.rows_of("id");
  // A frame claims its own size; refuse sizes that cannot be real before allocating for them.
  if (n > static_cast<std::size_t>(1) << 34) f.fail("claims " + std::to_string(n) + " particles");
  auto& p = out.particles;
  p.resize_owned(n);
  // Every field of the particle store under its own name (Particles::for_each_field): the schema's fields must be
  // there; the restart extensions make the frame restartable only if all of them are.
  bool has_restart_fields = true;
  p.for_each_field([&](const char* field, FrameRole role, auto&) {
    if (role == FrameRole::restart) has_restart_fields &= f.has(field);
  });
  p.for_each_field([&](const char* field, FrameRole role, auto& values) {
    using T = typename std::decay_t<decltype(values)>::value_type;
    if (role == FrameRole::schema || has_restart_fields)
      f.read(field, Hdf5Element<T>::type(), n, Hdf5Element<T>::columns, hdf5_data(values));
  });
  out.restartable = has_restart_fields;
  if (out.restartable) {
    out.restartable &= f.attribute("next_frame", H5T_NATIVE_INT64, out.state.next_frame, false);
    out.restartable &= f.attribute("next_output", H5T_NATIVE_DOUBLE, out.state.next_output, false);
    out.restartable &= f.attribute("next_probe", H5T_NATIVE_DOUBLE, out.state.next_probe, false);
    std::int32_t checkpoint = 0;
    f.attribute("checkpoint", H5T_NATIVE_INT32, checkpoint, false);
    out.state.checkpoint = checkpoint != 0;
  } else {
    // What add() gives a particle generated at this position: no group, no mass, reference = position.
    std::fill(p.group.begin(), p.group.end(), -1);
    p.reference = p.position;
  }
  std::unordered_set<std::int64_t> seen;
  seen.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string particle = "particle id " + std::to_string(p.id[i]);
    if (!p.position[i].allFinite() || !p.velocity[i].allFinite() || !std::isfinite(p.pressure[i]) ||
        !std::isfinite(p.density[i]) || !(p.density[i] > 0.0))
      f.fail(particle + " has a non-finite position, velocity, pressure or density");
    if (p.kind[i] < 0 || p.kind[i] > 2) f.fail(particle + " has unknown kind " + std::to_string(p.kind[i]));
    if (!seen.insert(p.id[i]).second) f.fail(particle + " appears twice");
    p.free_surface[i] = p.free_surface[i] ? 1 : 0;
    if (!out.restartable) continue;
    if (!(p.mass[i] > 0.0 && std::isfinite(p.mass[i]))) f.fail(particle + " has a non-positive mass");
    if ((p.kind[i] == 0) != (p.group[i] < 0)) f.fail(particle + " has a wall group inconsistent with its kind");
    if (!p.reference[i].allFinite()) f.fail(particle + " has a non-finite reference position");
  }
  return out;
}

}  // namespace

int frame_dimension(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) return 0;
  std::int32_t d = 0;
  try {
    FrameFile(file.get(), path).attribute("dimension", H5T_NATIVE_INT32, d, true);
  } catch (const IoError&) {
    return 0;
  }
  return d;
}

template <int Dim>
FrameData<Dim> read_frame(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw IoError(path + ": cannot open as an HDF5 frame (missing, unreadable or not HDF5)");
  return read_open_frame<Dim>(file.get(), path);
}

template <int Dim>
FrameData<Dim> read_frame_image(const void* data, std::size_t size, const std::string& name) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  // The core driver reads the file from memory; the image is copied, so `data` may be const.
  if (H5Pset_fapl_core(fapl.get(), 1 << 16, 0) < 0 || H5Pset_file_image(fapl.get(), const_cast<void*>(data), size) < 0)
    throw IoError(name + ": cannot set up an in-memory HDF5 image");
  Handle file(H5Fopen(name.c_str(), H5F_ACC_RDONLY, fapl.get()), H5Fclose);
  if (!file.ok()) throw IoError(name + ": not an HDF5 file");
  return read_open_frame<Dim>(file.get(), name);
}

template FrameData<2> read_frame<2>(const std::string&);
template FrameData<3> read_frame<3>(const std::string&);
template FrameData<2> read_frame_image<2>(const void*, std::size_t, const std::string&);
template FrameData<3> read_frame_image<3>(const void*, std::size_t, const std::string&);

}  // namespace isph
