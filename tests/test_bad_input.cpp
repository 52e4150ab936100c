// Bad input: the CLI rejects it with one line on stderr, nothing on stdout and exit status 2;
// evaluation and normalization functions give defined, finite answers for any finite input.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <schlickbrdf/schlickbrdf.hpp>

#include "cli.hpp"

namespace sb = schlickbrdf;

namespace {

struct cli_result {
  int status;
  std::string out, err;
};

cli_result run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "schlickbrdf");
  std::ostringstream out, err;
  int rc = schlickbrdf_cli::run(args, out, err);
  return {rc, out.str(), err.str()};
}

// A bad-input answer: status 2, empty stdout, exactly one line on stderr mentioning `needle`.
void check_rejected(const std::vector<std::string>& args, const std::string& needle) {
  cli_result r = run_cli(args);
  std::string joined;
  for (const auto& a : args) joined += a + " ";
  CAPTURE(joined, r.status, r.out, r.err);
  CHECK(r.status == schlickbrdf_cli::exit_bad_input);
  CHECK(r.out.empty());
  REQUIRE(!r.err.empty());
  CHECK(r.err.back() == '\n');
  CHECK(r.err.find('\n') == r.err.size() - 1);
  CHECK(r.err.find(needle) != std::string::npos);
}

}  // namespace

TEST_CASE("bad input: the CLI rejects unknown commands, models and methods", "[bad_input][cli]") {
  check_rejected({}, "subcommand");
  check_rejected({"frobnicate"}, "unknown command 'frobnicate'");
  check_rejected({"coef", "--model", "cook_torrance", "--n", "10"}, "unknown model 'cook_torrance'");
  check_rejected({"coef", "--model", "phong", "--n", "10", "--method", "magic"}, "unknown method 'magic'");
  check_rejected({"coef", "--model", "phong", "--n", "10", "--method", "paper"}, "not available for model 'phong'");
  check_rejected({"coef", "--model", "gaussian", "--n", "10", "--method", "exact"}, "not available");
  check_rejected({"coef", "--model", "phong", "--n", "10", "--bogus"}, "--bogus");
}

TEST_CASE("bad input: the CLI rejects bad specularities", "[bad_input][cli]") {
  check_rejected({"coef", "--model", "phong", "--n", "0"}, "must be > 0");
  check_rejected({"coef", "--model", "phong", "--n", "-3"}, "must be > 0");
  check_rejected({"coef", "--model", "phong", "--n", "nan"}, "NaN");
  check_rejected({"coef", "--model", "phong", "--n", "inf"}, "infinite");
  check_rejected({"coef", "--model", "phong", "--n", "-inf"}, "infinite");
  check_rejected({"coef", "--model", "phong", "--n", "1e400"}, "out of range");
  check_rejected({"coef", "--model", "phong", "--n", "ten"}, "not a number");
  check_rejected({"coef", "--model", "phong", "--n", "10x"}, "not a number");
  check_rejected({"coef", "--model", "phong", "--n", ""}, "needs a number");
  check_rejected({"coef", "--model", "phong", "--n", "1e20"}, "outside the supported range");
  check_rejected({"albedo", "--model", "phong", "--n", "-1", "--theta-deg", "10"}, "must be > 0");
}

TEST_CASE("bad input: the CLI rejects incidence angles outside 0 to 90 degrees", "[bad_input][cli]") {
  for (const char* t : {"90", "-0.5", "120", "nan", "inf", "x"}) {
    CAPTURE(t);
    cli_result r = run_cli({"albedo", "--model", "phong", "--n", "10", "--theta-deg", t});
    CHECK(r.status == schlickbrdf_cli::exit_bad_input);
    CHECK(r.out.empty());
    CHECK(r.err.find("theta") != std::string::npos);
  }
}

TEST_CASE("bad input: the CLI rejects missing values", "[bad_input][cli]") {
  check_rejected({"coef", "--model", "phong"}, "--n");
  check_rejected({"coef", "--n", "3"}, "--model");
  check_rejected({"coef", "--model", "phong", "--n"}, "--n");
  check_rejected({"albedo", "--model", "phong", "--n", "3"}, "--theta-deg");
}

TEST_CASE("bad input: the CLI rejects unknown energy forms and conserving outside albedo", "[bad_input][cli]") {
  check_rejected({"albedo", "--model", "phong", "--n", "3", "--theta-deg", "10", "--form", "ward"},
                 "unknown energy form 'ward' (known: plain, neumann)");
  check_rejected({"coef", "--model", "phong", "--n", "3", "--method", "conserving"}, "unknown method 'conserving'");
  check_rejected({"albedo", "--model", "phong", "--n", "3", "--theta-deg", "10", "--method", "paper"},
                 "method 'paper' is not available for model 'phong'");
}

TEST_CASE("bad input: the CLI's albedo options give the forms' albedo", "[cli][energy]") {
  // modified_schlick n = 50 at 80 degrees: plain 0.203, neumann 0.716 (docs/energy-forms.md), and the
  // compensated conserving material returns all the light (within the fit's 1e-4).
  const std::vector<std::string> base = {"albedo", "--model", "modified_schlick", "--n", "50", "--theta-deg", "80"};
  auto albedo_of = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    cli_result r = run_cli(args);
    INFO(r.err);
    REQUIRE(r.status == 0);
    REQUIRE(r.err.empty());
    return std::stod(r.out);
  };
  CHECK(std::fabs(albedo_of({}) - 0.203034) < 1e-6);
  CHECK(std::fabs(albedo_of({"--form", "neumann"}) - 0.715766) < 1e-6);
  CHECK(std::fabs(albedo_of({"--form", "neumann", "--method", "conserving", "--compensated"}) - 1) < 1e-4);
  CHECK(std::fabs(albedo_of({"--method", "conserving", "--compensated"}) - 1) < 1e-4);
  cli_result r = run_cli({"albedo", "--model", "phong", "--n", "10", "--theta-deg", "30", "--form", "neumann", "--json"});
  CHECK(r.out.find("\"form\":\"neumann\"") != std::string::npos);
  CHECK(r.out.find("\"compensated\":false") != std::string::npos);
}

TEST_CASE("bad input: the CLI rejects bad conversions and fidelity options", "[bad_input][cli]") {
  check_rejected({"convert", "--from", "cook_torrance", "--param", "10", "--to", "phong"}, "unknown model 'cook_torrance'");
  check_rejected({"convert", "--from", "phong", "--param", "10", "--to", "beckmann"}, "unknown model 'beckmann'");
  check_rejected({"convert", "--from", "phong", "--param", "0", "--to", "ggx"}, "must be > 0");
  check_rejected({"convert", "--from", "phong", "--param", "nan", "--to", "ggx"}, "NaN");
  check_rejected({"convert", "--from", "phong", "--param", "x", "--to", "ggx"}, "not a number");
  check_rejected({"convert", "--from", "ggx", "--param", "1.5", "--to", "phong"}, "GGX alpha = 1.5 is outside");
  check_rejected({"convert", "--from", "ggx", "--param", "0", "--to", "phong"}, "GGX alpha = 0 is outside");
  check_rejected({"convert", "--from", "phong", "--param", "10"}, "--to");
  check_rejected({"convert", "--from", "phong", "--to", "ggx"}, "--param");
  // Below n ~ 0.6 the half-vector lobes have no Phong equivalent (conversion.hpp): said, not printed.
  check_rejected({"convert", "--from", "modified_schlick_half", "--param", "0.5", "--to", "phong"},
                 "no phong parameter matches");
  check_rejected({"fidelity", "--bogus"}, "--bogus");
}

TEST_CASE("bad input: the CLI rejects bad threshold searches", "[bad_input][cli]") {
  check_rejected({"threshold"}, "--model");
  check_rejected({"threshold", "--model", "nope"}, "unknown model 'nope'");
  check_rejected({"threshold", "--model", "phong", "--method", "paper"}, "not available for model 'phong'");
  check_rejected({"threshold", "--model", "phong", "--n-min", "0"}, "--n-min: specularity n = 0 must be > 0");
  check_rejected({"threshold", "--model", "phong", "--n-max", "nan"}, "NaN");
  check_rejected({"threshold", "--model", "phong", "--n-max", "1e20"}, "--n-max: specularity");
  check_rejected({"threshold", "--model", "phong", "--n-min", "x"}, "not a number");
  check_rejected({"threshold", "--model", "phong", "--n-min", "2", "--n-max", "1"}, "--n-min must be below --n-max");
  check_rejected({"threshold", "--model", "phong", "--n-min", "2", "--n-max", "2"}, "--n-min must be below --n-max");
}

TEST_CASE("threshold: the CLI prints the threshold, or says there is none", "[cli][threshold]") {
  // Narrow ranges keep each search near 0.1 s.
  cli_result r = run_cli({"threshold", "--model", "modified_schlick", "--n-min", "0.05", "--n-max", "0.2"});
  CAPTURE(r.out, r.err);
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out.rfind("0.0898", 0) == 0);
  CHECK(r.out.find("gains-below, maximum at 18.") != std::string::npos);
  r = run_cli({"threshold", "--model", "modified_schlick", "--n-min", "1", "--n-max", "10", "--json"});
  CAPTURE(r.out);
  CHECK(r.status == 0);
  CHECK(r.out.find("\"outcome\":\"never_gains\"") != std::string::npos);
  r = run_cli({"threshold", "--model", "modified_schlick", "--n-min", "0.01", "--n-max", "0.05"});
  CAPTURE(r.out);
  CHECK(r.out == "none in [0.01, 0.05]: gains everywhere\n");
}

TEST_CASE("bad input: valid invocations print on stdout only", "[bad_input][cli]") {
  cli_result r = run_cli({"coef", "--model", "modified_schlick", "--n", "1.25"});
  CHECK(r.status == 0);
  CHECK(r.err.empty());
  CHECK(r.out == "0.46627424733953715\n");
  r = run_cli({"albedo", "--model", "phong", "--n", "10", "--theta-deg", "0", "--json"});
  CHECK(r.status == 0);
  CHECK(r.out.find("\"albedo\":") != std::string::npos);
  CHECK(r.out.find("\"error_estimate\":") != std::string::npos);
  CHECK(r.out.find("\"evaluations\":") != std::string::npos);
  r = run_cli({"models"});
  CHECK(r.status == 0);
  CHECK(std::count(r.out.begin(), r.out.end(), '\n') == sb::model_count);
}

TEMPLATE_TEST_CASE("bad input: evaluation is 0 below the horizon and finite everywhere", "[bad_input]", float,
                   double) {
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  // Cosines and specularities at and beyond the edges of their domains.
  const std::vector<T> cosines = {T(-2), T(-1), T(-1e-30), T(0), std::numeric_limits<T>::denorm_min(),
                                  T(1e-30), T(0.5), T(1) - std::numeric_limits<T>::epsilon(), T(1), T(1.5), T(3)};
  const std::vector<T> specs = {T(-5), T(0), std::numeric_limits<T>::denorm_min(), T(1e-30), T(1e-3), T(1),
                                T(1.25), T(1e8), T(1e30), std::numeric_limits<T>::max()};
  for (const sb::model_info& mi : sb::model_table) {
    for (T n : specs) {
      T coef = sb::norm(mi.id, n);
      CAPTURE(mi.name, n, coef);
      CHECK(std::isfinite(coef));
      CHECK(coef > 0);
      for (T u : cosines) {
        T l = sb::lobe(mi.lobe, u, n);
        CAPTURE(u, l);
        CHECK(std::isfinite(l));
        CHECK(l >= 0);
        if (!(u > 0)) CHECK(l == 0);
      }
      for (T NoL : cosines)
        for (T NoV : cosines) {
          T f = sb::brdf(mi.id, NoL, NoV, T(0.3), n, coef);
          CAPTURE(NoL, NoV, f);
          CHECK(std::isfinite(f));
          CHECK(f >= 0);
          if (!(NoL > 0 && NoV > 0)) CHECK(f == 0);
        }
    }
    // NaN and infinite cosines: no NaN out, and "not above the horizon" gives 0.
    T coef = sb::norm(mi.id, T(10));
    CHECK(sb::brdf(mi.id, nan, T(0.5), T(0.1), T(10), coef) == 0);
    CHECK(sb::brdf(mi.id, T(0.5), nan, T(0.1), T(10), coef) == 0);
    CHECK(std::isfinite(sb::brdf(mi.id, T(0.5), T(0.5), nan, T(10), coef)));
    CHECK(sb::brdf(mi.id, -inf, T(0.5), T(0.1), T(10), coef) == 0);
    CHECK(std::isfinite(sb::lobe(mi.lobe, nan, T(10))));
    CHECK(sb::lobe(mi.lobe, nan, T(10)) == 0);
    CHECK(std::isfinite(sb::norm(mi.id, nan)));
  }
}

TEMPLATE_TEST_CASE("bad input: GGX is 0 below the horizon and finite for every alpha", "[bad_input]", float,
                   double) {
  // The reference BRDF of the conversions and the bench (ggx.hpp) keeps the models' contract: alpha
  // = 0 at N.H = 1 was 0 / 0 and alpha = inf gave inf / inf before alpha was clamped.
  using T = TestType;
  const T inf = std::numeric_limits<T>::infinity();
  const T nan = std::numeric_limits<T>::quiet_NaN();
  const std::vector<T> cosines = {T(-2), T(-1), T(0), std::numeric_limits<T>::denorm_min(), T(0.5), T(1), T(1.5),
                                  nan, inf, -inf};
  const std::vector<T> alphas = {T(-1), T(0), std::numeric_limits<T>::denorm_min(), sb::ggx_alpha_min<T>, T(0.3),
                                 T(1), T(2), nan, inf, -inf};
  for (T a : alphas) {
    for (T h : cosines) {
      CAPTURE(a, h);
      CHECK(std::isfinite(sb::ggx_distribution(h, a)));
    }
    for (T NoL : cosines)
      for (T NoV : cosines)
        for (T LoV : {T(-1), T(0), T(0.3), T(1), nan}) {
          const T f = sb::ggx_brdf(NoL, NoV, LoV, a);
          CAPTURE(a, NoL, NoV, LoV, f);
          CHECK(std::isfinite(f));
          CHECK(f >= 0);
          if (!(NoL > 0 && NoV > 0)) CHECK(f == 0);
        }
  }
}

TEST_CASE("bad input: unnormalized and degenerate vectors give finite BRDFs", "[bad_input]") {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> uni(-3, 3);
  const glm::dvec3 zero(0, 0, 0);
  for (const sb::model_info& mi : sb::model_table) {
    double coef = sb::norm(mi.id, 50.0);
    CAPTURE(mi.name);
    CHECK(sb::brdf(mi.id, zero, zero, zero, 50.0, coef) == 0);
    // L = -V: |L + V| = 0 in the half vector.
    CHECK(std::isfinite(sb::brdf(mi.id, glm::dvec3(0, 0, 1), glm::dvec3(0.6, 0, 0.8), glm::dvec3(-0.6, 0, -0.8), 50.0, coef)));
    for (int i = 0; i < 20000; ++i) {
      glm::dvec3 N(uni(rng), uni(rng), uni(rng)), L(uni(rng), uni(rng), uni(rng)), V(uni(rng), uni(rng), uni(rng));
      double f = sb::brdf(mi.id, N, L, V, 50.0, coef);
      // Catch2 formats a CAPTURE's values on every pass: formatting the 10 values of these 240,000
      // inputs was nearly all of the test's 12 s. Only a failing input gets them.
      if (std::isfinite(f) && f >= 0) continue;
      CAPTURE(N.x, N.y, N.z, L.x, L.y, L.z, V.x, V.y, V.z, f);
      REQUIRE(std::isfinite(f));
      REQUIRE(f >= 0);
    }
  }
}

TEST_CASE("bad input: validation messages say what was wrong", "[bad_input]") {
  // The message's range must be the real one.
  CHECK(sb::specularity_min<double> == 1e-6);
  CHECK(sb::specularity_max<double> == 1e10);
  CHECK(sb::check_specularity(10).empty());
  CHECK(sb::check_specularity(0).find("> 0") != std::string::npos);
  CHECK(sb::check_specularity(std::nan("")).find("NaN") != std::string::npos);
  CHECK(sb::check_specularity(1e11).find("[1e-6, 1e10]") != std::string::npos);
  CHECK(sb::check_incidence_deg(45).empty());
  CHECK(sb::check_incidence_deg(90).find("[0, 90)") != std::string::npos);
  CHECK(sb::check_method(sb::model::phong, sb::norm_method::paper).find("exact, numeric") != std::string::npos);
  CHECK(sb::check_method(sb::model::modified_schlick, sb::norm_method::paper).empty());
}
