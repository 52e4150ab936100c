# Sourced by test.sh: nvcc for the CUDA compile tests (tests/cuda), from PyPI wheels installed with
# pip into a cache folder, never by a configure step. Sets SCHLICKBRDF_NVCC to its path, or to ""
# with a message when the wheels cannot be installed (the tests then skip and say so).
#
# The packages: NVIDIA's CUDA 13 wheels. The CUDA 12 ones (nvidia-cuda-nvcc-cu12 12.1.105 to
# 12.9.86) ship ptxas but no nvcc driver and no cicc, so they cannot compile a .cu file.
SCHLICKBRDF_CUDA_VERSION=13.5.37
SCHLICKBRDF_CUDA_PACKAGES=(nvidia-cuda-nvcc nvidia-nvvm nvidia-cuda-runtime nvidia-cuda-crt)

schlickbrdf_install_nvcc() {
  local dir="${XDG_CACHE_HOME:-$HOME/.cache}/schlickbrdf/cuda-$SCHLICKBRDF_CUDA_VERSION"
  local nvcc="$dir/nvidia/cu13/bin/nvcc"
  SCHLICKBRDF_NVCC=""
  if [ ! -x "$nvcc" ]; then
    mkdir -p "$(dirname "$dir")"
    local specs=()
    for p in "${SCHLICKBRDF_CUDA_PACKAGES[@]}"; do specs+=("$p==$SCHLICKBRDF_CUDA_VERSION"); done
    echo "installing nvcc $SCHLICKBRDF_CUDA_VERSION from PyPI into $dir (for the CUDA compile tests)"
    local pip=(python3 -m pip install -q --disable-pip-version-check --no-warn-script-location --target "$dir.tmp")
    # A Debian python refuses pip installs (PEP 668) unless told that this one only fills a folder.
    if ! { "${pip[@]}" "${specs[@]}" >"$dir.log" 2>&1 || "${pip[@]}" --break-system-packages "${specs[@]}" >>"$dir.log" 2>&1; } ||
       ! mv "$dir.tmp" "$dir"; then
      echo "note: could not install nvcc from PyPI ($(tail -n 1 "$dir.log")); the CUDA tests will be skipped"
      rm -rf "$dir.tmp"
      return 0
    fi
  fi
  [ -x "$nvcc" ] && SCHLICKBRDF_NVCC="$nvcc"
}
