// The WebGL2 page: loads scene.json (written by sbrdf_web_scene: the cells render_spheres would
// draw), the GLSL ES twins (shaders/schlickbrdf_all.glsl) and the two shader bodies, and draws
// one instanced quad per sphere. document.title becomes "rendered" or "failed: <reason>" (the
// ctest waits for it).
"use strict";

async function text(url) {
  const r = await fetch(url);
  if (!r.ok) throw new Error(url + ": HTTP " + r.status);
  return r.text();
}

// The library after the ES header. The library's own values are highp whatever the default
// (SBRDF_HIGHP); the default here is highp for the page's own variables (the sphere's normal).
function source(library, body) {
  return "#version 300 es\nprecision highp float;\nprecision highp int;\n" + library + "\n" + body;
}

function compile(gl, type, src) {
  const s = gl.createShader(type);
  gl.shaderSource(s, src);
  gl.compileShader(s);
  if (!gl.getShaderParameter(s, gl.COMPILE_STATUS)) throw new Error("shader: " + gl.getShaderInfoLog(s));
  return s;
}

function program(gl, vs, fs) {
  const p = gl.createProgram();
  gl.attachShader(p, compile(gl, gl.VERTEX_SHADER, vs));
  gl.attachShader(p, compile(gl, gl.FRAGMENT_SHADER, fs));
  gl.linkProgram(p);
  if (!gl.getProgramParameter(p, gl.LINK_STATUS)) throw new Error("link: " + gl.getProgramInfoLog(p));
  return p;
}

// Per-instance attributes: center (2), radius, model, n, form, coef_scale, compensated (floats; the
// ids exact).
function instances(gl, prog, cells) {
  const data = new Float32Array(cells.length * 8);
  cells.forEach((c, i) =>
    data.set([c.center[0], c.center[1], c.radius, c.model, c.n, c.form, c.coef_scale, c.compensated], 8 * i));
  const buf = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, buf);
  gl.bufferData(gl.ARRAY_BUFFER, data, gl.STATIC_DRAW);
  const attrs = [["a_center", 2, 0], ["a_radius", 1, 2], ["a_model", 1, 3], ["a_n", 1, 4], ["a_form", 1, 5],
    ["a_coef_scale", 1, 6], ["a_compensated", 1, 7]];
  for (const [name, size, offset] of attrs) {
    const loc = gl.getAttribLocation(prog, name);
    gl.enableVertexAttribArray(loc);
    gl.vertexAttribPointer(loc, size, gl.FLOAT, false, 32, 4 * offset);
    gl.vertexAttribDivisor(loc, 1);
  }
}

// The compensated cells' materials (scene.json "material": 170 floats) as an RGBA32F texture, one
// row per cell, read with texelFetch by spheres.frag (a 1 x 1 texture when no cell has one).
const MATERIAL_TEXELS = 43;  // ceil(170 / 4)
function materials(gl, prog, cells) {
  const rows = cells.some((c) => c.material) ? cells.length : 1;
  const data = new Float32Array(MATERIAL_TEXELS * 4 * rows);
  cells.forEach((c, i) => { if (c.material) data.set(c.material, MATERIAL_TEXELS * 4 * i); });
  const tex = gl.createTexture();
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, tex);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, MATERIAL_TEXELS, rows, 0, gl.RGBA, gl.FLOAT, data);
  gl.uniform1i(gl.getUniformLocation(prog, "u_materials"), 0);
}

function draw(gl, prog, scene) {
  gl.viewport(0, 0, scene.width, scene.height);
  const bg = scene.background_rgb8;
  gl.clearColor(bg[0] / 255, bg[1] / 255, bg[2] / 255, 1);
  gl.clear(gl.COLOR_BUFFER_BIT);
  gl.useProgram(prog);
  const u = (name) => gl.getUniformLocation(prog, name);
  gl.uniform2f(u("u_viewport"), scene.width, scene.height);
  gl.uniform1f(u("u_height"), scene.height);
  gl.uniform3fv(u("u_light_dir"), scene.light_dir);
  gl.uniform4f(u("u_light_color"), ...scene.light_color, scene.exposure);
  gl.uniform3fv(u("u_ambient"), scene.ambient);
  instances(gl, prog, scene.cells);
  materials(gl, prog, scene.cells);
  gl.drawArraysInstanced(gl.TRIANGLES, 0, 6, scene.cells.length);
  gl.finish();
}

async function main() {
  const [scene, library, vert, frag] = await Promise.all([
    text("scene.json").then(JSON.parse), text("shaders/schlickbrdf_all.glsl"), text("spheres.vert"), text("spheres.frag")]);
  const canvas = document.getElementById("grid");
  canvas.width = scene.width;
  canvas.height = scene.height;
  const gl = canvas.getContext("webgl2", {antialias: false, preserveDrawingBuffer: true});
  if (!gl) throw new Error("no WebGL2 context");
  draw(gl, program(gl, source(library, vert), source(library, frag)), scene);
  const e = gl.getError();
  if (e !== gl.NO_ERROR) throw new Error("GL error " + e);
  document.getElementById("status").textContent =
    scene.cells.length + " spheres, " + gl.getParameter(gl.VERSION) + ", " + gl.getParameter(gl.RENDERER);
  document.title = "rendered";
}

main().catch((e) => {
  document.getElementById("status").textContent = "failed: " + e.message;
  document.title = "failed: " + e.message;
});
