# A SystemVerilog package of the localparams in `params`, written only when it changes.
function(erp_write_sv_package path package source uses params)
  set(sv "// Generated from ${source} by cmake/GenerateFormats.cmake; do not edit.
package ${package};
  // Each ${uses}; the package holds them all.
  /* verilator lint_off UNUSEDPARAM */
${params}  /* verilator lint_on UNUSEDPARAM */
endpackage
")
  file(WRITE "${path}.tmp" "${sv}")
  file(COPY_FILE "${path}.tmp" "${path}" ONLY_IF_DIFFERENT)
  file(REMOVE "${path}.tmp")
endfunction()

# Writes the C++ formats header from constraints/formats.json so every width has one source.
# Usage: erp_generate_formats(<json> <output header>)
function(erp_generate_formats json header)
  file(READ "${json}" text)
  string(JSON count LENGTH "${text}" formats)
  math(EXPR last "${count} - 1")
  set(fields "")
  set(defaults "")
  set(limits "")
  set(sv_params "")
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${text}" formats ${i})
    string(JSON value GET "${text}" formats ${name} default)
    string(JSON lo GET "${text}" formats ${name} min)
    string(JSON hi GET "${text}" formats ${name} max)
    string(APPEND fields "  int ${name};\n")
    string(APPEND defaults "    ${value},  // ${name}\n")
    string(APPEND limits "    {\"${name}\", &Formats::${name}, ${lo}, ${hi}},\n")
    string(TOUPPER "${name}" upper)
    string(APPEND sv_params "  localparam int ${upper} = ${value};\n")
  endforeach()
  set(content "// Generated from constraints/formats.json by cmake/GenerateFormats.cmake; do not edit.
#pragma once

namespace erp::hw {

// Widths of the fixed-point pipeline. Kernels take them as configuration registers; a Vitis
// build passes kDefaultFormats, a constant, so every width folds into the datapath.
struct Formats {
${fields}};

inline constexpr Formats kDefaultFormats = {
${defaults}};

struct FormatField {
  const char* name;
  int Formats::*member;
  int min, max;
};

inline constexpr FormatField kFormatFields[] = {
${limits}};

}  // namespace erp::hw
")
  file(WRITE "${header}.tmp" "${content}")
  file(COPY_FILE "${header}.tmp" "${header}" ONLY_IF_DIFFERENT)
  file(REMOVE "${header}.tmp")
  # The same numbers for the RTL, as a SystemVerilog package next to the header.
  get_filename_component(dir "${header}" DIRECTORY)
  erp_write_sv_package("${dir}/erp_formats_pkg.sv" erp_formats_pkg constraints/formats.json
                       "kernel uses some of these widths" "${sv_params}")
endfunction()

# Writes a header of numeric design-point constants from a {"parameters": {name: {"value": v,
# "min": lo, "max": hi[, "integer": true]}}} JSON file, with a table of the names and ranges for
# the run-time reader. Usage: erp_generate_parameters(<json> <header> <struct name> <constant>)
function(erp_generate_parameters json header struct constant)
  file(READ "${json}" text)
  string(JSON count LENGTH "${text}" parameters)
  math(EXPR last "${count} - 1")
  set(fields "")
  set(values "")
  set(limits "")
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${text}" parameters ${i})
    string(JSON value GET "${text}" parameters ${name} value)
    string(JSON lo GET "${text}" parameters ${name} min)
    string(JSON hi GET "${text}" parameters ${name} max)
    string(JSON integer ERROR_VARIABLE no_integer GET "${text}" parameters ${name} integer)
    if(no_integer OR NOT integer)
      set(integer false)
    else()
      set(integer true)
    endif()
    string(APPEND fields "  double ${name};\n")
    string(APPEND values "    ${value},  // ${name}\n")
    string(APPEND limits "    {\"${name}\", &${struct}::${name}, ${lo}, ${hi}, ${integer}},\n")
  endforeach()
  set(content "// Generated from ${json} by cmake/GenerateFormats.cmake; do not edit.
#pragma once

namespace erp::hw {

struct ${struct} {
${fields}};

inline constexpr ${struct} ${constant} = {
${values}};

struct ${struct}Field {
  const char* name;
  double ${struct}::*member;
  double min, max;
  bool integer;
};

inline constexpr ${struct}Field k${struct}Fields[] = {
${limits}};

}  // namespace erp::hw
")
  file(WRITE "${header}.tmp" "${content}")
  file(COPY_FILE "${header}.tmp" "${header}" ONLY_IF_DIFFERENT)
  file(REMOVE "${header}.tmp")
endfunction()

# Writes a SystemVerilog package of the stage latencies (every "<unit>_latency" parameter of the
# JSON above, as <UNIT>_LATENCY): what the RTL's queues and delay lines must cover. erp cosim
# checks each of these against the RTL's own stages, so a depth derived from them follows the
# pipeline. Usage: erp_generate_latency_package(<json> <package file>)
function(erp_generate_latency_package json package)
  file(READ "${json}" text)
  string(JSON count LENGTH "${text}" parameters)
  math(EXPR last "${count} - 1")
  set(params "")
  foreach(i RANGE ${last})
    string(JSON name MEMBER "${text}" parameters ${i})
    if(name MATCHES "_latency$")
      string(JSON value GET "${text}" parameters ${name} value)
      string(TOUPPER "${name}" upper)
      string(APPEND params "  localparam int ${upper} = ${value};\n")
    endif()
  endforeach()
  cmake_path(GET json FILENAME json_name)
  erp_write_sv_package("${package}" erp_pipeline_pkg constraints/${json_name}
                       "unit uses some of these latencies" "${params}")
endfunction()
