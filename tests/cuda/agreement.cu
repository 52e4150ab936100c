// The library inside CUDA kernels (README "Add it to your project", CUDA): SBRDF_FUNC defined as
// __host__ __device__ inline before the first include makes every core function callable from
// device code. evaluate() runs every model's evaluation (lobe, BRDF from cosines and from
// vectors), normalization (accurate, fast, every analytic method) and sampling (sample, pdf from
// cosines and from vectors) on one input; the kernel runs it per thread.
//
// ctest cuda_ptx compiles this file to PTX and cuda_build builds the whole program (host and
// device) with nvcc; neither needs a GPU. Run on a GPU, the program compares every value with the
// same function compiled for the host (the C++ float instantiation) and prints the largest
// relative difference per quantity; its exit status is 0 when every result is finite where the
// host's is. It is built with --fmad=false so that only the device's math functions differ.
// [readme:cuda]
#define SBRDF_FUNC __host__ __device__ inline  // before the first schlickbrdf include
#include <schlickbrdf/schlickbrdf.hpp>
// [/readme]

#include <cmath>
#include <cstdio>
#include <vector>

#include <cuda_runtime.h>

namespace sb = schlickbrdf;

namespace {

struct input {
  float n, NoL, NoV, LoV, u, xi1, xi2, theta;
};

// Values per model, in this order (value_names below).
constexpr int values_per_model = 13 + sb::norm_method_count;
constexpr int values_per_input = values_per_model * sb::model_count;
const char* const value_names[13] = {"lobe",   "brdf",      "brdf_vec", "norm",     "norm_fast", "sample.pdf", "sample.weight",
                                     "sample.L.x", "sample.L.y", "sample.L.z", "pdf(cosines)", "pdf(vectors)", "brdf(m)"};

__host__ __device__ void evaluate(const input& in, float* out) {
  const glm::vec3 N(0.0f, 0.0f, 1.0f), V(std::sin(in.theta), 0.0f, std::cos(in.theta));
  sb::for_each_model([&](auto tag) {
    constexpr sb::model M = decltype(tag)::value;
    float* o = out + static_cast<int>(M) * values_per_model;
    using traits = sb::model_traits<M>;
    const float coef = traits::norm(in.n);
    o[0] = traits::lobe(in.u, in.n);
    o[1] = traits::brdf(in.NoL, in.NoV, in.LoV, in.n, coef);
    const glm::vec3 L(std::sqrt(sb::nonnegative(1.0f - in.NoL * in.NoL)), 0.0f, in.NoL);
    o[2] = sb::brdf<M>(N, L, V, in.n, coef);
    o[3] = coef;
    o[4] = traits::norm_fast(in.n);
    const sb::sample_result<float> s = sb::sample<M>(N, V, in.n, coef, in.xi1, in.xi2);
    o[5] = s.pdf;
    o[6] = s.weight;
    o[7] = s.L.x;
    o[8] = s.L.y;
    o[9] = s.L.z;
    o[10] = sb::pdf<M>(in.NoL, in.NoV, in.LoV, in.n);
    o[11] = sb::pdf<M>(N, V, s.L, in.n);
    o[12] = sb::brdf(M, in.NoL, in.NoV, in.LoV, in.n, coef);
    for (int k = 0; k < sb::norm_method_count; ++k) o[13 + k] = sb::norm_analytic(M, static_cast<sb::norm_method>(k), in.n);
  });
}

__global__ void evaluate_kernel(const input* in, float* out, int count) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i < count) evaluate(in[i], out + i * values_per_input);
}

// Inputs: n over [0.5, 1e4], cosines over [-0.2, 1.2], xi over [0, 1), a fixed LCG.
std::vector<input> make_inputs(int count) {
  std::vector<input> v(static_cast<std::size_t>(count));
  unsigned state = 12345u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return static_cast<float>(state >> 8) / 16777216.0f;
  };
  for (input& x : v) {
    x.n = std::pow(10.0f, -0.3f + 4.3f * next());
    x.NoL = -0.2f + 1.4f * next();
    x.NoV = -0.2f + 1.4f * next();
    x.LoV = -1.0f + 2.0f * next();
    x.u = -0.2f + 1.4f * next();
    x.xi1 = next();
    x.xi2 = next();
    x.theta = 1.5f * next();
  }
  return v;
}

bool check(cudaError_t e, const char* what) {
  if (e == cudaSuccess) return true;
  std::fprintf(stderr, "agreement: %s: %s\n", what, cudaGetErrorString(e));
  return false;
}

}  // namespace

int main() {
  const int count = 1 << 16;
  const std::vector<input> inputs = make_inputs(count);
  std::vector<float> host(static_cast<std::size_t>(count) * values_per_input), device(host.size());
  for (int i = 0; i < count; ++i) evaluate(inputs[static_cast<std::size_t>(i)], &host[static_cast<std::size_t>(i) * values_per_input]);

  input* d_in = nullptr;
  float* d_out = nullptr;
  if (!check(cudaMalloc(&d_in, sizeof(input) * inputs.size()), "cudaMalloc") ||
      !check(cudaMalloc(&d_out, sizeof(float) * device.size()), "cudaMalloc") ||
      !check(cudaMemcpy(d_in, inputs.data(), sizeof(input) * inputs.size(), cudaMemcpyHostToDevice), "copy in"))
    return 2;
  evaluate_kernel<<<(count + 127) / 128, 128>>>(d_in, d_out, count);
  if (!check(cudaGetLastError(), "launch") ||
      !check(cudaMemcpy(device.data(), d_out, sizeof(float) * device.size(), cudaMemcpyDeviceToHost), "copy out"))
    return 2;
  cudaFree(d_in);
  cudaFree(d_out);

  // Largest relative difference |device - host| / max(|host|, 1e-30) per model and quantity.
  bool finite_ok = true;
  for (int m = 0; m < sb::model_count; ++m) {
    std::printf("%s:", sb::model_table[m].name);
    for (int k = 0; k < values_per_model; ++k) {
      double worst = 0;
      for (int i = 0; i < count; ++i) {
        const std::size_t at = static_cast<std::size_t>(i) * values_per_input + static_cast<std::size_t>(m * values_per_model + k);
        const double h = host[at], d = device[at];
        if (std::isfinite(h) != std::isfinite(d)) finite_ok = false;
        const double rel = std::fabs(d - h) / std::fmax(std::fabs(h), 1e-30);
        worst = std::fmax(worst, rel);
      }
      if (k < 13)
        std::printf(" %s %.3g", value_names[k], worst);
      else
        std::printf(" norm[%s] %.3g", sb::norm_method_name(static_cast<sb::norm_method>(k - 13)), worst);
    }
    std::printf("\n");
  }
  std::printf("agreement: %d inputs, every result finite where the host's is: %s\n", count, finite_ok ? "yes" : "NO");
  return finite_ok ? 0 : 1;
}
