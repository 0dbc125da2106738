// The few C++ runtime hooks a heap-free, exception-free image still references: pure
// virtual calls and the deleting destructors of polymorphic classes. All of them trap.
#include <cstddef>

#include "platform.hpp"

extern "C" [[noreturn]] void __cxa_pure_virtual() { snarc::fw::platform::fault("pure virtual call"); }

// There is no heap: a delete can only come from a virtual destructor and never runs.
void operator delete(void*) noexcept { snarc::fw::platform::fault("operator delete"); }
void operator delete(void*, std::size_t) noexcept { snarc::fw::platform::fault("operator delete"); }
