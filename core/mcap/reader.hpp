#pragma once
// An MCAP reader. An indexed file is opened from its footer and summary alone (schemas, channels,
// statistics, chunk indexes), so that opening costs the same whatever the file's size; messages
// are read chunk by chunk, by time range and topic, each chunk's CRC checked. A file without a
// summary (its writer was killed) is scanned from the start instead, and its complete chunks are
// read. Any malformed byte gives mcap::Error naming its offset, never a crash.

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "mcap/records.hpp"

namespace gpmppi::mcap {

struct ReadOptions {
  std::vector<std::string> topics;  ///< empty: every topic
  std::uint64_t start = 0;          ///< log times in [start, end]
  std::uint64_t end = std::numeric_limits<std::uint64_t>::max();
};

/// True when path ends with the MCAP magic, as a file its writer closed does (a killed writer's
/// does not). Reads only the last 8 bytes.
bool ends_with_magic(const std::string& path);

class Reader {
 public:
  /// Throws std::runtime_error when the file cannot be opened, mcap::Error when it is not MCAP.
  explicit Reader(const std::string& path);
  ~Reader();
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  /// True when the footer and summary were found and their CRC holds.
  bool indexed() const { return indexed_; }
  /// For a file read without its summary: why, and where the scan stopped.
  const std::string& recovery_note() const { return note_; }
  const std::map<std::uint16_t, Schema>& schemas() const { return schemas_; }
  const std::map<std::uint16_t, Channel>& channels() const { return channels_; }
  /// From the summary; for a recovered file, counted by the scan (message counts after read()).
  const Statistics& statistics() const { return stats_; }
  const std::vector<ChunkIndex>& chunk_indexes() const { return chunks_; }
  std::uint64_t file_size() const { return size_; }

  /// Calls handle(channel, message) for every message that passes, in log-time order within each
  /// chunk and chunks by start time.
  void read(const ReadOptions& options,
            const std::function<void(const Channel&, const MessageView&)>& handle);

 private:
  std::string bytes(std::uint64_t offset, std::uint64_t size);
  bool open_indexed();
  void scan();
  void records(const std::string& data, std::uint64_t base, bool in_chunk,
               std::vector<MessageView>* messages);

  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  bool indexed_ = false;
  std::string note_;
  std::map<std::uint16_t, Schema> schemas_;
  std::map<std::uint16_t, Channel> channels_;
  Statistics stats_;
  std::vector<ChunkIndex> chunks_;
  std::string chunk_buffer_, records_buffer_;
};

}  // namespace gpmppi::mcap
