#include "mcap/records.hpp"

#include <zlib.h>

#include <algorithm>

namespace gpmppi::mcap {

const config::EnumNames<Compression>& compression_names() {
  static const config::EnumNames<Compression> names{"compression", {"none", "zstd", "lz4"}};
  return names;
}

const char* compression_field(Compression c) {
  return c == Compression::kNone ? "" : compression_names()(c).c_str();
}

std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size) {
  // zlib takes uInt lengths: feed it in pieces below 4 GiB.
  const auto* p = static_cast<const Bytef*>(data);
  uLong c = crc;
  while (size > 0) {
    const uInt piece = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    c = ::crc32(c, p, piece);
    p += piece;
    size -= piece;
  }
  return static_cast<std::uint32_t>(c);
}

}  // namespace gpmppi::mcap
