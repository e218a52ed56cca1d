// crc32 against the standard check value and a bitwise (table-free)
// reference written here, so the table cannot carry a shared mistake.

#include "hardware/crc32.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <string_view>
#include <vector>

namespace pab::hardware {
namespace {

// The textbook bit-at-a-time CRC-32 (reflected 0xEDB88320, init and final xor ~0).
std::uint32_t bitwiseCrc32(const std::vector<std::uint8_t>& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::uint8_t byte : bytes) {
    crc ^= byte;
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

std::vector<std::uint8_t> bytesOf(std::string_view text) { return {text.begin(), text.end()}; }

TEST(Crc32, StandardCheckValue) {
  // The check value of the CRC-32/ISO-HDLC catalogue entry (also zlib.crc32).
  EXPECT_EQ(crc32(bytesOf("123456789")), 0xCBF43926u);
  EXPECT_EQ(bitwiseCrc32(bytesOf("123456789")), 0xCBF43926u);
}

TEST(Crc32, EmptySpanIsZero) { EXPECT_EQ(crc32({}), 0u); }

TEST(Crc32, KnownZlibValues) {
  // python3 -c 'import zlib; print(hex(zlib.crc32(b"The quick brown fox jumps over the lazy dog")))'
  EXPECT_EQ(crc32(bytesOf("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
  EXPECT_EQ(crc32(bytesOf("a")), 0xE8B7BE43u);
}

TEST(Crc32, EqualsBitwiseReferenceOnRandomBuffers) {
  std::mt19937 random(20180101);
  std::uniform_int_distribution<int> byte(0, 255);
  for (std::size_t size : {1u, 2u, 3u, 7u, 8u, 63u, 64u, 65u, 1000u, 1500u, 4099u}) {
    for (int trial = 0; trial < 5; ++trial) {
      std::vector<std::uint8_t> buffer(size);
      for (auto& b : buffer) b = static_cast<std::uint8_t>(byte(random));
      EXPECT_EQ(crc32(buffer), bitwiseCrc32(buffer)) << "size " << size;
    }
  }
}

}  // namespace
}  // namespace pab::hardware
