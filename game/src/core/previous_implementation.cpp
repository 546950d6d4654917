// The switch to the previous implementation of the hot paths.
#include "game/core/previous_implementation.h"

#include <atomic>

namespace game {

namespace {
std::atomic<bool> g_previous{false};
}  // namespace

void UsePreviousImplementation(bool on) { g_previous = on; }
bool PreviousImplementation() { return g_previous; }

}  // namespace game
