#pragma once
// Counts heap allocations made by this process while enabled (global operator new is replaced in
// AllocationCounter.cpp). Used to prove hot paths allocate nothing in steady state.
#include <cstddef>

namespace oe::test {

void startCountingAllocations();
size_t stopCountingAllocations();  // allocations since start

}  // namespace oe::test
