#include "report.hpp"

#include <sys/utsname.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>
#include <schlickbrdf/version.hpp>

#include "bench_models.hpp"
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

// A JSON number, or null for NaN/Inf (JSON has neither).
json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double get(const json& j, const char* key) { return j.contains(key) && j[key].is_number() ? j[key].get<double>() : nan_v; }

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

 private:
  const collector& c_;
};

std::vector<std::string> bench_model_names() {
  std::vector<std::string> v;
  for (int id = 0; id < bench_model_count; ++id) v.push_back(bench_model_name(id));
  return v;
}

json build_document(const config& cfg, const collector& col, const vulkan_status& vk, const run_context& run) {
  const lookup L(col);
  json doc;
  doc["schema"] = "schlickbrdf_bench/1";
  doc["version"] = std::to_string(SCHLICKBRDF_VERSION_MAJOR) + "." + std::to_string(SCHLICKBRDF_VERSION_MINOR) + "." +
                   std::to_string(SCHLICKBRDF_VERSION_PATCH);
  doc["mode"] = cfg.quick ? "quick" : "full";
  utsname u{};
  uname(&u);
  const benchmark::CPUInfo& ci = benchmark::CPUInfo::Get();
  doc["machine"] = {{"cpu", cpu_model_name()},
                    {"cpus", ci.num_cpus},
                    {"mhz", ci.cycles_per_second / 1e6},
                    {"frequency_scaling", ci.scaling == benchmark::CPUInfo::ENABLED},
                    {"kernel", std::string(u.sysname) + " " + u.release},
                    {"load_before", run.load_before},
                    {"load_after", run.load_after},
                    {"started_utc", run.started_utc},
                    {"seconds", run.seconds}};
  doc["build"] = {{"compiler", SBRDF_BENCH_COMPILER}, {"flags", SBRDF_BENCH_FLAGS}};
  doc["config"] = {{"n", cfg.n},
                   {"pool_size", pool_size},
                   {"chunk_size", chunk_size},
                   {"seed", input_seed},
                   {"repetitions", cfg.repetitions},
                   {"min_time_s", cfg.min_time_s},
                   {"statistic", "fastest repetition (ns_per_eval); median also given"},
                   {"clock", "CPU time of the benchmark thread; Vulkan: host time around the dispatch fence"},
                   {"reflect_cosine_positive_fraction", inputs<float>().fraction_reflect_positive}};
  doc["models"] = bench_model_names();

  // CPU evaluation table.
  json cols = json::array();
  for (const column& c : cpu_columns) cols.push_back({{"id", c.id}, {"what", c.what}});
  json cpu = json::array();
  for (const char* type : {"float", "double"}) {
    for (const std::string& m : bench_model_names()) {
      for (const column& c : cpu_columns) {
        const case_result* r = L.find("cpu", c.id, type, m);
        if (!r) continue;
        const double t = r->min_ns_per_eval();
        json e = {{"type", type},
                  {"column", c.id},
                  {"model", m},
                  {"ns_per_eval", num(t)},
                  {"ns_per_eval_median", num(r->median_ns_per_eval())},
                  {"speedup_vs_phong", num(L.ns("cpu", c.id, type, "phong") / t)}};
        if (m == "modified_schlick") {
          e["speedup_vs_schlick"] = num(L.ns("cpu", c.id, type, "schlick") / t);
          e["speedup_vs_ggx"] = num(L.ns("cpu", c.id, type, "ggx") / t);
        }
        cpu.push_back(e);
      }
    }
  }
  doc["cpu"] = {{"unit", "ns per evaluation"}, {"columns", cols}, {"results", cpu}};

  // Abstraction: the public API against the same formula written by hand.
  json abst = json::array();
  for (const char* type : {"float", "double"}) {
    for (const char* m : {"modified_schlick", "modified_schlick_half", "phong"}) {
      for (const column& c : cpu_columns) {
        const double hand = L.ns("abstraction", c.id, type, m, "hand");
        if (!std::isfinite(hand)) continue;
        const double api = L.ns("cpu", c.id, type, m);
        abst.push_back({{"type", type},
                        {"column", c.id},
                        {"model", m},
                        {"api_ns_per_eval", num(api)},
                        {"hand_ns_per_eval", num(hand)},
                        {"api_over_hand", num(api / hand)}});
      }
    }
  }
  doc["abstraction"] = abst;

  // Normalizations, per call; the ratio is in Phong BRDF evaluations (cos scalar) of the same type.
  json norms = json::array();
  for (const case_info& c : registered_cases()) {
    if (c.section != "norm") continue;
    const double t = L.ns("norm", c.column, c.type, c.model);
    norms.push_back({{"type", c.type},
                     {"model", c.model},
                     {"method", c.column},
                     {"ns_per_call", num(t)},
                     {"phong_brdf_evaluations", num(t / L.ns("cpu", "brdf_scalar", c.type, "phong"))}});
  }
  doc["normalization"] = norms;

  // Energy checks.
  json energy = json::array();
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
    energy.push_back({{"model", c.model},
                      {"n", std::stod(c.param.substr(2))},
                      {"theta_deg", 60},
                      {"rel_tol", 1e-10},
                      {"us_per_call", num(t / 1e3)},
                      {"evaluations", num(evals)},
                      {"ns_per_evaluation", num(t / evals)},
                      {"converged", counter("converged") == 1},
                      {"albedo", num(counter("value"))},
                      {"error_estimate", num(counter("error"))},
                      {"phong_brdf_evaluations", num(t / L.ns("cpu", "brdf_scalar", "double", "phong"))}});
  }
  doc["energy"] = energy;

  // Vulkan.
  json v = {{"available", vk.available}};
  if (!vk.available) {
    v["reason"] = vk.reason;
  } else {
    v["device"] = vk.device;
    v["driver"] = vk.driver;
    v["validation"] = vk.validation;
    v["evaluations_per_dispatch"] = vk.evals_per_dispatch;
    v["invocations"] = vk.invocations;
    v["evaluations_per_invocation"] = vk.evals_per_invocation;
    v["buffer_inputs"] = vk.buffer_inputs;
    json res = json::array();
    for (const case_info& c : registered_cases()) {
      if (c.section != "vulkan") continue;
      const case_result* r = L.find("vulkan", c.column, c.type, c.model);
      if (!r) continue;
      const double t = r->min_ns_per_eval();
      const double phong = L.ns("vulkan", c.column, c.type, "phong");
      const std::string base_variant = c.column == "direct" ? "generated" : c.column;
      const double base = L.ns("vulkan", base_variant, c.type, "inputs_only");
      const double phong_net = phong - base;
      json e = {{"variant", c.column},
                {"model", c.model},
                {"evaluations_per_s", num(1e9 / t)},
                {"ns_per_eval", num(t)},
                {"ms_per_dispatch", num(r->min_ns_per_eval() * c.evals_per_iter / 1e6)},
                {"ms_per_dispatch_median", num(r->median_ns_per_eval() * c.evals_per_iter / 1e6)},
                {"speedup_vs_phong", num(phong / t)}};
      if (c.model != "inputs_only") {
        // Net of the loop without a BRDF (inputs_only of the same variant): the BRDF's own cost.
        // Below inputs_only's own time it is noise, not a cost: null.
        const double net = t - base > 0 ? t - base : nan_v;
        e["ns_per_eval_net"] = num(net);
        e["speedup_vs_phong_net"] = num(phong_net / net);
      }
      if (c.model == "modified_schlick") {
        e["speedup_vs_schlick"] = num(L.ns("vulkan", c.column, c.type, "schlick") / t);
        e["speedup_vs_ggx"] = num(L.ns("vulkan", c.column, c.type, "ggx") / t);
      }
      res.push_back(e);
    }
    v["results"] = res;
  }
  doc["vulkan"] = v;

  // Targets.
  json targets = json::array();
  {
    const double ms = L.ns("cpu", "brdf_batch", "float", "modified_schlick");
    const double ph = L.ns("cpu", "brdf_batch", "float", "phong");
    const double sc = L.ns("cpu", "brdf_batch", "float", "schlick");
    targets.push_back({{"id", "batch_float_vs_phong"},
                       {"what", "brdf_batch<modified_schlick, float> at least 20x faster than brdf_batch<phong, float>"},
                       {"measured", num(ph / ms)},
                       {"required", ">= 20"},
                       {"met", ph / ms >= target_batch_vs_phong}});
    targets.push_back({{"id", "batch_float_vs_schlick"},
                       {"what", "brdf_batch<modified_schlick, float> within 1.5x of brdf_batch<schlick, float> (time ratio)"},
                       {"measured", num(ms / sc)},
                       {"required", "<= 1.5"},
                       {"met", ms / sc <= target_batch_vs_schlick}});
    const double lms = L.ns("cpu", "lobe_batch", "float", "modified_schlick");
    const double lph = L.ns("cpu", "lobe_batch", "float", "phong");
    targets.push_back({{"id", "lobe_batch_float_reference"},
                       {"what", "lobe alone, float batch: modified_schlick and phong ns (issue's reference: 0.34 and 18.6)"},
                       {"measured", {{"modified_schlick_ns", num(lms)}, {"phong_ns", num(lph)}, {"speedup", num(lph / lms)}}},
                       {"required", "information"},
                       {"met", nullptr}});
  }
  {
    double worst = 0;
    std::string where;
    for (const json& a : abst) {
      const double r = get(a, "api_over_hand");
      if (std::isfinite(r) && r > worst) {
        worst = r;
        where = a["column"].get<std::string>() + " " + a["type"].get<std::string>() + " " +
                a["model"].get<std::string>();
      }
    }
    targets.push_back({{"id", "scalar_api_vs_hand"},
                       {"what", "public API no slower than the same formula written by hand (worst API/hand time ratio)"},
                       {"measured", num(abst.empty() ? nan_v : worst)},
                       {"where", where},
                       {"required", "<= 1.05 (5% measurement margin)"},
                       {"met", !abst.empty() && worst <= 1 + target_abstraction_margin}});
    // The same lobe where its branches always go the same way (u = N.H > 0 for every input):
    // what is left is the abstraction itself, without the branch mispredictions whose cost
    // depends on how the compiler lays out each copy (docs/performance.md).
    double worst_pred = 0;
    std::string where_pred;
    for (const json& a : abst) {
      const double r = get(a, "api_over_hand");
      if (a["model"] == "modified_schlick_half" && std::isfinite(r) && r > worst_pred) {
        worst_pred = r;
        where_pred = a["column"].get<std::string>() + " " + a["type"].get<std::string>();
      }
    }
    targets.push_back({{"id", "scalar_api_vs_hand_predictable"},
                       {"what", "the same, modified Schlick lobe at u = N.H > 0 (branches predictable; worst API/hand)"},
                       {"measured", num(worst_pred > 0 ? worst_pred : nan_v)},
                       {"where", where_pred},
                       {"required", "<= 1.05 (5% measurement margin)"},
                       {"met", worst_pred > 0 && worst_pred <= 1 + target_abstraction_margin}});
  }
  if (vk.available) {
    const double ms = L.ns("vulkan", "generated", "float", "modified_schlick");
    const double ph = L.ns("vulkan", "generated", "float", "phong");
    targets.push_back({{"id", "vulkan_vs_phong"},
                       {"what", "Vulkan, inputs generated in the shader: modified_schlick / phong throughput ratio (explained in docs/performance.md when below 2)"},
                       {"measured", num(ph / ms)},
                       {"measured_net_of_inputs", num((ph - L.ns("vulkan", "generated", "float", "inputs_only")) /
                                                      (ms - L.ns("vulkan", "generated", "float", "inputs_only")))},
                       {"required", "report; explain if < 2"},
                       {"met", ph / ms >= target_vulkan_ratio}});
  }
  doc["targets"] = targets;
  return doc;
}

// ---- text rendering ------------------------------------------------------------------------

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

const json* find_entry(const json& arr, std::initializer_list<std::pair<const char*, std::string>> keys) {
  for (const json& e : arr) {
    bool ok = true;
    for (const auto& k : keys)
      if (!e.contains(k.first) || !e[k.first].is_string() || e[k.first].get<std::string>() != k.second) ok = false;
    if (ok) return &e;
  }
  return nullptr;
}

void print_text(std::ostream& os, const json& doc, const config& cfg) {
  const json& m = doc["machine"];
  os << "schlickbrdf_bench " << doc["version"].get<std::string>() << " (" << doc["mode"].get<std::string>()
     << " run, n = " << cfg.n << ")\n";
  os << "machine: " << m["cpu"].get<std::string>() << ", " << m["cpus"] << " CPUs, " << m["kernel"].get<std::string>()
     << "; load average " << fmt("%.2f", m["load_before"][0].is_number() ? m["load_before"][0].get<double>() : nan_v)
     << " before, " << fmt("%.2f", m["load_after"][0].is_number() ? m["load_after"][0].get<double>() : nan_v)
     << " after (1-minute)\n";
  os << "build: " << doc["build"]["compiler"].get<std::string>() << ", flags: " << doc["build"]["flags"].get<std::string>()
     << "\n";
  os << "Each figure is the fastest of " << cfg.repetitions << " repetition(s), CPU time of the benchmark thread; "
     << "(Nx) = how many times faster than the pow-based Phong BRDF in the same column and run.\n";
  os << "Inputs: " << pool_size << " seeded upper-hemisphere (N, L, V) triples, " << chunk_size
     << " per call; R.V > 0 for " << fmt("%.0f", 100 * doc["config"]["reflect_cosine_positive_fraction"].get<double>())
     << "% of them.\n\n";

  const json& cpu = doc["cpu"]["results"];
  const std::size_t w0 = 22, w = 17;
  for (const char* type : {"float", "double"}) {
    os << "CPU, " << type << ": ns per evaluation (x faster than phong)\n";
    os << pad("model", w0, true);
    for (const column& c : cpu_columns) os << pad(c.header, w);
    os << "\n";
    for (const json& name : doc["models"]) {
      const std::string mname = name.get<std::string>();
      os << pad(mname, w0, true);
      for (const column& c : cpu_columns) {
        const json* e = find_entry(cpu, {{"type", type}, {"column", c.id}, {"model", mname}});
        std::string cell = e ? fmt_ns(get(*e, "ns_per_eval")) + " (" + fmt_ratio(get(*e, "speedup_vs_phong")) + ")" : "-";
        os << pad(cell, w);
      }
      os << "\n";
    }
    os << pad("modified_schlick time", w0, true);
    for (const column& c : cpu_columns) {
      const json* e = find_entry(cpu, {{"type", type}, {"column", c.id}, {"model", "modified_schlick"}});
      os << pad(e ? fmt("%.2f", 1 / get(*e, "speedup_vs_schlick")) + " schlick" : "-", w);
    }
    os << "\n" << pad("modified_schlick vs ggx", w0, true);
    for (const column& c : cpu_columns) {
      const json* e = find_entry(cpu, {{"type", type}, {"column", c.id}, {"model", "modified_schlick"}});
      os << pad(e ? fmt_ratio(get(*e, "speedup_vs_ggx")) + " faster" : "-", w);
    }
    os << "\n\n";
  }
  os << "Columns:\n";
  for (const column& c : cpu_columns) os << "  " << pad(c.header, 13, true) << c.what << "\n";
  os << "  ggx = Filament's D_GGX * V_SmithGGXCorrelated (bench/ggx.hpp), alpha = sqrt(2 / (n + 2)); its lobe is D.\n\n";

  os << "Abstraction: public API vs the same formula written by hand, ns per evaluation\n";
  os << pad("column", 17, true) << pad("type", 8, true) << pad("model", 23, true) << pad("API", 9) << pad("hand", 9)
     << pad("API/hand", 10) << "\n";
  for (const json& a : doc["abstraction"]) {
    os << pad(a["column"].get<std::string>(), 17, true) << pad(a["type"].get<std::string>(), 8, true)
       << pad(a["model"].get<std::string>(), 23, true) << pad(fmt_ns(get(a, "api_ns_per_eval")), 9)
       << pad(fmt_ns(get(a, "hand_ns_per_eval")), 9) << pad(fmt("%.3f", get(a, "api_over_hand")), 10) << "\n";
  }
  os << "\n";

  os << "Normalization cost per call, n log-uniform in [1, 1000]: ns (= cost in Phong BRDF evaluations, cos scalar)\n";
  os << pad("model", 22, true) << pad("method", 8, true) << pad("float", 20) << pad("double", 20) << "\n";
  for (const json& e : doc["normalization"]) {
    if (e["type"] != "float") continue;
    const json* d = find_entry(doc["normalization"], {{"type", "double"},
                                                      {"model", e["model"].get<std::string>()},
                                                      {"method", e["method"].get<std::string>()}});
    auto cell = [](const json* x) {
      return x ? fmt_ns(get(*x, "ns_per_call")) + " (=" + fmt("%.2f", get(*x, "phong_brdf_evaluations")) + ")"
               : std::string("-");
    };
    os << pad(e["model"].get<std::string>(), 22, true) << pad(e["method"].get<std::string>(), 8, true)
       << pad(cell(&e), 20) << pad(cell(d), 20) << "\n";
  }
  os << "\n";

  os << "Energy check: one directional albedo at 60 degrees to 1e-10 relative (double, adaptive Gauss-Kronrod)\n";
  os << pad("model", 22, true) << pad("n", 7) << pad("us/call", 10) << pad("evals", 8) << pad("ns/eval", 9)
     << pad("= Phong", 9) << pad("conv", 6) << pad("albedo", 20) << "\n";
  for (const json& e : doc["energy"]) {
    os << pad(e["model"].get<std::string>(), 22, true) << pad(fmt("%.0e", get(e, "n")), 7)
       << pad(fmt("%.1f", get(e, "us_per_call")), 10) << pad(fmt("%.0f", get(e, "evaluations")), 8)
       << pad(fmt_ns(get(e, "ns_per_evaluation")), 9) << pad(fmt("%.0f", get(e, "phong_brdf_evaluations")), 9)
       << pad(e["converged"].get<bool>() ? "yes" : "NO", 6) << pad(fmt("%.15f", get(e, "albedo")), 20) << "\n";
  }
  os << "  (= Phong: the call's cost in scalar double Phong BRDF evaluations)\n\n";

  const json& v = doc["vulkan"];
  if (!v["available"].get<bool>()) {
    os << "Vulkan: skipped: " << v["reason"].get<std::string>() << "\n\n";
  } else {
    os << "Vulkan: " << v["driver"].get<std::string>() << "\n";
    os << "  " << v["evaluations_per_dispatch"] << " evaluations per dispatch (" << v["invocations"]
       << " invocations x " << v["evaluations_per_invocation"]
       << "); host time around the fence, fastest dispatch; validation " << (v["validation"].get<bool>() ? "on" : "off")
       << "\n";
    os << pad("model", 22, true) << pad("generated: M evals/s", 24) << pad("net of inputs: ns/eval", 26)
       << pad("buffer: M evals/s", 22) << pad("net: ns/eval", 20) << "\n";
    std::vector<std::string> names = {"inputs_only"};
    for (const json& n : doc["models"]) names.push_back(n.get<std::string>());
    for (const std::string& mname : names) {
      os << pad(mname, 22, true);
      for (const char* variant : {"generated", "buffer"}) {
        const json* e = find_entry(v["results"], {{"variant", variant}, {"model", mname}});
        std::string rate = e ? fmt("%.0f", get(*e, "evaluations_per_s") / 1e6) + " (" +
                                   fmt_ratio(get(*e, "speedup_vs_phong")) + ")"
                             : "-";
        std::string net = e && e->contains("ns_per_eval_net") && (*e)["ns_per_eval_net"].is_number()
                              ? fmt("%.3f", get(*e, "ns_per_eval_net")) + " (" + fmt_ratio(get(*e, "speedup_vs_phong_net")) + ")"
                              : "-";
        os << pad(rate, std::string(variant) == "generated" ? 24 : 22) << pad(net, std::string(variant) == "generated" ? 26 : 20);
      }
      os << "\n";
    }
    const json* direct = find_entry(v["results"], {{"variant", "direct"}, {"model", "modified_schlick"}});
    const json* spec = find_entry(v["results"], {{"variant", "generated"}, {"model", "modified_schlick"}});
    if (direct && spec)
      os << "  specialization check: sbrdf_modified_schlick_brdf called by name " << fmt("%.0f", get(*direct, "evaluations_per_s") / 1e6)
         << " M evals/s, through the specialized sbrdf_brdf switch " << fmt("%.0f", get(*spec, "evaluations_per_s") / 1e6)
         << " M evals/s\n";
    os << "  (Nx) = throughput relative to phong's; inputs_only = the same loop with no BRDF (input generation or loads,\n"
       << "  accumulation); net = time per evaluation minus inputs_only's, with its ratio to phong's net time\n\n";
  }

  os << "Targets" << (cfg.quick ? " (a --quick run is one short repetition: judge the targets on a full run)" : "")
     << "\n";
  for (const json& t : doc["targets"]) {
    std::string state = t["met"].is_null() ? "info" : t["met"].get<bool>() ? "met" : "NOT MET";
    if (t["id"] == "vulkan_vs_phong" && !t["met"].get<bool>()) state = "below 2x: see docs/performance.md";
    os << "  [" << state << "] " << t["what"].get<std::string>() << ": ";
    if (t["measured"].is_object()) {
      os << "modified_schlick " << fmt_ns(get(t["measured"], "modified_schlick_ns")) << " ns, phong "
         << fmt_ns(get(t["measured"], "phong_ns")) << " ns (" << fmt_ratio(get(t["measured"], "speedup")) << ")";
    } else {
      os << fmt("%.3f", get(t, "measured"));
      if (t.contains("where") && !t["where"].get<std::string>().empty()) os << " (" << t["where"].get<std::string>() << ")";
      if (t.contains("measured_net_of_inputs")) os << " (" << fmt("%.3f", get(t, "measured_net_of_inputs")) << " net of inputs_only)";
      os << ", required " << t["required"].get<std::string>();
    }
    os << "\n";
  }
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
                  const run_context& run) {
  const json doc = build_document(cfg, results, vk, run);
  if (cfg.json) {
    os << doc.dump(2) << "\n";
  } else {
    print_text(os, doc, cfg);
  }
  if (cfg.json_out.empty()) return true;
  std::ofstream f(cfg.json_out);
  f << doc.dump(2) << "\n";
  return static_cast<bool>(f.flush());
}

}  // namespace schlickbrdf::bench
