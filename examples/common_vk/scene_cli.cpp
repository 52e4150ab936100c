// See scene_cli.hpp.
#include "scene_cli.hpp"

#include <schlickbrdf/compensation.hpp>
#include <schlickbrdf/validate.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "exit_codes.hpp"

namespace sbrdf_example {
namespace {

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}

std::string join_floats(const std::vector<float>& v) {
  std::string s;
  for (float x : v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%s%g", s.empty() ? "" : ",", static_cast<double>(x));
    s += buf;
  }
  return s;
}

}  // namespace

double parse_number(const std::string& what, const std::string& text) {
  if (text.empty()) throw std::invalid_argument(what + " is empty");
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0') throw std::invalid_argument(what + " '" + text + "' is not a number");
  if (!std::isfinite(v) || errno == ERANGE) throw std::invalid_argument(what + " '" + text + "' is not finite");
  return v;
}

void add_scene_options(CLI::App& app, scene_cli& raw, const scene_settings& d) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "Image size WIDTHxHEIGHT in pixels (default %dx%d)", d.width, d.height);
  app.add_option("--size", raw.size, buf);
  app.add_option("--models", raw.models, "Models, one row each, comma separated (default: all, table order)")
      ->delimiter(',');
  app.add_option("--n", raw.ns, "Specularities n, one column each, comma separated (default " + join_floats(d.ns) + ")")
      ->delimiter(',');
  std::snprintf(buf, sizeof buf, "Direction towards the light x,y,z, normalized; +z points at the camera, +y up (default %g,%g,%g)",
                static_cast<double>(d.light.x), static_cast<double>(d.light.y), static_cast<double>(d.light.z));
  app.add_option("--light", raw.light, buf);
  std::snprintf(buf, sizeof buf, "Exposure: radiance scale before the Reinhard tone map (default %g)",
                static_cast<double>(d.exposure));
  app.add_option("--exposure", raw.exposure, buf);
  app.add_option("--form", raw.form, "Energy form: " + sb::energy_form_names() + " (default plain)");
  app.add_option("--norm", raw.norm,
                 std::string("Normalization: ") + sb::conserving_method_name +
                     " (coef scaled so that no directional albedo exceeds 1 in the form; default: each model's "
                     "accurate normalization)");
  app.add_flag("--compensated", raw.compensated,
               "Add the Kulla-Conty compensation lobe (the material from the host's fitted albedo)");
}

scene_settings finish_scene(const scene_cli& raw, scene_settings s) {
  if (!raw.size.empty()) {
    const auto x = raw.size.find_first_of("xX");
    if (x == std::string::npos) throw std::invalid_argument("--size '" + raw.size + "' is not WIDTHxHEIGHT");
    const double w = parse_number("--size width", raw.size.substr(0, x));
    const double h = parse_number("--size height", raw.size.substr(x + 1));
    // 16384: the smallest maxImageDimension2D / maxFramebufferWidth a Vulkan 1.1 desktop device has.
    if (w != std::floor(w) || h != std::floor(h) || w < 16 || h < 16 || w > 16384 || h > 16384)
      throw std::invalid_argument("--size '" + raw.size + "' must be two integers in [16, 16384]");
    s.width = static_cast<int>(w);
    s.height = static_cast<int>(h);
  }
  if (!raw.models.empty()) {
    s.models.clear();
    for (const std::string& name : raw.models) {
      if (name == "all") {
        for (sb::model m : all_models()) s.models.push_back(m);
        continue;
      }
      s.models.push_back(parse_model(name));
    }
  }
  if (s.models.empty()) s.models = all_models();
  if (!raw.ns.empty()) {
    s.ns.clear();
    for (const std::string& t : raw.ns) {
      const double n = parse_number("--n", t);
      const std::string why = sb::check_specularity(n);
      if (!why.empty()) throw std::invalid_argument("--n: " + why);
      s.ns.push_back(static_cast<float>(n));
    }
  }
  if (!raw.light.empty()) {
    const auto parts = split(raw.light, ',');
    if (parts.size() != 3) throw std::invalid_argument("--light '" + raw.light + "' is not x,y,z");
    s.light = glm::vec3(static_cast<float>(parse_number("--light x", parts[0])),
                        static_cast<float>(parse_number("--light y", parts[1])),
                        static_cast<float>(parse_number("--light z", parts[2])));
  }
  s.light = normalize_light(s.light);
  if (!raw.exposure.empty()) {
    const double e = parse_number("--exposure", raw.exposure);
    if (!(e > 0) || e > 1e6) throw std::invalid_argument("--exposure '" + raw.exposure + "' must be in (0, 1e6]");
    s.exposure = static_cast<float>(e);
  }
  if (!raw.form.empty()) {
    const auto f = sb::find_energy_form(raw.form);
    if (!f) throw std::invalid_argument("unknown energy form '" + raw.form + "' (known: " + sb::energy_form_names() + ")");
    s.energy.form = *f;
  }
  if (!raw.norm.empty()) {
    // The shaders compute the accurate normalization; the conserving scale comes from the host.
    if (raw.norm != sb::conserving_method_name)
      throw std::invalid_argument("--norm '" + raw.norm + "': the GPU scene takes only " + sb::conserving_method_name +
                                  " (default: each model's accurate normalization)");
    s.energy.conserving = true;
  }
  s.energy.compensated = raw.compensated;
  return s;
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    std::ostringstream ignored;
    app.exit(e, std::cout, ignored);
    return exit_ok;
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": " << one_line(e.what()) << "\n";
    return exit_usage;
  }
  return std::nullopt;
}

}  // namespace sbrdf_example
