#include "geometry/scene.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <unordered_map>

#include "core/error.hpp"
#include "core/text.hpp"
#include "kernels/kernel.hpp"
#include "neighbours/cell_grid.hpp"

namespace isph {

namespace {

/// Linear (Airy) theory of the wave eta = a cos(k x + phase) travelling towards +x over a flat bed at the box's
/// bottom, depth d from the bed to the box top: omega^2 = g k tanh(k d) and, at t = 0,
///   u = a omega cosh(k z') / sinh(k d) cos(k x + phase),  w = a omega sinh(k z') / sinh(k d) sin(k x + phase),
/// z' the height above the bed (e.g. Dean & Dalrymple 1991, ch. 3). Particles above the still level (crests) get
/// the same expressions continued upwards.
template <int Dim>
Vec<Dim> progressive_wave_velocity(const GeometryBlock& g, double gravity, const Vec<Dim>& x) {
  const int up = Dim - 1;
  const double k = 2.0 * M_PI / g.wave_length, depth = g.max[up] - g.min[up], z = x[up] - g.min[up];
  const double omega = std::sqrt(gravity * k * std::tanh(k * depth));
  const double theta = k * x[0] + g.wave_phase, scale = g.wave_amplitude * omega / std::sinh(k * depth);
  Vec<Dim> u = Vec<Dim>::Zero();
  u[0] = scale * std::cosh(k * z) * std::cos(theta);
  u[up] = scale * std::sinh(k * z) * std::sin(theta);
  return u;
}

/// Whether the lattice point x of a fluid_box with a surface wave eta(x) = A cos(2 pi x / L + phase) lies under the
/// wave. The column of cells at x keeps its lowest n rows, n = floor(F(x + dx/2)) - floor(F(x - dx/2)) with
/// F(s) = int_{min_x}^{s} (H + eta) / dx^2 the fluid's cumulative volume in particles (H the box's height): the
/// counts are the cumulative volume rounded, so every run of columns holds the wave's volume to one particle and
/// the staircase's long waves are the wave's. Rounding each column on its own (keeping the cells whose centre
/// lies below the surface, the rule before 2026-12-22) quantises eta to whole rows: at an amplitude of 1.5 dx,
/// the progressive wave's, the fundamental of that staircase is 1.2 dx (20% low), and the wave started with the
/// velocities of the full amplitude.
template <int Dim>
bool under_surface_wave(const GeometryBlock& g, const Vec<Dim>& x, double dx) {
  const int up = Dim - 1;
  const double H = g.max[up] - g.min[up], k = 2.0 * M_PI / g.wave_length;
  auto volume = [&](double s) {  // F(s), in particles; the constant at min_x is common to both ends
    return (H * (s - g.min[0]) + g.wave_amplitude / k * std::sin(k * s + g.wave_phase)) / (dx * dx);
  };
  // 1e-9: a column of a flat surface holds H / dx rows exactly; without it round-off could move a particle
  // between neighbouring columns.
  const double rows = std::floor(volume(x[0] + 0.5 * dx) + 1e-9) - std::floor(volume(x[0] - 0.5 * dx) + 1e-9);
  const double row = std::round((x[up] - g.min[up]) / dx - 0.5);  // 0 for the bottom row
  return row < rows;
}

/// Cell-centre coordinates of a lattice of spacing dx filling [lo, hi) from lo.
std::vector<double> lattice_1d(double lo, double hi, double dx) {
  // The small tolerance keeps a box whose extent is an exact multiple of dx (up to rounding) fully filled.
  const auto n = static_cast<long long>(std::floor((hi - lo) / dx + 1e-6));
  std::vector<double> x;
  x.reserve(std::max(0LL, n));
  for (long long k = 0; k < n; ++k) x.push_back(lo + (static_cast<double>(k) + 0.5) * dx);
  return x;
}

struct Coord {
  double x;
  bool wall;  ///< the coordinate lies in a wall layer (outside the tank interior)
};

/// Coordinates of one axis of a tank: `layers` wall layers below lo, interior coordinates spread evenly over
/// [lo, hi] (so that the far wall also sits dx/2 outside its face), and `layers` above hi unless `open_hi`.
std::vector<Coord> tank_axis(double lo, double hi, double dx, int layers, bool open_hi) {
  std::vector<Coord> c;
  for (int k = layers - 1; k >= 0; --k) c.push_back({lo - (k + 0.5) * dx, true});
  const auto n = std::max(1LL, static_cast<long long>(std::llround((hi - lo) / dx)));
  const double step = (hi - lo) / static_cast<double>(n);
  for (long long k = 0; k < n; ++k) c.push_back({lo + (static_cast<double>(k) + 0.5) * step, false});
  if (!open_hi)
    for (int k = 0; k < layers; ++k) c.push_back({hi + (k + 0.5) * dx, true});
  return c;
}

int tank_layers(const Case& c, const GeometryBlock& g) {
  if (g.layers > 0) return g.layers;
  // Enough layers that a fluid particle dx/2 from the wall face sees wall particles across its whole support.
  const double support = Kernel<2>::support_in_h(parse_kernel_type(c.kernel.type)) * c.h();
  return static_cast<int>(std::ceil(support / c.particle_spacing - 1e-9));
}

std::string at(const Case& c, const GeometryBlock& g) { return c.source + ":" + std::to_string(g.line); }

/// A polyline segment, with its unit tangent and the unit normal pointing into the solid.
struct Segment {
  Vec<2> a, b, tangent, solid_normal;
  double length;
};

std::vector<Segment> polyline_segments(const GeometryBlock& g) {
  std::vector<Segment> segments;
  for (std::size_t k = 0; k + 1 < g.points.size(); ++k) {
    Segment s;
    s.a = Vec<2>(g.points[k][0], g.points[k][1]);
    s.b = Vec<2>(g.points[k + 1][0], g.points[k + 1][1]);
    s.length = (s.b - s.a).norm();
    s.tangent = (s.b - s.a) / s.length;
    // Right of the direction of travel is (t_y, -t_x).
    s.solid_normal = g.side == "right" ? Vec<2>(s.tangent[1], -s.tangent[0]) : Vec<2>(-s.tangent[1], s.tangent[0]);
    segments.push_back(s);
  }
  return segments;
}

/// Signed distance from x to a polyline, positive on the fluid side (from the nearest segment).
double signed_distance(const std::vector<Segment>& segments, const Vec<2>& x) {
  double best = std::numeric_limits<double>::infinity(), sign = 1.0;
  for (const auto& s : segments) {
    const double along = std::clamp((x - s.a).dot(s.tangent), 0.0, s.length);
    const Vec<2> foot = s.a + along * s.tangent;
    const double d = (x - foot).norm();
    if (d < best) {
      best = d;
      sign = (x - foot).dot(s.solid_normal) > 0.0 ? -1.0 : 1.0;
    }
  }
  return sign * best;
}

/// Whether the point x lies in the solid of a wall block other than `self`: in a wall_box, or in a tank's walls
/// (outside its interior, within its layers; not above an open top). Polylines are not considered.
template <int Dim>
bool in_other_solid(const Case& c, const GeometryBlock& self, const Vec<Dim>& x) {
  for (const auto& g : c.geometry) {
    if (&g == &self) continue;
    if (g.type == GeometryBlock::Type::wall_box) {
      bool inside = true;
      for (int d = 0; d < Dim; ++d) inside = inside && x[d] > g.min[d] && x[d] < g.max[d];
      if (inside) return true;
    } else if (g.type == GeometryBlock::Type::tank) {
      const double t = tank_layers(c, g) * c.particle_spacing;
      bool in_outer = true, in_interior = true;
      for (int d = 0; d < Dim; ++d) {
        const double top = (g.open_top && d == Dim - 1) ? std::numeric_limits<double>::infinity() : g.max[d] + t;
        in_outer = in_outer && x[d] > g.min[d] - t && x[d] < top;
        in_interior = in_interior && x[d] > g.min[d] && x[d] < g.max[d];
      }
      if (in_outer && !in_interior) return true;
    }
  }
  return false;
}

/// The wall normal (out of the solid, towards the fluid) at a wall point of a box-shaped block: for a tank, the
/// direction from the point to the nearest point of the empty interior; for a wall_box, the outward normal of the
/// nearest face, averaged over equally near faces (an edge or a corner).
///
/// A wall_box face buried in another wall block (the point dx/2 beyond it lies in that block's solid, e.g. the
/// bottom of a box standing on a tank's floor) faces no fluid. Where an open face is less than dx/2 farther than
/// the nearest face, the nearest open face is taken instead: the particle lies in that face's outer layer as much
/// as in the buried face's. Without this the bottom row of a box on the floor whose height is not a multiple of dx
/// (the obstacle of cases/dam_break_3d.yaml: 0.02 m from the floor, 0.021 m from its front face at dx = 0.04)
/// has normals into the floor, and the wall contact (boundary/wall_contact.hpp) lets fluid into the box's front
/// face there. Deeper in, the nearest face is kept even if buried (where two wall_boxes meet in an L, the particles
/// inside the join keep the normal of the face towards the fluid corner, not of the far outer faces).
template <int Dim>
Vec<Dim> box_wall_normal(const Case& c, const GeometryBlock& g, const Vec<Dim>& x) {
  Vec<Dim> n = Vec<Dim>::Zero();
  if (g.type == GeometryBlock::Type::tank) {
    for (int d = 0; d < Dim; ++d) n[d] = std::clamp(x[d], g.min[d], g.max[d]) - x[d];
  } else {
    const double inf = std::numeric_limits<double>::infinity();
    double distance[Dim][2];
    bool open[Dim][2];
    double nearest = inf, nearest_open = inf;
    for (int d = 0; d < Dim; ++d)
      for (int s = 0; s < 2; ++s) {
        distance[d][s] = s == 0 ? x[d] - g.min[d] : g.max[d] - x[d];
        Vec<Dim> beyond = x;
        beyond[d] += (s == 0 ? -1.0 : 1.0) * (distance[d][s] + 0.5 * c.particle_spacing);
        open[d][s] = !in_other_solid<Dim>(c, g, beyond);
        nearest = std::min(nearest, distance[d][s]);
        if (open[d][s]) nearest_open = std::min(nearest_open, distance[d][s]);
      }
    const bool use_open = nearest_open < nearest + 0.5 * c.particle_spacing;
    const double chosen = use_open ? nearest_open : nearest;
    for (int d = 0; d < Dim; ++d)
      for (int s = 0; s < 2; ++s)
        if ((open[d][s] || !use_open) && distance[d][s] <= chosen * (1 + 1e-9)) n[d] += s == 0 ? -1.0 : 1.0;
  }
  const double norm = n.norm();
  return norm > 0.0 ? Vec<Dim>(n / norm) : n;
}

/// Call f(point, is_wall, wall normal) for every lattice point of a block (the normal is zero for fluid points).
template <int Dim, class F>
void for_each_block_point(const Case& c, const GeometryBlock& g, F&& f) {
  const double dx = c.particle_spacing;
  if constexpr (Dim == 2) {
    if (g.type == GeometryBlock::Type::wall_polyline) {
      // Layers of wall particles along the wall normal: on each segment, n = round(L/dx) particles evenly spaced
      // along it, repeated at depths (m + 1/2) dx into the solid. At a concave vertex the layers of two segments
      // overlap; a point closer than dx/2 to one already placed on an earlier segment is skipped. The earlier points
      // are found through a hash grid of cells of size dx/2 (a clash, closer than one cell, lies in the 3 x 3 cells
      // around the point), so placing a polyline costs O(n) in its particles, not O(n^2).
      const int layers = tank_layers(c, g);
      const double cell = 0.5 * dx;
      std::unordered_map<std::int64_t, std::vector<Vec<2>>> earlier;  // points of the finished segments, by cell
      auto key = [](std::int64_t ix, std::int64_t iy) { return ix * 4000037LL + iy; };
      std::vector<Vec<2>> segment_points;
      for (const auto& s : polyline_segments(g)) {
        const auto n = std::max(1LL, static_cast<long long>(std::llround(s.length / dx)));
        segment_points.clear();
        for (int m = 0; m < layers; ++m)
          for (long long k = 0; k < n; ++k) {
            const Vec<2> x =
                s.a + ((static_cast<double>(k) + 0.5) * s.length / n) * s.tangent + ((m + 0.5) * dx) * s.solid_normal;
            const auto ix = static_cast<std::int64_t>(std::floor(x[0] / cell));
            const auto iy = static_cast<std::int64_t>(std::floor(x[1] / cell));
            bool clash = false;
            for (std::int64_t a = ix - 1; a <= ix + 1 && !clash; ++a)
              for (std::int64_t b = iy - 1; b <= iy + 1 && !clash; ++b) {
                const auto found = earlier.find(key(a, b));
                if (found == earlier.end()) continue;
                for (const auto& q : found->second)
                  if ((q - x).norm() < 0.5 * dx) {
                    clash = true;
                    break;
                  }
              }
            if (clash) continue;
            segment_points.push_back(x);
            f(x, true, Vec<2>(-s.solid_normal));
          }
        // Points of one segment never clash with each other (spacing >= dx along and across it): register them
        // only once the segment is done.
        for (const auto& x : segment_points)
          earlier[key(static_cast<std::int64_t>(std::floor(x[0] / cell)),
                      static_cast<std::int64_t>(std::floor(x[1] / cell)))]
              .push_back(x);
      }
      return;
    }
  }
  std::vector<std::vector<Coord>> axes(Dim);
  for (int d = 0; d < Dim; ++d) {
    if (g.type == GeometryBlock::Type::tank) {
      axes[d] = tank_axis(g.min[d], g.max[d], dx, tank_layers(c, g), g.open_top && d == Dim - 1);
    } else {
      // A wavy fluid surface needs the lattice to reach the crests (and one row more: a column's count is rounded
      // from its neighbours' too, below); points above the surface are dropped below.
      const double top =
          g.max[d] + ((g.has_surface_wave && d == Dim - 1) ? std::abs(g.wave_amplitude) + c.particle_spacing : 0.0);
      for (double x : lattice_1d(g.min[d], top, dx)) axes[d].push_back({x, false});
    }
  }
  std::vector<std::size_t> k(Dim, 0);
  for (int d = 0; d < Dim; ++d)
    if (axes[d].empty()) return;
  while (true) {
    Vec<Dim> x;
    bool wall = false;
    for (int d = 0; d < Dim; ++d) {
      x[d] = axes[d][k[d]].x;
      wall |= axes[d][k[d]].wall;
    }
    f(x, wall, wall || g.type == GeometryBlock::Type::wall_box ? box_wall_normal<Dim>(c, g, x) : Vec<Dim>::Zero());
    int d = 0;
    while (d < Dim && ++k[d] == axes[d].size()) {
      k[d] = 0;
      ++d;
    }
    if (d == Dim) break;
  }
}

/// Points of a block that become particles, without generating them.
double count_block(const Case& c, const GeometryBlock& g) {
  const double dx = c.particle_spacing;
  if (g.type == GeometryBlock::Type::wall_polyline) {
    // An upper bound: every segment's layers, before the overlaps at concave vertices are removed.
    double n = 0.0;
    for (const auto& s : polyline_segments(g)) n += std::max(1.0, std::round(s.length / dx)) * tank_layers(c, g);
    return n;
  }
  double total = 1.0, interior = 1.0;
  for (int d = 0; d < c.dimension; ++d) {
    const double extent = g.max[d] - g.min[d];
    if (g.type == GeometryBlock::Type::tank) {
      const double n_in = std::max(1.0, std::round(extent / dx));
      const int layers = tank_layers(c, g);
      total *= n_in + layers * ((g.open_top && d == c.dimension - 1) ? 1 : 2);
      interior *= n_in;
    } else {
      total *= std::floor(extent / dx + 1e-6);
      interior = 0.0;
    }
  }
  return g.type == GeometryBlock::Type::tank ? total - interior : total;
}

double available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  double kb = 0.0;
  std::string unit;
  while (meminfo >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024.0;
  return std::numeric_limits<double>::infinity();
}

template <int Dim>
Box<Dim> block_box(const GeometryBlock& g) {
  Box<Dim> b;
  for (int d = 0; d < Dim; ++d) {
    b.lo[d] = g.min[d];
    b.hi[d] = g.max[d];
  }
  return b;
}

/// Cells of a CellGrid of `cell` over `box`, as CellGrid::build counts them (in double: the count of a hostile
/// domain does not fit in an integer).
template <int Dim>
double grid_cells(const Box<Dim>& box, double cell, double& widest_axis) {
  double total = 1.0;
  widest_axis = 0.0;
  for (int d = 0; d < Dim; ++d) {
    const double n = std::max(1.0, std::floor((box.hi[d] - box.lo[d]) / cell) + 1.0);
    widest_axis = std::max(widest_axis, n);
    total *= n;
  }
  return total;
}

/// Refuse, before the cell grids are allocated, a domain whose cells cannot fit next to the particles: the check
/// grid below (cells of dx over the domain) and the neighbour search's (cells of the kernel support over the domain
/// widened by the support on periodic axes) each hold 16 bytes per cell while they are built (cell offsets and
/// their copy, 8 bytes each). A cell count per axis must also fit in an int (CellGrid's coordinates).
template <int Dim>
void check_grid_memory(const Case& c, const Box<Dim>& domain, double n_particles) {
  const double dx = c.particle_spacing;
  const double support = Kernel<Dim>::support_in_h(parse_kernel_type(c.kernel.type)) * c.h();
  Box<Dim> search = domain;
  for (int d = 0; d < Dim; ++d)
    if (c.periodic[d]) search.lo[d] -= support, search.hi[d] += support;
  double widest_check = 0.0, widest_search = 0.0;
  const double cells = grid_cells(domain, dx, widest_check) + grid_cells(search, support, widest_search);
  std::ostringstream count;
  count.precision(3);
  if (std::isfinite(cells)) {
    count << "about " << cells;
  } else {
    count << "more than 1e308";  // a double's range: the domain is astronomically large
  }
  const double bytes = 16.0 * cells + n_particles * estimated_bytes_per_particle(Dim);
  const double available = available_memory_bytes();
  const double int_max = static_cast<double>(std::numeric_limits<int>::max());
  if (!(bytes <= 0.8 * available) || !(std::max(widest_check, widest_search) <= int_max)) {
    std::ostringstream msg;
    msg.precision(3);
    msg << (c.domain.given ? c.domain.at + ": key 'domain'" : c.source + ": key 'geometry'") << ": the domain ("
        << domain.lo.transpose() << ") - (" << domain.hi.transpose() << ") cut into cells of " << dx
        << " m (particle_spacing) makes " << count.str() << " cells; with the particles that needs "
        << (std::isfinite(bytes) ? "about " : "more than ") << (std::isfinite(bytes) ? bytes / 1e9 : 1e299)
        << " GB, more than the " << 0.8 * available / 1e9
        << " GB this machine can spare (or more than 2^31 cells along an axis): "
        << (c.domain.given ? "use a smaller domain" : "keep the blocks closer together") << " or a larger spacing";
    throw InputError(msg.str());
  }
}

/// The domain build_scene will use, from the blocks alone (before any particle exists): the given domain, or the
/// blocks' bounding box (walls with their layers, a wavy surface with its crests) plus the margin build_scene adds.
/// It contains the domain computed from the particles, so a check on it is a check on that.
template <int Dim>
Box<Dim> estimated_domain(const Case& c) {
  Box<Dim> box;
  if (c.domain.given) {
    for (int d = 0; d < Dim; ++d) box.lo[d] = c.domain.min[d], box.hi[d] = c.domain.max[d];
    return box;
  }
  const double dx = c.particle_spacing;
  box.lo.setConstant(std::numeric_limits<double>::infinity());
  box.hi.setConstant(-std::numeric_limits<double>::infinity());
  for (const auto& g : c.geometry) {
    const double layers = g.type == GeometryBlock::Type::fluid_box ? 0.0 : tank_layers(c, g) * dx;
    for (int d = 0; d < Dim; ++d) {
      const double crest = g.has_surface_wave && d == Dim - 1 ? std::abs(g.wave_amplitude) : 0.0;
      box.lo[d] = std::min(box.lo[d], g.min[d] - layers);
      box.hi[d] = std::max(box.hi[d], g.max[d] + layers + crest);
    }
  }
  const Vec<Dim> margin = (0.1 * box.extent()).array() + 2.0 * c.h();
  box.lo -= margin;
  box.hi += margin;
  return box;
}

}  // namespace

double estimate_particle_count(const Case& c) {
  double n = 0.0;
  for (const auto& g : c.geometry) n += count_block(c, g);
  return n;
}

template <int Dim>
Scene<Dim> build_scene(const Case& c) {
  const double dx = c.particle_spacing;

  // Refuse before allocating anything if the particles cannot fit.
  const double n_estimate = estimate_particle_count(c);
  const double bytes = n_estimate * estimated_bytes_per_particle(Dim);
  const double available = available_memory_bytes();
  if (n_estimate > static_cast<double>(std::numeric_limits<std::int32_t>::max()) || bytes > 0.8 * available) {
    std::ostringstream msg;
    msg.precision(3);
    msg << (c.particle_spacing_at.empty() ? c.source : c.particle_spacing_at) << ": key 'particle_spacing': value "
        << dx << " gives about " << n_estimate << " particles, needing about " << bytes / 1e9 << " GB, more than the "
        << 0.8 * available / 1e9 << " GB this machine can spare (or more than 2^31 particles): use a larger spacing";
    throw InputError(msg.str());
  }
  // The cells too, before any particle is made: a domain of +-1e6 m would otherwise end in std::bad_alloc.
  check_grid_memory(c, estimated_domain<Dim>(c), n_estimate);

  Scene<Dim> scene;
  auto& p = scene.particles;
  const double rho = c.fluid.density;
  const double mass = rho * std::pow(dx, Dim);
  Vec<Dim> gravity;
  for (int d = 0; d < Dim; ++d) gravity[d] = c.gravity[d];
  std::int64_t next_id = 0;
  double fluid_lo = std::numeric_limits<double>::infinity(), fluid_hi = -fluid_lo;

  // Walls first, so that fluid can be checked against them.
  std::vector<int> block_of_particle;
  std::set<std::string> group_names;  // a set: comparing every pair of blocks would cost O(n^2)
  TimeSeriesFiles time_series;        // a file named by many blocks is read once
  for (std::size_t b = 0; b < c.geometry.size(); ++b) {
    const auto& g = c.geometry[b];
    if (g.type == GeometryBlock::Type::fluid_box) continue;
    if (!group_names.insert(g.group).second)
      throw InputError(at(c, g) + ": wall group name '" + shown(g.group) + "' is used twice");
    WallGroup<Dim> group;
    group.name = g.group;
    group.motion = make_motion<Dim>(g.motion, c.source, &time_series);
    const auto gi = static_cast<std::int32_t>(scene.groups.size());
    scene.groups.push_back(group);
    const Kind kind = group.motion ? Kind::moving_wall : Kind::fixed_wall;
    const RigidState<Dim> start = group.at(0.0);
    const std::size_t before = p.size();
    for_each_block_point<Dim>(c, g, [&](const Vec<Dim>& x, bool wall, const Vec<Dim>& normal) {
      if (g.type == GeometryBlock::Type::tank && !wall) return;
      p.add(x, kind, gi, mass, rho, next_id++);
      p.wall_normal.back() = normal;
      Vec<Dim> r, v, a;
      start.point(x, r, v, a);
      p.velocity.back() = v;
      block_of_particle.push_back(static_cast<int>(b));
    });
    if (g.type == GeometryBlock::Type::tank) scene.tank_interiors.push_back(block_box<Dim>(g));
    // A wall_box thinner than dx holds no particle: it would be no wall at all, and the overlap check below, which
    // finds a wall_box through its cells, relies on every wall_box being made of particles.
    if (g.type == GeometryBlock::Type::wall_box && p.size() == before)
      throw InputError(at(c, g) + ": wall_box is thinner than one particle spacing (" + std::to_string(dx) +
                       "): it holds no particle");
  }
  const std::size_t n_wall = p.size();

  for (std::size_t b = 0; b < c.geometry.size(); ++b) {
    const auto& g = c.geometry[b];
    if (g.type != GeometryBlock::Type::fluid_box) continue;
    Vec<Dim> u0;
    for (int d = 0; d < Dim; ++d) u0[d] = g.velocity[d];
    const std::size_t before = p.size();
    for_each_block_point<Dim>(c, g, [&](const Vec<Dim>& x, bool, const Vec<Dim>&) {
      if (g.has_surface_wave && !under_surface_wave<Dim>(g, x, dx)) return;
      p.add(x, Kind::fluid, -1, mass, rho, next_id++);
      p.velocity.back() = g.wave_progressive ? progressive_wave_velocity<Dim>(g, gravity.norm(), x) : u0;
      p.pressure_gradient.back() = rho * gravity;  // hydrostatic until a scheme computes it
      block_of_particle.push_back(static_cast<int>(b));
    });
    if (p.size() == before)
      throw InputError(at(c, g) + ": fluid_box is thinner than one particle spacing (" + std::to_string(dx) +
                       "): it holds no particle");
    fluid_lo = std::min(fluid_lo, g.min[Dim - 1]);
    fluid_hi = std::max(fluid_hi, g.max[Dim - 1]);  // still-water level for a wavy surface
  }

  // Polyline walls carve the fluid: a fluid particle whose centre lies on the solid side of the line is removed (a
  // lattice cell is fluid when its centre is). The kept particles then hold the volume on the fluid side of the line,
  // on average over the line, whatever its slope. (Removing the particles closer than dx/2 as well, as before
  // 2026-12-22, left a saw-tooth of empty triangles under every sloping line, dx/2 times its length: 0.02 m^2 under the
  // solitary case's beach, a 2.3 mm drop of the whole flume's level that ran off the beach as a depression wave;
  // docs/validation.md.)
  if constexpr (Dim == 2) {
    std::vector<char> keep(p.size(), 1);
    bool carved = false;
    for (const auto& g : c.geometry) {
      if (g.type != GeometryBlock::Type::wall_polyline) continue;
      const auto segments = polyline_segments(g);
      for (std::size_t i = n_wall; i < p.size(); ++i)
        if (signed_distance(segments, p.position[i]) < 0.0) {
          keep[i] = 0;
          carved = true;
        }
    }
    if (carved) {
      std::vector<int> blocks;
      for (std::size_t i = 0; i < p.size(); ++i)
        if (keep[i]) blocks.push_back(block_of_particle[i]);
      p.compact(keep);
      block_of_particle = blocks;
      // Ids stay contiguous: renumber the fluid after the walls.
      for (std::size_t i = n_wall; i < p.size(); ++i) p.id[i] = static_cast<std::int64_t>(i);
    }
  }
  scene.fluid_height = fluid_hi - fluid_lo;
  scene.fluid_top = fluid_hi;

  // Bounding box of everything, and the domain.
  Box<Dim> bounds;
  bounds.lo = bounds.hi = p.position[0];
  for (const auto& x : p.position) {
    bounds.lo = bounds.lo.cwiseMin(x);
    bounds.hi = bounds.hi.cwiseMax(x);
  }
  if (c.domain.given) {
    for (int d = 0; d < Dim; ++d) {
      scene.domain.lo[d] = c.domain.min[d];
      scene.domain.hi[d] = c.domain.max[d];
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      if (!scene.domain.contains(p.position[i]))
        throw InputError(at(c, c.geometry[block_of_particle[i]]) +
                         ": block reaches outside the domain box (key "
                         "'domain')");
  } else {
    const Vec<Dim> margin = (0.1 * bounds.extent()).array() + 2.0 * c.h();
    scene.domain.lo = bounds.lo - margin;
    scene.domain.hi = bounds.hi + margin;
  }

  // Fluid checks: inside a tank when there are tanks, not inside or too close to a wall, no duplicates.
  const double too_close = 0.5 * dx;
  CellGrid<Dim> grid;
  grid.build(scene.domain, dx, p.position, p.size());
  // The wall_box blocks by the grid cells they cover, so that a fluid particle is tested against the few wall boxes
  // around it, not against every block (which would cost particles x blocks). A box covers about as many cells of
  // size dx as it holds particles, so this map is no larger than the particles.
  std::unordered_map<std::int64_t, std::vector<std::size_t>> wall_boxes_by_cell;
  for (std::size_t b = 0; b < c.geometry.size(); ++b) {
    const auto& w = c.geometry[b];
    if (w.type != GeometryBlock::Type::wall_box) continue;
    const Box<Dim> box = block_box<Dim>(w);
    const auto lo = grid.cell_coords(box.lo), hi = grid.cell_coords(box.hi);
    auto k = lo;
    while (true) {
      wall_boxes_by_cell[grid.cell_index(k)].push_back(b);
      int d = 0;
      while (d < Dim && ++k[d] > hi[d]) {
        k[d] = lo[d];
        ++d;
      }
      if (d == Dim) break;
    }
  }
  for (std::size_t i = n_wall; i < p.size(); ++i) {
    const auto& g = c.geometry[block_of_particle[i]];
    const Vec<Dim> xi = p.position[i];
    if (!scene.tank_interiors.empty()) {
      bool inside = false;
      for (const auto& t : scene.tank_interiors) inside |= t.contains(xi);
      if (!inside) {
        std::ostringstream msg;
        msg << at(c, g) << ": fluid_box reaches outside every tank (a fluid particle at (" << xi.transpose()
            << ") is in no tank interior)";
        throw InputError(msg.str());
      }
    }
    const auto near = wall_boxes_by_cell.find(grid.cell_index(grid.cell_coords(xi)));
    if (near != wall_boxes_by_cell.end())
      for (const std::size_t b : near->second) {
        const auto& w = c.geometry[b];
        if (block_box<Dim>(w).contains_strictly(xi, 1e-9 * dx))
          throw InputError(at(c, g) + ": fluid_box overlaps the wall_box at " + at(c, w));
      }
    grid.for_each_candidate(xi, [&](std::int32_t j) {
      if (static_cast<std::size_t>(j) == i || (xi - p.position[j]).norm() >= too_close) return;
      const auto& other = c.geometry[block_of_particle[j]];
      if (static_cast<std::size_t>(j) < n_wall)
        throw InputError(at(c, g) + ": fluid_box overlaps the wall particles of the " +
                         (other.type == GeometryBlock::Type::tank ? "tank" : "wall_box") + " at " + at(c, other));
      if (&other != &g) throw InputError(at(c, g) + ": fluid_box overlaps the fluid_box at " + at(c, other));
    });
  }

  auto group_exists = [&](const std::string& name) { return group_names.count(name) > 0; };
  for (const auto& probe : c.probes)
    if (!probe.group.empty() && !group_exists(probe.group))
      throw InputError(c.source + ":" + std::to_string(probe.line) + ": probe '" + probe.name + "': no wall group '" +
                       shown(probe.group) + "'");
  for (const auto& gauge : c.gauges)
    if (!gauge.group.empty() && !group_exists(gauge.group))
      throw InputError(c.source + ":" + std::to_string(gauge.line) + ": gauge '" + gauge.name + "': no wall group '" +
                       shown(gauge.group) + "'");
  for (const auto& probe : c.probes) {
    Vec<Dim> x;
    for (int d = 0; d < Dim; ++d) x[d] = probe.position[d];
    if (!scene.domain.contains(x)) {
      std::ostringstream msg;
      msg << c.source << ":" << probe.line << ": probe '" << probe.name << "' at (" << x.transpose()
          << ") is outside the domain (" << scene.domain.lo.transpose() << ") - (" << scene.domain.hi.transpose()
          << ")";
      throw InputError(msg.str());
    }
  }
  for (const auto& gauge : c.gauges) {
    const bool inside = gauge.x >= scene.domain.lo[0] && gauge.x <= scene.domain.hi[0] &&
                        (Dim == 2 || (gauge.y >= scene.domain.lo[1] && gauge.y <= scene.domain.hi[1]));
    if (!inside) {
      std::ostringstream msg;
      msg << c.source << ":" << gauge.line << ": gauge '" << gauge.name << "' at x = " << gauge.x
          << (Dim == 3 ? ", y = " : "") << (Dim == 3 ? std::to_string(gauge.y) : "") << " is outside the domain ("
          << scene.domain.lo.transpose() << ") - (" << scene.domain.hi.transpose() << ")";
      throw InputError(msg.str());
    }
  }
  return scene;
}

template Scene<2> build_scene<2>(const Case&);
template Scene<3> build_scene<3>(const Case&);

}  // namespace isph
