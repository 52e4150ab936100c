#include "inputs.hpp"

#include <cmath>
#include <random>

#include <glm/geometric.hpp>
#include <schlickbrdf/common.hpp>

namespace schlickbrdf::bench {
namespace {

glm::dvec3 uniform_sphere(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0), phi(0.0, 2.0 * pi_v<double>);
  double z = u(rng);
  double p = phi(rng);
  double r = std::sqrt(1.0 - z * z);
  return {r * std::cos(p), r * std::sin(p), z};
}

// Uniform on the hemisphere around n, at least 1e-3 above it (a strictly positive cosine in
// float too, so every sample is a real evaluation, not the horizon early-out).
glm::dvec3 uniform_hemisphere(std::mt19937_64& rng, const glm::dvec3& n) {
  for (;;) {
    glm::dvec3 d = uniform_sphere(rng);
    double c = glm::dot(d, n);
    if (c < 0) d = -d, c = -c;
    if (c > 1e-3) return d;
  }
}

template <class T>
input_set<T> make_inputs() {
  std::mt19937_64 rng(input_seed);
  input_set<T> s;
  s.N.resize(pool_size);
  s.L.resize(pool_size);
  s.V.resize(pool_size);
  s.NoL.resize(pool_size);
  s.NoV.resize(pool_size);
  s.LoV.resize(pool_size);
  s.u_reflect.resize(pool_size);
  s.u_half.resize(pool_size);
  s.specularity.resize(pool_size);
  std::size_t positive = 0;
  std::uniform_real_distribution<double> log_n(0.0, 3.0);
  for (std::size_t i = 0; i < pool_size; ++i) {
    glm::dvec3 n = uniform_sphere(rng);
    glm::dvec3 l = uniform_hemisphere(rng, n);
    glm::dvec3 v = uniform_hemisphere(rng, n);
    s.N[i] = glm::normalize(glm::vec<3, T>(n));
    s.L[i] = glm::normalize(glm::vec<3, T>(l));
    s.V[i] = glm::normalize(glm::vec<3, T>(v));
    s.NoL[i] = glm::dot(s.N[i], s.L[i]);
    s.NoV[i] = glm::dot(s.N[i], s.V[i]);
    s.LoV[i] = glm::dot(s.L[i], s.V[i]);
    s.u_reflect[i] = reflect_cosine(s.NoL[i], s.NoV[i], s.LoV[i]);
    s.u_half[i] = half_cosine(s.NoL[i], s.NoV[i], s.LoV[i]);
    s.specularity[i] = static_cast<T>(std::pow(10.0, log_n(rng)));
    positive += s.u_reflect[i] > T(0) ? 1 : 0;
  }
  s.fraction_reflect_positive = double(positive) / double(pool_size);
  return s;
}

}  // namespace

template <class T>
const input_set<T>& inputs() {
  static const input_set<T> s = make_inputs<T>();
  return s;
}

template const input_set<float>& inputs<float>();
template const input_set<double>& inputs<double>();

}  // namespace schlickbrdf::bench
