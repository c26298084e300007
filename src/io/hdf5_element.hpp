#pragma once
// The HDF5 memory type and the number of columns of a particle field's element type, so that the frame writer and
// reader handle every field of Particles::for_each_field the same way: scalars are 1-D datasets of N rows, Eigen
// vectors N x Dim datasets (fixed-size Eigen vectors are Dim packed doubles, so they are written in place).
#include <hdf5.h>

#include <cstdint>

#include "core/vec.hpp"

namespace isph {

template <class T>
struct Hdf5Element;

template <>
struct Hdf5Element<double> {
  static hid_t type() { return H5T_NATIVE_DOUBLE; }
  static constexpr int columns = 1;
};
template <>
struct Hdf5Element<std::int32_t> {
  static hid_t type() { return H5T_NATIVE_INT32; }
  static constexpr int columns = 1;
};
template <>
struct Hdf5Element<std::int64_t> {
  static hid_t type() { return H5T_NATIVE_INT64; }
  static constexpr int columns = 1;
};
template <>
struct Hdf5Element<std::uint8_t> {
  static hid_t type() { return H5T_NATIVE_UINT8; }
  static constexpr int columns = 1;
};
template <int Dim>
struct Hdf5Element<Vec<Dim>> {
  static_assert(sizeof(Vec<Dim>) == Dim * sizeof(double), "Vec must be packed");
  static hid_t type() { return H5T_NATIVE_DOUBLE; }
  static constexpr int columns = Dim;
};

/// The first scalar of a field's storage, for H5Dwrite/H5Dread.
template <class T>
auto* hdf5_data(std::vector<T>& v) {
  if constexpr (Hdf5Element<T>::columns == 1) {
    return v.data();
  } else {
    return v.data()->data();
  }
}
template <class T>
const auto* hdf5_data(const std::vector<T>& v) {
  if constexpr (Hdf5Element<T>::columns == 1) {
    return v.data();
  } else {
    return v.data()->data();
  }
}

}  // namespace isph
