// build/bin/cpu_render: renders the sphere grid (one row per model, one column per n) on the CPU
// through the C++ path of schlickbrdf, or its white furnace. See docs/cpu_render.md.
//
//   cpu_render [--size 724x832] [--models a,b] [--n 2,10,50,250,1000] [--light -0.5,0.6,1]
//              [--exposure 1] [--out cpu_spheres.png]           (the flags of render_spheres)
//   cpu_render --scene furnace [--spp 256] [--check] [--false-color] [--out white_furnace.png]
//
// Bad input prints one line on stderr and exits with 2 (like the schlickbrdf CLI).
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cpu_render.hpp"

namespace {

namespace sb = schlickbrdf;
using cpu_render::options;

constexpr int exit_usage = 2;

struct bad_input {
  std::string message;
};

// The whole text must be a finite number.
double parse_number(const std::string& what, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0') throw bad_input{what + " '" + text + "' is not a number"};
  if (!std::isfinite(v) || errno == ERANGE) throw bad_input{what + " '" + text + "' is not finite"};
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  for (;;) {
    const std::size_t end = s.find(sep, pos);
    out.push_back(s.substr(pos, end == std::string::npos ? std::string::npos : end - pos));
    if (end == std::string::npos) return out;
    pos = end + 1;
  }
}

// Progress bar on stderr, `[#####.....]  52%   1.3 s`, redrawn in place with \r.
class progress_bar {
 public:
  explicit progress_bar(bool live) : live_(live), start_(std::chrono::steady_clock::now()) {}
  void update(int done, int total) {
    if (!live_) return;
    constexpr int width = 40;
    const int filled = total > 0 ? done * width / total : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.append(static_cast<std::size_t>(width - filled), '.');
    std::fprintf(stderr, "\r[%s] %3d%% %6.1f s", bar.c_str(), total > 0 ? done * 100 / total : 100, seconds());
    if (done == total) std::fputc('\n', stderr);
    std::fflush(stderr);
  }
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }

 private:
  bool live_;
  std::chrono::steady_clock::time_point start_;
};

int run(int argc, char** argv) {
  options o;
  std::string scene = "spheres", size, light, exposure, method = "exact", out;
  std::string sampler = "brdf";
  std::vector<std::string> models, ns;
  bool progress = false, no_labels = false;

  CLI::App app{"cpu_render: the schlickbrdf sphere grid on the CPU (direct light, or the white furnace)"};
  app.add_option("--scene", scene, "spheres (directional light + ambient, as render_spheres) or furnace")
      ->check(CLI::IsMember({"spheres", "furnace"}));
  app.add_option("--size", size, "Image size WIDTHxHEIGHT in pixels (default 724x832)");
  app.add_option("--models", models, "Models, one row each, comma separated (default: all, table order)")->delimiter(',');
  app.add_option("--n", ns, "Specularities n, one column each, comma separated (default 2,10,50,250,1000)")
      ->delimiter(',');
  app.add_option("--light", light, "Direction towards the light x,y,z, normalized; +z points at the camera, +y up "
                                   "(default -0.5,0.6,1)");
  app.add_option("--exposure", exposure, "Radiance scale before the Reinhard tone map (default 1)");
  app.add_flag("--no-labels", no_labels, "No model names, n values and caption");
  std::vector<std::string> methods;  // every method of the table, so a new one needs no edit here
  std::string method_list;
  for (int i = 0; i < sb::norm_method_count; ++i) {
    methods.push_back(sb::norm_method_name(static_cast<sb::norm_method>(i)));
    method_list += (i ? "|" : "") + methods.back();
  }
  methods.push_back(sb::conserving_method_name);
  app.add_option("--norm", method,
                 "Normalization where the model has it: " + method_list + " (default: each model's accurate one), or " +
                     sb::conserving_method_name + " (furnace: no albedo above 1 in the form)")
      ->check(CLI::IsMember(methods));
  std::vector<std::string> forms;
  for (int i = 0; i < sb::energy_form_count; ++i) forms.push_back(sb::energy_form_name(static_cast<sb::energy_form>(i)));
  std::string form = "plain";
  app.add_option("--form", form, "Energy form, " + sb::energy_form_names() + " (default plain)")
      ->check(CLI::IsMember(forms));
  app.add_flag("--compensated", o.energy.compensated, "Add the Kulla-Conty compensation lobe");
  app.add_option("--spp", o.spp, "Furnace: samples per pixel (default 256)");
  app.add_option("--seed", o.seed, "Furnace: seed of the per-pixel generators (default 1)");
  app.add_option("--sampling", sampler,
                 "Furnace: brdf (the library's importance sampling), cosine (hemisphere) or mis (one of "
                 "the two per sample, balance heuristic); default " + sampler)
      ->check(CLI::IsMember({"cosine", "brdf", "mis"}));
  app.add_flag("--check", o.check, "Furnace: compare every pixel with the quadrature albedo; table on stdout");
  app.add_flag("--false-color", o.false_color, "Furnace: blue = loss, white = 1, red = gain, instead of grey");
  app.add_option("--false-color-range", o.false_color_range, "Furnace: |radiance - 1| of full colour (default 0.25)");
  app.add_option("--threads", o.threads, "Worker threads (default 2)");
  app.add_flag("--progress", progress, "Progress bar on stderr even when stderr is not a terminal");
  app.add_option("--out", out, "PNG to write (default cpu_spheres.png, or white_furnace.png)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::string msg = e.what();
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    std::fprintf(stderr, "cpu_render: %s\n", msg.c_str());
    return exit_usage;
  }

  o.kind = scene == "furnace" ? cpu_render::scene::furnace : cpu_render::scene::spheres;
  const bool furnace = o.kind == cpu_render::scene::furnace;
  if (!size.empty()) {
    const auto x = size.find_first_of("xX");
    if (x == std::string::npos) throw bad_input{"--size '" + size + "' is not WIDTHxHEIGHT"};
    const double w = parse_number("--size width", size.substr(0, x));
    const double h = parse_number("--size height", size.substr(x + 1));
    if (w != std::floor(w) || h != std::floor(h) || w < 16 || h < 16 || w > 16384 || h > 16384)
      throw bad_input{"--size '" + size + "' must be two integers in [16, 16384]"};
    o.width = static_cast<int>(w);
    o.height = static_cast<int>(h);
  }
  for (const std::string& name : models) {
    if (name == "all") {
      for (const sb::model_info& mi : sb::model_table) o.models.push_back(mi.id);
      continue;
    }
    auto m = sb::find_model(name);
    if (!m) throw bad_input{"unknown model '" + name + "' (models: " + sb::model_names() + ")"};
    o.models.push_back(*m);
  }
  for (const std::string& t : ns) o.ns.push_back(parse_number("--n", t));
  if (!light.empty()) {
    const auto parts = split(light, ',');
    if (parts.size() != 3) throw bad_input{"--light '" + light + "' is not x,y,z"};
    o.light = glm::vec3(static_cast<float>(parse_number("--light x", parts[0])),
                        static_cast<float>(parse_number("--light y", parts[1])),
                        static_cast<float>(parse_number("--light z", parts[2])));
  }
  if (!exposure.empty()) o.exposure = static_cast<float>(parse_number("--exposure", exposure));
  o.labels = !no_labels;
  o.energy.conserving = method == sb::conserving_method_name;
  o.method = o.energy.conserving ? sb::norm_method::exact : *sb::find_method(method);
  o.energy.form = *sb::find_energy_form(form);
  o.sampler = sampler == "brdf" ? cpu_render::sampling::brdf
              : sampler == "mis" ? cpu_render::sampling::mis
                                 : cpu_render::sampling::cosine;
  if (out.empty()) out = furnace ? "white_furnace.png" : "cpu_spheres.png";
  o = cpu_render::with_defaults(o);
  if (std::string why = cpu_render::check_options(o); !why.empty()) throw bad_input{why};

  progress_bar bar(progress || isatty(STDERR_FILENO) == 1);
  const cpu_render::image img = cpu_render::render(o, [&](int done, int total) { bar.update(done, total); });
  const double secs = bar.seconds();
  if (std::string why = cpu_render::write_png(out, img); !why.empty()) {
    std::fprintf(stderr, "cpu_render: %s\n", why.c_str());
    return 1;
  }
  std::fprintf(stderr, "cpu_render: %s %dx%d, %zu x %zu spheres", scene.c_str(), o.width, o.height, o.models.size(),
               o.ns.size());
  if (furnace) std::fprintf(stderr, ", %d spp %s", o.spp, sampler.c_str());
  std::fprintf(stderr, ", %d threads, %.2f s -> %s\n", o.threads, secs, out.c_str());

  if (furnace && o.check) {
    std::printf("%-22s %7s %7s %9s %9s %10s %10s %8s %7s %7s\n", "model", "n", "pixels", "radiance", "albedo",
                "mean|d|", "mean_se", "cell_z", "rms_z", "|z|>3");
    for (const cpu_render::cell_check& cc : cpu_render::check_cells(o, img)) {
      std::printf("%-22s %7g %7d %9.6f %9.6f %10.3e %10.3e %8.2f %7.3g %6.2f%%\n",
                  sb::info(o.models[static_cast<std::size_t>(cc.row)]).name, o.ns[static_cast<std::size_t>(cc.col)],
                  cc.pixels, cc.mean_radiance, cc.mean_albedo, cc.mean_abs_diff, cc.mean_std_error, cc.cell_z,
                  cc.rms_z, 100.0 * cc.frac_z_gt3);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const bad_input& e) {
    std::fprintf(stderr, "cpu_render: %s\n", e.message.c_str());
    return exit_usage;
  }
}
