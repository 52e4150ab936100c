// Shared by spheres.vert and spheres.frag: the per-sphere storage buffer and the push constants.
// C++ side: struct gpu_cell and struct gpu_scene in examples/common_vk/scene.hpp.

// One sphere: centre and radius in framebuffer pixels (y down), model id, specularity n, energy
// form, the scale of its coefficient (1, or the conserving scale the host computed), and whether
// it is shaded with its compensated material (spheres.frag's binding 1, one per cell).
struct Cell {
  vec2 center;
  float radius;
  int model;  // SBRDF_MODEL_*
  float n;
  int form;   // SBRDF_ENERGY_FORM_*
  float coef_scale;
  int compensated;
};

layout(std430, set = 0, binding = 0) readonly buffer Cells {
  Cell cells[];
};

layout(push_constant) uniform Scene {
  layout(offset = 0) vec4 light_dir;     // xyz: unit direction towards the light
  layout(offset = 16) vec4 light_color;  // rgb: irradiance scale; w: exposure
  layout(offset = 32) vec4 ambient;      // rgb: ambient radiance
  layout(offset = 48) vec2 viewport;     // framebuffer size in pixels
} scene;
