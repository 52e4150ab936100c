#pragma once
// Interval scalars that stand for one fp32 value of a Vulkan shader: the set of results a driver
// may return. Instantiating the schlickbrdf templates on them evaluates the SAME source as the
// float twin and yields, per input, an interval [lo, hi] containing every allowed result. This
// is the Vulkan CTS method: double interval arithmetic, rounded outward to float after every
// operation. Two rule sets:
//
//  vk_float  = basic_vk_float<rules::vulkan>: what the Vulkan precision rules allow (check 2).
//   ("ulp(x)": the float spacing of the binade of |x|, 2^-149 below FLT_MIN)
//   + - *             correctly rounded, direction free: [round_down(lo), round_up(hi)] of the
//                     exact interval, so exact operations (2x, 1 - u by Sterbenz) stay points
//   x / y             2.5 ulp, for |y| in [2^-126, 2^126]; any other y: unbounded (undefined)
//   sqrt              inherited from 1 / inversesqrt: inversesqrt 2 ulp, then the 2.5-ulp
//                     division; sqrt(0) = 0 (1 / inversesqrt(0) = 1 / inf is taken as 0);
//                     x < 0: unbounded
//   exp, exp2         3 + 2 |x| ulp
//   log, log2         3 ulp outside [0.5, 2], absolute 2^-21 inside; x < 0: unbounded
//   pow(x, y)         inherited from exp2(y * log2(x)), each step by its own rule
//   sin, cos          absolute 2^-11 on [-pi, pi]; outside: unbounded
//   acos              inherited from atan2(sqrt(1 - x x), x), atan2 4096 ulp (not reached by the
//                     core: these are float twins, so lobe_acos takes acos_poly)
//   abs, unary -      exact
//   denormals         any subnormal result may be flushed to 0 (no DenormPreserve), so an
//                     interval reaching below FLT_MIN in magnitude is extended to 0; subnormal
//                     inputs likewise (input())
//
//  lvp_float = basic_vk_float<rules::lavapipe>: lavapipe 22.3.6 as measured (check 1; the probe
//  test case of each parity runner, check_driver_model, re-measures every constant below).
//   + - * / sqrt      correctly rounded to nearest (docs/gpu-precision.md; the 0-ULP results confirm it), so a
//                     computation without transcendental functions is a point equal to C++ float
//   exp2              within lavapipe_model::exp2_ulp of the exact result; results below
//                     FLT_MIN may be flushed
//   exp(x)            exp2(x * log2(e)) with the product rounded to nearest: llvmpipe's lowering,
//                     which is why its error grows with |x| (6 ulp near 0, 63 near 88)
//   log2              lavapipe_model::log2_abs absolute inside [0.5, 2], log2_ulp outside
//   log(x)            log2(x) * ln(2), product rounded to nearest
//   pow(x, y)         exp2(y * log2(x)) with the two above (llvmpipe's lowering)
//   sin, cos          lavapipe_model::sincos_ulp ulp on [-pi, pi]
//
// "Unbounded" ([-inf, inf]) means anything is allowed there, NaN included.
//
// Comparisons and selects. A comparison whose operands' intervals decide it returns that answer.
// Otherwise it is ambiguous: a conforming driver may take either branch. evaluate_all_paths()
// runs the computation once per combination of ambiguous decisions (depth-first over the decision
// tree; the first run takes at each ambiguous point the branch of the interval midpoints, i.e. the
// double reference's branch) and returns the union of the results. On each path a decision is
// applied to its operands: `x > 0` taken as true restricts x to (0, hi] for the rest of that path,
// so `saturate` followed by `pow` never sees the negative half of a straddling interval. Every
// value carries an id (copies share it) and the restrictions are kept per id. More than max_paths
// paths: the input is reported as capped (the union is then incomplete). Inside such a
// computation, merged_paths() enumerates one step's own paths and returns their union as one
// value, so a chain of branchy steps (a sampler's direction, then the pdf and the BRDF at it)
// costs the sum of the steps' paths, not their product; the price is a wider interval.
//
// The core calls std::sqrt, std::exp, ... qualified, so argument-dependent lookup cannot find
// overloads in this namespace: they are declared in namespace std. Formally [namespace.std] does
// not allow adding function overloads there; GCC/libstdc++ and Clang/libc++ accept it, and it is
// confined to the parity test. Include this header BEFORE any schlickbrdf header, so the overloads
// are visible where the core's templates are defined (it includes common.hpp itself, last).

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <type_traits>
#include <vector>

namespace schlickbrdf::parity {

enum class rules { vulkan, lavapipe };

// The measured lavapipe 22.3.6 ("llvmpipe (LLVM 15.0.6, 256 bits)") errors behind rules::lavapipe,
// each the largest error seen over 2^20 probe inputs rounded up (docs/parity.md has the table).
struct lavapipe_model {
  static constexpr double exp2_ulp = 3.5;      // measured 3.0 ulp on [-150, 130]
  static constexpr double log2_abs = 2.5e-7;   // measured 1.9e-7 absolute on [0.5, 2]
  static constexpr double log2_ulp = 4.0;      // measured outside [0.5, 2], normal x
  static constexpr double sincos_ulp = 2.0;    // measured 1.5 ulp on [-pi, pi]
};

namespace interval_detail {

constexpr double inf = std::numeric_limits<double>::infinity();

inline std::uint32_t bits_of(float f) {
  std::uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b;
}
inline float float_of(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}
// Next float toward +inf / -inf (finite or infinite f, not NaN).
inline float next_up(float f) {
  if (f == std::numeric_limits<float>::infinity()) return f;
  if (f == 0) return std::numeric_limits<float>::denorm_min();
  const std::uint32_t b = bits_of(f);
  return float_of(f > 0 ? b + 1 : b - 1);
}
inline float next_down(float f) { return -next_up(-f); }

// Largest float <= s + err / smallest float >= s + err, where s + err is exact and err is far
// below the float spacing at s (a TwoSum error, or a sign carrier).
inline double round_down_f(double s, double err = 0.0) {
  if (s != s) return s;
  float f = static_cast<float>(s);
  const double fd = f;
  if (fd > s || (fd == s && err < 0)) f = next_down(f);
  return f;
}
inline double round_up_f(double s, double err = 0.0) {
  if (s != s) return s;
  float f = static_cast<float>(s);
  const double fd = f;
  if (fd < s || (fd == s && err > 0)) f = next_up(f);
  return f;
}
// Float nearest to s + err (ties to even), without the double rounding of float(s) when s is
// exactly halfway between two floats and err says on which side the exact value lies.
inline double round_nearest_f(double s, double err = 0.0) {
  const float f = static_cast<float>(s);
  const double fd = f;
  if (err == 0 || fd == s || !(fd - fd == 0)) return fd;
  const double d = s - fd;
  const double gd = d > 0 ? next_up(f) : next_down(f);
  if (gd - s == s - fd) return ((err > 0) == (d > 0)) ? gd : fd;  // a tie broken by err
  return fd;
}

// Float spacing in the binade of |x| (2^-149 for subnormal and zero x; inf for inf).
inline double ulpf(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  const int e = int((b >> 52) & 0x7ff) - 1023;
  if (e == 1024) return inf;
  if (e < -126) return 0x1p-149;
  const std::uint64_t r = std::uint64_t(e - 23 + 1023) << 52;
  double u;
  std::memcpy(&u, &r, sizeof u);
  return u;
}

// Slack for a double library function (std::exp, std::log, ... are within a double ulp or so);
// far below one float ulp, it only guards the outward rounding.
inline double dslack(double x) { return std::fabs(x) * 0x1p-50 + 0x1p-1074; }

// TwoSum: s + e == a + b exactly (finite inputs).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  if (!(s - s == 0)) {
    e = 0;
    return;
  }
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// Per-thread state of evaluate_all_paths(): plain data, so the thread_locals need no guard.
struct restriction {
  std::uint64_t id;
  double lo;
  double hi;
};
struct branch_step {
  bool decision;
  bool second;  // the alternative branch (an earlier run of this prefix took !decision)
};
constexpr int kMaxRestrictions = 256;
constexpr int kMaxDecisions = 1024;
struct branch_state {
  std::uint64_t next_id;
  bool quiet;  // inside quiet_scope: ambiguous comparisons take the default, no paths, no restrictions
  bool subnormal_log_argument;  // a log/log2/pow argument reached positive subnormal values
  int restriction_count;
  int path_size;  // decisions recorded for the current run
  int pos;        // next decision to consume
  bool overflow;  // a fixed-size table overflowed: the result is marked unbounded
  bool merged_capped;  // a merged_paths() inside the current evaluation ran out of paths
  restriction restrictions[kMaxRestrictions];
  branch_step path[kMaxDecisions];
};
// Internal linkage: each test translation unit has its own, accessed without a TLS wrapper call.
static thread_local branch_state tls_state{};

// Ambiguous comparisons inside take the midpoint branch without enumerating the alternatives.
// Sound only around code whose comparisons cannot affect the values used afterwards (QUADPACK's
// error estimate in gauss_kronrod15, of which gaussian_panel_integral uses only the value).
class quiet_scope {
 public:
  quiet_scope() : previous_(tls_state.quiet) { tls_state.quiet = true; }
  ~quiet_scope() { tls_state.quiet = previous_; }
  quiet_scope(const quiet_scope&) = delete;
  quiet_scope& operator=(const quiet_scope&) = delete;

 private:
  bool previous_;
};

}  // namespace interval_detail

template <rules R>
class basic_vk_float {
 public:
  double lo = 0;
  double hi = 0;
  std::uint64_t id = 0;  // 0: a constant, never restricted

  constexpr basic_vk_float() = default;
  // A literal: T(0.1) rounds decimal -> double -> float, as glslang does for a GLSL literal.
  constexpr explicit basic_vk_float(double literal)
      : lo(static_cast<double>(static_cast<float>(literal))), hi(static_cast<double>(static_cast<float>(literal))) {}

  // A shader input read from a buffer (under the Vulkan rules a subnormal may be flushed).
  static basic_vk_float input(float x) { return R == rules::vulkan ? make(x, x) : make_exact(x, x); }
  // A fresh value; under the Vulkan rules extended to 0 where it reaches subnormal magnitudes.
  static basic_vk_float make(double l, double h) {
    if (l != l || h != h) return unbounded();
    if (R == rules::vulkan) return make_flushable(l, h);
    return make_exact(l, h);
  }
  // A fresh value whose subnormal results may be flushed to 0 (any rule set).
  static basic_vk_float make_flushable(double l, double h) {
    if (l > 0 && l < FLT_MIN) l = 0;
    if (h < 0 && h > -FLT_MIN) h = 0;
    return make_exact(l, h);
  }
  static basic_vk_float make_exact(double l, double h) {
    basic_vk_float r;
    r.lo = l;
    r.hi = h;
    r.id = interval_detail::tls_state.next_id++;
    return r;
  }
  static basic_vk_float unbounded() { return make_exact(-interval_detail::inf, interval_detail::inf); }

  bool is_point() const { return lo == hi; }
  bool is_unbounded() const { return lo == -interval_detail::inf && hi == interval_detail::inf; }
  bool contains(double x) const { return is_unbounded() || (lo <= x && x <= hi); }
  double mid() const {
    if (std::isfinite(lo) && std::isfinite(hi)) return 0.5 * lo + 0.5 * hi;
    return lo == -hi ? 0.0 : lo + hi;
  }

  // This value with the restrictions recorded for its id on the current path.
  basic_vk_float refined() const {
    const interval_detail::branch_state& s = interval_detail::tls_state;
    if (id == 0 || s.restriction_count == 0) return *this;
    basic_vk_float r = *this;
    for (int i = 0; i < s.restriction_count; ++i) {
      const interval_detail::restriction& c = s.restrictions[i];
      if (c.id != id) continue;
      r.lo = c.lo > r.lo ? c.lo : r.lo;
      r.hi = c.hi < r.hi ? c.hi : r.hi;
    }
    return r;
  }

  basic_vk_float operator-() const {
    const basic_vk_float a = refined();
    return make(-a.hi, -a.lo);
  }
  basic_vk_float operator+() const { return *this; }
  basic_vk_float& operator+=(const basic_vk_float& b) { return *this = *this + b; }
  basic_vk_float& operator-=(const basic_vk_float& b) { return *this = *this - b; }
  basic_vk_float& operator*=(const basic_vk_float& b) { return *this = *this * b; }
  basic_vk_float& operator/=(const basic_vk_float& b) { return *this = *this / b; }

  friend basic_vk_float operator+(const basic_vk_float& x, const basic_vk_float& y) {
    using namespace interval_detail;
    const basic_vk_float a = x.refined(), b = y.refined();
    double s, e;
    two_sum(a.lo, b.lo, s, e);
    const double l = R == rules::vulkan ? round_down_f(s, e) : round_nearest_f(s, e);
    two_sum(a.hi, b.hi, s, e);
    const double h = R == rules::vulkan ? round_up_f(s, e) : round_nearest_f(s, e);
    return make(l, h);
  }
  friend basic_vk_float operator-(const basic_vk_float& x, const basic_vk_float& y) { return x + (-y); }
  friend basic_vk_float operator*(const basic_vk_float& x, const basic_vk_float& y) {
    using namespace interval_detail;
    const basic_vk_float a = x.refined(), b = y.refined();
    // Products of two floats are exact in double (48 significant bits, no underflow).
    double mn, mx;
    if (a.is_point() && b.is_point()) {
      mn = mx = a.lo * b.lo;
      if (mn != mn) return unbounded();
    } else {
      const double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
      mn = p[0];
      mx = p[0];
      for (double v : p) {
        if (v != v) return unbounded();
        mn = v < mn ? v : mn;
        mx = v > mx ? v : mx;
      }
    }
    if (R == rules::vulkan) return make(round_down_f(mn), round_up_f(mx));
    return make(round_nearest_f(mn), round_nearest_f(mx));
  }
  friend basic_vk_float operator/(const basic_vk_float& x, const basic_vk_float& y) {
    using namespace interval_detail;
    const basic_vk_float a = x.refined(), b = y.refined();
    if (R == rules::vulkan) {
      // 2.5 ulp only for |y| in [2^-126, 2^126]; elsewhere the quotient is undefined.
      const double lim_lo = 0x1p-126, lim_hi = 0x1p126;
      const bool pos = b.lo >= lim_lo && b.hi <= lim_hi;
      const bool neg = b.hi <= -lim_lo && b.lo >= -lim_hi;
      if (!pos && !neg) return unbounded();
    } else if (b.lo <= 0 && b.hi >= 0) {
      return unbounded();
    }
    // Correctly rounded quotient of each corner: q and the sign of its error (exact remainder).
    double mn = inf, mx = -inf, emn = 0, emx = 0;
    const double xs[2] = {a.lo, a.hi}, ys[2] = {b.lo, b.hi};
    for (int i = 0; i < (a.is_point() ? 1 : 2); ++i)
      for (int j = 0; j < (b.is_point() ? 1 : 2); ++j) {
        const double q = xs[i] / ys[j];
        if (q != q) return unbounded();
        const double rem = std::fma(-q, ys[j], xs[i]);
        const double err = (rem == 0 || !std::isfinite(q)) ? 0.0 : ((rem > 0) == (ys[j] > 0) ? 1.0 : -1.0);
        if (q < mn || (q == mn && err < emn)) {
          mn = q;
          emn = err;
        }
        if (q > mx || (q == mx && err > emx)) {
          mx = q;
          emx = err;
        }
      }
    if (R == rules::vulkan)
      return make(round_down_f(mn - 2.5 * ulpf(mn) - dslack(mn)), round_up_f(mx + 2.5 * ulpf(mx) + dslack(mx)));
    return make(round_nearest_f(mn, emn), round_nearest_f(mx, emx));
  }

  // Comparisons: decided by the intervals when they can be, else by the current path.
  friend bool operator<(const basic_vk_float& x, const basic_vk_float& y) { return less(x, y); }
  friend bool operator>(const basic_vk_float& x, const basic_vk_float& y) { return less(y, x); }
  friend bool operator<=(const basic_vk_float& x, const basic_vk_float& y) { return !less(y, x); }
  friend bool operator>=(const basic_vk_float& x, const basic_vk_float& y) { return !less(x, y); }
  friend bool operator==(const basic_vk_float& x, const basic_vk_float& y) { return equal(x, y); }
  friend bool operator!=(const basic_vk_float& x, const basic_vk_float& y) { return !equal(x, y); }

 private:
  // The next decision of the current path: forced by the path, or the default (appended).
  static bool decide(bool default_decision) {
    interval_detail::branch_state& s = interval_detail::tls_state;
    if (s.quiet) return default_decision;
    if (s.pos < s.path_size) return s.path[s.pos++].decision;
    if (s.path_size == interval_detail::kMaxDecisions) {
      s.overflow = true;
      return default_decision;
    }
    s.path[s.path_size++] = {default_decision, false};
    ++s.pos;
    return default_decision;
  }
  static void restrict_value(const basic_vk_float& v, double l, double h) {
    interval_detail::branch_state& s = interval_detail::tls_state;
    if (v.id == 0 || s.quiet) return;
    if (s.restriction_count == interval_detail::kMaxRestrictions) {
      s.overflow = true;
      return;
    }
    s.restrictions[s.restriction_count++] = {v.id, l, h};
  }

  // x < y. Decided: x.hi < y.lo (true) or x.lo >= y.hi (false). Otherwise ambiguous.
  static bool less(const basic_vk_float& xr, const basic_vk_float& yr) {
    const basic_vk_float x = xr.refined(), y = yr.refined();
    if (x.hi < y.lo) return true;
    if (x.lo >= y.hi) return false;
    const bool d = decide(x.mid() < y.mid());
    if (x.is_unbounded() || y.is_unbounded()) return d;
    if (d) {  // x < y: x <= pred(y.hi), y >= succ(x.lo)
      restrict_value(xr, -interval_detail::inf, interval_detail::next_down(static_cast<float>(y.hi)));
      restrict_value(yr, interval_detail::next_up(static_cast<float>(x.lo)), interval_detail::inf);
    } else {  // x >= y: x >= y.lo, y <= x.hi
      restrict_value(xr, y.lo, interval_detail::inf);
      restrict_value(yr, -interval_detail::inf, x.hi);
    }
    return d;
  }
  static bool equal(const basic_vk_float& xr, const basic_vk_float& yr) {
    const basic_vk_float x = xr.refined(), y = yr.refined();
    if (x.is_point() && y.is_point()) return x.lo == y.lo;
    if (x.hi < y.lo || y.hi < x.lo) return false;
    return decide(x.mid() == y.mid());
  }
};

using vk_float = basic_vk_float<rules::vulkan>;
using lvp_float = basic_vk_float<rules::lavapipe>;

template <class T>
struct is_interval : std::false_type {};
template <rules R>
struct is_interval<basic_vk_float<R>> : std::true_type {};

// The union of f() over every combination of ambiguous comparisons (see the file comment).
template <class V>
struct path_union {
  V value;              // union of the results of all paths explored
  int paths = 0;        // paths explored
  bool capped = false;  // more than max_paths paths: value is the union of the first max_paths
  bool subnormal_log_argument = false;  // on some path a log/log2/pow argument was subnormal
};

namespace interval_detail {

// The path enumeration of evaluate_all_paths() and merged_paths(): every run starts with the
// first base_restrictions restrictions and ids from first_id on.
template <class V, class F>
path_union<V> enumerate_paths(F&& f, int max_paths, int base_restrictions, std::uint64_t first_id) {
  branch_state& s = tls_state;
  path_union<V> u;
  s.path_size = 0;
  s.overflow = false;
  s.subnormal_log_argument = false;
  for (;;) {
    s.pos = 0;
    s.restriction_count = base_restrictions;
    s.next_id = first_id;
    const V r = static_cast<V>(f()).refined();
    if (u.paths == 0) {
      u.value = r;
    } else {
      u.value.lo = r.lo < u.value.lo ? r.lo : u.value.lo;
      u.value.hi = r.hi > u.value.hi ? r.hi : u.value.hi;
    }
    ++u.paths;
    // Backtrack: drop decisions whose alternative was taken, flip the last untried one.
    s.path_size = s.pos;
    while (s.path_size > 0 && s.path[s.path_size - 1].second) --s.path_size;
    if (s.path_size == 0 || s.overflow) break;
    if (u.paths >= max_paths) {
      u.capped = true;
      break;
    }
    branch_step& last = s.path[s.path_size - 1];
    last = {!last.decision, true};
  }
  if (s.overflow) u.value = V::unbounded();
  u.subnormal_log_argument = s.subnormal_log_argument;
  return u;
}

}  // namespace interval_detail

template <class V, class F>
path_union<V> evaluate_all_paths(F&& f, int max_paths) {
  interval_detail::branch_state& s = interval_detail::tls_state;
  s.merged_capped = false;
  path_union<V> u = interval_detail::enumerate_paths<V>(f, max_paths, 0, 1);
  u.capped = u.capped || s.merged_capped;
  s.path_size = 0;
  s.restriction_count = 0;
  u.value.id = 0;
  return u;
}

// Inside an evaluate_all_paths() computation: the union of f() over its own decision paths as
// ONE value (a fresh id), so the paths of a step are not multiplied with those of the steps
// around it. Sound: interval arithmetic on the union contains every result of every path; it
// only forgets how the step's result correlates with values of other steps (wider, never
// narrower). f may read values from before (with their restrictions on the current path); the
// decisions and restrictions made inside it are dropped afterwards. Running out of max_paths here
// marks the enclosing evaluation capped.
template <class V, class F>
V merged_paths(F&& f, int max_paths) {
  interval_detail::branch_state& s = interval_detail::tls_state;
  if (s.quiet) return static_cast<V>(f());
  const interval_detail::branch_state outer = s;
  const path_union<V> u = interval_detail::enumerate_paths<V>(f, max_paths, outer.restriction_count, outer.next_id);
  const bool overflow = s.overflow;
  const std::uint64_t next_id = s.next_id;
  s = outer;
  s.next_id = next_id > outer.next_id ? next_id : outer.next_id;
  s.overflow = outer.overflow || overflow;
  s.subnormal_log_argument = outer.subnormal_log_argument || u.subnormal_log_argument;
  s.merged_capped = outer.merged_capped || u.capped;
  return V::make_exact(u.value.lo, u.value.hi);
}

namespace interval_detail {

// Widens the exact interval [l, h] of a monotone function by k ulp (Vulkan exp/exp2) or
// rel_ulp ulp, rounds outward, and allows flushing of subnormal results.
template <rules R>
basic_vk_float<R> widen_ulp(double l, double h, double k) {
  return basic_vk_float<R>::make_flushable(round_down_f(l - k * ulpf(l) - dslack(l)), round_up_f(h + k * ulpf(h) + dslack(h)));
}

template <rules R>
basic_vk_float<R> exp2_rule(const basic_vk_float<R>& x) {
  const basic_vk_float<R> a = x.refined();
  if (a.lo != a.lo || a.hi != a.hi) return basic_vk_float<R>::unbounded();
  const double k = R == rules::vulkan ? 3.0 + 2.0 * std::fmax(std::fabs(a.lo), std::fabs(a.hi)) : lavapipe_model::exp2_ulp;
  if (!(k < inf)) return basic_vk_float<R>::unbounded();
  return widen_ulp<R>(std::exp2(a.lo), std::exp2(a.hi), k);
}

template <rules R>
basic_vk_float<R> exp_rule(const basic_vk_float<R>& x) {
  if (R == rules::lavapipe) return exp2_rule(x * basic_vk_float<R>(1.44269504088896340736));  // log2(e)
  const basic_vk_float<R> a = x.refined();
  if (a.lo != a.lo || a.hi != a.hi) return basic_vk_float<R>::unbounded();
  const double k = 3.0 + 2.0 * std::fmax(std::fabs(a.lo), std::fabs(a.hi));
  if (!(k < inf)) return basic_vk_float<R>::unbounded();
  return widen_ulp<R>(std::exp(a.lo), std::exp(a.hi), k);
}

// log2 (natural = false) or log: Vulkan 3 ulp outside [0.5, 2], absolute 2^-21 inside;
// lavapipe log2 per lavapipe_model, and log(x) = log2(x) * ln 2.
template <rules R>
basic_vk_float<R> log_rule(const basic_vk_float<R>& x, bool natural) {
  const basic_vk_float<R> a = x.refined();
  if (R == rules::lavapipe) {
    if (natural) return log_rule(a, false) * basic_vk_float<R>(0.693147180559945309417);
    if (!(a.lo >= FLT_MIN)) return basic_vk_float<R>::unbounded();  // subnormal inputs: not modelled
  }
  if (!(a.lo >= 0)) return basic_vk_float<R>::unbounded();
  if (a.lo < FLT_MIN && a.hi > 0) tls_state.subnormal_log_argument = true;
  const bool straddles = (a.lo < 0.5 && a.hi >= 0.5) || (a.lo <= 2.0 && a.hi > 2.0);
  const double abs_err = R == rules::vulkan ? 0x1p-21 : lavapipe_model::log2_abs;
  const double k = R == rules::vulkan ? 3.0 : lavapipe_model::log2_ulp;
  auto err = [&](double v, double l) {
    const double rel = k * ulpf(l);
    if (straddles) return std::fmax(rel, abs_err);
    return (v >= 0.5 && v <= 2.0) ? abs_err : rel;
  };
  auto fn = [natural](double v) { return natural ? std::log(v) : std::log2(v); };
  const double llo = a.lo == 0 ? -inf : fn(a.lo);
  const double lhi = fn(a.hi);
  const double l = llo == -inf ? -inf : round_down_f(llo - err(a.lo, llo) - dslack(llo));
  const double h = round_up_f(lhi + err(a.hi, lhi) + dslack(lhi));
  return basic_vk_float<R>::make(l, h);
}

// sin (phase 0) or cos (phase pi/2, cos t = sin(t + pi/2)) on [-pi, pi]: Vulkan 2^-11 absolute,
// lavapipe lavapipe_model::sincos_ulp.
template <rules R, class Fn>
basic_vk_float<R> trig_rule(const basic_vk_float<R>& x, Fn fn, double phase) {
  const basic_vk_float<R> a = x.refined();
  const double pi = 3.141592653589793238;
  // The float nearest pi is above pi; both are inside the domain the rule speaks of.
  const double lim = static_cast<double>(static_cast<float>(pi));
  if (!(a.lo >= -lim && a.hi <= lim)) return basic_vk_float<R>::unbounded();
  double mn = std::fmin(fn(a.lo), fn(a.hi));
  double mx = std::fmax(fn(a.lo), fn(a.hi));
  if (!a.is_point()) {
    // Extremes inside: sin(t + phase) peaks at t = pi/2 - phase + 2k pi, dips at -pi/2 - phase + 2k pi.
    for (int k = -2; k <= 2; ++k) {
      const double tmax = pi / 2 - phase + 2 * pi * k, tmin = -pi / 2 - phase + 2 * pi * k;
      if (a.lo <= tmax && tmax <= a.hi) mx = 1;
      if (a.lo <= tmin && tmin <= a.hi) mn = -1;
    }
  }
  if (R == rules::vulkan) {
    const double e = 0x1p-11;
    return basic_vk_float<R>::make(round_down_f(mn - e - dslack(mn)), round_up_f(mx + e + dslack(mx)));
  }
  return widen_ulp<R>(mn, mx, lavapipe_model::sincos_ulp);
}

}  // namespace interval_detail

template <rules R>
basic_vk_float<R> abs(const basic_vk_float<R>& x) {
  const basic_vk_float<R> a = x.refined();
  if (a.lo >= 0) return basic_vk_float<R>::make(a.lo, a.hi);
  if (a.hi <= 0) return basic_vk_float<R>::make(-a.hi, -a.lo);
  return basic_vk_float<R>::make(0, std::fmax(-a.lo, a.hi));
}

template <rules R>
basic_vk_float<R> sqrt(const basic_vk_float<R>& x) {
  using namespace interval_detail;
  const basic_vk_float<R> a = x.refined();
  if (!(a.lo >= 0)) return basic_vk_float<R>::unbounded();
  if (R == rules::lavapipe) {  // correctly rounded to nearest
    auto rn = [](double v) {
      const double s = std::sqrt(v);
      const double rem = std::fma(-s, s, v);
      return round_nearest_f(s, rem);
    };
    return basic_vk_float<R>::make(rn(a.lo), a.is_point() ? rn(a.lo) : rn(a.hi));
  }
  if (a.hi == 0) return basic_vk_float<R>::make(0, 0);
  // inversesqrt: 2 ulp; then 1 / that: 2.5 ulp.
  const double rlo = 1.0 / std::sqrt(a.hi);
  const double ilo = round_down_f(rlo - 2 * ulpf(rlo) - dslack(rlo));
  double ihi = inf;
  if (a.lo > 0) {
    const double rhi = 1.0 / std::sqrt(a.lo);
    ihi = round_up_f(rhi + 2 * ulpf(rhi) + dslack(rhi));
  }
  const double qlo = ihi == inf ? 0.0 : 1.0 / ihi;
  const double qhi = 1.0 / ilo;
  const double l = qlo == 0 ? 0.0 : round_down_f(qlo - 2.5 * ulpf(qlo) - dslack(qlo));
  return basic_vk_float<R>::make(l, round_up_f(qhi + 2.5 * ulpf(qhi) + dslack(qhi)));
}

template <rules R>
basic_vk_float<R> exp(const basic_vk_float<R>& x) {
  return interval_detail::exp_rule(x);
}
template <rules R>
basic_vk_float<R> exp2(const basic_vk_float<R>& x) {
  return interval_detail::exp2_rule(x);
}
template <rules R>
basic_vk_float<R> log(const basic_vk_float<R>& x) {
  return interval_detail::log_rule(x, true);
}
template <rules R>
basic_vk_float<R> log2(const basic_vk_float<R>& x) {
  return interval_detail::log_rule(x, false);
}
// pow(x, y) = exp2(y * log2(x)), each step by its own rule (GLSL: undefined for x < 0, and for
// x = 0 with y <= 0).
template <rules R>
basic_vk_float<R> pow(const basic_vk_float<R>& x, const basic_vk_float<R>& y) {
  const basic_vk_float<R> a = x.refined();
  if (!(a.lo >= 0)) return basic_vk_float<R>::unbounded();
  return exp2(y * log2(a));
}
template <rules R>
basic_vk_float<R> sin(const basic_vk_float<R>& x) {
  return interval_detail::trig_rule(x, [](double v) { return std::sin(v); }, 0.0);
}
template <rules R>
basic_vk_float<R> cos(const basic_vk_float<R>& x) {
  return interval_detail::trig_rule(x, [](double v) { return std::cos(v); }, 3.141592653589793238 / 2);
}
// acos(x) = atan2(sqrt(1 - x x), x) with atan2 at 4096 ulp; t = sqrt(1 - x x) >= 0, so the angle
// is in [0, pi], decreasing in x and increasing in t.
template <rules R>
basic_vk_float<R> acos(const basic_vk_float<R>& x) {
  using namespace interval_detail;
  const basic_vk_float<R> a = x.refined();
  const basic_vk_float<R> t = sqrt(basic_vk_float<R>(1.0) - a * a);
  if (t.is_unbounded() || !(t.lo >= 0)) return basic_vk_float<R>::unbounded();
  const double l = std::atan2(t.lo, a.hi), h = std::atan2(t.hi, a.lo);
  return basic_vk_float<R>::make(round_down_f(l - 4096 * ulpf(l) - dslack(l)), round_up_f(h + 4096 * ulpf(h) + dslack(h)));
}

}  // namespace schlickbrdf::parity

// The core calls these qualified (std::sqrt(x)); see the file comment.
namespace std {
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> abs(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::abs(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> fabs(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::abs(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> sqrt(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::sqrt(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> exp(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::exp(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> exp2(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::exp2(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> log(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::log(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> log2(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::log2(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> pow(const schlickbrdf::parity::basic_vk_float<R>& x,
                                           const schlickbrdf::parity::basic_vk_float<R>& y) {
  return schlickbrdf::parity::pow(x, y);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> sin(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::sin(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> cos(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::cos(x);
}
template <schlickbrdf::parity::rules R>
schlickbrdf::parity::basic_vk_float<R> acos(const schlickbrdf::parity::basic_vk_float<R>& x) {
  return schlickbrdf::parity::acos(x);
}

// numeric_limits of the modelled type: those of float, as points.
template <schlickbrdf::parity::rules R>
class numeric_limits<schlickbrdf::parity::basic_vk_float<R>> : public numeric_limits<float> {
  using T = schlickbrdf::parity::basic_vk_float<R>;

 public:
  static constexpr T min() noexcept { return T(static_cast<double>(numeric_limits<float>::min())); }
  static constexpr T max() noexcept { return T(static_cast<double>(numeric_limits<float>::max())); }
  static constexpr T lowest() noexcept { return T(static_cast<double>(numeric_limits<float>::lowest())); }
  static constexpr T epsilon() noexcept { return T(static_cast<double>(numeric_limits<float>::epsilon())); }
  static constexpr T infinity() noexcept { return T(static_cast<double>(numeric_limits<float>::infinity())); }
  static constexpr T denorm_min() noexcept { return T(static_cast<double>(numeric_limits<float>::denorm_min())); }
};
}  // namespace std

// Only now the core: its templates must see the std:: overloads above.
#include "schlickbrdf/common.hpp"

// Both model a GPU float: scalars of the core that take the float-only paths (acos_poly).
namespace schlickbrdf {
template <parity::rules R>
struct is_scalar<parity::basic_vk_float<R>> : std::true_type {};
template <parity::rules R>
struct is_float_twin<parity::basic_vk_float<R>> : std::true_type {};
}  // namespace schlickbrdf
