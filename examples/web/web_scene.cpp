// sbrdf_web_scene: the sphere grid of render_spheres as a scene file for the WebGL2 page
// (examples/web/index.html). The page has no C++: it draws the cells listed here with the GLSL ES
// twins (schlickbrdf_all.glsl), and coef = sbrdf_norm(model, n) is evaluated in its vertex shader.
//
//   sbrdf_web_scene --out site/scene.json [--size WxH] [--models a,b] [--n 2,10] [--light x,y,z]
//                   [--exposure E] [--form F] [--norm conserving] [--compensated]
// A compensated cell carries its material (gpu_energy_material as 170 floats), which the page
// puts in a float texture, one row per cell (WebGL2 has no storage buffers).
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
namespace sb = schlickbrdf;

namespace {

// A compensated cell's material as the page's texture row holds it: gpu_energy_material's members
// in order, as floats (the ids and the node count exactly).
std::vector<float> material_floats(const sb::gpu_energy_material& m) {
  std::vector<float> v = {float(m.model), float(m.form), float(m.compensated), m.n, m.coef, m.albedo_scale,
                          m.compensation_scale, float(m.count), m.width, m.y_scale};
  v.insert(v.end(), m.y, m.y + sb::albedo_column_capacity);
  v.insert(v.end(), m.e, m.e + sb::albedo_column_capacity);
  return v;
}

nlohmann::json scene_json(const ex::scene_settings& s) {
  const ex::grid_layout g = ex::make_layout(s.width, s.height, static_cast<int>(s.models.size()),
                                            static_cast<int>(s.ns.size()));
  nlohmann::json cells = nlohmann::json::array();
  const std::vector<ex::gpu_cell> grid = ex::make_cells(g, s.models, s.ns, s.energy);
  const std::vector<sb::gpu_energy_material> materials = ex::make_materials(grid, s.energy);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const ex::gpu_cell& c = grid[i];
    nlohmann::json cell = {{"center", {c.center[0], c.center[1]}},
                           {"radius", c.radius},
                           {"model", c.model},
                           {"n", c.n},
                           {"form", c.form},
                           {"coef_scale", c.coef_scale},
                           {"compensated", c.compensated}};
    if (c.compensated != 0) cell["material"] = material_floats(materials[i]);
    cells.push_back(cell);
  }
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
