// The report: the run's figures gathered once into typed tables (bench_results), then printed
// from them as the readable tables or as the JSON document (schema schlickbrdf_bench/1).
#include "report.hpp"

#include <sys/utsname.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>
#include <schlickbrdf/albedo_fit.hpp>
#include <schlickbrdf/version.hpp>

#include "bench_models.hpp"
#include "cpu_cases.hpp"
#include "inputs.hpp"

#ifndef SBRDF_BENCH_COMPILER
#define SBRDF_BENCH_COMPILER "unknown"
#endif
#ifndef SBRDF_BENCH_FLAGS
#define SBRDF_BENCH_FLAGS "unknown"
#endif

namespace schlickbrdf::bench {
namespace {

using json = nlohmann::json;

constexpr double nan_v = std::numeric_limits<double>::quiet_NaN();

// Targets of issue 4, checked from the output (never as timed tests).
constexpr double target_batch_vs_phong = 20;       // modified_schlick brdf_batch (float) >= 20x phong
constexpr double target_batch_vs_schlick = 1.5;    // ... and within 1.5x of the original Schlick
// "No slower than a hand-written loop": API / hand <= 1 + this margin, the repetition-to-repetition
// spread of these sub-nanosecond loops on a shared machine.
constexpr double target_abstraction_margin = 0.05;
constexpr double target_vulkan_ratio = 2;          // explained in docs/performance.md when below
// Issue 16: brdf_batch of each half-vector model within 1.5x of the reflect model of its lobe
// (its square root and second division are the only extra work).
constexpr double target_half_vs_reflect = 1.5;

// The models the report names: phong is the reference of every ratio; modified_schlick is also
// compared with schlick and ggx.
const std::string phong = bench_model_name(static_cast<int>(model::phong));
const std::string modified_schlick = bench_model_name(static_cast<int>(model::modified_schlick));
const std::string schlick = bench_model_name(static_cast<int>(model::schlick));
const std::string modified_schlick_half = bench_model_name(static_cast<int>(model::modified_schlick_half));
const std::string ggx = bench_model_name(ggx_id);

const char* const types[] = {"float", "double"};

struct column {
  const char* id;
  const char* header;
  const char* what;
};

constexpr column cpu_columns[] = {
    {"brdf_vec_scalar", "N,L,V scalar", "brdf<M>(N, L, V, n, coef) from glm vectors, one call at a time (vectorizer off)"},
    {"brdf_vec_loop", "N,L,V loop", "the same call in a plain loop the compiler may vectorize"},
    {"brdf_scalar", "cos scalar", "<model>_brdf(NoL, NoV, LoV, n, coef), one call at a time (vectorizer off)"},
    {"brdf_batch", "brdf_batch", "brdf_batch<M>(NoL[], NoV[], LoV[], n, coef, out[], 1024) (batch.hpp)"},
    {"lobe_scalar", "lobe scalar", "<lobe>_lobe(u, n) alone, one call at a time (vectorizer off)"},
    {"lobe_batch", "lobe_batch", "lobe_batch<M>(u[], n, out[], 1024) (batch.hpp)"},
};
constexpr std::size_t cpu_column_count = std::size(cpu_columns);

std::size_t column_index(const char* id) {
  for (std::size_t i = 0; i < cpu_column_count; ++i)
    if (std::string(cpu_columns[i].id) == id) return i;
  return cpu_column_count;
}

// ---- the machine -------------------------------------------------------------------------------

std::string read_first_line(const char* path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line;
}

std::vector<double> load_average() {
  std::istringstream s(read_first_line("/proc/loadavg"));
  std::vector<double> v(3, nan_v);
  s >> v[0] >> v[1] >> v[2];
  return v;
}

std::string cpu_model_name() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0) {
      auto p = line.find(':');
      if (p != std::string::npos) return line.substr(p + 2);
    }
  }
  return "unknown";
}

std::string utc_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

// ---- the typed results -------------------------------------------------------------------------
// Every figure is finite or NaN; NaN means "none" (a case that did not run, a ratio of nothing)
// and is null in the JSON.

double figure(double v) { return std::isfinite(v) ? v : nan_v; }

struct machine_info {
  std::string cpu;
  int cpus = 0;
  double mhz = 0;
  bool frequency_scaling = false;
  std::string kernel;
  run_context run;
};

// One model in one column of the CPU table.
struct cpu_cell {
  double ns_per_eval, ns_per_eval_median, speedup_vs_phong;
  std::optional<double> speedup_vs_schlick, speedup_vs_ggx;  // modified_schlick only
};
struct cpu_row {
  std::string model;
  std::optional<cpu_cell> cells[cpu_column_count];  // in cpu_columns order
};
struct cpu_table {
  const char* type = "";
  std::vector<cpu_row> rows;  // bench model order
};

// The public API against the same formula written by hand.
struct abstraction_row {
  const char* type;
  const char* column;
  std::string model;
  double api_ns_per_eval, hand_ns_per_eval, api_over_hand;
};

// One normalization per call; the ratio is in Phong BRDF evaluations (cos scalar) of its type.
struct norm_cost {
  double ns_per_call, phong_brdf_evaluations;
};
struct norm_row {
  std::string model, method;
  std::optional<norm_cost> by_type[2];  // float, double
};

struct energy_row {
  std::string model;
  double n;
  double us_per_call, evaluations, ns_per_evaluation;
  bool converged;
  double albedo, error_estimate, phong_brdf_evaluations;
};
constexpr int energy_theta_deg = 60;

// One (model, form) of the compensation section: ns per call of the fitted albedo and of the
// compensated BRDF, float and double, and the fit's size.
struct compensation_row {
  std::string model, form;
  double fit_ns[2], compensated_ns[2], plain_ns[2];  // float, double; plain: the model's brdf_scalar
  double bytes;
};
constexpr double energy_rel_tol = 1e-10;

// One row of the competitors table: brdf_batch of a model a renderer might pick instead, float
// and double, and how many times faster modified_schlick's brdf_batch is in the same run.
struct competitor_row {
  std::string model, what;
  double ns[2], modified_schlick_speedup[2];  // float, double
};

// Divisions and square roots per element of a rational model's BRDF (its lobe is modified
// Schlick's or Schlick's), counted from the formulas: the lobe's one division (2 u / (c d^2),
// u / d), and for the half-vector models N.H = (N.L + N.V) / sqrt(2 + 2 L.V), one more of each.
// The limits section turns them into a lower bound of ns per evaluation (cpu_limits.cpp).
struct op_mix {
  model m;
  int divisions, square_roots;
};
std::vector<op_mix> rational_op_mix() {
  std::vector<op_mix> v;
  for (const model_info& mi : model_table) {
    if (mi.lobe != lobe_kind::modified_schlick && mi.lobe != lobe_kind::schlick) continue;
    const int half = mi.param == parametrization::half ? 1 : 0;
    v.push_back({mi.id, 1 + half, half});
  }
  return v;
}
constexpr double target_limit_ratio = 1.5;  // modified_schlick float brdf_batch within 1.5x of its limit

// One rational model: its limit from the measured unit times and brdf_batch against it.
struct limit_row {
  std::string model;
  int divisions, square_roots;
  double limit_ns[2], measured_ns[2], ratio[2];  // float, double; ratio = measured / limit
};
struct limits_info {
  double divide_ns[2], sqrt_ns[2];  // the unit's time per element, float and double
  std::vector<limit_row> rows;
};

// brdf_batch of one bench model on one thread and on two (each over half of every chunk), wall time.
struct threads_row {
  std::string model;
  double one_ns[2], two_ns[2], speedup[2];  // float, double; speedup = one / two
};

struct vulkan_cell {
  double evaluations_per_s, ns_per_eval, ms_per_dispatch, ms_per_dispatch_median, speedup_vs_phong;
  // Net of inputs_only (the loop without a BRDF) of the same variant; not for inputs_only itself.
  std::optional<double> ns_per_eval_net, speedup_vs_phong_net;
  std::optional<double> speedup_vs_schlick, speedup_vs_ggx;  // modified_schlick only
};
struct vulkan_row {
  std::string model;  // inputs_only, then the bench models
  std::optional<vulkan_cell> generated, buffer, direct;  // direct: modified_schlick only
};
// The variants in registration order (vulkan.cpp), as the JSON lists them.
constexpr std::pair<const char*, std::optional<vulkan_cell> vulkan_row::*> vulkan_variants[] = {
    {"generated", &vulkan_row::generated}, {"buffer", &vulkan_row::buffer}, {"direct", &vulkan_row::direct}};

struct lobe_reference {
  double modified_schlick_ns, phong_ns, speedup;
};
struct target {
  target(std::string id_, std::string what_) : id(std::move(id_)), what(std::move(what_)) {}
  std::string id, what;
  double measured = nan_v;
  std::optional<lobe_reference> reference;  // instead of `measured`: two times and their ratio
  std::optional<double> measured_net_of_inputs;
  std::optional<std::string> where;
  std::string required;
  std::optional<bool> met;  // none: information only
};

struct bench_results {
  std::string version, mode;
  machine_info machine;
  config cfg;
  double reflect_cosine_positive_fraction = 0;
  std::vector<std::string> models;
  cpu_table cpu[2];  // float, double
  std::vector<abstraction_row> abstraction;
  std::vector<norm_row> normalization;
  std::vector<energy_row> energy;
  std::vector<compensation_row> compensation;
  bool competitors_built = false;  // SLEEF and AVX2 / AVX-512 in this build (cpu_competitors.cpp)
  std::vector<competitor_row> competitors;
  std::vector<threads_row> threads;
  limits_info limits;
  std::vector<mode_run> modes;  // this build (default) first, then the others; empty with --no-modes
  vulkan_status vk;
  std::vector<vulkan_row> vulkan;  // empty when !vk.available
  std::vector<target> targets;
};

const cpu_row* find_row(const cpu_table& t, const std::string& model) {
  for (const cpu_row& r : t.rows)
    if (r.model == model) return &r;
  return nullptr;
}
const vulkan_row* find_row(const std::vector<vulkan_row>& rows, const std::string& model) {
  for (const vulkan_row& r : rows)
    if (r.model == model) return &r;
  return nullptr;
}
// ns per evaluation of one CPU case; NaN when it did not run.
double cpu_ns(const bench_results& b, int type, const std::string& model, const char* col) {
  const cpu_row* r = find_row(b.cpu[type], model);
  const std::optional<cpu_cell>* c = r ? &r->cells[column_index(col)] : nullptr;
  return c && *c ? (*c)->ns_per_eval : nan_v;
}
double vulkan_ns(const bench_results& b, const std::string& model) {
  const vulkan_row* r = find_row(b.vulkan, model);
  return r && r->generated ? r->generated->ns_per_eval : nan_v;
}

// ---- gathering: Google Benchmark's results, found by their registered names ------------------

class lookup {
 public:
  explicit lookup(const collector& c) : c_(c) {}
  const case_result* find(const std::string& section, const std::string& column, const std::string& type,
                          const std::string& model, const std::string& param = "") const {
    case_info k;
    k.section = section;
    k.column = column;
    k.type = type;
    k.model = model;
    k.param = param;
    auto it = c_.results().find(k.name());
    return it == c_.results().end() || it->second.ns_per_iter.empty() ? nullptr : &it->second;
  }
  double ns(const std::string& section, const std::string& column, const std::string& type, const std::string& model,
            const std::string& param = "") const {
    const case_result* r = find(section, column, type, model, param);
    return r ? r->min_ns_per_eval() : nan_v;
  }
  double median_ns(const std::string& section, const std::string& column, const std::string& type,
                   const std::string& model, const std::string& param = "") const {
    const case_result* r = find(section, column, type, model, param);
    return r ? r->median_ns_per_eval() : nan_v;
  }

 private:
  const collector& c_;
};

std::vector<std::string> bench_model_names() {
  std::vector<std::string> v;
  for (int id = 0; id < bench_model_count; ++id) v.push_back(bench_model_name(id));
  return v;
}

machine_info gather_machine(const run_context& run) {
  utsname u{};
  uname(&u);
  const benchmark::CPUInfo& ci = benchmark::CPUInfo::Get();
  return {cpu_model_name(), ci.num_cpus, ci.cycles_per_second / 1e6, ci.scaling == benchmark::CPUInfo::ENABLED,
          std::string(u.sysname) + " " + u.release, run};
}

std::optional<cpu_cell> gather_cpu_cell(const lookup& L, const char* type, const std::string& m, const char* col) {
  const case_result* r = L.find("cpu", col, type, m);
  if (!r) return std::nullopt;
  const double t = r->min_ns_per_eval();
  cpu_cell c{figure(t), figure(r->median_ns_per_eval()), figure(L.ns("cpu", col, type, phong) / t), {}, {}};
  if (m == modified_schlick) {
    c.speedup_vs_schlick = figure(L.ns("cpu", col, type, schlick) / t);
    c.speedup_vs_ggx = figure(L.ns("cpu", col, type, ggx) / t);
  }
  return c;
}

cpu_table gather_cpu(const lookup& L, const char* type) {
  cpu_table t{type, {}};
  for (const std::string& m : bench_model_names()) {
    cpu_row row;
    row.model = m;
    for (std::size_t i = 0; i < cpu_column_count; ++i) row.cells[i] = gather_cpu_cell(L, type, m, cpu_columns[i].id);
    t.rows.push_back(row);
  }
  return t;
}

// Every bench model that has a hand-written twin (the "hand" cases of cpu_kernels.hpp).
std::vector<abstraction_row> gather_abstraction(const lookup& L) {
  std::vector<abstraction_row> rows;
  for (const char* type : types)
    for (const std::string& m : bench_model_names())
      for (const column& c : cpu_columns) {
        const double hand = L.ns("abstraction", c.id, type, m, "hand");
        if (!std::isfinite(hand)) continue;
        const double api = L.ns("cpu", c.id, type, m);
        rows.push_back({type, c.id, m, figure(api), figure(hand), figure(api / hand)});
      }
  return rows;
}

// One row per (model, method) in registration order; float and double are registered alike.
std::vector<norm_row> gather_norms(const lookup& L) {
  std::vector<norm_row> rows;
  for (const case_info& c : registered_cases()) {
    if (c.section != "norm") continue;
    const int type = c.type == "float" ? 0 : 1;
    const double t = L.ns("norm", c.column, c.type, c.model);
    const norm_cost cost{figure(t), figure(t / L.ns("cpu", "brdf_scalar", c.type, phong))};
    auto same = [&](const norm_row& r) { return r.model == c.model && r.method == c.column; };
    auto it = std::find_if(rows.begin(), rows.end(), same);
    if (it == rows.end()) it = rows.insert(rows.end(), norm_row{c.model, c.column, {}});
    it->by_type[type] = cost;
  }
  return rows;
}

std::vector<energy_row> gather_energy(const lookup& L) {
  std::vector<energy_row> rows;
  for (const case_info& c : registered_cases()) {
    if (c.section != "energy") continue;
    const case_result* r = L.find("energy", c.column, c.type, c.model, c.param);
    if (!r) continue;
    const double t = r->min_ns_per_eval();
    auto counter = [&](const char* k) {
      auto it = r->counters.find(k);
      return it == r->counters.end() ? nan_v : it->second;
    };
    const double evals = counter("evaluations");
    rows.push_back({c.model, std::stod(c.param.substr(2)), figure(t / 1e3), figure(evals), figure(t / evals),
                    counter("converged") == 1, figure(counter("value")), figure(counter("error")),
                    figure(t / L.ns("cpu", "brdf_scalar", "double", phong))});
  }
  return rows;
}

std::vector<compensation_row> gather_compensation(const lookup& L) {
  std::vector<compensation_row> rows;
  for (const model_info& mi : model_table)
    for (int f = 0; f < energy_form_count; ++f) {
      const auto form = static_cast<energy_form>(f);
      const detail::albedo_fit_entry& e = detail::albedo_fit_entry_of(mi.id, form);
      compensation_row r{mi.name, energy_form_name(form), {}, {}, {}, 0};
      for (int t = 0; t < 2; ++t) {
        r.fit_ns[t] = L.ns("compensation", "fitted_albedo", types[t], mi.name, r.form);
        r.compensated_ns[t] = L.ns("compensation", "compensated_brdf", types[t], mi.name, r.form);
        r.plain_ns[t] = L.ns("cpu", "brdf_scalar", types[t], mi.name);
      }
      r.bytes = 4.0 * (e.x_count + e.y_count + e.x_count * e.y_count + 2 * e.x_count);
      rows.push_back(r);
    }
  return rows;
}

// The competitors' rows: every other model of the table (its citation says what it is), each
// pow-based one followed by its SLEEF vector-pow twin (cpu_competitors.cpp), then GGX.
competitor_row competitor(const lookup& L, const char* section, const std::string& m, const std::string& what) {
  competitor_row r{m, what, {}, {}};
  for (int t = 0; t < 2; ++t) {
    r.ns[t] = figure(L.ns(section, "brdf_batch", types[t], m));
    r.modified_schlick_speedup[t] = figure(r.ns[t] / L.ns("cpu", "brdf_batch", types[t], modified_schlick));
  }
  return r;
}

std::vector<competitor_row> gather_competitors(const lookup& L) {
  std::vector<competitor_row> rows;
  for (const model_info& mi : model_table) {
    if (mi.name == modified_schlick) continue;
    rows.push_back(competitor(L, "cpu", mi.name, mi.citation));
    if (has_simd_pow(mi))
      rows.push_back(competitor(L, "competitors", simd_pow_name(mi), std::string(mi.citation) + ", with SLEEF's vector pow"));
  }
  rows.push_back(competitor(L, "cpu", ggx, "GGX (Walter et al. 2007), Filament's D and V"));
  return rows;
}

std::vector<threads_row> gather_threads(const lookup& L) {
  std::vector<threads_row> rows;
  for (const std::string& m : bench_model_names()) {
    threads_row r{m, {}, {}, {}};
    for (int t = 0; t < 2; ++t) {
      // Medians: on this VM the fastest of the two-thread repetitions is sometimes more than twice
      // as fast as one thread (the two virtual CPUs do not always run at the same speed), which
      // the fastest repetition would report as the speedup.
      r.one_ns[t] = figure(L.median_ns("threads", "brdf_batch", types[t], m, "1"));
      r.two_ns[t] = figure(L.median_ns("threads", "brdf_batch", types[t], m, "2"));
      r.speedup[t] = figure(r.one_ns[t] / r.two_ns[t]);
    }
    rows.push_back(r);
  }
  return rows;
}

// The modes table's rows: every bench model (section cpu), then the SLEEF competitors.
struct mode_row {
  const char* section;
  std::string model;
};
std::vector<mode_row> mode_rows() {
  std::vector<mode_row> v;
  for (const std::string& m : bench_model_names()) v.push_back({"cpu", m});
  for (const model_info& mi : model_table)
    if (has_simd_pow(mi)) v.push_back({"competitors", simd_pow_name(mi)});
  return v;
}

// This build's brdf_batch figures, as the other modes report theirs.
mode_run this_mode(const lookup& L) {
  mode_run r;
  r.mode = "default";
  r.flags = SBRDF_BENCH_FLAGS;
  for (const mode_row& row : mode_rows())
    for (int t = 0; t < 2; ++t) {
      const double ns = L.ns(row.section, "brdf_batch", types[t], row.model);
      if (std::isfinite(ns)) r.brdf_batch_ns[t][row.model] = ns;
    }
  return r;
}

double mode_ns(const mode_run& r, int t, const std::string& m) {
  auto it = r.brdf_batch_ns[t].find(m);
  return it == r.brdf_batch_ns[t].end() ? nan_v : it->second;
}

limits_info gather_limits(const lookup& L) {
  limits_info li{};
  for (int t = 0; t < 2; ++t) {
    li.divide_ns[t] = figure(L.ns("limits", "divide", types[t], "unit"));
    li.sqrt_ns[t] = figure(L.ns("limits", "sqrt", types[t], "unit"));
  }
  for (const op_mix& op : rational_op_mix()) {
    limit_row r{bench_model_name(int(op.m)), op.divisions, op.square_roots, {}, {}, {}};
    for (int t = 0; t < 2; ++t) {
      r.limit_ns[t] = figure(op.divisions * li.divide_ns[t] + op.square_roots * li.sqrt_ns[t]);
      r.measured_ns[t] = figure(L.ns("cpu", "brdf_batch", types[t], r.model));
      r.ratio[t] = figure(r.measured_ns[t] / r.limit_ns[t]);
    }
    li.rows.push_back(r);
  }
  return li;
}

std::optional<vulkan_cell> gather_vulkan_cell(const lookup& L, const std::string& variant, const std::string& m) {
  const case_result* r = L.find("vulkan", variant, "float", m);
  if (!r) return std::nullopt;
  const double t = r->min_ns_per_eval();
  const double evals = r->info.evals_per_iter;
  const double ph = L.ns("vulkan", variant, "float", phong);
  const std::string base_variant = variant == "direct" ? "generated" : variant;
  const double base = L.ns("vulkan", base_variant, "float", "inputs_only");
  vulkan_cell c{figure(1e9 / t), figure(t), figure(t * evals / 1e6), figure(r->median_ns_per_eval() * evals / 1e6),
                figure(ph / t), {}, {}, {}, {}};
  if (m != "inputs_only") {
    // Below inputs_only's own time it is noise, not a cost: none.
    const double net = t - base > 0 ? t - base : nan_v;
    c.ns_per_eval_net = figure(net);
    c.speedup_vs_phong_net = figure((ph - base) / net);
  }
  if (m == modified_schlick) {
    c.speedup_vs_schlick = figure(L.ns("vulkan", variant, "float", schlick) / t);
    c.speedup_vs_ggx = figure(L.ns("vulkan", variant, "float", ggx) / t);
  }
  return c;
}

std::vector<vulkan_row> gather_vulkan(const lookup& L) {
  std::vector<std::string> names = {"inputs_only"};
  for (const std::string& m : bench_model_names()) names.push_back(m);
  std::vector<vulkan_row> rows;
  for (const std::string& m : names) {
    vulkan_row row;
    row.model = m;
    for (const auto& [variant, cell] : vulkan_variants) row.*cell = gather_vulkan_cell(L, variant, m);
    rows.push_back(row);
  }
  return rows;
}

// ---- targets -----------------------------------------------------------------------------------

std::vector<target> batch_targets(const bench_results& b) {
  const double ms = cpu_ns(b, 0, modified_schlick, "brdf_batch");
  const double ph = cpu_ns(b, 0, phong, "brdf_batch");
  const double sc = cpu_ns(b, 0, schlick, "brdf_batch");
  const double lms = cpu_ns(b, 0, modified_schlick, "lobe_batch");
  const double lph = cpu_ns(b, 0, phong, "lobe_batch");
  target vs_phong{"batch_float_vs_phong",
                  "brdf_batch<modified_schlick, float> at least 20x faster than brdf_batch<phong, float>"};
  vs_phong.measured = figure(ph / ms);
  vs_phong.required = ">= 20";
  vs_phong.met = ph / ms >= target_batch_vs_phong;
  target vs_schlick{"batch_float_vs_schlick",
                    "brdf_batch<modified_schlick, float> within 1.5x of brdf_batch<schlick, float> (time ratio)"};
  vs_schlick.measured = figure(ms / sc);
  vs_schlick.required = "<= 1.5";
  vs_schlick.met = ms / sc <= target_batch_vs_schlick;
  target lobe{"lobe_batch_float_reference",
              "lobe alone, float batch: modified_schlick and phong ns (issue's reference: 0.34 and 18.6)"};
  lobe.reference = lobe_reference{figure(lms), figure(lph), figure(lph / lms)};
  lobe.required = "information";
  return {vs_phong, vs_schlick, lobe};
}

// The reflect model with the lobe of `half` (model_table), or none.
std::optional<int> reflect_variant(const model_info& half) {
  for (const model_info& m : model_table)
    if (m.lobe == half.lobe && m.param == parametrization::reflect) return static_cast<int>(m.id);
  return std::nullopt;
}

// The worst brdf_batch time ratio of a half-vector model to its reflect variant, float and
// double, over the models whose batch loop vectorizes (the reflect variant below 1 ns: the pow,
// exp and acos lobes call libm per element in either parametrization, so their ratio says
// nothing about the half vector's cost).
target half_target(const bench_results& b) {
  target t{"batch_half_vs_reflect",
           "brdf_batch of every vectorized half-vector model within 1.5x of its reflect variant, float and double "
           "(worst time ratio)"};
  double worst = 0;
  std::string at;
  for (const model_info& m : model_table) {
    const std::optional<int> r = m.param == parametrization::half ? reflect_variant(m) : std::nullopt;
    for (int type = 0; r && type < 2; ++type) {
      const double reflect_ns = cpu_ns(b, type, bench_model_name(*r), "brdf_batch");
      const double ratio = cpu_ns(b, type, m.name, "brdf_batch") / reflect_ns;
      if (reflect_ns < 1 && std::isfinite(ratio) && ratio > worst) {
        worst = ratio;
        at = std::string(m.name) + " " + types[type];
      }
    }
  }
  t.measured = worst > 0 ? worst : nan_v;
  t.where = at;
  t.required = "<= 1.5";
  t.met = worst > 0 && worst <= target_half_vs_reflect;
  return t;
}

target limit_target(const bench_results& b) {
  target t{"batch_float_vs_limit",
           "brdf_batch<modified_schlick, float> within 1.5x of the divider's limit (time ratio, limits section)"};
  const limit_row* ms = nullptr;
  for (const limit_row& r : b.limits.rows)
    if (r.model == modified_schlick) ms = &r;
  t.measured = ms ? ms->ratio[0] : nan_v;
  t.required = "<= 1.5";
  t.met = t.measured <= target_limit_ratio;
  return t;
}

// The worst API/hand ratio over the rows `use` accepts, and where ("" when none is finite).
template <class Accept, class Where>
std::pair<double, std::string> worst_abstraction(const bench_results& b, Accept use, Where where) {
  double worst = 0;
  std::string at;
  for (const abstraction_row& a : b.abstraction)
    if (use(a) && std::isfinite(a.api_over_hand) && a.api_over_hand > worst) {
      worst = a.api_over_hand;
      at = where(a);
    }
  return {worst, at};
}

std::vector<target> abstraction_targets(const bench_results& b) {
  const auto [worst, where] = worst_abstraction(
      b, [](const abstraction_row&) { return true; },
      [](const abstraction_row& a) { return std::string(a.column) + " " + a.type + " " + a.model; });
  target any{"scalar_api_vs_hand", "public API no slower than the same formula written by hand (worst API/hand time ratio)"};
  any.measured = b.abstraction.empty() ? nan_v : worst;
  any.where = where;
  any.required = "<= 1.05 (5% measurement margin)";
  any.met = !b.abstraction.empty() && worst <= 1 + target_abstraction_margin;
  // The same lobe where its branches always go the same way (u = N.H > 0 for every input):
  // what is left is the abstraction itself, without the branch mispredictions whose cost
  // depends on how the compiler lays out each copy (docs/performance.md).
  const auto [worst_pred, where_pred] = worst_abstraction(
      b, [](const abstraction_row& a) { return a.model == modified_schlick_half; },
      [](const abstraction_row& a) { return std::string(a.column) + " " + a.type; });
  target pred{"scalar_api_vs_hand_predictable",
              "the same, modified Schlick lobe at u = N.H > 0 (branches predictable; worst API/hand)"};
  pred.measured = worst_pred > 0 ? worst_pred : nan_v;
  pred.where = where_pred;
  pred.required = "<= 1.05 (5% measurement margin)";
  pred.met = worst_pred > 0 && worst_pred <= 1 + target_abstraction_margin;
  return {any, pred};
}

target vulkan_target(const bench_results& b) {
  const double ms = vulkan_ns(b, modified_schlick);
  const double ph = vulkan_ns(b, phong);
  const double base = vulkan_ns(b, "inputs_only");
  target t{"vulkan_vs_phong",
           "Vulkan, inputs generated in the shader: modified_schlick / phong throughput ratio (explained in "
           "docs/performance.md when below 2)"};
  t.measured = figure(ph / ms);
  t.measured_net_of_inputs = figure((ph - base) / (ms - base));
  t.required = "report; explain if < 2";
  t.met = ph / ms >= target_vulkan_ratio;
  return t;
}

std::vector<target> gather_targets(const bench_results& b) {
  std::vector<target> t = batch_targets(b);
  t.push_back(half_target(b));
  t.push_back(limit_target(b));
  for (const target& a : abstraction_targets(b)) t.push_back(a);
  if (b.vk.available) t.push_back(vulkan_target(b));
  return t;
}

bench_results gather(const config& cfg, const collector& col, const vulkan_status& vk, const run_context& run,
                     const std::vector<mode_run>& modes) {
  const lookup L(col);
  bench_results b;
  b.version = std::to_string(SCHLICKBRDF_VERSION_MAJOR) + "." + std::to_string(SCHLICKBRDF_VERSION_MINOR) + "." +
              std::to_string(SCHLICKBRDF_VERSION_PATCH);
  b.mode = cfg.quick ? "quick" : "full";
  b.machine = gather_machine(run);
  b.cfg = cfg;
  b.reflect_cosine_positive_fraction = inputs<float>().fraction_reflect_positive;
  b.models = bench_model_names();
  for (int t = 0; t < 2; ++t) b.cpu[t] = gather_cpu(L, types[t]);
  b.abstraction = gather_abstraction(L);
  b.normalization = gather_norms(L);
  b.energy = gather_energy(L);
  b.compensation = gather_compensation(L);
  b.competitors_built = competitors_available();
  b.competitors = gather_competitors(L);
  b.threads = gather_threads(L);
  b.limits = gather_limits(L);
  if (cfg.modes) {
    b.modes.push_back(this_mode(L));
    for (const mode_run& m : modes) b.modes.push_back(m);
  }
  b.vk = vk;
  if (vk.available) b.vulkan = gather_vulkan(L);
  b.targets = gather_targets(b);
  return b;
}

// ---- JSON --------------------------------------------------------------------------------------

// A JSON number, or null for NaN/Inf (JSON has neither).
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json machine_json(const machine_info& m) {
  return {{"cpu", m.cpu},
          {"cpus", m.cpus},
          {"mhz", m.mhz},
          {"frequency_scaling", m.frequency_scaling},
          {"kernel", m.kernel},
          {"load_before", m.run.load_before},
          {"load_after", m.run.load_after},
          {"started_utc", m.run.started_utc},
          {"seconds", m.run.seconds}};
}

json config_json(const bench_results& b) {
  return {{"n", b.cfg.n},
          {"pool_size", pool_size},
          {"chunk_size", chunk_size},
          {"seed", input_seed},
          {"repetitions", b.cfg.repetitions},
          {"min_time_s", b.cfg.min_time_s},
          {"statistic", "fastest repetition (ns_per_eval); median also given"},
          {"clock", "CPU time of the benchmark thread; Vulkan: host time around the dispatch fence"},
          {"reflect_cosine_positive_fraction", b.reflect_cosine_positive_fraction}};
}

json cpu_json(const bench_results& b) {
  json cols = json::array();
  for (const column& c : cpu_columns) cols.push_back({{"id", c.id}, {"what", c.what}});
  json results = json::array();
  for (const cpu_table& t : b.cpu)
    for (const cpu_row& row : t.rows)
      for (std::size_t i = 0; i < cpu_column_count; ++i) {
        if (!row.cells[i]) continue;
        const cpu_cell& c = *row.cells[i];
        json e = {{"type", t.type},
                  {"column", cpu_columns[i].id},
                  {"model", row.model},
                  {"ns_per_eval", num(c.ns_per_eval)},
                  {"ns_per_eval_median", num(c.ns_per_eval_median)},
                  {"speedup_vs_phong", num(c.speedup_vs_phong)}};
        if (c.speedup_vs_schlick) e["speedup_vs_schlick"] = num(*c.speedup_vs_schlick);
        if (c.speedup_vs_ggx) e["speedup_vs_ggx"] = num(*c.speedup_vs_ggx);
        results.push_back(e);
      }
  return {{"unit", "ns per evaluation"}, {"columns", cols}, {"results", results}};
}

json abstraction_json(const bench_results& b) {
  json rows = json::array();
  for (const abstraction_row& a : b.abstraction)
    rows.push_back({{"type", a.type},
                    {"column", a.column},
                    {"model", a.model},
                    {"api_ns_per_eval", num(a.api_ns_per_eval)},
                    {"hand_ns_per_eval", num(a.hand_ns_per_eval)},
                    {"api_over_hand", num(a.api_over_hand)}});
  return rows;
}

// Registration order: every float method, then every double one.
json normalization_json(const bench_results& b) {
  json rows = json::array();
  for (int t = 0; t < 2; ++t)
    for (const norm_row& r : b.normalization) {
      if (!r.by_type[t]) continue;
      rows.push_back({{"type", types[t]},
                      {"model", r.model},
                      {"method", r.method},
                      {"ns_per_call", num(r.by_type[t]->ns_per_call)},
                      {"phong_brdf_evaluations", num(r.by_type[t]->phong_brdf_evaluations)}});
    }
  return rows;
}

json energy_json(const bench_results& b) {
  json rows = json::array();
  for (const energy_row& e : b.energy)
    rows.push_back({{"model", e.model},
                    {"n", e.n},
                    {"theta_deg", energy_theta_deg},
                    {"rel_tol", energy_rel_tol},
                    {"us_per_call", num(e.us_per_call)},
                    {"evaluations", num(e.evaluations)},
                    {"ns_per_evaluation", num(e.ns_per_evaluation)},
                    {"converged", e.converged},
                    {"albedo", num(e.albedo)},
                    {"error_estimate", num(e.error_estimate)},
                    {"phong_brdf_evaluations", num(e.phong_brdf_evaluations)}});
  return rows;
}

json compensation_json(const bench_results& b) {
  json rows = json::array();
  for (const compensation_row& r : b.compensation)
    rows.push_back({{"model", r.model},
                    {"form", r.form},
                    {"fit_bytes", r.bytes},
                    {"fitted_albedo_ns", {{"float", num(r.fit_ns[0])}, {"double", num(r.fit_ns[1])}}},
                    {"compensated_brdf_ns", {{"float", num(r.compensated_ns[0])}, {"double", num(r.compensated_ns[1])}}},
                    {"plain_brdf_ns", {{"float", num(r.plain_ns[0])}, {"double", num(r.plain_ns[1])}}}});
  return rows;
}

// A {"float": x, "double": y} pair.
json by_type(const double (&v)[2]) { return {{"float", num(v[0])}, {"double", num(v[1])}}; }

json competitors_json(const bench_results& b) {
  json rows = json::array();
  for (const competitor_row& r : b.competitors)
    rows.push_back({{"model", r.model},
                    {"what", r.what},
                    {"brdf_batch_ns", by_type(r.ns)},
                    {"modified_schlick_speedup", by_type(r.modified_schlick_speedup)}});
  return {{"simd_pow_built", b.competitors_built}, {"rows", rows}};
}

json threads_json(const bench_results& b) {
  json rows = json::array();
  for (const threads_row& r : b.threads)
    rows.push_back({{"model", r.model},
                    {"one_thread_ns", by_type(r.one_ns)},
                    {"two_threads_ns", by_type(r.two_ns)},
                    {"speedup", by_type(r.speedup)}});
  return rows;
}

json limits_json(const bench_results& b) {
  json rows = json::array();
  for (const limit_row& r : b.limits.rows)
    rows.push_back({{"model", r.model},
                    {"divisions", r.divisions},
                    {"square_roots", r.square_roots},
                    {"limit_ns", by_type(r.limit_ns)},
                    {"brdf_batch_ns", by_type(r.measured_ns)},
                    {"measured_over_limit", by_type(r.ratio)}});
  return {{"divide_ns", by_type(b.limits.divide_ns)}, {"sqrt_ns", by_type(b.limits.sqrt_ns)}, {"rows", rows}};
}

json modes_json(const bench_results& b) {
  json modes = json::array();
  for (const mode_run& r : b.modes) {
    json rows = json::array();
    for (const mode_row& row : mode_rows()) {
      const double ns[2] = {mode_ns(r, 0, row.model), mode_ns(r, 1, row.model)};
      rows.push_back({{"model", row.model}, {"brdf_batch_ns", by_type(ns)}});
    }
    modes.push_back({{"mode", r.mode}, {"flags", r.flags}, {"error", r.error}, {"rows", rows}});
  }
  return modes;
}

json vulkan_cell_json(const char* variant, const std::string& model, const vulkan_cell& c) {
  json e = {{"variant", variant},
            {"model", model},
            {"evaluations_per_s", num(c.evaluations_per_s)},
            {"ns_per_eval", num(c.ns_per_eval)},
            {"ms_per_dispatch", num(c.ms_per_dispatch)},
            {"ms_per_dispatch_median", num(c.ms_per_dispatch_median)},
            {"speedup_vs_phong", num(c.speedup_vs_phong)}};
  if (c.ns_per_eval_net) e["ns_per_eval_net"] = num(*c.ns_per_eval_net);
  if (c.speedup_vs_phong_net) e["speedup_vs_phong_net"] = num(*c.speedup_vs_phong_net);
  if (c.speedup_vs_schlick) e["speedup_vs_schlick"] = num(*c.speedup_vs_schlick);
  if (c.speedup_vs_ggx) e["speedup_vs_ggx"] = num(*c.speedup_vs_ggx);
  return e;
}

json vulkan_json(const bench_results& b) {
  const vulkan_status& vk = b.vk;
  json v = {{"available", vk.available}};
  if (!vk.available) {
    v["reason"] = vk.reason;
    return v;
  }
  v["device"] = vk.device;
  v["driver"] = vk.driver;
  v["validation"] = vk.validation;
  v["evaluations_per_dispatch"] = vk.evals_per_dispatch;
  v["invocations"] = vk.invocations;
  v["evaluations_per_invocation"] = vk.evals_per_invocation;
  v["buffer_inputs"] = vk.buffer_inputs;
  json res = json::array();
  for (const auto& [variant, cell] : vulkan_variants)
    for (const vulkan_row& row : b.vulkan)
      if (row.*cell) res.push_back(vulkan_cell_json(variant, row.model, *(row.*cell)));
  v["results"] = res;
  return v;
}

json target_json(const target& t) {
  json j = {{"id", t.id}, {"what", t.what}, {"required", t.required}};
  j["measured"] = t.reference ? json{{"modified_schlick_ns", num(t.reference->modified_schlick_ns)},
                                     {"phong_ns", num(t.reference->phong_ns)},
                                     {"speedup", num(t.reference->speedup)}}
                              : num(t.measured);
  if (t.measured_net_of_inputs) j["measured_net_of_inputs"] = num(*t.measured_net_of_inputs);
  if (t.where) j["where"] = *t.where;
  j["met"] = t.met ? json(*t.met) : json(nullptr);
  return j;
}

json to_json(const bench_results& b) {
  json doc;
  doc["schema"] = "schlickbrdf_bench/1";
  doc["version"] = b.version;
  doc["mode"] = b.mode;
  doc["machine"] = machine_json(b.machine);
  doc["build"] = {{"compiler", SBRDF_BENCH_COMPILER}, {"flags", SBRDF_BENCH_FLAGS}};
  doc["config"] = config_json(b);
  doc["models"] = b.models;
  doc["cpu"] = cpu_json(b);
  doc["abstraction"] = abstraction_json(b);
  doc["normalization"] = normalization_json(b);
  doc["energy"] = energy_json(b);
  doc["compensation"] = compensation_json(b);
  doc["competitors"] = competitors_json(b);
  doc["threads"] = threads_json(b);
  doc["limits"] = limits_json(b);
  doc["modes"] = modes_json(b);
  doc["vulkan"] = vulkan_json(b);
  json targets = json::array();
  for (const target& t : b.targets) targets.push_back(target_json(t));
  doc["targets"] = targets;
  return doc;
}

// ---- text --------------------------------------------------------------------------------------

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

// ns with three significant digits, at least two decimals below 10.
std::string fmt_ns(double v) {
  if (!std::isfinite(v)) return "-";
  if (v < 10) return fmt("%.2f", v);
  if (v < 100) return fmt("%.1f", v);
  return fmt("%.0f", v);
}

std::string fmt_ratio(double v) {
  if (!std::isfinite(v)) return "-";
  if (v < 10) return fmt("%.2fx", v);
  return fmt("%.1fx", v);
}

std::string pad(const std::string& s, std::size_t w, bool left = false) {
  if (s.size() >= w) return s;
  return left ? s + std::string(w - s.size(), ' ') : std::string(w - s.size(), ' ') + s;
}

void print_header(std::ostream& os, const bench_results& b) {
  const machine_info& m = b.machine;
  os << "schlickbrdf_bench " << b.version << " (" << b.mode << " run, n = " << b.cfg.n << ")\n";
  os << "machine: " << m.cpu << ", " << m.cpus << " CPUs, " << m.kernel << "; load average "
     << fmt("%.2f", m.run.load_before[0]) << " before, " << fmt("%.2f", m.run.load_after[0]) << " after (1-minute)\n";
  os << "build: " << SBRDF_BENCH_COMPILER << ", flags: " << SBRDF_BENCH_FLAGS << "\n";
  os << "Each figure is the fastest of " << b.cfg.repetitions << " repetition(s), CPU time of the benchmark thread; "
     << "(Nx) = how many times faster than the pow-based Phong BRDF in the same column and run.\n";
  os << "Inputs: " << pool_size << " seeded upper-hemisphere (N, L, V) triples, " << chunk_size
     << " per call; R.V > 0 for " << fmt("%.0f", 100 * b.reflect_cosine_positive_fraction) << "% of them.\n\n";
}

// The two rows under the models: modified_schlick's time in schlick's, and its speedup over ggx.
void print_cpu_comparisons(std::ostream& os, const cpu_table& t, std::size_t w0, std::size_t w) {
  const cpu_row* ms = find_row(t, modified_schlick);
  os << pad("modified_schlick time", w0, true);
  for (std::size_t i = 0; i < cpu_column_count; ++i) {
    const cpu_cell* c = ms && ms->cells[i] ? &*ms->cells[i] : nullptr;
    os << pad(c ? fmt("%.2f", 1 / c->speedup_vs_schlick.value_or(nan_v)) + " schlick" : "-", w);
  }
  os << "\n" << pad("modified_schlick vs ggx", w0, true);
  for (std::size_t i = 0; i < cpu_column_count; ++i) {
    const cpu_cell* c = ms && ms->cells[i] ? &*ms->cells[i] : nullptr;
    os << pad(c ? fmt_ratio(c->speedup_vs_ggx.value_or(nan_v)) + " faster" : "-", w);
  }
  os << "\n\n";
}

void print_cpu(std::ostream& os, const cpu_table& t) {
  const std::size_t w0 = 22, w = 17;
  os << "CPU, " << t.type << ": ns per evaluation (x faster than phong)\n";
  os << pad("model", w0, true);
  for (const column& c : cpu_columns) os << pad(c.header, w);
  os << "\n";
  for (const cpu_row& row : t.rows) {
    os << pad(row.model, w0, true);
    for (const std::optional<cpu_cell>& c : row.cells)
      os << pad(c ? fmt_ns(c->ns_per_eval) + " (" + fmt_ratio(c->speedup_vs_phong) + ")" : "-", w);
    os << "\n";
  }
  print_cpu_comparisons(os, t, w0, w);
}

void print_columns(std::ostream& os) {
  os << "Columns:\n";
  for (const column& c : cpu_columns) os << "  " << pad(c.header, 13, true) << c.what << "\n";
  os << "  ggx = Filament's D_GGX * V_SmithGGXCorrelated (bench/ggx.hpp), alpha = sqrt(2 / (n + 2)); its lobe is D.\n\n";
}

void print_abstraction(std::ostream& os, const bench_results& b) {
  os << "Abstraction: public API vs the same formula written by hand, ns per evaluation\n";
  os << pad("column", 17, true) << pad("type", 8, true) << pad("model", 23, true) << pad("API", 9) << pad("hand", 9)
     << pad("API/hand", 10) << "\n";
  for (const abstraction_row& a : b.abstraction)
    os << pad(a.column, 17, true) << pad(a.type, 8, true) << pad(a.model, 23, true) << pad(fmt_ns(a.api_ns_per_eval), 9)
       << pad(fmt_ns(a.hand_ns_per_eval), 9) << pad(fmt("%.3f", a.api_over_hand), 10) << "\n";
  os << "\n";
}

std::string norm_cell(const std::optional<norm_cost>& c) {
  return c ? fmt_ns(c->ns_per_call) + " (=" + fmt("%.2f", c->phong_brdf_evaluations) + ")" : std::string("-");
}

void print_norms(std::ostream& os, const bench_results& b) {
  os << "Normalization cost per call, n log-uniform in [1, 1000]: ns (= cost in Phong BRDF evaluations, cos scalar)\n";
  os << pad("model", 22, true) << pad("method", 8, true) << pad("float", 20) << pad("double", 20) << "\n";
  for (const norm_row& r : b.normalization) {
    if (!r.by_type[0]) continue;
    os << pad(r.model, 22, true) << pad(r.method, 8, true) << pad(norm_cell(r.by_type[0]), 20)
       << pad(norm_cell(r.by_type[1]), 20) << "\n";
  }
  os << "\n";
}

void print_energy(std::ostream& os, const bench_results& b) {
  os << "Energy check: one directional albedo at 60 degrees to 1e-10 relative (double, adaptive Gauss-Kronrod)\n";
  os << pad("model", 22, true) << pad("n", 7) << pad("us/call", 10) << pad("evals", 8) << pad("ns/eval", 9)
     << pad("= Phong", 9) << pad("conv", 6) << pad("albedo", 20) << "\n";
  for (const energy_row& e : b.energy)
    os << pad(e.model, 22, true) << pad(fmt("%.0e", e.n), 7) << pad(fmt("%.1f", e.us_per_call), 10)
       << pad(fmt("%.0f", e.evaluations), 8) << pad(fmt_ns(e.ns_per_evaluation), 9)
       << pad(fmt("%.0f", e.phong_brdf_evaluations), 9) << pad(e.converged ? "yes" : "NO", 6)
       << pad(fmt("%.15f", e.albedo), 20) << "\n";
  os << "  (= Phong: the call's cost in scalar double Phong BRDF evaluations)\n\n";
}

void print_compensation(std::ostream& os, const bench_results& b) {
  os << "Energy-correct materials (compensation.hpp) at n = " << b.cfg.n
     << ": ns per call of the fitted albedo E(mu) and of the compensated conserving BRDF, beside the plain brdf\n";
  os << pad("model", 22, true) << pad("form", 8, true) << pad("fit bytes", 10) << pad("E float", 9)
     << pad("E double", 9) << pad("comp float", 11) << pad("comp double", 12) << pad("plain float", 12)
     << pad("plain double", 13) << "\n";
  for (const compensation_row& r : b.compensation)
    os << pad(r.model, 22, true) << pad(r.form, 8, true) << pad(fmt("%.0f", r.bytes), 10) << pad(fmt_ns(r.fit_ns[0]), 9)
       << pad(fmt_ns(r.fit_ns[1]), 9) << pad(fmt_ns(r.compensated_ns[0]), 11) << pad(fmt_ns(r.compensated_ns[1]), 12)
       << pad(fmt_ns(r.plain_ns[0]), 12) << pad(fmt_ns(r.plain_ns[1]), 13) << "\n";
  os << "\n";
}

void print_competitors(std::ostream& os, const bench_results& b) {
  os << "Competitors: brdf_batch, ns per evaluation (x = how many times faster modified_schlick's brdf_batch is)\n";
  if (!b.competitors_built) os << "  (no SLEEF rows: this build has no SLEEF, or neither AVX2 nor AVX-512)\n";
  os << pad("model", 26, true) << pad("float", 9) << pad("(x)", 9) << pad("double", 9) << pad("(x)", 9) << "  what\n";
  for (const competitor_row& r : b.competitors)
    os << pad(r.model, 26, true) << pad(fmt_ns(r.ns[0]), 9) << pad(fmt_ratio(r.modified_schlick_speedup[0]), 9)
       << pad(fmt_ns(r.ns[1]), 9) << pad(fmt_ratio(r.modified_schlick_speedup[1]), 9) << "  " << r.what << "\n";
  os << "\n";
}

void print_threads(std::ostream& os, const bench_results& b) {
  os << "Threads: brdf_batch on one thread and on two (each over half of every chunk), wall-clock ns per evaluation,\n"
     << "median of the repetitions\n";
  os << pad("model", 22, true) << pad("float 1", 9) << pad("float 2", 9) << pad("speedup", 9) << pad("double 1", 10)
     << pad("double 2", 10) << pad("speedup", 9) << "\n";
  for (const threads_row& r : b.threads)
    os << pad(r.model, 22, true) << pad(fmt_ns(r.one_ns[0]), 9) << pad(fmt_ns(r.two_ns[0]), 9)
       << pad(fmt_ratio(r.speedup[0]), 9) << pad(fmt_ns(r.one_ns[1]), 10) << pad(fmt_ns(r.two_ns[1]), 10)
       << pad(fmt_ratio(r.speedup[1]), 9) << "\n";
  os << "\n";
}

void print_limits(std::ostream& os, const bench_results& b) {
  const limits_info& li = b.limits;
  os << "Limits: the divide / square-root unit, ns per element measured alone (cpu_limits.cpp): divide "
     << fmt_ns(li.divide_ns[0]) << " float, " << fmt_ns(li.divide_ns[1]) << " double; sqrt " << fmt_ns(li.sqrt_ns[0])
     << " float, " << fmt_ns(li.sqrt_ns[1]) << " double\n";
  os << pad("model", 22, true) << pad("div", 5) << pad("sqrt", 5) << pad("float limit", 13) << pad("brdf_batch", 12)
     << pad("ratio", 8) << pad("double limit", 14) << pad("brdf_batch", 12) << pad("ratio", 8) << "\n";
  for (const limit_row& r : li.rows)
    os << pad(r.model, 22, true) << pad(std::to_string(r.divisions), 5) << pad(std::to_string(r.square_roots), 5)
       << pad(fmt_ns(r.limit_ns[0]), 13) << pad(fmt_ns(r.measured_ns[0]), 12) << pad(fmt("%.2f", r.ratio[0]), 8)
       << pad(fmt_ns(r.limit_ns[1]), 14) << pad(fmt_ns(r.measured_ns[1]), 12) << pad(fmt("%.2f", r.ratio[1]), 8)
       << "\n";
  os << "  limit = divisions x divide + square roots x sqrt; ratio = brdf_batch / limit (1 = bound by the divider)\n\n";
}

void print_modes(std::ostream& os, const bench_results& b) {
  if (b.modes.empty()) return;
  os << "Build modes: brdf_batch, ns per evaluation (x = how many times faster modified_schlick is in the same mode)\n";
  for (const mode_run& r : b.modes)
    os << "  " << pad(r.mode, 14, true) << (r.error.empty() ? r.flags : r.error) << "\n";
  os << "  (-ffast-math: the edge tests pass in this build's flags; the contract fuzzer finds violations in\n"
     << "  schlick's and schlick_half's float samplers with -march=native, docs/edges.md)\n";
  for (int t = 0; t < 2; ++t) {
    os << pad(std::string(types[t]), 22, true);
    for (const mode_run& r : b.modes) os << pad(r.mode, 18);
    os << "\n";
    for (const mode_row& row : mode_rows()) {
      os << pad(row.model, 22, true);
      for (const mode_run& r : b.modes) {
        const double ns = mode_ns(r, t, row.model);
        os << pad(fmt_ns(ns) + " (" + fmt_ratio(ns / mode_ns(r, t, modified_schlick)) + ")", 18);
      }
      os << "\n";
    }
  }
  os << "\n";
}

// "rate (ratio)" and "net (ratio)" of one variant's cell, "-" where there is none.
std::string vulkan_rate(const std::optional<vulkan_cell>& c) {
  return c ? fmt("%.0f", c->evaluations_per_s / 1e6) + " (" + fmt_ratio(c->speedup_vs_phong) + ")" : "-";
}
std::string vulkan_net(const std::optional<vulkan_cell>& c) {
  if (!c || !c->ns_per_eval_net || !std::isfinite(*c->ns_per_eval_net)) return "-";
  return fmt("%.3f", *c->ns_per_eval_net) + " (" + fmt_ratio(c->speedup_vs_phong_net.value_or(nan_v)) + ")";
}

void print_vulkan_table(std::ostream& os, const bench_results& b) {
  os << pad("model", 22, true) << pad("generated: M evals/s", 24) << pad("net of inputs: ns/eval", 26)
     << pad("buffer: M evals/s", 22) << pad("net: ns/eval", 20) << "\n";
  for (const vulkan_row& row : b.vulkan)
    os << pad(row.model, 22, true) << pad(vulkan_rate(row.generated), 24) << pad(vulkan_net(row.generated), 26)
       << pad(vulkan_rate(row.buffer), 22) << pad(vulkan_net(row.buffer), 20) << "\n";
  const vulkan_row* ms = find_row(b.vulkan, modified_schlick);
  if (ms && ms->direct && ms->generated)
    os << "  specialization check: sbrdf_modified_schlick_brdf called by name "
       << fmt("%.0f", ms->direct->evaluations_per_s / 1e6) << " M evals/s, through the specialized sbrdf_brdf switch "
       << fmt("%.0f", ms->generated->evaluations_per_s / 1e6) << " M evals/s\n";
}

void print_vulkan(std::ostream& os, const bench_results& b) {
  const vulkan_status& vk = b.vk;
  if (!vk.available) {
    os << "Vulkan: skipped: " << vk.reason << "\n\n";
    return;
  }
  os << "Vulkan: " << vk.driver << "\n";
  os << "  " << vk.evals_per_dispatch << " evaluations per dispatch (" << vk.invocations << " invocations x "
     << vk.evals_per_invocation << "); host time around the fence, fastest dispatch; validation "
     << (vk.validation ? "on" : "off") << "\n";
  print_vulkan_table(os, b);
  os << "  (Nx) = throughput relative to phong's; inputs_only = the same loop with no BRDF (input generation or loads,\n"
     << "  accumulation); net = time per evaluation minus inputs_only's, with its ratio to phong's net time\n\n";
}

void print_target(std::ostream& os, const target& t) {
  std::string state = !t.met ? "info" : *t.met ? "met" : "NOT MET";
  if (t.id == "vulkan_vs_phong" && !t.met.value_or(false)) state = "below 2x: see docs/performance.md";
  os << "  [" << state << "] " << t.what << ": ";
  if (t.reference) {
    os << "modified_schlick " << fmt_ns(t.reference->modified_schlick_ns) << " ns, phong "
       << fmt_ns(t.reference->phong_ns) << " ns (" << fmt_ratio(t.reference->speedup) << ")";
  } else {
    os << fmt("%.3f", t.measured);
    if (t.where && !t.where->empty()) os << " (" << *t.where << ")";
    if (t.measured_net_of_inputs) os << " (" << fmt("%.3f", *t.measured_net_of_inputs) << " net of inputs_only)";
    os << ", required " << t.required;
  }
  os << "\n";
}

void print_text(std::ostream& os, const bench_results& b) {
  print_header(os, b);
  for (const cpu_table& t : b.cpu) print_cpu(os, t);
  print_columns(os);
  print_abstraction(os, b);
  print_norms(os, b);
  print_energy(os, b);
  print_compensation(os, b);
  print_competitors(os, b);
  print_threads(os, b);
  print_limits(os, b);
  print_modes(os, b);
  print_vulkan(os, b);
  os << "Targets" << (b.cfg.quick ? " (a --quick run is one short repetition: judge the targets on a full run)" : "")
     << "\n";
  for (const target& t : b.targets) print_target(os, t);
}

}  // namespace

run_context begin_run() {
  run_context r;
  r.load_before = load_average();
  r.started_utc = utc_now();
  r.seconds = static_cast<double>(std::chrono::steady_clock::now().time_since_epoch().count());
  return r;
}

void end_run(run_context& run) {
  run.load_after = load_average();
  const double now = static_cast<double>(std::chrono::steady_clock::now().time_since_epoch().count());
  run.seconds = (now - run.seconds) * std::chrono::steady_clock::period::num / std::chrono::steady_clock::period::den;
}

bool print_report(std::ostream& os, const config& cfg, const collector& results, const vulkan_status& vk,
                  const run_context& run, const std::vector<mode_run>& modes) {
  const bench_results b = gather(cfg, results, vk, run, modes);
  if (cfg.json) {
    os << to_json(b).dump(2) << "\n";
  } else {
    print_text(os, b);
  }
  if (cfg.json_out.empty()) return true;
  std::ofstream f(cfg.json_out);
  f << to_json(b).dump(2) << "\n";
  return static_cast<bool>(f.flush());
}

}  // namespace schlickbrdf::bench
