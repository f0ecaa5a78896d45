// libFuzzer target body for one reader; CMake compiles it once per target with
// MS_FUZZ_READER set to a ms::fuzz::Reader enumerator (see fuzz_readers.h for the contract).
#include <cstdio>

#include "tests/fuzz/fuzz_readers.h"

#ifndef MS_FUZZ_READER
#error "MS_FUZZ_READER must name a ms::fuzz::Reader enumerator"
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  constexpr const char* kSourceName = "fuzz-input";
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  const ms::fuzz::Outcome outcome = ms::fuzz::readInput(ms::fuzz::Reader::MS_FUZZ_READER, bytes, kSourceName);
  if (!outcome.violation.empty()) {
    std::fprintf(stderr, "broken reader guarantee: %s\n", outcome.violation.c_str());
    __builtin_trap();
  }
  for (const std::string& message : outcome.errorMessages) {
    if (message.find(kSourceName) == std::string::npos) {
      std::fprintf(stderr, "error message does not name the input: '%s'\n", message.c_str());
      __builtin_trap();
    }
  }
  return 0;
}
