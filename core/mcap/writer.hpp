#pragma once
// An MCAP writer: Header, Schema and Channel records, Messages in compressed chunks (zstd or lz4)
// each followed by its Message Index records, then Data End, the summary (schemas, channels,
// statistics, chunk indexes), Summary Offsets and the Footer, with CRCs throughout. Every chunk
// reaches the file when it is complete, so a writer that is killed leaves its chunks readable.

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "mcap/records.hpp"

namespace gpmppi::mcap {

struct WriterOptions {
  Compression compression = Compression::kZstd;
  std::size_t chunk_size = 4 << 20;  ///< uncompressed bytes at which a chunk is closed
  int zstd_level = 1;                ///< fast: a recorder must keep up with the sensor
  std::string profile;               ///< Header profile ("" for our own message types)
};

class Writer {
 public:
  /// Creates (truncates) path; throws std::runtime_error when it cannot.
  Writer(const std::string& path, const WriterOptions& options);
  ~Writer();  // closes
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  std::uint16_t add_schema(const std::string& name, const std::string& encoding,
                           const std::string& data);
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic,
                            const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);
  void write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
             std::uint64_t publish_time, const void* data, std::size_t size);
  /// Writes the last chunk, the summary and the footer; later calls do nothing.
  void close();

  /// Bytes in the file so far (the open chunk not counted).
  std::uint64_t file_bytes() const { return offset_; }
  /// Uncompressed bytes in the open chunk.
  std::uint64_t pending_bytes() const { return chunk_.size(); }
  const Statistics& statistics() const { return stats_; }
  const std::string& path() const { return path_; }

 private:
  void emit(const std::string& bytes, bool data_section = true);
  void flush_chunk();

  std::string path_;
  WriterOptions options_;
  std::FILE* file_ = nullptr;
  std::uint64_t offset_ = 0;
  std::uint32_t data_crc_ = 0;
  std::vector<Schema> schemas_;
  std::vector<Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunk_indexes_;
  // The open chunk: its records uncompressed, its time range, and per channel (log_time, offset).
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::string compressed_;
};

}  // namespace gpmppi::mcap
