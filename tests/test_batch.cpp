// The batch API gives the scalar API's values, for every model, float and double.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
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

// Cosines a renderer can pass by mistake, and the exact edges of the half vector (L = -V gives
// |L+V| = 0; L = V gives 4): the batch must give the scalar call's answer for each, in every
// position of a chunk (the half-vector loops run in chunks of detail::half_batch_chunk).
template <class T>
struct cosine_arrays {
  std::vector<T> NoL, NoV, LoV;
  void push(T a, T b, T c) {
    NoL.push_back(a);
    NoV.push_back(b);
    LoV.push_back(c);
  }
  // Every (N.L, N.V, L.V) triple of the edge values.
  void push_edge_triples() {
    using lim = std::numeric_limits<T>;
    const T edges[] = {T(0), -T(0), T(1), T(-1), T(0.5), lim::denorm_min(), lim::min(), lim::max(), -lim::max(),
                       lim::infinity(), -lim::infinity(), lim::quiet_NaN(), T(1) + lim::epsilon(),
                       T(-1) - lim::epsilon()};
    for (T a : edges)
      for (T b : edges)
        for (T c : edges) push(a, b, c);
  }
};

TEMPLATE_TEST_CASE("bad input: brdf_batch gives the scalar answer for non-finite and edge cosines", "[batch]", float,
                   double) {
  using T = TestType;
  cosine_arrays<T> in;
  in.push_edge_triples();
  const std::vector<T>&NoL = in.NoL, &NoV = in.NoV, &LoV = in.LoV;
  std::vector<T> out(NoL.size());
  for (const sb::model_info& mi : sb::model_table) {
    const T n = T(12);
    const T coef = sb::norm(mi.id, n);
    sb::brdf_batch(mi.id, NoL.data(), NoV.data(), LoV.data(), n, coef, out.data(), out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      T s = sb::brdf(mi.id, NoL[i], NoV[i], LoV[i], n, coef);
      if (!std::isfinite(out[i]) || !close_ulps(out[i], s, batch_ulps)) {
        CAPTURE(mi.name, i, NoL[i], NoV[i], LoV[i], out[i], s);
        FAIL_CHECK("batch != scalar, or not finite");
      }
    }
  }
  SUCCEED();
}

TEMPLATE_TEST_CASE("batch: ggx_brdf_batch equals ggx_brdf, also for non-finite and edge cosines", "[batch]", float,
                   double) {
  using T = TestType;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<T> uni(T(-0.2), T(1));
  cosine_arrays<T> in;
  for (std::size_t i = 0; i < batch_size; ++i) {
    const T a = uni(rng), b = uni(rng);
    in.push(a, b, T(2) * uni(rng) - T(0.6));
  }
  in.push_edge_triples();
  const std::vector<T>&NoL = in.NoL, &NoV = in.NoV, &LoV = in.LoV;
  std::vector<T> out(NoL.size());
  for (T alpha : {T(0), T(0.05), T(0.5), T(1), std::numeric_limits<T>::quiet_NaN()}) {
    sb::ggx_brdf_batch(NoL.data(), NoV.data(), LoV.data(), alpha, out.data(), out.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
      T s = sb::ggx_brdf(NoL[i], NoV[i], LoV[i], alpha);
      if (!std::isfinite(out[i]) || !close_ulps(out[i], s, batch_ulps)) {
        CAPTURE(alpha, i, NoL[i], NoV[i], LoV[i], out[i], s);
        FAIL_CHECK("ggx batch != scalar, or not finite");
      }
    }
  }
  SUCCEED();
}

// The half-vector batch loops rest on packed_sqrt being the IEEE square root: the same bits as
// std::sqrt for every value and every count (each vector width's loop and the scalar tail).
TEMPLATE_TEST_CASE("known values: packed_sqrt gives std::sqrt's bits", "[batch]", float, double) {
  using T = TestType;
  using lim = std::numeric_limits<T>;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<T> uni(T(0), T(4));
  std::vector<T> values = {T(0), -T(0), lim::denorm_min(), lim::min(), T(1), T(2), T(4), lim::max(), lim::infinity()};
  while (values.size() < 64) values.push_back(uni(rng));
  for (std::size_t count = 0; count <= values.size(); ++count) {
    std::vector<T> x(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(count));
    sb::detail::packed_sqrt(x.data(), count);
    for (std::size_t i = 0; i < count; ++i) {
      T s = std::sqrt(values[i]);
      if (std::memcmp(&x[i], &s, sizeof(T)) != 0) {
        CAPTURE(count, i, values[i], x[i], s);
        FAIL_CHECK("packed_sqrt != std::sqrt");
      }
    }
  }
  // A negative argument: NaN, as std::sqrt's result (never reached from the batch API, whose
  // squared lengths are floored at the smallest normal number).
  T negative[] = {T(-1)};
  sb::detail::packed_sqrt(negative, 1);
  CHECK(std::isnan(negative[0]));
#if (defined(__x86_64__) || defined(_M_X64)) && !defined(__NO_MATH_ERRNO__) && !defined(__CUDACC__)
  // On x86-64 with math errno on (the tests' flags) the packed instructions are the ones in use.
  CHECK(sb::detail::has_packed_sqrt<T>);
#endif
}

TEST_CASE("batch: an empty batch writes nothing", "[batch]") {
  float sentinel = -1;
  sb::brdf_batch(sb::model::phong, &sentinel, &sentinel, &sentinel, 1.0f, 1.0f, &sentinel, 0);
  CHECK(sentinel == -1);
}
