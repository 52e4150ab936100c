// Fidelity to Phong (cli/fidelity.cpp): the claims' verdicts follow their thresholds, the metrics
// of known shapes are what their formulas say, and the best-matching n agrees with the library's
// conversion where the row is a model.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <string>

#include <schlickbrdf/schlickbrdf.hpp>
#include <schlickbrdf/conversion.hpp>

#include "cli.hpp"
#include "fidelity.hpp"

namespace sb = schlickbrdf;
namespace cli = schlickbrdf_cli;

namespace {

// The fidelity table, measured once for the test cases below (about a second).
const cli::fidelity_section& measured() {
  static const cli::fidelity_section s = cli::measure_fidelity();
  return s;
}

const cli::fidelity_row& row(const std::string& lobe, double n) {
  for (const cli::fidelity_row& r : measured().rows)
    if (r.lobe == lobe && r.n == Approx(n)) return r;
  FAIL("no fidelity row " << lobe << " at n = " << n);
  return measured().rows.front();
}

// A section with one n and the given rows, for the verdicts alone.
cli::fidelity_section synthetic(std::vector<cli::fidelity_row> rows, double phong_outside) {
  cli::fidelity_section s;
  s.n_values = {10};
  s.phong_outside = {phong_outside};
  s.rows = std::move(rows);
  return s;
}

cli::fidelity_row synthetic_row(const std::string& lobe, double core, double visible, double outside) {
  cli::fidelity_row r;
  r.lobe = lobe;
  r.n = 10;
  r.usual.core_error = r.best.core_error = core;
  r.usual.visible_error = r.best.visible_error = visible;
  r.usual.outside = r.best.outside = outside;
  return r;
}

const cli::fidelity_claim& claim_about(const std::vector<cli::fidelity_claim>& claims, const std::string& word) {
  for (const cli::fidelity_claim& c : claims)
    if (c.claim.find(word) != std::string::npos) return c;
  FAIL("no claim about " << word);
  return claims.front();
}

}  // namespace

TEST_CASE("fidelity: the claims' verdicts follow their stated thresholds", "[fidelity]") {
  // Lyon: accurate (<= 10%) in the core, not beyond it: supported; inaccurate in the core: not.
  auto c = cli::judge_claims(synthetic({synthetic_row("lyon_g8", 0.03, 0.5, 0.01)}, 0.01));
  CHECK(claim_about(c, "Lyon").verdict == "supported");
  c = cli::judge_claims(synthetic({synthetic_row("lyon_g8", 0.12, 0.5, 0.01)}, 0.01));
  CHECK(claim_about(c, "Lyon").verdict == "not supported");
  // Three quadratic sections: low accuracy means above 10% over the visible highlight at its best n.
  c = cli::judge_claims(synthetic({synthetic_row("kuijk_blake", 0.05, 0.3, 0.01)}, 0.01));
  CHECK(claim_about(c, "quadratic").verdict == "supported");
  c = cli::judge_claims(synthetic({synthetic_row("kuijk_blake", 0.01, 0.05, 0.01)}, 0.01));
  CHECK(claim_about(c, "quadratic").verdict == "not supported");
  // A Phong exponent the lobe cannot match at all (no best fit: its shape saturates) is counted
  // apart, not judged: its 5% would otherwise make the claim "not supported".
  cli::fidelity_row unmatched = synthetic_row("kuijk_blake", 0.01, 0.05, 0.01);
  unmatched.best.found = false;
  c = cli::judge_claims(synthetic({synthetic_row("kuijk_blake", 0.05, 0.3, 0.01), unmatched}, 0.01));
  CHECK(claim_about(c, "quadratic").verdict == "supported");
  CHECK(claim_about(c, "quadratic").number.find("1 of 2") != std::string::npos);
  // Schlick: epicentre under 10%, and a tail above twice cos^n's own energy fraction.
  c = cli::judge_claims(synthetic({synthetic_row("schlick", 0.09, 0.5, 0.05)}, 0.01));
  CHECK(claim_about(c, "epicentre").verdict == "supported");
  CHECK(claim_about(c, "slowly").verdict == "supported");
  c = cli::judge_claims(synthetic({synthetic_row("schlick", 0.11, 0.5, 0.015)}, 0.01));
  CHECK(claim_about(c, "epicentre").verdict == "not supported");
  CHECK(claim_about(c, "slowly").verdict == "not supported");
  // A lobe missing from the table is not measured, never a verdict.
  c = cli::judge_claims(synthetic({}, 0.01));
  CHECK(claim_about(c, "Lyon").verdict == "not measured");
}

TEST_CASE("fidelity: cos^n's own energy outside its 1% contour is 0.01^((n + 2) / n)", "[fidelity]") {
  const auto& s = measured();
  for (std::size_t k = 0; k < s.n_values.size(); ++k)
    CHECK(s.phong_outside[k] == Approx(std::pow(0.01, (s.n_values[k] + 2) / s.n_values[k])).epsilon(1e-14));
}

TEST_CASE("fidelity: Blinn-Phong at 4n approaches cos^n as n grows", "[fidelity]") {
  // cos^(4n)(theta/2) / cos^n(theta) = exp(n theta^4 / 16 + ...): in the core, theta^2 ~ 2 ln 2 / n,
  // so the error falls like (ln 2)^2 / (4 n): 1.2e-4 at n = 1000; 1e-3 bounds it and rejects 2n or 8n.
  CHECK(row("blinn_phong_4n", 1000).usual.core_error < 1e-3);
  CHECK(row("blinn_phong_4n", 1000).usual.hwhm_ratio == Approx(1).epsilon(1e-3));
}

TEST_CASE("fidelity: the best-matching n of a model row is the library's conversion", "[fidelity]") {
  // The row normalizes its lobe by quadrature (to 1e-12), the library by the closed form; through the
  // central difference of step 6e-6 that noise moves the root by about 1e-12 / 6e-6 ~ 2e-7 relative.
  constexpr double numeric_norm_rel_tol = 1e-6;
  for (double n : measured().n_values) {
    CAPTURE(n);
    CHECK(row("schlick", n).best.p ==
          Approx(sb::specularity_from_phong_exponent(sb::model::schlick, n).value).epsilon(numeric_norm_rel_tol));
    CHECK(row("blinn_phong_4n", n).best.p ==
          Approx(sb::specularity_from_phong_exponent(sb::model::blinn_phong, n).value).epsilon(numeric_norm_rel_tol));
  }
}

TEST_CASE("fidelity: `schlickbrdf fidelity --json` prints one JSON document with the claims", "[fidelity][cli]") {
  std::ostringstream out, err;
  const int rc = cli::run({"schlickbrdf", "fidelity", "--json"}, out, err);
  CHECK(rc == 0);
  CHECK(err.str().empty());
  const std::string s = out.str();
  CHECK(s.find("\"claims\":") != std::string::npos);
  CHECK(s.find('\n') == s.size() - 1);
}
