#pragma once
// Parameter validation (C++ only; evaluation never throws and never validates). Each check
// returns an empty string when the value is valid, else one line saying what was wrong.

#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "detail/float_bits.hpp"
#include "energy_form.hpp"
#include "models.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

inline std::string format_value(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// n must be finite and in [specularity_min, specularity_max] = [1e-6, 1e10] (the domain where every
// normalization is accurate and finite; evaluation clamps into it).
inline std::string check_specularity(double n) {
  // Bit tests, not std::isnan: -ffast-math folds std::isnan to false (detail/float_bits.hpp).
  if (detail::is_nan(n)) return "specularity n is NaN; it must be a finite number > 0";
  if (!detail::is_finite(n)) return "specularity n is infinite; it must be a finite number > 0";
  if (n <= 0) return "specularity n = " + format_value(n) + " must be > 0";
  if (n < specularity_min<double> || n > specularity_max<double>)
    return "specularity n = " + format_value(n) + " is outside the supported range [1e-6, 1e10]";
  return {};
}

// Incidence angle in degrees: [0, 90).
inline std::string check_incidence_deg(double theta_deg) {
  if (!detail::is_finite(theta_deg)) return "incidence angle theta is not a finite number";
  if (theta_deg < 0 || theta_deg >= 90)
    return "incidence angle theta = " + format_value(theta_deg) + " degrees is outside [0, 90)";
  return {};
}

inline std::optional<model> find_model(std::string_view name) {
  for (const model_info& mi : model_table)
    if (name == mi.name) return mi.id;
  return std::nullopt;
}

inline std::optional<norm_method> find_method(std::string_view name) {
  for (int i = 0; i < norm_method_count; ++i) {
    auto m = static_cast<norm_method>(i);
    if (name == norm_method_name(m)) return m;
  }
  return std::nullopt;
}

inline std::optional<energy_form> find_energy_form(std::string_view name) {
  for (int i = 0; i < energy_form_count; ++i) {
    auto f = static_cast<energy_form>(i);
    if (name == energy_form_name(f)) return f;
  }
  return std::nullopt;
}

// The energy forms, comma separated.
inline std::string energy_form_names() {
  std::string s;
  for (int i = 0; i < energy_form_count; ++i) {
    if (!s.empty()) s += ", ";
    s += energy_form_name(static_cast<energy_form>(i));
  }
  return s;
}

inline std::string model_names() {
  std::string s;
  for (const model_info& mi : model_table) {
    if (!s.empty()) s += ", ";
    s += mi.name;
  }
  return s;
}

// Methods model m supports, comma separated.
inline std::string method_names(model m) {
  std::string s;
  for (int i = 0; i < norm_method_count; ++i) {
    auto meth = static_cast<norm_method>(i);
    if (!supports(m, meth)) continue;
    if (!s.empty()) s += ", ";
    s += norm_method_name(meth);
  }
  return s;
}

inline std::string check_method(model m, norm_method method) {
  if (supports(m, method)) return {};
  return std::string("method '") + norm_method_name(method) + "' is not available for model '" +
         info(m).name + "' (available: " + method_names(m) + ")";
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
