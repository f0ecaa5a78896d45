#pragma once
// Whether this test binary runs under AddressSanitizer: heavy real-data tests skip there (the CI's
// ASan suite runs 10-50x slower), saying so.
namespace ms::test {

constexpr bool underAddressSanitizer() {
#if defined(__SANITIZE_ADDRESS__)
  return true;
#else
  return false;
#endif
}

}  // namespace ms::test
