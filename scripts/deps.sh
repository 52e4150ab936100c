# Sourced by demo.sh and test.sh: installs the Debian 12 packages schlickbrdf needs, only those
# missing, with apt (as root, or through sudo).
SCHLICKBRDF_PACKAGES=(
  g++ cmake ninja-build pkg-config           # toolchain
  libglm-dev libcli11-dev nlohmann-json3-dev # library and CLI
  catch2 libboost-math-dev                   # tests (Boost.Math: quadrature oracle only)
  gnuplot-nox                                # report plots
  glslang-tools libvulkan-dev mesa-vulkan-drivers vulkan-validationlayers  # GLSL twins on lavapipe
  libegl-dev libgles-dev libegl-mesa0 libgl1-mesa-dri   # GLSL ES twins on llvmpipe (EGL surfaceless)
  libbenchmark-dev libsleef-dev              # schlickbrdf_bench (SLEEF: the competitors' vector pow)
  libstb-dev libglfw3-dev xvfb xauth         # examples: PNG output, the viewer under xvfb-run
  chromium                                   # the WebGL2 page, headless (software WebGL)
  clang libclang-rt-14-dev                   # sanitizer build and libFuzzer
)

schlickbrdf_install_packages() {
  local missing=()
  for p in "${SCHLICKBRDF_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Configures and builds into build/ (Release, Ninja); extra arguments go to the configure step.
schlickbrdf_build() {
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
  cmake --build build -j"$(nproc)"
}
