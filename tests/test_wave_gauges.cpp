// Wave gauges (src/probes/wave_gauges.hpp) on particle lattices whose surface is known exactly: a layer of still
// water of depth d in a tank, with and without a slab of airborne water above a dry gap. The `top` mode must read
// the slab's top, the `column` mode the layer's surface, in 2D and 3D, at mid-tank and on a wall face.
#include <catch2/catch.hpp>

#include <string>

#include "case/case.hpp"
#include "geometry/scene.hpp"
#include "probes/wave_gauges.hpp"
#include "system/particle_system.hpp"

namespace {

constexpr double dx = 0.01;
constexpr double depth = 0.1;    // the water layer on the floor: its lattice rows end at y = depth - dx/2
constexpr double slab_lo = 0.2;  // the airborne slab, 0.2-0.25 m, above a dry gap of 10 dx
constexpr double slab_hi = 0.25;
// The tolerance of a reading: C = 1/2 is where a lattice's volume ends only up to the lattice's kernel sum (1.01,
// not 1, for Wendland C2 at h = 1.3 dx, over a fall of C across about 2h) and the curvature of C between samples
// dx/4 apart; each moves the reading by about 0.01 dx (measured here: 0.005-0.011 dx below the exact surface, 2D
// and 3D, mid-tank and on the wall face). 0.02 dx holds both and is 500 times smaller than the 10 dx gap the two
// modes must tell apart.
constexpr double tolerance = 0.02 * dx;

template <int Dim>
std::string case_text(bool with_slab) {
  const std::string d = Dim == 2 ? "2" : "3";
  // 3D: a slice 0.2 m across; the gauges sit on its centre line y = 0.1.
  const std::string y = Dim == 2 ? "" : "0.2, ";
  const std::string lo = Dim == 2 ? "[0, " : "[0, 0, ";
  std::string text = "name: gauges\ndimension: " + d + "\nparticle_spacing: " + std::to_string(dx) +
                     "\ntime: {end: 1.0}\ngeometry:\n"
                     "  - {type: tank, min: " +
                     lo + "0], max: [0.3, " + y +
                     "0.4], open_top: true}\n"
                     "  - {type: fluid_box, min: " +
                     lo + "0], max: [0.3, " + y + std::to_string(depth) + "]}\n";
  if (with_slab)
    text += "  - {type: fluid_box, min: " + lo + std::to_string(slab_lo) + "], max: [0.3, " + y +
            std::to_string(slab_hi) + "]}\n";
  return text;
}

template <int Dim>
std::vector<double> read_gauges(bool with_slab) {
  const isph::Case c = isph::read_case_text(case_text<Dim>(with_slab), "gauges.yaml");
  isph::ParticleSystem<Dim> s(c, isph::build_scene<Dim>(c));
  s.update_neighbours(0);
  std::vector<isph::Gauge> gauges;
  for (const std::string mode : {"top", "column"})
    for (const double x : {0.15, 0.0}) {  // mid-tank, and on the face of the wall at x = 0
      isph::Gauge g;
      g.name = mode + std::to_string(gauges.size());
      g.x = x;
      g.y = 0.1;
      g.mode = mode;
      gauges.push_back(g);
    }
  const isph::WaveGauges<Dim> w(gauges, s.groups);
  return w.sample(s, 0.0);
}

template <int Dim>
void check_gauges() {
  const std::vector<double> layer = read_gauges<Dim>(false);
  const std::vector<double> slab = read_gauges<Dim>(true);
  for (std::size_t g = 0; g < 4; ++g) {
    INFO("gauge " << g << " (0, 1: top mode; 2, 3: column mode; odd: on the wall face)");
    // One wet interval: both modes read the layer's surface.
    CHECK(layer[g] == Approx(depth).margin(tolerance));
    // The slab above a dry gap: top mode reads the slab's top, column mode still the layer's surface.
    CHECK(slab[g] == Approx(g < 2 ? slab_hi : depth).margin(tolerance));
  }
}

}  // namespace

TEST_CASE("wave gauges: top mode reads airborne water, column mode the water on the bed (2D)", "[gauges]") {
  check_gauges<2>();
}

TEST_CASE("wave gauges: top mode reads airborne water, column mode the water on the bed (3D)", "[gauges]") {
  check_gauges<3>();
}
