#include "particles/particles.hpp"

#include <cassert>

#include "core/error.hpp"

namespace isph {

template <int Dim>
void Particles<Dim>::add(const Vec<Dim>& x, Kind k, std::int32_t group_index, double particle_mass, double rho,
                         std::int64_t particle_id) {
  assert(n_ghost() == 0);
  // Every field gets an entry (zero unless set below), so a new field needs no line here.
  for_each_field([](const char*, FrameRole, auto& field) {
    field.push_back(zero_value<typename std::decay_t<decltype(field)>::value_type>());
  });
  position.back() = x;
  density.back() = rho;
  mass.back() = particle_mass;
  kind.back() = static_cast<std::int32_t>(k);
  group.back() = group_index;
  id.back() = particle_id;
  reference.back() = x;
  n_owned_ = size();
}

template <int Dim>
void Particles<Dim>::resize_owned(std::size_t n) {
  for_each_field([n](const char*, FrameRole, auto& field) {
    field.resize(n, zero_value<typename std::decay_t<decltype(field)>::value_type>());
  });
  n_owned_ = n;
}

template <int Dim>
void Particles<Dim>::remove_ghosts() {
  for_each_field([n = n_owned_](const char*, FrameRole, auto& field) { field.resize(n); });
}

template <int Dim>
void Particles<Dim>::add_ghost(std::size_t source, const Vec<Dim>& x) {
  for_each_field([source](const char*, FrameRole, auto& field) { field.push_back(field[source]); });
  position.back() = x;
}

template <int Dim>
void Particles<Dim>::resize_ghosts(std::size_t n_ghost) {
  for_each_field([n = n_owned_ + n_ghost](const char*, FrameRole, auto& field) { field.resize(n); });
}

template <int Dim>
void Particles<Dim>::append_owned(std::size_t count) {
  ISPH_VERIFY(n_ghost() == 0, "append_owned with " << n_ghost() << " ghosts");
  resize_owned(n_owned_ + count);
}

template <int Dim>
void Particles<Dim>::permute(const std::vector<std::int32_t>& order) {
  ISPH_VERIFY(n_ghost() == 0 && order.size() == size(),
              "permute: " << order.size() << " indices for " << size() << " particles, " << n_ghost() << " ghosts");
  for_each_field([&order](const char*, FrameRole, auto& field) {
    auto old = field;
    for (std::size_t k = 0; k < order.size(); ++k) field[k] = old[order[k]];
  });
}

template <int Dim>
std::size_t Particles<Dim>::compact(const std::vector<char>& keep) {
  ISPH_VERIFY(n_ghost() == 0 && keep.size() == size(),
              "compact: " << keep.size() << " flags for " << size() << " particles, " << n_ghost() << " ghosts");
  std::size_t dropped = 0;
  for_each_field([&keep, &dropped](const char*, FrameRole, auto& field) {
    std::size_t w = 0;
    for (std::size_t r = 0; r < field.size(); ++r)
      if (keep[r]) field[w++] = field[r];
    dropped = field.size() - w;
    field.resize(w);
  });
  n_owned_ = size();
  return dropped;
}

template <int Dim>
std::size_t Particles<Dim>::count_kind(Kind k) const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < n_owned_; ++i) n += kind[i] == static_cast<std::int32_t>(k);
  return n;
}

template class Particles<2>;
template class Particles<3>;

}  // namespace isph
