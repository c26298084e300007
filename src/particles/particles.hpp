#pragma once
// The particle store: one contiguous array per field (structure of arrays).
//
// Terms used throughout isph:
//   owned particle  a particle this process integrates in time; owned particles occupy [0, n_owned()).
//   ghost particle  a read-only copy of a particle (from a periodic image or, with MPI, from another rank),
//                   appended after the owned ones: [n_owned(), size()). Ghosts carry the id of their source and
//                   are rebuilt every step; they are never written to frames.
//   kind            fluid, fixed wall or moving wall (the frame schema's `kind` dataset, docs/output.md).
//
// Only fields that persist from one step to the next live here; schemes keep their scratch arrays themselves.
// Every field is listed once in for_each_field(), so resizing, permuting (reordering by cell) and ghost copies
// can never forget one.
#include <cstdint>
#include <type_traits>
#include <vector>

#include "core/vec.hpp"

namespace isph {

enum class Kind : std::int32_t { fluid = 0, fixed_wall = 1, moving_wall = 2 };

inline bool is_wall(std::int32_t k) { return k != static_cast<std::int32_t>(Kind::fluid); }
inline bool is_fluid(std::int32_t k) { return k == static_cast<std::int32_t>(Kind::fluid); }

/// How a field appears in a frame file (docs/output.md): part of the schema other tools read, or one of the
/// documented extensions that make a frame a restart point.
enum class FrameRole { schema, restart };

/// The value a new entry of a field starts with: zero (Eigen vectors are not zero-initialised by default).
template <class T>
T zero_value() {
  if constexpr (std::is_arithmetic_v<T>) {
    return T(0);
  } else {
    return T::Zero();
  }
}

template <int Dim>
class Particles {
 public:
  // Persistent fields, indexed by particle.
  std::vector<Vec<Dim>> position;
  std::vector<Vec<Dim>> velocity;
  std::vector<double> pressure;
  std::vector<double> density;
  std::vector<double> mass;
  std::vector<std::int32_t> kind;
  std::vector<std::int32_t> group;  ///< wall group index (motion, forces); -1 for fluid
  std::vector<std::int64_t> id;     ///< stable across frames and reorderings
  std::vector<std::uint8_t> free_surface;
  std::vector<Vec<Dim>> reference;  ///< walls: position at t = 0, which a prescribed motion maps to r(t)
  /// walls: unit normal of the wall face at t = 0, pointing out of the solid towards the fluid (zero for fluid)
  std::vector<Vec<Dim>> wall_normal;
  /// fluid: the pressure gradient of the last step (the corrected SPH gradient of the ISPH correction; rho0 g
  /// at the start), with which the pressure is continued through walls and up to the free surface
  std::vector<Vec<Dim>> pressure_gradient;

  /// Apply f(name, role, array) to every field array. This is the one list of fields: resizing, permuting
  /// (reordering by cell), ghost copies, add(), and the frame writer and reader (where `name` is the dataset name)
  /// all go through it, so adding a field means adding it here and nowhere else.
  template <class F>
  void for_each_field(F&& f) {
    visit_fields(*this, f);
  }
  template <class F>
  void for_each_field(F&& f) const {
    visit_fields(*this, f);
  }

  std::size_t size() const { return id.size(); }
  std::size_t n_owned() const { return n_owned_; }
  std::size_t n_ghost() const { return size() - n_owned_; }

  /// Append one owned particle (only valid while there are no ghosts).
  void add(const Vec<Dim>& x, Kind k, std::int32_t group_index, double particle_mass, double rho,
           std::int64_t particle_id);

  /// Drop all ghost copies, leaving the owned particles.
  void remove_ghosts();

  /// Append a ghost copy of particle `source` at position `x` (a periodic image or a halo copy).
  void add_ghost(std::size_t source, const Vec<Dim>& x);

  /// Reorder the owned particles: new particle k is old particle order[k]. Requires no ghosts.
  void permute(const std::vector<std::int32_t>& order);

  /// Keep only the owned particles for which keep[i] is true (no ghosts allowed); returns how many were dropped.
  std::size_t compact(const std::vector<char>& keep);

  /// Make every field n entries long and all of them owned, with no ghosts (a frame reader then fills the fields;
  /// new entries are zero).
  void resize_owned(std::size_t n);

  std::size_t count_kind(Kind k) const;

 private:
  template <class Self, class F>
  static void visit_fields(Self& self, F& f) {
    f("position", FrameRole::schema, self.position);
    f("velocity", FrameRole::schema, self.velocity);
    f("pressure", FrameRole::schema, self.pressure);
    f("density", FrameRole::schema, self.density);
    f("kind", FrameRole::schema, self.kind);
    f("free_surface", FrameRole::schema, self.free_surface);
    f("id", FrameRole::schema, self.id);
    f("group", FrameRole::restart, self.group);
    f("mass", FrameRole::restart, self.mass);
    f("reference_position", FrameRole::restart, self.reference);
    f("wall_normal", FrameRole::restart, self.wall_normal);
    f("pressure_gradient", FrameRole::restart, self.pressure_gradient);
  }

  std::size_t n_owned_ = 0;
};

}  // namespace isph
