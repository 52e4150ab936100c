#pragma once
// GLM wrappers: BRDF evaluation from directions. N, L, V are unit vectors pointing away from
// the surface (normalize them first; unnormalized input gives the BRDF of the cosines it implies,
// always finite). L or V on or below the horizon gives 0.
// GLSL twin: shaders/schlickbrdf/models.glsl (sbrdf_brdf_vec, sbrdf_<model>_brdf_vec).

#include <glm/vec3.hpp>
#include <glm/geometric.hpp>

#include "models.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

template <class T, glm::qualifier Q>
SBRDF_FUNC T brdf(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L,
                  const glm::vec<3, T, Q>& V, T n, T coef) {
  return brdf(m, glm::dot(N, L), glm::dot(N, V), glm::dot(L, V), n, coef);
}

// Compile-time model: no dispatch, for renderer inner loops.
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T brdf(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L, const glm::vec<3, T, Q>& V,
                  T n, T coef) {
  return model_traits<M>::brdf(glm::dot(N, L), glm::dot(N, V), glm::dot(L, V), n, coef);
}

// Mirror direction of L about N: R = 2 (N.L) N - L (GLSL's reflect(-L, N)).
template <class T, glm::qualifier Q>
SBRDF_FUNC glm::vec<3, T, Q> mirror(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L) {
  return T(2) * glm::dot(N, L) * N - L;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
