#pragma once
// CRC-32 as IEEE 802.3 and zlib compute it (reflected polynomial 0xEDB88320,
// init and final xor 0xFFFFFFFF): the check every wire packet carries, so a
// bridge can verify it with its platform's zlib or Ethernet CRC routine.

#include <cstdint>
#include <span>

namespace pab::hardware {

// CRC-32 of `bytes`; 0 for an empty span, 0xCBF43926 for "123456789".
// Table-driven, allocation-free.
std::uint32_t crc32(std::span<const std::uint8_t> bytes);

}  // namespace pab::hardware
