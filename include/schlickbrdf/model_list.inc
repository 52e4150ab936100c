// The one list of schlickbrdf's models, lobes, lobe cosines and normalization methods: a row per
// entry. Everything that iterates models is expanded from it:
//   C++:  X-macros (models.hpp: the enums, model_table, model_traits, every dispatcher and the
//         per-model functions; the tests, the fuzzer, the parity suite, the bench and the tools
//         iterate model_table or for_each_model);
//   GLSL: cmake/SchlickbrdfGlslTemplates.cmake expands the `// @models` blocks of the
//         shaders/schlickbrdf/*.glsl.in templates from these rows at configure time (GLSL ES has
//         no ## to paste names, so the GLSL side cannot use the macros), into the folder
//         SCHLICKBRDF_SHADER_DIR; this file is staged there too.
// docs/adding-a-model.md says what else a new model needs (its lobe's header and GLSL twin, its
// tests and reference values).
//
// The rows are read by the C preprocessor and by the CMake expander: one X(...) per line, values
// without commas except the quoted citation, which comes last, and no comments inside a list.

// Normalization methods, X(name, id): how a coefficient is obtained (models.hpp, norm_method).
#define SBRDF_NORM_METHOD_LIST(X) \
  X(exact, 0)                     \
  X(series, 1)                    \
  X(paper, 2)                     \
  X(blinn8, 3)                    \
  X(numeric, 4)                   \
  X(fast, 5)

// Energy forms, X(name, id): how the lobe becomes a BRDF (energy_form.hpp, energy_form):
// plain coef * lobe, neumann coef * lobe / max(N.L, N.V).
#define SBRDF_ENERGY_FORM_LIST(X) \
  X(plain, 0)                     \
  X(neumann, 1)

// Lobe cosines, X(name, id): u = <name>_cosine(N.L, N.V, L.V), common.hpp.
#define SBRDF_PARAMETRIZATION_LIST(X) \
  X(reflect, 0)                       \
  X(half, 1)

// Lobes, X(name, id): <name>.hpp defines <name>_lobe(u, n), <name>_sample_lobe(xi, n) and
// <name>_lobe_pdf(u, n), and shaders/schlickbrdf/<name>.glsl their twins.
#define SBRDF_LOBE_LIST(X) \
  X(modified_schlick, 0)   \
  X(schlick, 1)            \
  X(cosine_power, 2)       \
  X(gaussian, 3)            \
  X(lyon, 4)                \
  X(kuijk_blake, 5)

// Models, X(name, id, lobe, parametrization, exact, series, paper, blinn8, numeric, fast,
//           default_method, "citation"):
//   the BRDF is coef * <lobe>_lobe(<parametrization>_cosine(N.L, N.V, L.V), n) above the
//   horizon; ids are dense and in row order (shared with GLSL as SBRDF_MODEL_<NAME>);
//   the six 0/1 columns say which normalization methods it has, in SBRDF_NORM_METHOD_LIST order:
//   exact or series is <name>_norm(n), paper <name>_norm_paper(n), blinn8 <name>_norm_blinn8(n),
//   fast <name>_norm_fast(n) with its stated accuracy <name>_norm_fast_accuracy, numeric the
//   quadrature (energy.hpp); default_method is the accurate one, <name>_norm.
#define SBRDF_MODEL_LIST(X)                                                                              \
  X(modified_schlick, 0, modified_schlick, reflect, 1, 0, 1, 0, 1, 1, exact, "the modified Schlick paper (docs/paper.md)") \
  X(modified_schlick_half, 1, modified_schlick, half, 1, 0, 0, 0, 1, 1, exact, "the modified Schlick paper, half-vector variant") \
  X(schlick, 2, schlick, reflect, 1, 0, 0, 0, 1, 1, exact, "Schlick 1994, \"A Fast Alternative to Phong's Specular Model\"") \
  X(schlick_half, 3, schlick, half, 1, 0, 0, 0, 1, 1, exact, "Schlick 1994, half-vector variant") \
  X(phong, 4, cosine_power, reflect, 1, 0, 0, 0, 1, 0, exact, "Phong 1975, \"Illumination for Computer Generated Pictures\"") \
  X(blinn_phong, 5, cosine_power, half, 1, 0, 0, 1, 1, 0, exact, "Blinn 1977, \"Models of Light Reflection for Computer Synthesized Pictures\"") \
  X(gaussian, 6, gaussian, reflect, 0, 1, 0, 0, 1, 1, series, "Ward 1992, \"Measuring and Modeling Anisotropic Reflection\"") \
  X(gaussian_half, 7, gaussian, half, 0, 1, 0, 0, 1, 1, series, "Ward 1992, half-vector variant") \
  X(lyon, 8, lyon, reflect, 1, 0, 0, 0, 1, 0, exact, "Lyon 1993, \"Phong Shading Reformulation for Hardware Renderer Simplification\"") \
  X(lyon_half, 9, lyon, half, 1, 0, 0, 0, 1, 0, exact, "Lyon 1993, half-vector variant") \
  X(kuijk_blake, 10, kuijk_blake, reflect, 1, 0, 0, 0, 1, 0, exact, "Kuijk and Blake 1989, \"Faster Phong Shading via Angular Interpolation\"") \
  X(kuijk_blake_half, 11, kuijk_blake, half, 1, 0, 0, 0, 1, 0, exact, "Kuijk and Blake 1989, half-vector variant")
