#pragma once
// GLM wrappers: BRDF evaluation from directions. N, L, V are unit vectors pointing away from
// the surface (normalize them first; unnormalized input gives the BRDF of the cosines it implies,
// always finite). L or V on or below the horizon gives 0. The cosines are detail::dot3, written
// out, so that the GLSL twin rounds them alike on every driver.
// GLSL twin: shaders/schlickbrdf/models.glsl (sbrdf_brdf_vec, sbrdf_<model>_brdf_vec, sbrdf_mirror).

#include <glm/geometric.hpp>  // not used here since dot3; kept for code that relied on it
#include <glm/vec3.hpp>

#include "models.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {
namespace detail {

// a.b summed as (a.x b.x + a.y b.y) + a.z b.z (as glm::dot does), written out in both twins:
// GLSL's built-in dot() rounds as the driver likes (Mesa's OpenGL ES driver fuses it into
// multiply-adds, which moved a mirror direction by up to 16384 ulp and flipped horizon tests).
template <class T, glm::qualifier Q>
SBRDF_FUNC T dot3(const glm::vec<3, T, Q>& a, const glm::vec<3, T, Q>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

}  // namespace detail

template <class T, glm::qualifier Q>
SBRDF_FUNC T brdf(model m, const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L,
                  const glm::vec<3, T, Q>& V, T n, T coef) {
  return brdf(m, detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V), n, coef);
}

// Compile-time model: no dispatch, for renderer inner loops.
template <model M, class T, glm::qualifier Q>
SBRDF_FUNC T brdf(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L, const glm::vec<3, T, Q>& V,
                  T n, T coef) {
  return model_traits<M>::brdf(detail::dot3(N, L), detail::dot3(N, V), detail::dot3(L, V), n, coef);
}

// Mirror direction of L about N: R = 2 (N.L) N - L (GLSL's reflect(-L, N)).
template <class T, glm::qualifier Q>
SBRDF_FUNC glm::vec<3, T, Q> mirror(const glm::vec<3, T, Q>& N, const glm::vec<3, T, Q>& L) {
  return T(2) * detail::dot3(N, L) * N - L;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
