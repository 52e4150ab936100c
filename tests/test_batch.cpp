// The batch API gives the scalar API's values, for every model, float and double.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

namespace sb = schlickbrdf;

namespace {
// The batch loop inlines the same functions as the scalar call. Without -ffp-contract=off a
// compiler may fuse a*b+c differently in the vectorized and the scalar code (the tests build
// without -march=native, where it cannot, but a user's flags may differ): 4 ulps covers one
// fused operation in the lobe cosine plus the division.
constexpr int batch_ulps = 4;
constexpr std::size_t batch_size = 4099;  // not a multiple of any vector width: the tail runs
constexpr unsigned seed = 3u;

template <class T>
bool close_ulps(T a, T b, int ulps) {
  if (a == b) return true;
  T scale = std::max(std::fabs(a), std::fabs(b));
  return std::fabs(a - b) <= ulps * std::numeric_limits<T>::epsilon() * scale;
}
}  // namespace

TEMPLATE_TEST_CASE("batch: brdf_batch and lobe_batch equal the scalar API", "[batch]", float, double) {
  using T = TestType;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<T> uni(T(-0.2), T(1));
  std::vector<T> NoL(batch_size), NoV(batch_size), LoV(batch_size), u(batch_size), out(batch_size);
  for (std::size_t i = 0; i < batch_size; ++i) {
    NoL[i] = uni(rng);
    NoV[i] = uni(rng);
    LoV[i] = T(2) * uni(rng) - T(0.6);
    u[i] = uni(rng);
  }
  for (const sb::model_info& mi : sb::model_table) {
    for (T n : {T(0.3), T(12), T(2000)}) {
      T coef = sb::norm(mi.id, n);
      sb::brdf_batch(mi.id, NoL.data(), NoV.data(), LoV.data(), n, coef, out.data(), batch_size);
      for (std::size_t i = 0; i < batch_size; ++i) {
        T s = sb::brdf(mi.id, NoL[i], NoV[i], LoV[i], n, coef);
        if (!close_ulps(out[i], s, batch_ulps)) {
          CAPTURE(mi.name, n, i, NoL[i], NoV[i], LoV[i], out[i], s);
          FAIL_CHECK("batch != scalar");
        }
      }
      sb::lobe_batch(mi.id, u.data(), n, out.data(), batch_size);
      for (std::size_t i = 0; i < batch_size; ++i) {
        T s = sb::lobe(mi.lobe, u[i], n);
        if (!close_ulps(out[i], s, batch_ulps)) {
          CAPTURE(mi.name, n, i, u[i], out[i], s);
          FAIL_CHECK("lobe batch != scalar");
        }
      }
    }
  }
  SUCCEED();
}

TEST_CASE("batch: an empty batch writes nothing", "[batch]") {
  float sentinel = -1;
  sb::brdf_batch(sb::model::phong, &sentinel, &sentinel, &sentinel, 1.0f, 1.0f, &sentinel, 0);
  CHECK(sentinel == -1);
}
