#include "model_description/guid.hpp"

#include <array>
#include <cstdint>

namespace gp::md {
namespace {

// unsigned __int128 is a GCC/Clang extension; __extension__ keeps -Wpedantic quiet.
__extension__ typedef unsigned __int128 Uint128;

constexpr Uint128 make128(std::uint64_t hi, std::uint64_t lo) {
  return (static_cast<Uint128>(hi) << 64) | lo;
}

// FNV-1a 128-bit parameters (offset basis and prime 2^88 + 2^8 + 0x3b).
constexpr Uint128 kOffsetBasis = make128(0x6c62272e07bb0142ULL, 0x62b821756295c58dULL);
constexpr Uint128 kPrime = make128(0x0000000001000000ULL, 0x000000000000013bULL);

}  // namespace

std::string fnv1a128Guid(std::string_view text) {
  Uint128 hash = kOffsetBasis;
  for (const char c : text) {
    hash ^= static_cast<unsigned char>(c);
    hash *= kPrime;
  }
  constexpr std::array<char, 16> hex = {'0', '1', '2', '3', '4', '5', '6', '7',
                                        '8', '9', 'a', 'b', 'c', 'd', 'e', 'f'};
  std::string digits(32, '0');
  for (int i = 31; i >= 0; --i) {
    digits[static_cast<std::size_t>(i)] = hex[static_cast<std::size_t>(hash & 0xF)];
    hash >>= 4;
  }
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&.
  std::string guid = "{";
  guid.append(digits, 0, 8).append("-").append(digits, 8, 4).append("-");
  guid.append(digits, 12, 4).append("-").append(digits, 16, 4).append("-");
  guid.append(digits, 20, 12).append("}");
  return guid;
}

}  // namespace gp::md
