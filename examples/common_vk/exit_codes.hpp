#pragma once
// Exit statuses shared by render_spheres and viewer (and checked by the ctests).

namespace sbrdf_example {

constexpr int exit_ok = 0;
constexpr int exit_failure = 1;    // a Vulkan error, a write error, or validation messages with --strict
constexpr int exit_usage = 2;      // bad command line (one line on stderr, nothing on stdout)
constexpr int exit_no_device = 3;  // no Vulkan device, or (viewer) no display

}  // namespace sbrdf_example
