// The switch to the reference hot paths.
#include "game/reference_paths.h"

#include <atomic>

namespace game {

namespace {
std::atomic<bool> g_reference{false};
}  // namespace

void UseReferencePaths(bool on) { g_reference = on; }
bool ReferencePaths() { return g_reference; }

}  // namespace game
