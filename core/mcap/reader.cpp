#include "mcap/reader.hpp"

#include <fcntl.h>
#include <lz4frame.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace gpmppi::mcap {

namespace {

constexpr std::uint64_t kFooterSize = 1 + 8 + 8 + 8 + 4;
// Bounds what a length field may make us allocate: no record of ours comes near it.
constexpr std::uint64_t kMaxRecord = std::uint64_t{1} << 34;

// A bounds-checked little-endian parser over bytes that start at file offset base.
class Cursor {
 public:
  Cursor(const char* data, std::size_t size, std::uint64_t base)
      : p_(data), size_(size), base_(base) {}
  std::uint64_t offset() const { return base_ + at_; }
  std::size_t left() const { return size_ - at_; }
  void need(std::uint64_t n, const char* what) const {
    if (n > left()) throw Error(std::string("truncated ") + what, offset());
  }
  template <class T>
  T le(const char* what) {
    need(sizeof(T), what);
    T v = 0;
    for (std::size_t i = 0; i < sizeof(T); ++i) {
      v |= static_cast<T>(static_cast<T>(static_cast<unsigned char>(p_[at_ + i])) << (8 * i));
    }
    at_ += sizeof(T);
    return v;
  }
  std::string str(const char* what) {
    const auto n = le<std::uint32_t>(what);
    need(n, what);
    std::string s(p_ + at_, n);
    at_ += n;
    return s;
  }
  const char* take(std::uint64_t n, const char* what) {
    need(n, what);
    const char* q = p_ + at_;
    at_ += n;
    return q;
  }
  // A length-prefixed (uint32 bytes) map or array, as its own cursor.
  Cursor sub(const char* what) {
    const auto n = le<std::uint32_t>(what);
    const std::uint64_t start = offset();
    return Cursor(take(n, what), n, start);
  }
  // MCAP's map<uint16, uint64> (message counts, index offsets by channel).
  std::map<std::uint16_t, std::uint64_t> channel_map(const char* what) {
    std::map<std::uint16_t, std::uint64_t> out;
    Cursor m = sub(what);
    while (m.left() > 0) {
      const auto ch = m.le<std::uint16_t>(what);
      out[ch] = m.le<std::uint64_t>(what);
    }
    return out;
  }

 private:
  const char* p_;
  std::size_t size_, at_ = 0;
  std::uint64_t base_;
};

Schema parse_schema(Cursor c) {
  Schema s;
  s.id = c.le<std::uint16_t>("schema");
  s.name = c.str("schema name");
  s.encoding = c.str("schema encoding");
  s.data = c.str("schema data");
  if (s.id == 0) throw Error("schema id 0", c.offset());
  return s;
}

Channel parse_channel(Cursor c) {
  Channel ch;
  ch.id = c.le<std::uint16_t>("channel");
  ch.schema_id = c.le<std::uint16_t>("channel");
  ch.topic = c.str("channel topic");
  ch.message_encoding = c.str("channel encoding");
  Cursor m = c.sub("channel metadata");
  while (m.left() > 0) {
    std::string k = m.str("metadata key");
    ch.metadata[k] = m.str("metadata value");
  }
  return ch;
}

Statistics parse_statistics(Cursor r) {
  Statistics st;
  st.message_count = r.le<std::uint64_t>("statistics");
  st.schema_count = r.le<std::uint16_t>("statistics");
  st.channel_count = r.le<std::uint32_t>("statistics");
  st.attachment_count = r.le<std::uint32_t>("statistics");
  st.metadata_count = r.le<std::uint32_t>("statistics");
  st.chunk_count = r.le<std::uint32_t>("statistics");
  st.message_start_time = r.le<std::uint64_t>("statistics");
  st.message_end_time = r.le<std::uint64_t>("statistics");
  st.channel_message_counts = r.channel_map("statistics counts");
  return st;
}

ChunkIndex parse_chunk_index(Cursor r) {
  ChunkIndex ci;
  ci.message_start_time = r.le<std::uint64_t>("chunk index");
  ci.message_end_time = r.le<std::uint64_t>("chunk index");
  ci.chunk_start_offset = r.le<std::uint64_t>("chunk index");
  ci.chunk_length = r.le<std::uint64_t>("chunk index");
  ci.message_index_offsets = r.channel_map("chunk index offsets");
  ci.message_index_length = r.le<std::uint64_t>("chunk index");
  ci.compression = r.str("chunk index compression");
  ci.compressed_size = r.le<std::uint64_t>("chunk index");
  ci.uncompressed_size = r.le<std::uint64_t>("chunk index");
  return ci;
}

}  // namespace

bool ends_with_magic(const std::string& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in || in.tellg() < static_cast<std::streamoff>(sizeof kMagic)) return false;
  in.seekg(-static_cast<std::streamoff>(sizeof kMagic), std::ios::end);
  char tail[sizeof kMagic];
  in.read(tail, sizeof tail);
  return in && std::memcmp(tail, kMagic, sizeof kMagic) == 0;
}

Reader::Reader(const std::string& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  const off_t end = ::lseek(fd_, 0, SEEK_END);
  if (end < 0) throw std::runtime_error("cannot size " + path + ": " + std::strerror(errno));
  size_ = static_cast<std::uint64_t>(end);
  try {
    const std::string head = bytes(0, std::min<std::uint64_t>(size_, sizeof kMagic));
    if (head.size() < sizeof kMagic || std::memcmp(head.data(), kMagic, sizeof kMagic) != 0) {
      throw Error(path + ": not an MCAP file (no magic)", 0);
    }
    bool indexed = false;
    try {
      indexed = open_indexed();
    } catch (const Error& e) {
      // One flipped bit in the summary made the whole file unreadable; its chunks may be whole.
      schemas_.clear();
      channels_.clear();
      chunks_.clear();
      stats_ = {};
      note_ = std::string("summary unreadable: ") + e.what();
    }
    if (!indexed) scan();
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

Reader::~Reader() {
  if (fd_ >= 0) ::close(fd_);
}

std::string Reader::bytes(std::uint64_t offset, std::uint64_t size) {
  if (offset > size_ || size > size_ - offset) throw Error(path_ + ": read past the end", offset);
  std::string out(size, '\0');
  std::uint64_t done = 0;
  while (done < size) {
    const ssize_t n =
        ::pread(fd_, out.data() + done, size - done, static_cast<off_t>(offset + done));
    if (n <= 0) throw Error(path_ + ": read failed (" + std::strerror(errno) + ")", offset + done);
    done += static_cast<std::uint64_t>(n);
  }
  return out;
}

bool Reader::open_indexed() {
  if (size_ < 2 * sizeof kMagic + kFooterSize) {
    note_ = "too short for a footer";
    return false;
  }
  const std::uint64_t footer_at = size_ - sizeof kMagic - kFooterSize;
  const std::string tail = bytes(footer_at, kFooterSize + sizeof kMagic);
  if (std::memcmp(tail.data() + kFooterSize, kMagic, sizeof kMagic) != 0 ||
      static_cast<unsigned char>(tail[0]) != kFooter) {
    note_ = "no footer (the writer did not close the file)";
    return false;
  }
  Cursor f(tail.data() + 1, kFooterSize - 1, footer_at + 1);
  if (f.le<std::uint64_t>("footer") != kFooterSize - 9)
    throw Error(path_ + ": bad footer", footer_at);
  const auto summary_start = f.le<std::uint64_t>("footer");
  const auto summary_offset_start = f.le<std::uint64_t>("footer");
  const auto summary_crc = f.le<std::uint32_t>("footer");
  if (summary_start == 0) {
    note_ = "no summary section";
    return false;
  }
  if (summary_start > footer_at ||
      (summary_offset_start != 0 &&
       (summary_offset_start < summary_start || summary_offset_start > footer_at))) {
    throw Error(path_ + ": footer points outside the file", footer_at);
  }
  std::string summary = bytes(summary_start, footer_at - summary_start);
  if (summary_crc != 0) {
    std::uint32_t crc = crc32(0, summary.data(), summary.size());
    crc = crc32(crc, tail.data(), kFooterSize - 4);
    if (crc != summary_crc) throw Error(path_ + ": summary CRC mismatch", summary_start);
  }
  const std::uint64_t end =
      (summary_offset_start != 0 ? summary_offset_start : footer_at) - summary_start;
  Cursor c(summary.data(), end, summary_start);
  while (c.left() > 0) {
    const std::uint64_t at = c.offset();
    const auto op = c.le<std::uint8_t>("record");
    const auto len = c.le<std::uint64_t>("record length");
    Cursor r(c.take(len, "record"), len, at + 9);
    switch (op) {
      case kSchema: {
        Schema s = parse_schema(r);
        schemas_[s.id] = std::move(s);
        break;
      }
      case kChannel: {
        Channel ch = parse_channel(r);
        channels_[ch.id] = std::move(ch);
        break;
      }
      case kStatistics:
        stats_ = parse_statistics(r);
        break;
      case kChunkIndex: {
        ChunkIndex ci = parse_chunk_index(r);
        if (ci.chunk_start_offset > size_ || ci.chunk_length > size_ - ci.chunk_start_offset) {
          throw Error(path_ + ": chunk index points outside the file", at);
        }
        chunks_.push_back(std::move(ci));
        break;
      }
      default:  // other summary records (attachment and metadata indexes): not ours to need
        break;
    }
  }
  std::stable_sort(chunks_.begin(), chunks_.end(), [](const ChunkIndex& a, const ChunkIndex& b) {
    return a.message_start_time < b.message_start_time;
  });
  indexed_ = true;
  return true;
}

void Reader::scan() {
  // Record by record from the header on; a chunk's body is not decompressed here, only sized.
  std::uint64_t at = sizeof kMagic;
  std::string why = "end of file";
  while (at < size_) {
    if (size_ - at < 9) {
      why = "a truncated record header";
      break;
    }
    const std::string head = bytes(at, 9);
    Cursor h(head.data(), 9, at);
    const auto op = h.le<std::uint8_t>("record");
    const auto len = h.le<std::uint64_t>("record length");
    if (len > size_ - at - 9) {
      why = "a truncated record (opcode " + std::to_string(op) + ")";
      break;
    }
    if (op == kFooter || op == kDataEnd) {
      why = "the end of the data section";
      break;
    }
    if (op == kChunk) {
      // The chunk's header up to its records' length, with a compression name of up to 16 bytes.
      const std::string fixed = bytes(at + 9, std::min<std::uint64_t>(len, 8 * 3 + 4 + 4 + 16 + 8));
      Cursor c(fixed.data(), fixed.size(), at + 9);
      ChunkIndex ci;
      ci.message_start_time = c.le<std::uint64_t>("chunk");
      ci.message_end_time = c.le<std::uint64_t>("chunk");
      ci.uncompressed_size = c.le<std::uint64_t>("chunk");
      c.le<std::uint32_t>("chunk crc");
      ci.compression = c.str("chunk compression");
      ci.compressed_size = c.le<std::uint64_t>("chunk records");
      ci.chunk_start_offset = at;
      ci.chunk_length = 9 + len;
      chunks_.push_back(ci);
    } else if (op == kSchema || op == kChannel) {
      if (len > kMaxRecord) throw Error(path_ + ": record too large", at);
      const std::string body = bytes(at + 9, len);
      records(head + body, at, false, nullptr);
    }
    at += 9 + len;
  }
  note_ += "; scanned to offset " + std::to_string(at) + " (" + why + ")";
  // The time range from the chunks' own headers (messages are counted as they are read): a
  // player schedules from the first message's time, and 0 made it wait for decades.
  for (std::size_t i = 0; i < chunks_.size(); ++i) {
    const ChunkIndex& ci = chunks_[i];
    stats_.message_start_time =
        i == 0 ? ci.message_start_time : std::min(stats_.message_start_time, ci.message_start_time);
    stats_.message_end_time = std::max(stats_.message_end_time, ci.message_end_time);
  }
  stats_.chunk_count = static_cast<std::uint32_t>(chunks_.size());
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
}

void Reader::records(const std::string& data, std::uint64_t base, bool in_chunk,
                     std::vector<MessageView>* messages) {
  Cursor c(data.data(), data.size(), base);
  while (c.left() > 0) {
    const std::uint64_t at = c.offset();
    const auto op = c.le<std::uint8_t>("record");
    const auto len = c.le<std::uint64_t>("record length");
    Cursor r(c.take(len, "record"), len, at + 9);
    if (op == kSchema) {
      Schema s = parse_schema(r);
      schemas_.emplace(s.id, std::move(s));
    } else if (op == kChannel) {
      Channel ch = parse_channel(r);
      channels_.emplace(ch.id, std::move(ch));
    } else if (op == kMessage && in_chunk && messages != nullptr) {
      MessageView m;
      m.channel_id = r.le<std::uint16_t>("message");
      m.sequence = r.le<std::uint32_t>("message");
      m.log_time = r.le<std::uint64_t>("message");
      m.publish_time = r.le<std::uint64_t>("message");
      m.size = r.left();
      m.data = reinterpret_cast<const std::byte*>(r.take(m.size, "message"));
      messages->push_back(m);
    }
  }
}

void Reader::read(const ReadOptions& options,
                  const std::function<void(const Channel&, const MessageView&)>& handle) {
  std::vector<MessageView> messages;
  for (const ChunkIndex& ci : chunks_) {
    if (ci.message_end_time < options.start || ci.message_start_time > options.end) continue;
    if (ci.chunk_length > kMaxRecord)
      throw Error(path_ + ": chunk too large", ci.chunk_start_offset);
    chunk_buffer_ = bytes(ci.chunk_start_offset, ci.chunk_length);
    Cursor c(chunk_buffer_.data(), chunk_buffer_.size(), ci.chunk_start_offset);
    if (c.le<std::uint8_t>("chunk") != kChunk) {
      throw Error(path_ + ": no chunk where the index says", ci.chunk_start_offset);
    }
    c.le<std::uint64_t>("chunk length");
    c.le<std::uint64_t>("chunk");
    c.le<std::uint64_t>("chunk");
    const auto uncompressed_size = c.le<std::uint64_t>("chunk");
    const auto crc = c.le<std::uint32_t>("chunk");
    const std::string compression = c.str("chunk compression");
    const auto records_size = c.le<std::uint64_t>("chunk records");
    const std::uint64_t records_at = c.offset();
    const char* compressed = c.take(records_size, "chunk records");
    if (uncompressed_size > kMaxRecord) throw Error(path_ + ": chunk too large", records_at);
    records_buffer_.resize(uncompressed_size);
    if (compression.empty()) {
      if (records_size != uncompressed_size)
        throw Error(path_ + ": chunk sizes differ", records_at);
      std::memcpy(records_buffer_.data(), compressed, records_size);
    } else if (compression == "zstd") {
      const std::size_t n =
          ZSTD_decompress(records_buffer_.data(), records_buffer_.size(), compressed, records_size);
      if (ZSTD_isError(n) || n != uncompressed_size) {
        throw Error(path_ + ": zstd chunk does not decompress", records_at);
      }
    } else if (compression == "lz4") {
      LZ4F_dctx* ctx = nullptr;
      LZ4F_createDecompressionContext(&ctx, LZ4F_VERSION);
      std::size_t out = records_buffer_.size(), in = records_size;
      const std::size_t r =
          LZ4F_decompress(ctx, records_buffer_.data(), &out, compressed, &in, nullptr);
      LZ4F_freeDecompressionContext(ctx);
      if (LZ4F_isError(r) || r != 0 || out != uncompressed_size || in != records_size) {
        throw Error(path_ + ": lz4 chunk does not decompress", records_at);
      }
    } else {
      throw Error(path_ + ": unknown chunk compression '" + compression + "'", records_at);
    }
    if (crc != 0 && crc32(0, records_buffer_.data(), records_buffer_.size()) != crc) {
      throw Error(path_ + ": chunk CRC mismatch", ci.chunk_start_offset);
    }
    messages.clear();
    // Offsets inside a chunk are reported from the chunk's records as the file has them.
    records(records_buffer_, records_at, true, &messages);
    std::stable_sort(
        messages.begin(), messages.end(),
        [](const MessageView& a, const MessageView& b) { return a.log_time < b.log_time; });
    for (const MessageView& m : messages) {
      if (m.log_time < options.start || m.log_time > options.end) continue;
      const auto ch = channels_.find(m.channel_id);
      if (ch == channels_.end()) {
        throw Error(path_ + ": message on unknown channel " + std::to_string(m.channel_id),
                    ci.chunk_start_offset);
      }
      if (!options.topics.empty() && std::find(options.topics.begin(), options.topics.end(),
                                               ch->second.topic) == options.topics.end()) {
        continue;
      }
      if (!indexed_) {
        ++stats_.message_count;
        ++stats_.channel_message_counts[m.channel_id];
      }
      handle(ch->second, m);
    }
  }
}

}  // namespace gpmppi::mcap
