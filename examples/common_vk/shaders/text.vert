#version 450
// The viewer's overlay text: stb_easy_font quads as triangles, positions in framebuffer pixels.
layout(location = 0) in vec2 a_pos;
layout(location = 1) in vec4 a_color;
layout(location = 0) out vec4 v_color;

layout(push_constant) uniform Scene {
  layout(offset = 48) vec2 viewport;
} scene;

void main() {
  gl_Position = vec4(a_pos / scene.viewport * 2.0 - 1.0, 0.0, 1.0);
  v_color = a_color;
}
