// Programmer-error checks for the engine and everything built on it.
#pragma once

#include <cstdio>
#include <cstdlib>

/// Checks an invariant that only a programming error can break; define ENGINE_ASSERT before
/// including this header to route failures elsewhere (a test harness, a debugger trap).
#ifndef ENGINE_ASSERT
#define ENGINE_ASSERT(condition)                                                             \
  do {                                                                                       \
    if (!(condition)) {                                                                      \
      std::fprintf(stderr, "%s:%d: assertion failed: %s\n", __FILE__, __LINE__, #condition); \
      std::abort();                                                                          \
    }                                                                                        \
  } while (false)
#endif
