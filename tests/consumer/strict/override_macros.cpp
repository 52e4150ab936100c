// consumer_strict: a user defines the configuration macros before the first include (config.hpp):
// under -Werror a redefinition by the library would fail this file.
#define SBRDF_FUNC inline __attribute__((unused))
#define SBRDF_BIT_GUARDS 1
#include <schlickbrdf/schlickbrdf.hpp>

static_assert(schlickbrdf::detail::bit_guards, "SBRDF_BIT_GUARDS=1 from the user is honoured");

float override_macros_lobe(float u, float n);
float override_macros_lobe(float u, float n) {
  return schlickbrdf::modified_schlick_lobe(u, n) + schlickbrdf::saturate(u);
}
