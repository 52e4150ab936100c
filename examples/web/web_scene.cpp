// sbrdf_web_scene: the sphere grid of render_spheres as a scene file for the WebGL2 page
// (examples/web/index.html). The page has no C++: it draws the cells listed here with the GLSL ES
// twins (schlickbrdf_all.glsl), and coef = sbrdf_norm(model, n) is evaluated in its vertex shader.
//
//   sbrdf_web_scene --out site/scene.json [--size WxH] [--models a,b] [--n 2,10] [--light x,y,z]
//                   [--exposure E]
// The options are render_spheres' (examples/common_vk/scene_cli.hpp), so the layout and every
// cell are those render_spheres would draw; no labels (the page draws no text). Exit 0, or 2 with
// one line on stderr for bad options.
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "scene.hpp"
#include "scene_cli.hpp"

namespace ex = sbrdf_example;

namespace {

nlohmann::json scene_json(const ex::scene_settings& s) {
  const ex::grid_layout g = ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()),
                                            static_cast<int>(s.ns.size()));
  nlohmann::json cells = nlohmann::json::array();
  for (const ex::gpu_cell& c : ex::make_cells(g, s.models, s.ns, s.energy))
    cells.push_back({{"center", {c.center[0], c.center[1]}},
                     {"radius", c.radius},
                     {"model", c.model},
                     {"n", c.n},
                     {"form", c.form},
                     {"coef_scale", c.coef_scale}});
  const glm::vec3 l = s.light;  // unit (finish_scene normalizes it)
  return {{"width", s.width},
          {"height", s.height},
          {"background_rgb8", ex::background_rgb8},
          {"light_dir", {l.x, l.y, l.z}},
          {"light_color", ex::light_color},
          {"ambient", ex::ambient_color},
          {"exposure", s.exposure},
          {"cells", cells}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The sphere grid of render_spheres as scene.json for the WebGL2 page"};
  app.name("sbrdf_web_scene");
  ex::scene_settings defaults;
  ex::scene_cli raw;
  ex::add_scene_options(app, raw, defaults);
  std::string out;
  app.add_option("--out", out, "scene file to write")->required();
  if (const auto stop = ex::parse_command_line(app, argc, argv)) return *stop;
  ex::scene_settings s;
  try {
    s = ex::finish_scene(raw, defaults);
    // The compensated material is 680 bytes a sphere, read from a storage buffer, which WebGL2 lacks.
    if (s.energy.compensated)
      throw std::invalid_argument("--compensated: the WebGL2 page has no storage buffers for the materials "
                                  "(render_spheres and the viewer take it)");
    // The grid must fit (scene_json lays it out): an image too small for it is bad input too.
    ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()), static_cast<int>(s.ns.size()));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sbrdf_web_scene: %s\n", e.what());
    return ex::exit_usage;
  }
  std::ofstream file(out);
  file << scene_json(s).dump(1) << "\n";
  if (!file) {
    std::fprintf(stderr, "sbrdf_web_scene: cannot write %s\n", out.c_str());
    return 1;
  }
  return 0;
}
