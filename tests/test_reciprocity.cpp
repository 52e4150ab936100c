// Reciprocity f(L, V) = f(V, L) for every model, float and double, from vectors and cosines.
#include <catch2/catch.hpp>

#include <limits>
#include <random>

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {

// Both lobe cosines are symmetric in L and V term by term (2 NoL NoV - LoV, (NoL + NoV)/|L+V|),
// and IEEE + and * commute, so the BRDF must be bitwise reciprocal: any asymmetric factor (a
// cosine folded into the BRDF, a wrong operand) breaks equality, not just a tolerance.
constexpr int pairs_per_case = 20000;
constexpr unsigned seed = 7u;

template <class T>
glm::vec<3, T> random_direction(std::mt19937_64& rng, bool upper) {
  std::uniform_real_distribution<T> uni(T(0), T(1));
  T z = upper ? uni(rng) : T(2) * uni(rng) - T(1);
  T phi = T(2) * sb::pi_v<T> * uni(rng);
  T r = std::sqrt(sb::nonnegative(T(1) - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

}  // namespace

TEMPLATE_TEST_CASE("reciprocity: f(L, V) == f(V, L) bitwise for every model", "[reciprocity]", float, double) {
  using T = TestType;
  std::mt19937_64 rng(seed);
  const glm::vec<3, T> N(0, 0, 1);
  for (const sb::model_info& mi : sb::model_table) {
    for (T n : {T(0.5), T(10), T(1000)}) {
      T coef = sb::norm(mi.id, n);
      for (int i = 0; i < pairs_per_case; ++i) {
        // Mostly upper-hemisphere pairs, some below the horizon (both sides must give 0).
        glm::vec<3, T> L = random_direction<T>(rng, i % 8 != 0), V = random_direction<T>(rng, i % 8 != 1);
        T a = sb::brdf(mi.id, N, L, V, n, coef);
        T b = sb::brdf(mi.id, N, V, L, n, coef);
        if (a != b) {
          CAPTURE(mi.name, n, L.x, L.y, L.z, V.x, V.y, V.z, a, b);
          FAIL_CHECK("not reciprocal");
        }
      }
    }
  }
  SUCCEED();
}

TEST_CASE("reciprocity: the compile-time and runtime paths agree", "[reciprocity]") {
  std::mt19937_64 rng(seed + 1);
  const glm::dvec3 N(0, 0, 1);
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    for (int i = 0; i < 1000; ++i) {
      glm::dvec3 L = random_direction<double>(rng, true), V = random_direction<double>(rng, true);
      double a = sb::brdf<M>(N, L, V, 20.0, 1.5);
      double b = sb::brdf(M, N, L, V, 20.0, 1.5);
      CAPTURE(sb::info(M).name, a, b);
      REQUIRE(a == b);
    }
  });
}

TEMPLATE_TEST_CASE("reciprocity: extreme finite cosines stay reciprocal (fuzzer regression)", "[reciprocity]", float,
                   double) {
  // schlickbrdf_fuzz found (2 NoL) NoV overflowing for NoL near the largest finite value and
  // NoV subnormal, while (2 NoV) NoL did not: reflect_cosine now multiplies NoL NoV first.
  using T = TestType;
  const T big = std::numeric_limits<T>::max() * T(0.9);
  const T tiny = std::numeric_limits<T>::denorm_min();
  for (const sb::model_info& mi : sb::model_table) {
    CAPTURE(mi.name);
    for (T LoV : {T(0.46), T(-0.13)}) {
      T a = sb::brdf(mi.id, big, tiny, LoV, T(1.4), T(0.5));
      T b = sb::brdf(mi.id, tiny, big, LoV, T(1.4), T(0.5));
      CAPTURE(LoV, a, b);
      CHECK(a == b);
    }
  }
}
