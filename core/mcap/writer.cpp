#include "mcap/writer.hpp"

#include <fcntl.h>
#include <lz4frame.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace gpmppi::mcap {

namespace {

// Little-endian field encoders appending to a record body.
void u8(std::string& b, std::uint8_t v) { b.push_back(static_cast<char>(v)); }
template <class T>
void le(std::string& b, T v) {
  for (std::size_t i = 0; i < sizeof(T); ++i) b.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void str(std::string& b, const std::string& s) {
  le<std::uint32_t>(b, static_cast<std::uint32_t>(s.size()));
  b += s;
}
// MCAP's map<uint16, uint64>, length-prefixed.
void channel_map(std::string& b, const std::map<std::uint16_t, std::uint64_t>& m) {
  std::string entries;
  for (const auto& [channel, n] : m) {
    le<std::uint16_t>(entries, channel);
    le<std::uint64_t>(entries, n);
  }
  str(b, entries);
}
std::string record(Opcode op, const std::string& body) {
  std::string r;
  r.reserve(9 + body.size());
  u8(r, op);
  le<std::uint64_t>(r, body.size());
  r += body;
  return r;
}
std::string schema_record(const Schema& s) {
  std::string b;
  le<std::uint16_t>(b, s.id);
  str(b, s.name);
  str(b, s.encoding);
  str(b, s.data);
  return record(kSchema, b);
}
std::string channel_record(const Channel& c) {
  std::string b, map;
  le<std::uint16_t>(b, c.id);
  le<std::uint16_t>(b, c.schema_id);
  str(b, c.topic);
  str(b, c.message_encoding);
  for (const auto& [k, v] : c.metadata) {
    str(map, k);
    str(map, v);
  }
  str(b, map);
  return record(kChannel, b);
}

}  // namespace

Writer::Writer(const std::string& path, const WriterOptions& options)
    : path_(path), options_(options) {
  // Locked before it is emptied: two recorders on one file wrote it in turn and corrupted it.
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd);
    throw std::runtime_error(path + " is being written by another process");
  }
  struct stat st {};
  const bool regular = ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode);
  if ((regular && ::ftruncate(fd, 0) != 0) || (file_ = ::fdopen(fd, "wb")) == nullptr) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    throw std::runtime_error("cannot create " + path + ": " + why);
  }
  emit(std::string(reinterpret_cast<const char*>(kMagic), sizeof kMagic));
  std::string header;
  str(header, options_.profile);
  str(header, "gpmppi");
  emit(record(kHeader, header));
  std::fflush(file_);
}

Writer::~Writer() {
  try {
    close();
  } catch (...) {  // a destructor must not throw; close() explicitly to see the error
  }
}

void Writer::emit(const std::string& bytes, bool data_section) {
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw std::runtime_error("cannot write " + path_ + ": " + std::strerror(errno));
  }
  if (data_section) data_crc_ = crc32(data_crc_, bytes.data(), bytes.size());
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding,
                                 const std::string& data) {
  Schema s{static_cast<std::uint16_t>(schemas_.size() + 1), name, encoding, data};
  emit(schema_record(s));  // before any chunk that needs it
  schemas_.push_back(s);
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  return s.id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic,
                                  const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  Channel c{static_cast<std::uint16_t>(channels_.size() + 1), schema_id, topic, message_encoding,
            metadata};
  emit(channel_record(c));
  channels_.push_back(c);
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  return c.id;
}

void Writer::write(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                   std::uint64_t publish_time, const void* data, std::size_t size) {
  if (file_ == nullptr) throw std::runtime_error(path_ + " is closed");
  if (chunk_.empty()) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel_id].emplace_back(log_time, chunk_.size());
  u8(chunk_, kMessage);
  le<std::uint64_t>(chunk_, 2 + 4 + 8 + 8 + size);
  le<std::uint16_t>(chunk_, channel_id);
  le<std::uint32_t>(chunk_, sequence);
  le<std::uint64_t>(chunk_, log_time);
  le<std::uint64_t>(chunk_, publish_time);
  chunk_.append(static_cast<const char*>(data), size);
  if (stats_.message_count == 0) stats_.message_start_time = stats_.message_end_time = log_time;
  stats_.message_start_time = std::min(stats_.message_start_time, log_time);
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel_id];
  if (chunk_.size() >= options_.chunk_size) flush_chunk();
}

void Writer::flush_chunk() {
  if (chunk_.empty()) return;
  const std::uint32_t crc = crc32(0, chunk_.data(), chunk_.size());
  const char* records = chunk_.data();
  std::size_t records_size = chunk_.size();
  if (options_.compression == Compression::kZstd) {
    compressed_.resize(ZSTD_compressBound(chunk_.size()));
    const std::size_t n = ZSTD_compress(compressed_.data(), compressed_.size(), chunk_.data(),
                                        chunk_.size(), options_.zstd_level);
    if (ZSTD_isError(n)) throw std::runtime_error(std::string("zstd: ") + ZSTD_getErrorName(n));
    records = compressed_.data();
    records_size = n;
  } else if (options_.compression == Compression::kLz4) {
    compressed_.resize(LZ4F_compressFrameBound(chunk_.size(), nullptr));
    const std::size_t n = LZ4F_compressFrame(compressed_.data(), compressed_.size(), chunk_.data(),
                                             chunk_.size(), nullptr);
    if (LZ4F_isError(n)) throw std::runtime_error(std::string("lz4: ") + LZ4F_getErrorName(n));
    records = compressed_.data();
    records_size = n;
  }
  std::string body;
  body.reserve(8 * 3 + 4 + 8 + 8 + records_size);
  le<std::uint64_t>(body, chunk_start_);
  le<std::uint64_t>(body, chunk_end_);
  le<std::uint64_t>(body, chunk_.size());
  le<std::uint32_t>(body, crc);
  str(body, compression_field(options_.compression));
  le<std::uint64_t>(body, records_size);
  body.append(records, records_size);
  ChunkIndex index;
  index.message_start_time = chunk_start_;
  index.message_end_time = chunk_end_;
  index.chunk_start_offset = offset_;
  index.compression = compression_field(options_.compression);
  index.compressed_size = records_size;
  index.uncompressed_size = chunk_.size();
  emit(record(kChunk, body));
  index.chunk_length = offset_ - index.chunk_start_offset;
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    std::string b, array;
    le<std::uint16_t>(b, channel);
    for (const auto& [t, off] : entries) {
      le<std::uint64_t>(array, t);
      le<std::uint64_t>(array, off);
    }
    str(b, array);
    index.message_index_offsets[channel] = offset_;
    emit(record(kMessageIndex, b));
  }
  index.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(index));
  ++stats_.chunk_count;
  chunk_.clear();
  chunk_index_.clear();
  std::fflush(file_);  // a complete chunk survives a kill
}

void Writer::close() {
  if (file_ == nullptr) return;
  flush_chunk();
  std::string data_end;
  le<std::uint32_t>(data_end, data_crc_);
  emit(record(kDataEnd, data_end), false);

  const std::uint64_t summary_start = offset_;
  std::uint32_t summary_crc = 0;
  auto summary = [&](const std::string& bytes) {
    summary_crc = crc32(summary_crc, bytes.data(), bytes.size());
    emit(bytes, false);
  };
  struct Group {
    Opcode op;
    std::uint64_t start, length;
  };
  std::vector<Group> groups;
  auto group = [&](Opcode op, auto&& write_records) {
    const std::uint64_t start = offset_;
    write_records();
    if (offset_ > start) groups.push_back({op, start, offset_ - start});
  };
  group(kSchema, [&] {
    for (const Schema& s : schemas_) summary(schema_record(s));
  });
  group(kChannel, [&] {
    for (const Channel& c : channels_) summary(channel_record(c));
  });
  group(kStatistics, [&] {
    std::string b;
    le<std::uint64_t>(b, stats_.message_count);
    le<std::uint16_t>(b, stats_.schema_count);
    le<std::uint32_t>(b, stats_.channel_count);
    le<std::uint32_t>(b, stats_.attachment_count);
    le<std::uint32_t>(b, stats_.metadata_count);
    le<std::uint32_t>(b, stats_.chunk_count);
    le<std::uint64_t>(b, stats_.message_start_time);
    le<std::uint64_t>(b, stats_.message_end_time);
    channel_map(b, stats_.channel_message_counts);
    summary(record(kStatistics, b));
  });
  group(kChunkIndex, [&] {
    for (const ChunkIndex& c : chunk_indexes_) {
      std::string b;
      le<std::uint64_t>(b, c.message_start_time);
      le<std::uint64_t>(b, c.message_end_time);
      le<std::uint64_t>(b, c.chunk_start_offset);
      le<std::uint64_t>(b, c.chunk_length);
      channel_map(b, c.message_index_offsets);
      le<std::uint64_t>(b, c.message_index_length);
      str(b, c.compression);
      le<std::uint64_t>(b, c.compressed_size);
      le<std::uint64_t>(b, c.uncompressed_size);
      summary(record(kChunkIndex, b));
    }
  });
  const std::uint64_t summary_offset_start = offset_;
  for (const Group& g : groups) {
    std::string b;
    u8(b, g.op);
    le<std::uint64_t>(b, g.start);
    le<std::uint64_t>(b, g.length);
    summary(record(kSummaryOffset, b));
  }
  // The footer's CRC covers the summary through the footer's own summary_offset_start field.
  std::string footer;
  u8(footer, kFooter);
  le<std::uint64_t>(footer, 8 + 8 + 4);
  le<std::uint64_t>(footer, summary_start);
  le<std::uint64_t>(footer, summary_offset_start);
  summary_crc = crc32(summary_crc, footer.data(), footer.size());
  le<std::uint32_t>(footer, summary_crc);
  emit(footer, false);
  emit(std::string(reinterpret_cast<const char*>(kMagic), sizeof kMagic), false);
  const bool ok = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok) throw std::runtime_error("cannot close " + path_ + ": " + std::strerror(errno));
}

}  // namespace gpmppi::mcap
