# Writes a genome image (.dvb) as a C++ byte array: cmake -DINPUT=x.dvb -DOUTPUT=x.cpp -P this.
# Plain CMake, so the build needs neither xxd nor Python.
if(NOT INPUT OR NOT OUTPUT)
  message(FATAL_ERROR "embed_genome.cmake: set INPUT and OUTPUT")
endif()
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" digits)
math(EXPR bytes "${digits} / 2")
if(bytes EQUAL 0)
  message(FATAL_ERROR "embed_genome.cmake: ${INPUT} is empty")
endif()
set(body "")
set(offset 0)
while(offset LESS digits)
  string(SUBSTRING "${hex}" ${offset} 24 chunk) # 12 bytes a line
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1, " chunk "${chunk}")
  string(STRIP "${chunk}" chunk)
  string(APPEND body "    ${chunk}\n")
  math(EXPR offset "${offset} + 24")
endwhile()
get_filename_component(name "${INPUT}" NAME)
file(WRITE "${OUTPUT}.tmp"
"// Generated from ${name} by targets/cortex-m3/embed_genome.cmake: do not edit.
#include \"targets/cortex-m3/probe_scenario.h\"

namespace devo_probe {

alignas(4) const uint8_t genome_image[${bytes}] = {
${body}};
const uint32_t genome_image_size = ${bytes};

} // namespace devo_probe
")
# Only touch the output when it changed, so an unchanged image does not relink.
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
