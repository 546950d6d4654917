// Visiting every kind of a closed set (a variant of shape or motion kinds) through its codec
// (game/src only): a kind without a codec does not compile.
#pragma once

#include <cstddef>
#include <type_traits>
#include <utility>
#include <variant>

namespace game {

/// f(Codec<Kind>{}) for each Kind of Variant, in its order, until f returns true; whether one
/// did.
template <template <class> class Codec, class Variant, class F, std::size_t... I>
bool AnyKindOf(F&& f, std::index_sequence<I...>) {
  return (f(Codec<std::variant_alternative_t<I, Variant>>{}) || ...);
}
template <template <class> class Codec, class Variant, class F>
bool AnyKindOf(F&& f) {
  return AnyKindOf<Codec, Variant>(std::forward<F>(f),
                                   std::make_index_sequence<std::variant_size_v<Variant>>{});
}

}  // namespace game
