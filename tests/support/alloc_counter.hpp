// Allocation counter for real-time tests: linking the `csef_alloc_counter` CMake target
// replaces every global operator new and delete of the test executable (plain, array,
// nothrow, aligned; [new.delete]) with counting versions, so a test can assert that a call
// allocates nothing. Give such a test an executable of its own (the replacement is global).
//
//   csef::test::AllocationCounter counter;     // starts a counting window
//   controller.step(q);                        // the code under test
//   const long n = counter.allocations();      // operator new calls since the window opened
//   REQUIRE(n == 0);                           // assert after the window: Catch2 allocates
//
// count_allocations(body) runs body and returns both counts made meanwhile.
#pragma once

#include <utility>

namespace csef::test {

/// Calls of the global operator new / delete since program start. Thread-safe (atomic).
long total_allocations() noexcept;
long total_deallocations() noexcept;

struct AllocationCount {
  long allocations = 0;    ///< operator new calls (every form)
  long deallocations = 0;  ///< operator delete calls on a non-null pointer (every form)
};

/// A counting window: the calls made since construction (any thread). Copyable, no heap.
class AllocationCounter {
 public:
  AllocationCounter() noexcept : a0_(total_allocations()), d0_(total_deallocations()) {}
  long allocations() const noexcept { return total_allocations() - a0_; }
  long deallocations() const noexcept { return total_deallocations() - d0_; }
  AllocationCount count() const noexcept { return {allocations(), deallocations()}; }

 private:
  long a0_;
  long d0_;
};

/// Runs body() and returns the operator new/delete calls it made.
template <class Body>
AllocationCount count_allocations(Body&& body) {
  const AllocationCounter counter;
  std::forward<Body>(body)();
  return counter.count();
}

}  // namespace csef::test
