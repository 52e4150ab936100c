// The `schlickbrdf` command line (CLI11): models, coef, albedo, threshold, fidelity, convert, report,
// --version.
#include "cli.hpp"
#include "format.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include <schlickbrdf/schlickbrdf.hpp>

#include "conversions.hpp"
#include "fidelity.hpp"
#include "report.hpp"

namespace schlickbrdf_cli {
namespace sb = schlickbrdf;

namespace {

// Error thrown by our own checks after CLI11 has parsed: carries the one-line message.
struct bad_input {
  std::string message;
};

std::string one_line(std::string s) {
  for (char& ch : s)
    if (ch == '\n' || ch == '\r') ch = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

sb::model require_model(const std::string& name) {
  auto m = sb::find_model(name);
  if (!m) throw bad_input{"unknown model '" + name + "' (known: " + sb::model_names() + ")"};
  return *m;
}

sb::norm_method require_method(sb::model m, const std::string& name) {
  if (name.empty()) return sb::info(m).default_method;
  auto meth = sb::find_method(name);
  if (!meth) {
    std::string known;
    for (int i = 0; i < sb::norm_method_count; ++i)
      known += std::string(known.empty() ? "" : ", ") + sb::norm_method_name(static_cast<sb::norm_method>(i));
    throw bad_input{"unknown method '" + name + "' (known: " + known + ", " + sb::conserving_method_name + " for albedo)"};
  }
  std::string why = sb::check_method(m, *meth);
  if (!why.empty()) throw bad_input{why};
  return *meth;
}

double require_specularity(const std::string& text) {
  double n = 0;
  std::string why = parse_number(text, "--n", n);
  if (!why.empty()) throw bad_input{why};
  why = sb::check_specularity(n);
  if (!why.empty()) throw bad_input{why};
  return n;
}

double require_theta(const std::string& text) {
  double t = 0;
  std::string why = parse_number(text, "--theta-deg", t);
  if (!why.empty()) throw bad_input{why};
  why = sb::check_incidence_deg(t);
  if (!why.empty()) throw bad_input{why};
  return t;
}

sb::energy_form require_form(const std::string& name) {
  if (name.empty()) return sb::energy_form::plain;
  auto f = sb::find_energy_form(name);
  if (!f) throw bad_input{"unknown energy form '" + name + "' (known: " + sb::energy_form_names() + ")"};
  return *f;
}

// Coefficient by method, in long double for the quadrature (numeric) path.
long double coefficient(sb::model m, sb::norm_method method, double n) {
  if (method == sb::norm_method::numeric) return sb::normalization<long double>(m, method, n);
  return sb::normalization<double>(m, method, n);
}

double require_number(const std::string& text, const std::string& what) {
  double x = 0;
  std::string why = parse_number(text, what, x);
  if (!why.empty()) throw bad_input{why};
  return x;
}

sb::conversion_family require_family(const std::string& name) {
  auto f = find_conversion_family(name);
  if (!f) throw bad_input{"unknown model '" + name + "' (known: ggx, " + sb::model_names() + ")"};
  return *f;
}

double require_parameter(sb::conversion_family family, const std::string& text) {
  const double x = require_number(text, "--param");
  const std::string why = check_conversion_parameter(family, x);
  if (!why.empty()) throw bad_input{why};
  return x;
}

// `convert`: the converted parameter, 17 significant digits; no equivalent in the search range
// is bad input too (the parameter is outside what the target family can match).
int run_convert(const std::string& from_name, const std::string& param_text, const std::string& to_name,
                std::ostream& out) {
  const sb::conversion_family from = require_family(from_name), to = require_family(to_name);
  const double x = require_parameter(from, param_text);
  const auto r = sb::convert_parameter(from, x, to);
  if (!r.converged)
    throw bad_input{"no " + to_name + " parameter matches " + from_name + " at " + format17(x) +
                    " inside the search range (stopped at " + format17(r.value) + ")"};
  out << format17(r.value) << "\n";
  return 0;
}

// The search range of `threshold`: each end a valid specularity, n_min < n_max.
void require_range(double n_min, double n_max) {
  if (std::string why = sb::check_specularity(n_min); !why.empty()) throw bad_input{"--n-min: " + why};
  if (std::string why = sb::check_specularity(n_max); !why.empty()) throw bad_input{"--n-max: " + why};
  if (!(n_min < n_max)) throw bad_input{"--n-min must be below --n-max"};
}

const char* outcome_name(sb::threshold_outcome o) {
  switch (o) {
    case sb::threshold_outcome::found: return "found";
    case sb::threshold_outcome::never_gains: return "never_gains";
    case sb::threshold_outcome::gains_everywhere: return "gains_everywhere";
  }
  return "unknown";
}

// `threshold`'s output: one line of text, or one JSON document.
void print_threshold(std::ostream& out, const sb::energy_threshold_result<double>& t, bool json) {
  const bool found = t.outcome == sb::threshold_outcome::found;
  if (json) {
    nlohmann::json j;
    j["outcome"] = outcome_name(t.outcome);
    j["n_min"] = t.n_lo;
    j["n_max"] = t.n_hi;
    if (found) {
      j["n"] = t.n;
      j["theta_deg"] = t.theta_deg;
      j["gains"] = t.gains_below ? "below" : "above";
      j["crossings"] = t.crossings;
    }
    out << j.dump() << "\n";
    return;
  }
  char range[96];
  std::snprintf(range, sizeof range, "[%g, %g]", t.n_lo, t.n_hi);
  if (!found) {
    out << "none in " << range << (t.outcome == sb::threshold_outcome::never_gains ? ": never gains" : ": gains everywhere")
        << "\n";
    return;
  }
  char line[160];
  std::snprintf(line, sizeof line, "%.7g %s, maximum at %.2f deg", t.n, t.gains_below ? "gains-below" : "gains-above",
                t.theta_deg);
  out << line << "\n";
}

bool is_command(const CLI::App& app, const std::string& name) {
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    if (sub->check_name(name)) return true;
  return false;
}

}  // namespace

std::string parse_number(const std::string& text, const std::string& what, double& value) {
  if (text.empty()) return what + " needs a number";
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0') return what + " '" + text + "' is not a number";
  if (std::isnan(v)) return what + " is NaN; it must be a finite number";
  if (std::isinf(v) || errno == ERANGE) {
    if (std::isinf(v) || std::fabs(v) > 1) return what + " '" + text + "' is infinite or out of range";
  }
  value = v;
  return {};
}

// A material for `albedo`: --method conserving is the conserving normalization of the form
// (compensation.hpp); any other method is a norm_method, checked for the model.
sb::energy_material<long double> require_material(sb::model m, const std::string& method_name, sb::energy_form form,
                                                  bool compensated, double n) {
  const bool conserving = method_name == sb::conserving_method_name;
  const sb::energy_options options{form, conserving, compensated};
  if (conserving) return sb::make_energy_material<long double>(m, n, options);
  return sb::make_energy_material<long double>(m, n, coefficient(m, require_method(m, method_name), n), options);
}

std::string version_text() {
  return "schlickbrdf " + std::to_string(SCHLICKBRDF_VERSION_MAJOR) + "." + std::to_string(SCHLICKBRDF_VERSION_MINOR) +
         "." + std::to_string(SCHLICKBRDF_VERSION_PATCH);
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"schlickbrdf: normalized modified Schlick and reference BRDF lobes"};
  app.name("schlickbrdf");
  app.require_subcommand(1);
  app.set_version_flag("--version", version_text(), "Print the version of the program and the library it was built with");

  CLI::App* models_cmd = app.add_subcommand("models", "List the models: name, lobe, parametrization, methods");

  std::string model_name, n_text, method_name, theta_text;
  CLI::App* coef_cmd = app.add_subcommand("coef", "Print the normalization coefficient coef(n)");
  coef_cmd->add_option("--model", model_name, "Model name (see `models`)")->required();
  coef_cmd->add_option("--n", n_text, "Specularity n > 0")->required();
  coef_cmd->add_option("--method", method_name, "exact|series|paper|blinn8|numeric|fast (default: the accurate one)");

  bool json = false;
  CLI::App* albedo_cmd = app.add_subcommand("albedo", "Print the directional albedo rho(theta_i)");
  albedo_cmd->add_option("--model", model_name, "Model name (see `models`)")->required();
  albedo_cmd->add_option("--n", n_text, "Specularity n > 0")->required();
  albedo_cmd->add_option("--theta-deg", theta_text, "Incidence angle in degrees, [0, 90)")->required();
  albedo_cmd->add_option("--method", method_name,
                          "Normalization method, or conserving (the largest coef whose albedo never exceeds 1 in the "
                          "form; default: the accurate one)");
  std::string form_name;
  bool compensated = false;
  albedo_cmd->add_option("--form", form_name, "Energy form: plain (coef * lobe, default) or neumann (/ max(N.L, N.V))");
  albedo_cmd->add_flag("--compensated", compensated, "Add the Kulla-Conty compensation lobe (from the fitted albedo)");
  albedo_cmd->add_flag("--json", json,
                       "Print {\"albedo\", \"error_estimate\", \"evaluations\", \"coef\", \"form\", \"compensated\"} as JSON");

  std::string n_min_text = "1e-3", n_max_text = "1e4";
  CLI::App* threshold_cmd =
      app.add_subcommand("threshold", "Find the specularity n* where the maximum albedo over incidence crosses 1");
  threshold_cmd->add_option("--model", model_name, "Model name (see `models`)")->required();
  threshold_cmd->add_option("--method", method_name, "Normalization method (default: the accurate one)");
  threshold_cmd->add_option("--n-min", n_min_text, "Lower end of the search (default 1e-3)");
  threshold_cmd->add_option("--n-max", n_max_text, "Upper end of the search (default 1e4)");
  threshold_cmd->add_flag("--json", json, "Print {\"outcome\", \"n\", \"theta_deg\", \"gains\", ...} as JSON");

  bool fidelity_json_flag = false;
  CLI::App* fidelity_cmd = app.add_subcommand("fidelity", "Measure how faithfully every lobe reproduces Phong's cos^n");
  fidelity_cmd->add_flag("--json", fidelity_json_flag, "Print the metrics and the claims' verdicts as one JSON document");

  std::string from_name, param_text, to_name;
  CLI::App* convert_cmd = app.add_subcommand("convert", "Convert a parameter between models (and ggx) by least squares");
  convert_cmd->add_option("--from", from_name, "Model name, or ggx")->required();
  convert_cmd->add_option("--param", param_text, "Its parameter: n, or GGX alpha")->required();
  convert_cmd->add_option("--to", to_name, "Model name, or ggx")->required();

  report_options ropt;
  bool no_plots = false;
  CLI::App* report_cmd = app.add_subcommand("report", "Reproduce the paper and measure every model (the main job)");
  report_cmd->add_option("--out", ropt.out_dir, "Output directory (default: out)");
  report_cmd->add_flag("--no-plots", no_plots, "Skip the gnuplot PNGs");

  // CLI11 would report an unknown command as "A subcommand is required"; name it instead.
  if (args.size() > 1 && !args[1].empty() && args[1][0] != '-' && !is_command(app, args[1])) {
    err << app.get_name() << ": unknown command '" << args[1]
        << "' (known: models, coef, albedo, threshold, fidelity, convert, report)\n";
    return exit_bad_input;
  }
  std::vector<std::string> rev(args.rbegin(), args.rend() - (args.empty() ? 0 : 1));
  try {
    app.parse(rev);
  } catch (const CLI::Success& e) {
    // --help and --version: the text is the requested output.
    std::ostringstream help_err;
    app.exit(e, out, help_err);
    return 0;
  } catch (const CLI::ParseError& e) {
    err << app.get_name() << ": " << one_line(e.what()) << "\n";
    return exit_bad_input;
  }

  try {
    if (models_cmd->parsed()) {
      for (const sb::model_info& mi : sb::model_table)
        out << mi.name << "  lobe=" << sb::lobe_name(mi.lobe)
            << "  parametrization=" << sb::parametrization_name(mi.param)
            << "  methods=" << sb::method_names(mi.id) << "  default=" << sb::norm_method_name(mi.default_method)
            << "\n";
      return 0;
    }
    if (coef_cmd->parsed()) {
      sb::model m = require_model(model_name);
      double n = require_specularity(n_text);
      sb::norm_method method = require_method(m, method_name);
      out << format17(static_cast<double>(coefficient(m, method, n))) << "\n";
      return 0;
    }
    if (albedo_cmd->parsed()) {
      sb::model m = require_model(model_name);
      double n = require_specularity(n_text);
      double theta = require_theta(theta_text);
      const sb::energy_form form = require_form(form_name);
      const sb::energy_material<long double> mat = require_material(m, method_name, form, compensated, n);
      // long double: 1 - u near a peak of width 1/n keeps 1e-10 relative up to n = 1e8.
      auto r = sb::material_albedo<long double>(mat, theta * sb::pi_v<long double> / 180, 1e-12L);
      if (!r.converged)
        err << app.get_name() << ": warning: the albedo integral did not reach its tolerance (error estimate "
            << format17(static_cast<double>(r.error)) << ")\n";
      if (json) {
        nlohmann::json j;
        j["albedo"] = static_cast<double>(r.value);
        j["error_estimate"] = static_cast<double>(r.error);
        j["evaluations"] = r.evaluations;
        j["coef"] = static_cast<double>(mat.coef);
        j["form"] = sb::energy_form_name(form);
        j["compensated"] = compensated;
        out << j.dump() << "\n";
      } else {
        out << format17(static_cast<double>(r.value)) << "\n";
      }
      return 0;
    }
    if (threshold_cmd->parsed()) {
      sb::model m = require_model(model_name);
      sb::norm_method method = require_method(m, method_name);
      const double n_min = require_number(n_min_text, "--n-min"), n_max = require_number(n_max_text, "--n-max");
      require_range(n_min, n_max);
      const sb::energy_threshold_result<double> t = sb::energy_threshold(m, method, n_min, n_max);
      if (!t.converged) err << app.get_name() << ": warning: an albedo integral did not reach its tolerance\n";
      print_threshold(out, t, json);
      return 0;
    }
    if (fidelity_cmd->parsed()) {
      const fidelity_section f = measure_fidelity();
      if (fidelity_json_flag)
        out << fidelity_json(f) << "\n";
      else
        print_fidelity_text(out, f);
      return 0;
    }
    if (convert_cmd->parsed()) return run_convert(from_name, param_text, to_name, out);
    if (report_cmd->parsed()) {
      if (ropt.out_dir.empty()) throw bad_input{"--out needs a directory"};
      ropt.plots = !no_plots;
      return write_report(ropt, out, err, err);
    }
  } catch (const bad_input& e) {
    err << app.get_name() << ": " << e.message << "\n";
    return exit_bad_input;
  }
  err << app.get_name() << ": no command given\n";
  return exit_bad_input;
}

}  // namespace schlickbrdf_cli
