#pragma once
// An OpenGL ES context without a window, and compute programs on it: shared by the GLES tests
// (gles_device.cpp, the parity runner test_gles_parity.cpp). EGL's surfaceless platform (Mesa's
// EGL_MESA_platform_surfaceless) needs neither a display server nor a GPU: llvmpipe in CI.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl32.h>

#include <string>
#include <vector>

namespace schlickbrdf::gles_test {

// Makes an ES `major`.`minor` context current on this thread (no config, no surface): "" or why not.
inline std::string make_context(int major, int minor) {
  auto get_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_display == nullptr) return "eglGetPlatformDisplayEXT missing";
  EGLDisplay d = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
  EGLint egl_major = 0, egl_minor = 0;
  if (d == EGL_NO_DISPLAY || !eglInitialize(d, &egl_major, &egl_minor)) return "eglInitialize failed (surfaceless platform)";
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return "eglBindAPI(EGL_OPENGL_ES_API) failed";
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, major, EGL_CONTEXT_MINOR_VERSION, minor, EGL_NONE};
  EGLContext c = eglCreateContext(d, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attribs);
  if (c == EGL_NO_CONTEXT)
    return "no ES " + std::to_string(major) + "." + std::to_string(minor) + " context (EGL_KHR_no_config_context)";
  if (!eglMakeCurrent(d, EGL_NO_SURFACE, EGL_NO_SURFACE, c)) return "eglMakeCurrent without a surface failed";
  return "";
}

// The context's GL_VERSION and GL_RENDERER, for messages.
inline std::string describe_context() {
  const auto text = [](GLenum name) {
    const GLubyte* s = glGetString(name);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return text(GL_VERSION) + ", " + text(GL_RENDERER);
}

// Compiles and links one compute shader: "" (and `program` set) or the compile / link log.
inline std::string build_program(const std::string& src, GLuint& program) {
  GLuint sh = glCreateShader(GL_COMPUTE_SHADER);
  const char* p = src.c_str();
  glShaderSource(sh, 1, &p, nullptr);
  glCompileShader(sh);
  GLint ok = 0;
  glGetShaderiv(sh, GL_COMPILE_STATUS, &ok);
  std::vector<char> log(8192);
  if (!ok) {
    glGetShaderInfoLog(sh, GLsizei(log.size()), nullptr, log.data());
    glDeleteShader(sh);
    return std::string("compile: ") + log.data();
  }
  program = glCreateProgram();
  glAttachShader(program, sh);
  glLinkProgram(program);
  glDeleteShader(sh);  // flagged: freed with the program
  glGetProgramiv(program, GL_LINK_STATUS, &ok);
  if (!ok) {
    glGetProgramInfoLog(program, GLsizei(log.size()), nullptr, log.data());
    return std::string("link: ") + log.data();
  }
  return "";
}

}  // namespace schlickbrdf::gles_test
