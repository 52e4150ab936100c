// Energy-check cost: one directional albedo (energy.hpp, adaptive Gauss-Kronrod) to 1e-10
// relative at theta_i = 60 degrees, n = 10, 1e3, 1e5, in double, for every library model (GGX has
// no entry in the integrator's model table). Counters carry the integrand evaluations, the value,
// the error estimate and whether the integrator converged.
#include <string>

#include "bench_models.hpp"
#include "cpu_cases.hpp"
#include "registry.hpp"

namespace schlickbrdf::bench {
namespace {

constexpr double energy_rel_tol = 1e-10;
constexpr double energy_theta_deg = 60;
constexpr double energy_n[] = {10, 1e3, 1e5};

std::string n_label(double n) {
  return n == 10 ? "n=10" : n == 1e3 ? "n=1e3" : "n=1e5";
}

}  // namespace

void register_energy() {
  for_each_model([](auto tag) {
    constexpr model M = decltype(tag)::value;
    for (double n : energy_n) {
      case_info c;
      c.section = "energy";
      c.column = "albedo";
      c.type = "double";
      c.model = info(M).name;
      c.param = n_label(n);
      c.evals_per_iter = 1;
      add_case(c, [n](benchmark::State& st) {
        const double nn = opaque(n);
        const double coef = norm(M, nn);
        const double theta = energy_theta_deg * pi_v<double> / 180;
        albedo_result<double> r{};
        for (auto _ : st) {
          r = directional_albedo(M, nn, coef, theta, energy_rel_tol);
          benchmark::DoNotOptimize(static_cast<const albedo_result<double>&>(r));  // input-only asm
        }
        st.counters["evaluations"] = r.evaluations;
        st.counters["converged"] = r.converged ? 1 : 0;
        st.counters["value"] = r.value;
        st.counters["error"] = r.error;
      });
    }
  });
}

}  // namespace schlickbrdf::bench
