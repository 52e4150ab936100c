#include "modes.hpp"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

namespace schlickbrdf::bench {
namespace {

using nlohmann::json;

struct mode_build {
  const char* mode;
  const char* executable;  // next to schlickbrdf_bench
};
constexpr mode_build other_modes[] = {{"no_math_errno", "schlickbrdf_bench_no_math_errno"},
                                      {"fast_math", "schlickbrdf_bench_fast_math"}};

// The folder of this executable (/proc/self/exe), with a trailing slash; "" when unknown.
std::string own_folder() {
  char buf[4096];
  const ssize_t n = readlink("/proc/self/exe", buf, sizeof buf - 1);
  if (n <= 0) return "";
  std::string path(buf, static_cast<std::size_t>(n));
  return path.substr(0, path.find_last_of('/') + 1);
}

// What the child runs: only the cases the modes table shows, as JSON, with this run's settings.
std::string command_line(const std::string& exe, const config& cfg) {
  std::ostringstream cmd;
  cmd << "'" << exe << "' --json --no-vulkan --no-modes --n " << cfg.n << (cfg.quick ? " --quick" : "")
      << " '--benchmark_filter=^(cpu/brdf_batch|competitors)/' 2>/dev/null";
  return cmd.str();
}

// Standard output of cmd, and whether it exited with 0.
bool run_capture(const std::string& cmd, std::string& out) {
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return false;
  char buf[65536];
  std::size_t got = 0;
  while ((got = std::fread(buf, 1, sizeof buf, p.get())) > 0) out.append(buf, got);
  return pclose(p.release()) == 0;
}

int type_index(const std::string& type) { return type == "double" ? 1 : 0; }

// The brdf_batch figures of a child's JSON document (the cpu table and the competitors' rows).
void read_figures(const json& doc, mode_run& r) {
  r.flags = doc.at("build").at("flags").get<std::string>();
  for (const json& e : doc.at("cpu").at("results"))
    if (e.at("column") == "brdf_batch" && e.at("ns_per_eval").is_number())
      r.brdf_batch_ns[type_index(e.at("type").get<std::string>())][e.at("model").get<std::string>()] =
          e.at("ns_per_eval").get<double>();
  for (const json& row : doc.at("competitors").at("rows"))
    for (const char* t : {"float", "double"})
      if (row.at("brdf_batch_ns").at(t).is_number())
        r.brdf_batch_ns[type_index(t)][row.at("model").get<std::string>()] = row.at("brdf_batch_ns").at(t).get<double>();
}

mode_run run_mode(const mode_build& m, const std::string& folder, const config& cfg) {
  mode_run r;
  r.mode = m.mode;
  r.executable = folder + m.executable;
  if (folder.empty() || access(r.executable.c_str(), X_OK) != 0) {
    r.error = "not built (" + r.executable + ")";
    return r;
  }
  std::string out;
  if (!run_capture(command_line(r.executable, cfg), out)) {
    r.error = std::string(m.executable) + " failed";
    return r;
  }
  try {
    read_figures(json::parse(out), r);
  } catch (const json::exception& e) {
    r.error = std::string(m.executable) + " printed no usable JSON document: " + e.what();
  }
  return r;
}

}  // namespace

std::vector<mode_run> run_other_modes(const config& cfg) {
  const std::string folder = own_folder();
  std::vector<mode_run> runs;
  for (const mode_build& m : other_modes) runs.push_back(run_mode(m, folder, cfg));
  return runs;
}

}  // namespace schlickbrdf::bench
