// Counts the heap allocations made by the calling thread while counting is on. Linking
// pneuma_alloc_counter replaces the global operator new of the test executable.
#pragma once

namespace pneuma::testing {

void count_allocations(bool on);
long allocations();  ///< made by this thread since the last count_allocations(true)

}  // namespace pneuma::testing
