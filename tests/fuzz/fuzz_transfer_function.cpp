// libFuzzer harness: a transfer function from a JSON file, then its table read everywhere.
#include "fuzz_support.h"
#include "reference/error.h"
#include "reference/transfer_function.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = erp::fuzz::write_file("tf.json", data, size);
  try {
    const erp::TransferFunction tf = erp::TransferFunction::from_spec(path);
    float sum = 0;
    for (float v = -0.25f; v <= 1.25f; v += 1.0f / 64) sum += tf.lookup(v).a;
    if (!(sum >= 0)) __builtin_trap();  // opacity is never negative or NaN
  } catch (const erp::InputError&) {
  }
  return 0;
}
