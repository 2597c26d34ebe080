// libFuzzer harness: constraints/formats.json and constraints/pipeline.json as `--constraints`
// reads them; every input goes to both parsers.
#include <string>

#include "host/constraints.h"
#include "reference/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    erp::host::parse_formats(text, "formats.json");
  } catch (const erp::InputError&) {
  }
  try {
    erp::host::parse_pipeline(text, "pipeline.json");
  } catch (const erp::InputError&) {
  }
  return 0;
}
