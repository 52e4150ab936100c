# The GLSL side of the one model list (include/schlickbrdf/model_list.inc). C++ expands the list's
# X-macros with its preprocessor; GLSL ES has no ## to paste names, so the GLSL twins are written
# as templates (shaders/schlickbrdf/*.glsl.in) whose marked blocks this module repeats once per
# row, at configure time, into SCHLICKBRDF_SHADER_DIR.
#
#   schlickbrdf_read_model_list(<model_list.inc>)
#       reads the five lists into variables of the caller (SBRDF_LIST_MODELS, SBRDF_LIST_LOBES,
#       SBRDF_LIST_PARAMETRIZATIONS, SBRDF_LIST_METHODS, SBRDF_LIST_ENERGY_FORMS: the names in row
#       order; per entry SBRDF_<KIND>_<name>_<COLUMN>, see below).
#   schlickbrdf_expand_glsl_template(<template> <output>)
#       writes <output> (only when its text changes).
#
# Template blocks: a line `// @models` (or `// @lobes`, `// @parametrizations`, `// @methods`,
# `// @energy_forms`),
# the lines to repeat, and a line `// @end`. `// @models <method>` repeats only for the models that
# have that normalization method (e.g. `// @models fast`). In a repeated line:
#   @name@ @NAME@ @id@                   the entry's name (lower and upper case) and id
#   @lobe@ @LOBE@ @param@ @PARAM@        a model's lobe and parametrization
#   @methods@                            a model's method bits, sum of 1 << method id
#   @default@ @DEFAULT@                  a model's default (accurate) method
# Anywhere: @model_count@ @lobe_count@ @parametrization_count@ @method_count@
# @energy_form_count@, and
# @last_model@ @last_lobe@ @last_param@ and @LAST_MODEL@ @LAST_LOBE@ @LAST_PARAM@ (the last row
# of each list: C++ maps an id outside a list to it, and the GLSL dispatchers do the same), and
# @last_model_lobe@ @LAST_MODEL_LOBE@ @LAST_MODEL_PARAM@ (the last model's lobe and parametrization).
# Semicolons in the template are kept (the text is processed with them masked).

# "@name@" must stay a literal in the functions below (the OLD behaviour of CMP0053 read it as a
# variable reference), also when this file is included from a script without a minimum version.
cmake_policy(PUSH)
cmake_policy(SET CMP0053 NEW)

set(_SBRDF_SEMICOLON "<sbrdf-semicolon>")

# The rows of list <list> in <text>: each X(...) of the #define SBRDF_<list>_LIST(X) block.
function(_sbrdf_list_rows text list out)
  string(REGEX MATCH "#define SBRDF_${list}_LIST\\(X\\)[^\n]*\n(([^\n]*\\\\\n)*[^\n]*\n)" block "${text}")
  if(block STREQUAL "")
    message(FATAL_ERROR "schlickbrdf: model_list.inc has no SBRDF_${list}_LIST(X)")
  endif()
  string(REPLACE ";" "${_SBRDF_SEMICOLON}" block "${block}")
  string(REPLACE "\\\n" "\n" block "${block}")  # the line continuations: "\;" would not split
  string(REPLACE "\n" ";" lines "${block}")
  set(rows "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ ]*X\\((.*)\\)[ ]*$")
      list(APPEND rows "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  set(${out} "${rows}" PARENT_SCOPE)
endfunction()

# The first <count> comma-separated fields of <row> (trimmed); the rest (the citation) is dropped.
function(_sbrdf_row_fields row count out)
  set(fields "")
  set(rest "${row}")
  foreach(i RANGE 1 ${count})
    string(FIND "${rest}" "," comma)
    if(comma EQUAL -1)
      set(field "${rest}")
      set(rest "")
    else()
      string(SUBSTRING "${rest}" 0 ${comma} field)
      math(EXPR next "${comma} + 1")
      string(SUBSTRING "${rest}" ${next} -1 rest)
    endif()
    string(STRIP "${field}" field)
    list(APPEND fields "${field}")
  endforeach()
  set(${out} "${fields}" PARENT_SCOPE)
endfunction()

macro(schlickbrdf_read_model_list file)
  file(READ "${file}" _sbrdf_text)
  foreach(_kind METHOD PARAMETRIZATION LOBE ENERGY_FORM)
    if(_kind STREQUAL "METHOD")
      _sbrdf_list_rows("${_sbrdf_text}" NORM_METHOD _sbrdf_rows)
    else()
      _sbrdf_list_rows("${_sbrdf_text}" ${_kind} _sbrdf_rows)
    endif()
    set(SBRDF_LIST_${_kind}S "")
    foreach(_row IN LISTS _sbrdf_rows)
      _sbrdf_row_fields("${_row}" 2 _f)
      list(GET _f 0 _name)
      list(GET _f 1 SBRDF_${_kind}_${_name}_ID)
      list(APPEND SBRDF_LIST_${_kind}S "${_name}")
    endforeach()
  endforeach()
  _sbrdf_list_rows("${_sbrdf_text}" MODEL _sbrdf_rows)
  set(SBRDF_LIST_MODELS "")
  foreach(_row IN LISTS _sbrdf_rows)
    _sbrdf_row_fields("${_row}" 11 _f)
    list(GET _f 0 _name)
    list(GET _f 1 SBRDF_MODEL_${_name}_ID)
    list(GET _f 2 SBRDF_MODEL_${_name}_LOBE)
    list(GET _f 3 SBRDF_MODEL_${_name}_PARAM)
    list(SUBLIST _f 4 6 SBRDF_MODEL_${_name}_FLAGS)
    list(GET _f 10 SBRDF_MODEL_${_name}_DEFAULT)
    set(_bits 0)
    set(_bit 1)
    foreach(_method _flag IN ZIP_LISTS SBRDF_LIST_METHODS SBRDF_MODEL_${_name}_FLAGS)
      set(SBRDF_MODEL_${_name}_HAS_${_method} ${_flag})
      if(_flag)
        math(EXPR _bits "${_bits} + ${_bit}")
      endif()
      math(EXPR _bit "${_bit} * 2")
    endforeach()
    set(SBRDF_MODEL_${_name}_METHODS ${_bits})
    list(APPEND SBRDF_LIST_MODELS "${_name}")
  endforeach()
  foreach(_kind MODEL LOBE PARAMETRIZATION METHOD ENERGY_FORM)
    list(LENGTH SBRDF_LIST_${_kind}S SBRDF_LIST_${_kind}_COUNT)
    list(GET SBRDF_LIST_${_kind}S -1 SBRDF_LIST_${_kind}_LAST)
  endforeach()
endmacro()

# <line> with the tokens of entry <name> of <kind> replaced (the caller's list variables).
function(_sbrdf_substitute line kind name out)
  string(TOUPPER "${name}" upper)
  string(REPLACE "@name@" "${name}" line "${line}")
  string(REPLACE "@NAME@" "${upper}" line "${line}")
  string(REPLACE "@id@" "${SBRDF_${kind}_${name}_ID}" line "${line}")
  if(kind STREQUAL "MODEL")
    string(TOUPPER "${SBRDF_MODEL_${name}_LOBE}" lobe_upper)
    string(TOUPPER "${SBRDF_MODEL_${name}_PARAM}" param_upper)
    string(TOUPPER "${SBRDF_MODEL_${name}_DEFAULT}" default_upper)
    string(REPLACE "@lobe@" "${SBRDF_MODEL_${name}_LOBE}" line "${line}")
    string(REPLACE "@LOBE@" "${lobe_upper}" line "${line}")
    string(REPLACE "@param@" "${SBRDF_MODEL_${name}_PARAM}" line "${line}")
    string(REPLACE "@PARAM@" "${param_upper}" line "${line}")
    string(REPLACE "@methods@" "${SBRDF_MODEL_${name}_METHODS}" line "${line}")
    string(REPLACE "@default@" "${SBRDF_MODEL_${name}_DEFAULT}" line "${line}")
    string(REPLACE "@DEFAULT@" "${default_upper}" line "${line}")
  endif()
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

# The tokens that do not depend on a row.
function(_sbrdf_substitute_globals line out)
  foreach(kind MODEL LOBE PARAMETRIZATION METHOD ENERGY_FORM)
    string(TOLOWER "${kind}" lower)
    string(REPLACE "@${lower}_count@" "${SBRDF_LIST_${kind}_COUNT}" line "${line}")
  endforeach()
  string(TOUPPER "${SBRDF_LIST_MODEL_LAST}" last_model_upper)
  string(TOUPPER "${SBRDF_LIST_LOBE_LAST}" last_lobe_upper)
  string(TOUPPER "${SBRDF_LIST_PARAMETRIZATION_LAST}" last_param_upper)
  string(REPLACE "@last_model@" "${SBRDF_LIST_MODEL_LAST}" line "${line}")
  string(REPLACE "@last_lobe@" "${SBRDF_LIST_LOBE_LAST}" line "${line}")
  set(last_model_lobe "${SBRDF_MODEL_${SBRDF_LIST_MODEL_LAST}_LOBE}")
  set(last_model_param "${SBRDF_MODEL_${SBRDF_LIST_MODEL_LAST}_PARAM}")
  string(TOUPPER "${last_model_lobe}" last_model_lobe_upper)
  string(TOUPPER "${last_model_param}" last_model_param_upper)
  string(REPLACE "@last_model_lobe@" "${last_model_lobe}" line "${line}")
  string(REPLACE "@LAST_MODEL_LOBE@" "${last_model_lobe_upper}" line "${line}")
  string(REPLACE "@LAST_MODEL_PARAM@" "${last_model_param_upper}" line "${line}")
  string(REPLACE "@last_param@" "${SBRDF_LIST_PARAMETRIZATION_LAST}" line "${line}")
  string(REPLACE "@LAST_MODEL@" "${last_model_upper}" line "${line}")
  string(REPLACE "@LAST_LOBE@" "${last_lobe_upper}" line "${line}")
  string(REPLACE "@LAST_PARAM@" "${last_param_upper}" line "${line}")
  set(${out} "${line}" PARENT_SCOPE)
endfunction()

function(schlickbrdf_expand_glsl_template template output)
  file(READ "${template}" text)
  if(text MATCHES "\\\\")
    message(FATAL_ERROR "schlickbrdf: ${template}: a backslash (GLSL 3.30 has no line continuation)")
  endif()
  string(REPLACE ";" "${_SBRDF_SEMICOLON}" text "${text}")
  string(REPLACE "\n" ";" lines "${text}")
  get_filename_component(template_name "${template}" NAME)
  set(result "// Generated at configure time from ${template_name} and model_list.inc by\n")
  string(APPEND result "// cmake/SchlickbrdfGlslTemplates.cmake: edit those, not this file.\n")
  set(block_kind "")
  foreach(line IN LISTS lines)
    if(block_kind STREQUAL "" AND line MATCHES "^[ ]*// @(models|lobes|parametrizations|methods|energy_forms)( ([a-z0-9_]+))?[ ]*$")
      set(block_filter "${CMAKE_MATCH_3}")  # before string(REGEX) resets CMAKE_MATCH_*
      string(TOUPPER "${CMAKE_MATCH_1}" block_kind)
      string(REGEX REPLACE "S$" "" block_kind "${block_kind}")
      set(block "")
    elseif(NOT block_kind STREQUAL "" AND line MATCHES "^[ ]*// @end[ ]*$")
      foreach(name IN LISTS SBRDF_LIST_${block_kind}S)
        if(NOT block_filter STREQUAL "" AND NOT SBRDF_MODEL_${name}_HAS_${block_filter})
          continue()
        endif()
        foreach(bline IN LISTS block)
          _sbrdf_substitute("${bline}" ${block_kind} "${name}" bline)
          _sbrdf_substitute_globals("${bline}" bline)
          string(APPEND result "${bline}\n")
        endforeach()
      endforeach()
      set(block_kind "")
    elseif(NOT block_kind STREQUAL "")
      list(APPEND block "${line}")
    else()
      _sbrdf_substitute_globals("${line}" line)
      string(APPEND result "${line}\n")
    endif()
  endforeach()
  if(NOT block_kind STREQUAL "")
    message(FATAL_ERROR "schlickbrdf: ${template}: a // @${block_kind} block without // @end")
  endif()
  string(REGEX REPLACE "\n$" "" result "${result}")  # the split added one line at the end
  string(REPLACE "${_SBRDF_SEMICOLON}" ";" result "${result}")
  if(result MATCHES "@[a-zA-Z_]+@")
    message(FATAL_ERROR "schlickbrdf: ${template}: unknown token ${CMAKE_MATCH_0}")
  endif()
  file(WRITE "${output}.new" "${result}")
  configure_file("${output}.new" "${output}" COPYONLY)
  file(REMOVE "${output}.new")
endfunction()

cmake_policy(POP)
