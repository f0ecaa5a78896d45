#pragma once
// Measures the largest single heap allocation made while a function runs (global operator new is
// replaced in allocation_probe.cpp for this test executable only).
#include <cstddef>
#include <functional>

namespace ms::test {

std::size_t largestAllocationDuring(const std::function<void()>& action);

}  // namespace ms::test
