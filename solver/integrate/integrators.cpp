#include "solver/integrate/integrators.hpp"

#include <algorithm>
#include <cstdio>

namespace sph::solver {
namespace {
constexpr auto kFluid = static_cast<std::uint8_t>(ParticleType::kFluid);
}

void allocate_history(ParticleState& s, int step_algorithm) {
  if (step_algorithm == 2) {
    s.pos_prev = s.pos;
  } else {
    s.pos_prev.clear();
  }
  s.vel_prev = s.vel;
  s.rho_prev = s.rho;
  s.set_has(Field::pos_prev, step_algorithm == 2);
  s.set_has(Field::vel_prev, true);
  s.set_has(Field::rho_prev, true);
}

void symplectic_predictor(ParticleState& s, const Derivatives& d, double dt, float rho0) {
  const std::int64_t n = static_cast<std::int64_t>(s.owned);
  const float* shift = d.with_shift ? d.shift.data() : nullptr;
  const double half = 0.5 * dt;
  const float halff = static_cast<float>(half);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    s.rho_prev[r] = s.rho[r];
    for (int c = 0; c < 3; ++c) {
      s.pos_prev[3 * r + c] = s.pos[3 * r + c];
      s.vel_prev[3 * r + c] = s.vel[3 * r + c];
    }
    const float rho = s.rho[r] + halff * d.drho[r];
    if (s.type[r] != kFluid) {
      s.rho[r] = std::max(rho, rho0);
      continue;
    }
    s.rho[r] = rho;
    for (int c = 0; c < 3; ++c) {
      s.pos[3 * r + c] +=
          half * s.vel[3 * r + c] + (shift ? static_cast<double>(shift[4 * r + c]) : 0.0);
      s.vel[3 * r + c] += halff * d.ace[3 * r + c];
    }
  }
}

void symplectic_corrector(ParticleState& s, const Derivatives& d, double dt, float rho0) {
  const std::int64_t n = static_cast<std::int64_t>(s.owned);
  const float* shift = d.with_shift ? d.shift.data() : nullptr;
  const float dtf = static_cast<float>(dt);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    const float eps = -d.drho[r] / s.rho[r] * dtf;
    const float rho = s.rho_prev[r] * (2.0f - eps) / (2.0f + eps);
    if (s.type[r] != kFluid) {
      s.rho[r] = std::max(rho, rho0);
      continue;
    }
    s.rho[r] = rho;
    for (int c = 0; c < 3; ++c) {
      const float v_new = s.vel_prev[3 * r + c] + dtf * d.ace[3 * r + c];
      s.pos[3 * r + c] =
          s.pos_prev[3 * r + c] +
          0.5 * dt * (static_cast<double>(v_new) + static_cast<double>(s.vel_prev[3 * r + c])) +
          (shift ? static_cast<double>(shift[4 * r + c]) : 0.0);
      s.vel[3 * r + c] = v_new;
    }
  }
}

void verlet_step(ParticleState& s, const Derivatives& d, double dt, bool euler, float rho0) {
  const std::int64_t n = static_cast<std::int64_t>(s.owned);
  const float dtf = static_cast<float>(dt);
  const float step = euler ? dtf : 2.0f * dtf;
  const float* shift = d.with_shift ? d.shift.data() : nullptr;
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    const std::size_t r = static_cast<std::size_t>(i);
    const float rho_base = euler ? s.rho[r] : s.rho_prev[r];
    const float rho = rho_base + step * d.drho[r];
    s.rho_prev[r] = s.rho[r];
    if (s.type[r] != kFluid) {
      s.rho[r] = std::max(rho, rho0);
      continue;
    }
    s.rho[r] = rho;
    for (int c = 0; c < 3; ++c) {
      const float v = s.vel[3 * r + c];
      const float a = d.ace[3 * r + c];
      const float v_base = euler ? v : s.vel_prev[3 * r + c];
      s.pos[3 * r + c] += dt * static_cast<double>(v) + 0.5 * dt * dt * static_cast<double>(a) +
                          (shift ? static_cast<double>(shift[4 * r + c]) : 0.0);
      s.vel_prev[3 * r + c] = v;
      s.vel[3 * r + c] = v_base + step * a;
    }
  }
}

std::vector<std::string> integrator_warnings(const Parameters& p, double cfl) {
  std::vector<std::string> out;
  if (p.step_algorithm == 1 && p.density_dt != 0 && p.verlet_steps > 10) {
    char text[640];
    std::snprintf(
        text, sizeof text,
        "Verlet with density diffusion and VerletSteps %d (CFL %g): between Euler steps the 2 dt "
        "step grows the sign-alternating second solution of the diffusion's damping; on the stress "
        "dam break (docs/STABILITY.md) VerletSteps 40 is unstable from CFL 0.3, 1.5 times 0.2, and "
        "VerletSteps 10 only from 0.6, at the same cost per step: set VerletSteps 10, or use "
        "Symplectic (StepAlgorithm 2)",
        p.verlet_steps, cfl);
    out.emplace_back(text);
  }
  return out;
}

}  // namespace sph::solver
