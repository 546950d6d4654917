// The one source of randomness: a seeded engine passed in explicitly. Distributions are
// written here, not taken from <random>, whose distributions differ between standard
// libraries; std::mt19937_64's output sequence is fixed by the C++ standard.
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>

namespace game {

/// A seeded random engine with portable uniform draws.
class Random {
 public:
  explicit Random(std::uint64_t seed) : m_engine(seed) {}

  /// 64 random bits: one draw.
  std::uint64_t Bits() { return m_engine(); }

  /// A double uniform in [0, 1), from the top 53 bits of one draw.
  double Uniform01() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }

  /// A double uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  /// A standard normal draw (Marsaglia's polar method: a point uniform in the unit disc gives
  /// two normals; the second is kept for the next call).
  double Gaussian() {
    if (m_spare) {
      const double spare = *m_spare;
      m_spare.reset();
      return spare;
    }
    double u, v, s;
    do {
      u = 2.0 * Uniform01() - 1.0;
      v = 2.0 * Uniform01() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double scale = std::sqrt(-2.0 * std::log(s) / s);
    m_spare = v * scale;
    return u * scale;
  }

  /// An integer uniform in [0, n), n > 0, without modulo bias (rejection sampling).
  std::uint64_t Below(std::uint64_t n) { return Below(Bounded(n)); }

  /// Below(n) for an n drawn from many times: the same draws and values without Below's two
  /// divisions per call. The bound is worked out once and the remainder by direct computation
  /// (D. Lemire, O. Kaser and N. Kurz, "Faster remainder by direct computation", Software:
  /// Practice and Experience 49, 2019): with M = ceil(2^128 / n), x mod n is the top 64 bits of
  /// ((M x) mod 2^128) n.
  class Bounded {
   public:
    explicit Bounded(std::uint64_t n)
        : m_n(n), m_limit(UINT64_MAX - UINT64_MAX % n), m_magic(~U128{0} / n + 1) {}
    std::uint64_t Limit() const { return m_limit; }
    std::uint64_t Remainder(std::uint64_t x) const {
      const U128 low = m_magic * x;
      const U128 bottom = (static_cast<U128>(static_cast<std::uint64_t>(low)) * m_n) >> 64;
      const U128 top = (low >> 64) * m_n;
      return static_cast<std::uint64_t>((bottom + top) >> 64);
    }

   private:
    __extension__ using U128 = unsigned __int128;
    std::uint64_t m_n, m_limit;
    U128 m_magic;
  };

  /// Below(bounded's n).
  std::uint64_t Below(const Bounded& bounded) {
    std::uint64_t draw;
    do {
      draw = m_engine();
    } while (draw >= bounded.Limit());
    return bounded.Remainder(draw);
  }

 private:
  std::mt19937_64 m_engine;
  std::optional<double> m_spare;
};

}  // namespace game
