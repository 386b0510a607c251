// The MCAP writer and reader: round trips in every compression, reads by topic and time, the
// summary's statistics, recovery of the complete chunks of a killed writer's file, and a fuzz test
// (truncations, bit flips): a clear mcap::Error naming the offset, never a crash.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "mcap/reader.hpp"
#include "mcap/writer.hpp"

namespace gpmppi::mcap {
namespace {

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("gpmppi_mcap_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// Message i of channel c: a size and bytes that say which it is.
std::string payload(int c, int i) {
  std::string s(static_cast<std::size_t>(40 + (i * 37 + c * 11) % 300), '\0');
  for (std::size_t k = 0; k < s.size(); ++k) s[k] = static_cast<char>((c * 131 + i * 7 + k) & 0xff);
  return s;
}

struct Recorded {
  std::uint16_t channel;
  std::uint64_t log_time;
  std::string data;
};

// Three topics, 600 messages, chunks of 4 KiB: some 50 chunks.
std::vector<Recorded> write_file(const std::string& path, Compression compression,
                                 bool close = true) {
  WriterOptions o;
  o.compression = compression;
  o.chunk_size = 4096;
  auto* w = new Writer(path, o);
  const std::uint16_t s = w->add_schema("pkg::msg::Thing", "omgidl", "struct Thing { long a; };");
  std::vector<std::uint16_t> channels;
  for (const char* topic : {"/a", "/b", "/c"}) {
    channels.push_back(w->add_channel(s, topic, "cdr", {{"qos", "reliable"}}));
  }
  std::vector<Recorded> out;
  for (int i = 0; i < 600; ++i) {
    const int c = i % 3;
    const std::string data = payload(c, i);
    const std::uint64_t t = 1'000'000'000ull + 10'000'000ull * static_cast<std::uint64_t>(i);
    w->write(channels[static_cast<std::size_t>(c)], static_cast<std::uint32_t>(i), t, t - 5,
             data.data(), data.size());
    out.push_back({channels[static_cast<std::size_t>(c)], t, data});
  }
  if (close) delete w;  // else the caller's process ends without closing (see KilledWriter)
  return out;
}

std::vector<Recorded> read_all(Reader& r, const ReadOptions& o = {}) {
  std::vector<Recorded> got;
  r.read(o, [&](const Channel& ch, const MessageView& m) {
    got.push_back({ch.id, m.log_time, std::string(reinterpret_cast<const char*>(m.data), m.size)});
    EXPECT_EQ(m.publish_time, m.log_time - 5);
  });
  return got;
}

class RoundTrip : public ::testing::TestWithParam<Compression> {};

TEST_P(RoundTrip, EveryMessageComesBackWithItsTimesAndTheSummaryCountsThem) {
  const std::string path = temp_path("roundtrip.mcap");
  const auto written = write_file(path, GetParam());
  Reader r(path);
  ASSERT_TRUE(r.indexed()) << r.recovery_note();
  EXPECT_EQ(r.statistics().message_count, 600u);
  EXPECT_EQ(r.statistics().channel_count, 3u);
  EXPECT_EQ(r.statistics().schema_count, 1u);
  EXPECT_GT(r.statistics().chunk_count, 20u);
  EXPECT_EQ(r.statistics().chunk_count, r.chunk_indexes().size());
  EXPECT_EQ(r.statistics().channel_message_counts.at(2), 200u);
  EXPECT_EQ(r.channels().at(1).metadata.at("qos"), "reliable");
  EXPECT_EQ(r.schemas().at(1).encoding, "omgidl");
  const auto got = read_all(r);
  ASSERT_EQ(got.size(), written.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].channel, written[i].channel) << i;
    EXPECT_EQ(got[i].log_time, written[i].log_time) << i;
    EXPECT_EQ(got[i].data, written[i].data) << i;
  }
  // One topic, a time window: exactly the messages written there.
  ReadOptions o;
  o.topics = {"/b"};
  o.start = written[100].log_time;
  o.end = written[200].log_time;
  const auto window = read_all(r, o);
  std::size_t want = 0;
  for (const auto& w : written) {
    want += w.channel == 2 && w.log_time >= o.start && w.log_time <= o.end;
  }
  EXPECT_EQ(window.size(), want);
  for (const auto& m : window) EXPECT_EQ(m.channel, 2);
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(Mcap, RoundTrip,
                         ::testing::Values(Compression::kZstd, Compression::kLz4,
                                           Compression::kNone));

TEST(Mcap, KilledWriterLeavesItsCompleteChunksReadable) {
  const std::string path = temp_path("killed.mcap");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_file(path, Compression::kZstd, /*close=*/false);
    ::kill(::getpid(), SIGKILL);  // the last chunk is still in memory, no summary
    ::_exit(1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  Reader r(path);
  EXPECT_FALSE(r.indexed());
  EXPECT_NE(r.recovery_note().find("no footer"), std::string::npos) << r.recovery_note();
  const auto got = read_all(r);
  // Every chunk closed before the kill, and nothing else: the same messages as a closed file
  // minus those of its last chunk.
  const std::string closed_path = temp_path("closed.mcap");
  const auto written = write_file(closed_path, Compression::kZstd);
  Reader closed(closed_path);
  std::size_t last = 0;
  closed.read({}, [&](const Channel&, const MessageView& m) {
    last += m.log_time >= closed.chunk_indexes().back().message_start_time;
  });
  ASSERT_GT(got.size(), 500u);
  EXPECT_EQ(got.size(), written.size() - last);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].data, written[i].data) << i;
  EXPECT_EQ(r.statistics().message_count, got.size());
  // Each recovered chunk says how it is compressed and how big it is, as the summary's index
  // would (`gpmppi mcap info` prints them).
  for (std::size_t i = 0; i + 1 < closed.chunk_indexes().size(); ++i) {
    const auto& recovered = r.chunk_indexes().at(i);
    EXPECT_EQ(recovered.compression, "zstd") << i;
    EXPECT_EQ(recovered.compressed_size, closed.chunk_indexes()[i].compressed_size) << i;
    EXPECT_EQ(recovered.uncompressed_size, closed.chunk_indexes()[i].uncompressed_size) << i;
  }
  // The time range comes from the chunks' headers before any read: a player schedules from it.
  Reader fresh(path);
  EXPECT_EQ(fresh.statistics().message_start_time, got.front().log_time);
  EXPECT_GE(fresh.statistics().message_end_time, got.back().log_time);
  EXPECT_FALSE(ends_with_magic(path));
  EXPECT_TRUE(ends_with_magic(closed_path));
  std::filesystem::remove(path);
  std::filesystem::remove(closed_path);
}

TEST(Mcap, AFileBeingWrittenCannotBeOpenedForWritingAgain) {
  const std::string path = temp_path("held.mcap");
  {
    Writer first(path, {});
    try {
      Writer second(path, {});
      ADD_FAILURE() << "a second writer opened " << path;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), path + " is being written by another process");
    }
    first.close();
  }
  Writer again(path, {});  // closed: free again
  again.close();
  std::filesystem::remove(path);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}
void spit(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Opens and reads the whole file: true if it read, false if it gave mcap::Error naming an offset.
bool opens(const std::string& path) {
  try {
    Reader r(path);
    std::size_t n = 0;
    r.read({}, [&](const Channel&, const MessageView& m) { n += m.size; });
    return true;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at offset"), std::string::npos) << e.what();
    return false;
  }
}

TEST(Mcap, ADamagedSummaryFallsBackToScanningTheChunks) {
  const std::string good = temp_path("summary_good.mcap"), bad = temp_path("summary_bad.mcap");
  const auto written = write_file(good, Compression::kZstd);
  std::uint64_t summary_start = 0;
  {
    Reader r(good);
    ASSERT_TRUE(r.indexed());
    summary_start = r.chunk_indexes().back().chunk_start_offset +
                    r.chunk_indexes().back().chunk_length;  // past the last chunk
  }
  std::string bytes = slurp(good);
  const std::size_t flip = bytes.size() - 60;  // in the summary, before the footer
  ASSERT_GT(flip, summary_start);
  bytes[flip] ^= 0x10;
  spit(bad, bytes);
  Reader r(bad);
  EXPECT_FALSE(r.indexed());
  EXPECT_NE(r.recovery_note().find("summary unreadable"), std::string::npos) << r.recovery_note();
  EXPECT_EQ(read_all(r).size(), written.size());
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

TEST(Mcap, TruncatedAndBitFlippedFilesGiveErrorsNamingTheOffset) {
  const std::string good = temp_path("good.mcap"), bad = temp_path("bad.mcap");
  write_file(good, Compression::kZstd);
  const std::string bytes = slurp(good);
  std::mt19937_64 rng(42);
  int errors = 0, read = 0;
  // Truncations: everywhere in the first and last kilobyte, and at random in between.
  std::vector<std::size_t> cuts;
  for (std::size_t n = 0; n < 1024; n += 7) cuts.push_back(n);
  for (std::size_t n = bytes.size() - 1024; n < bytes.size(); n += 5) cuts.push_back(n);
  for (int i = 0; i < 200; ++i) cuts.push_back(rng() % bytes.size());
  for (std::size_t n : cuts) {
    spit(bad, bytes.substr(0, n));
    (opens(bad) ? read : errors) += 1;
  }
  // Bit flips: one to four random bits.
  for (int i = 0; i < 1500; ++i) {
    std::string b = bytes;
    for (std::uint64_t k = 0, flips = 1 + rng() % 4; k < flips; ++k) {
      b[rng() % b.size()] ^= static_cast<char>(1u << (rng() % 8));
    }
    spit(bad, b);
    (opens(bad) ? read : errors) += 1;
  }
  std::printf("fuzz: %d read (recovered or harmless), %d clear errors\n", read, errors);
  EXPECT_GT(errors, 100);
  spit(bad, bytes.substr(0, 5));
  EXPECT_THROW(Reader{bad}, Error);  // not even the magic
  std::filesystem::remove(good);
  std::filesystem::remove(bad);
}

}  // namespace
}  // namespace gpmppi::mcap
