#include "system/particle_checks.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "core/error.hpp"

namespace isph {

template <int Dim>
std::int64_t check_particles(ParticleSystem<Dim>& s, bool delete_outside, std::int64_t step, double t) {
  auto& p = s.particles;
  std::string problem;
  std::vector<char> keep;
  std::int64_t n_outside = 0;
  for (std::size_t i = 0; i < s.n_owned() && problem.empty(); ++i) {
    const bool finite = p.position[i].allFinite() && p.velocity[i].allFinite() && std::isfinite(p.pressure[i]) &&
                        std::isfinite(p.density[i]);
    if (!finite) {
      // The message stream is made only for the particle that failed: a stream per particle and step cost 4% of
      // a whole run (its locale set-up).
      std::ostringstream msg;
      msg << "particle id " << p.id[i] << " has a non-finite field (position " << p.position[i].transpose()
          << ", velocity " << p.velocity[i].transpose() << ", pressure " << p.pressure[i] << ")";
      problem = msg.str();
    } else if (!s.inside_domain(p.position[i])) {
      if (delete_outside && is_fluid(p.kind[i])) {
        if (keep.empty()) keep.assign(s.n_owned(), 1);
        keep[i] = 0;
        ++n_outside;
        continue;
      }
      std::ostringstream msg;
      msg << "particle id " << p.id[i] << " left the domain at (" << p.position[i].transpose() << "); domain is ("
          << s.domain.lo.transpose() << ") - (" << s.domain.hi.transpose()
          << ") (set domain.outside: delete to remove such particles and go on)";
      problem = msg.str();
    }
  }
  if (s.comm.any(!problem.empty())) {
    std::ostringstream msg;
    msg << "step " << step << ", t = " << t
        << " s: " << (problem.empty() ? "a particle on another process failed" : problem);
    throw RunError(msg.str());
  }
  const std::int64_t removed = s.comm.sum(n_outside);
  if (removed > 0) {
    p.remove_ghosts();
    p.compact(keep.empty() ? std::vector<char>(s.n_owned(), 1) : keep);
  }
  return removed;
}

template std::int64_t check_particles<2>(ParticleSystem<2>&, bool, std::int64_t, double);
template std::int64_t check_particles<3>(ParticleSystem<3>&, bool, std::int64_t, double);

}  // namespace isph
