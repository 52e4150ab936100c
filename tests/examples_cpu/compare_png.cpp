// compare_png A.png B.png MAX_MEAN MAX_DIFF MAX_OUTLIERS: compares two 8-bit images channel by
// channel and prints the mean absolute difference, the largest difference (in 8-bit levels) and
// how many channels differ at all, by more than one level and by more than MAX_DIFF. Exit 0 when
// mean <= MAX_MEAN and at most a fraction MAX_OUTLIERS of the channels differ by more than
// MAX_DIFF, 1 when not, 2 on bad input (missing file, different sizes).
#define STB_IMAGE_IMPLEMENTATION
#include <stb_image.h>

#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: compare_png A.png B.png MAX_MEAN MAX_DIFF MAX_OUTLIERS\n");
    return 2;
  }
  int wa = 0, ha = 0, ca = 0, wb = 0, hb = 0, cb = 0;
  unsigned char* a = stbi_load(argv[1], &wa, &ha, &ca, 3);
  unsigned char* b = stbi_load(argv[2], &wb, &hb, &cb, 3);
  if (a == nullptr || b == nullptr) {
    std::fprintf(stderr, "compare_png: cannot read %s\n", a == nullptr ? argv[1] : argv[2]);
    return 2;
  }
  if (wa != wb || ha != hb) {
    std::fprintf(stderr, "compare_png: sizes differ: %dx%d and %dx%d\n", wa, ha, wb, hb);
    return 2;
  }
  const double max_mean = std::strtod(argv[3], nullptr);
  const int max_diff = std::atoi(argv[4]);
  const double max_outliers = std::strtod(argv[5], nullptr);
  const long long count = 3LL * wa * ha;
  long long sum = 0, over0 = 0, over1 = 0, outliers = 0;
  int worst = 0, worst_x = 0, worst_y = 0;
  for (long long i = 0; i < count; ++i) {
    const int d = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
    sum += d;
    if (d > 0) ++over0;
    if (d > 1) ++over1;
    if (d > max_diff) ++outliers;
    if (d > worst) {
      worst = d;
      worst_x = static_cast<int>((i / 3) % wa);
      worst_y = static_cast<int>((i / 3) / wa);
    }
  }
  const double mean = static_cast<double>(sum) / static_cast<double>(count);
  std::printf("%s vs %s (%dx%d): mean |diff| %.2e levels, max %d at (%d, %d); of %lld channels %lld differ, "
              "%lld by more than 1, %lld by more than %d\n",
              argv[1], argv[2], wa, ha, mean, worst, worst_x, worst_y, count, over0, over1, outliers, max_diff);
  stbi_image_free(a);
  stbi_image_free(b);
  return mean <= max_mean && static_cast<double>(outliers) <= max_outliers * static_cast<double>(count) ? 0 : 1;
}
