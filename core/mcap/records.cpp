#include "mcap/records.hpp"

#include <zlib.h>

#include <algorithm>

namespace gpmppi::mcap {

Compression parse_compression(const std::string& name) {
  if (name == "none") return Compression::kNone;
  if (name == "zstd") return Compression::kZstd;
  if (name == "lz4") return Compression::kLz4;
  throw std::invalid_argument("compression (" + name + ") must be zstd, lz4 or none");
}

const char* compression_field(Compression c) {
  switch (c) {
    case Compression::kZstd:
      return "zstd";
    case Compression::kLz4:
      return "lz4";
    case Compression::kNone:
      break;
  }
  return "";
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
