#pragma once
// The records of the MCAP format (mcap.dev/spec) that the writer and reader share.

#include <cstddef>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>

#include "config/enum_names.hpp"

namespace gpmppi::mcap {

inline constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

enum class Compression { kNone, kZstd, kLz4 };
/// "none", "zstd", "lz4": a recorder's `compression` parameter.
const config::EnumNames<Compression>& compression_names();
/// The chunk's compression field: "" for none, else the name.
const char* compression_field(Compression c);

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};

struct Channel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct Statistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

struct ChunkIndex {
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::uint64_t chunk_start_offset = 0, chunk_length = 0;
  std::map<std::uint16_t, std::uint64_t> message_index_offsets;
  std::uint64_t message_index_length = 0;
  std::string compression;
  std::uint64_t compressed_size = 0, uncompressed_size = 0;
};

/// A message as the reader hands it out: data points into the reader's buffer until the callback
/// returns.
struct MessageView {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  const std::byte* data = nullptr;
  std::size_t size = 0;
};

/// A malformed or unreadable file; what() names the file and the byte offset.
class Error : public std::runtime_error {
 public:
  Error(const std::string& what, std::uint64_t offset)
      : std::runtime_error(what + " at offset " + std::to_string(offset)), offset_(offset) {}
  std::uint64_t offset() const { return offset_; }

 private:
  std::uint64_t offset_;
};

/// CRC-32 (ISO-HDLC, as zlib), continuing from crc.
std::uint32_t crc32(std::uint32_t crc, const void* data, std::size_t size);

}  // namespace gpmppi::mcap
