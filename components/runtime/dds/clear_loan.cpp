#include "runtime/dds/clear_loan.hpp"

#include <emmintrin.h>

#include <cstdint>
#include <cstring>

namespace gpmppi::runtime {

void clear_loan(void* memory, std::size_t bytes) {
  // A regular memset of a loan larger than L2 evicts what the write path that follows needs (the
  // 4 MiB case measured 6.5 -> 27 µs one way); streaming stores leave the caches alone.
  constexpr std::size_t kStreamFrom = std::size_t{2} << 20;
  auto* p = static_cast<unsigned char*>(memory);
  if (bytes < kStreamFrom) {
    std::memset(p, 0, bytes);
    return;
  }
  const std::size_t head = (16 - reinterpret_cast<std::uintptr_t>(p) % 16) % 16;
  std::memset(p, 0, head);
  const std::size_t body = (bytes - head) / 16 * 16;
  const __m128i zero = _mm_setzero_si128();
  for (std::size_t i = head; i < head + body; i += 16) {
    _mm_stream_si128(reinterpret_cast<__m128i*>(p + i), zero);
  }
  _mm_sfence();  // the stores must be visible before the sample is handed to DDS
  std::memset(p + head + body, 0, bytes - head - body);
}

}  // namespace gpmppi::runtime
