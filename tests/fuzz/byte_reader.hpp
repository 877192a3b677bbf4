#pragma once
// Turns a fuzzer's bytes into structured decisions. Values are taken from
// the front of the input; once it is used up they come from an Rng seeded
// with a digest of every byte, so a short input still decodes to a rich
// case and any change to the input changes the case. Written for hullpoint
// in the spirit of LLVM's FuzzedDataProvider (not derived from its code).

#include "rng.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace hullpoint::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size), rng_(digest(data, size)) {}

  std::size_t remaining() const { return size_ - pos_; }
  bool exhausted() const { return pos_ >= size_; }

  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : static_cast<std::uint8_t>(rng_.next() >> 56); }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | byte();
    return v;
  }
  // Uniform-ish integer in [lo, hi] (inclusive) from as few bytes as the range needs.
  int integer(int lo, int hi) {
    if (hi <= lo) return lo;
    const std::uint32_t span = static_cast<std::uint32_t>(hi - lo) + 1u;
    std::uint32_t v = byte();
    if (span > 256u) v = (v << 8) | byte();
    if (span > 65536u) v = (v << 16) | (static_cast<std::uint32_t>(byte()) << 8) | byte();
    return lo + static_cast<int>(v % span);
  }
  int pick(int n) { return integer(0, n - 1); }
  bool flag() { return (byte() & 1u) != 0; }
  // True with probability about num / 256.
  bool chance(int num) { return byte() < num; }
  // [0, 1] from two bytes: coarse on purpose, the Rng supplies fine detail.
  double unit() { return static_cast<double>((static_cast<unsigned>(byte()) << 8) | byte()) / 65535.0; }
  double real(double lo, double hi) { return lo + (hi - lo) * unit(); }

  // The detail generator: seeded from all bytes, independent of how many
  // the structure has consumed.
  Rng& rng() { return rng_; }

  // What is left, as text (the whole input when nothing was consumed).
  std::string rest() const {
    return pos_ < size_ ? std::string(reinterpret_cast<const char*>(data_) + pos_, size_ - pos_) : std::string();
  }

  // FNV-1a over the bytes and the length.
  static std::uint64_t digest(const std::uint8_t* data, std::size_t size) {
    std::uint64_t h = 0xCBF29CE484222325ULL;
    for (std::size_t k = 0; k < size; ++k) {
      h ^= data[k];
      h *= 0x100000001B3ULL;
    }
    h ^= static_cast<std::uint64_t>(size);
    h *= 0x100000001B3ULL;
    return h;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  Rng rng_;
};

}  // namespace hullpoint::fuzz
