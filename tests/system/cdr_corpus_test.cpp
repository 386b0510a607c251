// The CDR corpus of the fault table (docs/measurements.md): while the realtime split stack drives
// the forest, a foreign participant publishes malformed payloads under our type names on each of
// the 7 topics the stack reads or writes (9 kinds each: empty, header only, half, one byte short,
// random, all 0xFF, all 0x7F, twice the size, big-endian). No process may die, and the stack must
// drive again once the garbage stops.
#include <gtest/gtest.h>

#include <cstdio>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <filesystem>
#include <random>
#include <sstream>

#include "forest_stack.hpp"
#include "process.hpp"
#include "runtime/dds/reader.hpp"

namespace gpmppi {
namespace {

namespace fs = std::filesystem;
namespace rt = gpmppi::runtime;
namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using testing::Process;
using namespace std::chrono_literals;

const std::string kGpmppi = GPMPPI_BIN;
constexpr int kDomain = 186;

// A type that serializes whatever bytes it is given, under another type's name.
struct Bytes {
  std::vector<unsigned char> data;
};
class RawType : public dds::TopicDataType {
 public:
  RawType(const std::string& name, std::uint32_t max_size) {
    setName(name.c_str());
    m_typeSize = max_size;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto& b = static_cast<Bytes*>(data)->data;
    if (b.size() > payload->max_size) return false;
    std::memcpy(payload->data, b.data(), b.size());
    payload->length = static_cast<std::uint32_t>(b.size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->data.size()); };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// The 9 payload kinds for a type whose CDR body has `size` bytes.
std::vector<std::pair<std::string, std::vector<unsigned char>>> corpus(std::size_t size,
                                                                       std::mt19937& rng) {
  const std::vector<unsigned char> le = {0x00, 0x01, 0x00, 0x00}, be = {0x00, 0x00, 0x00, 0x00};
  const auto with = [&](const std::vector<unsigned char>& header, std::size_t n, int byte) {
    std::vector<unsigned char> out = header;
    for (std::size_t i = 0; i < n; ++i) {
      out.push_back(static_cast<unsigned char>(byte < 0 ? rng() & 0xff : byte));
    }
    return out;
  };
  return {{"empty", {}},
          {"header only", le},
          {"half", with(le, size / 2, -1)},
          {"one byte short", with(le, size - 1, 0)},
          {"random", with(le, size, -1)},
          {"all 0xFF", with(le, size, 0xff)},
          {"all 0x7F", with(le, size, 0x7f)},
          {"twice the size", with(le, 2 * size, -1)},
          {"big-endian", with(be, size, 0x01)}};
}

struct Target {
  std::string topic;
  std::string type_name;
  std::size_t size;
  rt::QosProfile qos;
};

template <class T>
Target target_of(const rt::TopicSpec<T>& spec) {
  return {std::string(spec.name), rt::make_type_support<T>().get_type_name(), sizeof(T), spec.qos};
}

TEST(CdrCorpus, SevenTopicsNinePayloadKindsCrashNothingAndTheStackDrivesAgain) {
  const fs::path dir = testing::test_dir("gpmppi_cdr_corpus");
  const fs::path file = dir / "corpus.yaml";
  testing::write_forest_stack(file);
  rt::RuntimeOptions o;
  o.domain_id = kDomain;
  o.name = "cdr_corpus_test";
  rt::Runtime foreign(o);
  rt::Reader<geometry_msgs::msg::Twist> cmd(foreign, rt::topics::kCmdVel);
  Clock::time_point last_drive{};
  const auto poll = [&] {
    cmd.take([&](const geometry_msgs::msg::Twist& t, const rt::SampleMeta&) {
      if (t.linear().x() != 0 || t.angular().z() != 0) last_drive = Clock::now();
    });
  };
  const auto driving_since = [&](Clock::time_point since, std::chrono::seconds timeout) {
    return testing::eventually(
        [&] {
          poll();
          return last_drive > since + 1s;  // a second of driving commands after since
        },
        timeout);
  };
  Process launcher({kGpmppi, "launch", file.string(), "--domain", std::to_string(kDomain)},
                   (dir / "launch.log").string());
  ASSERT_TRUE(driving_since(Clock::now(), 60s)) << launcher.log();
  const std::vector<pid_t> children = launcher.children();
  ASSERT_EQ(children.size(), 3u);

  const std::vector<Target> targets = {
      target_of(rt::topics::kPoints),  target_of(rt::topics::kOdom),
      target_of(rt::topics::kGoal),    target_of(rt::topics::kCostmap),
      target_of(rt::topics::kSubgoal), target_of(rt::topics::kCmdVel),
      target_of(rt::topics::kClock)};
  std::mt19937 rng(7);
  std::printf(
      "| topic | payloads | processes | the stack said | drives again in |\n"
      "|---|---:|---|---|---:|\n");
  for (const Target& t : targets) {
    SCOPED_TRACE(t.topic);
    const auto type_size = static_cast<std::uint32_t>(2 * t.size + 64);
    dds::TypeSupport type(new RawType(t.type_name, type_size));
    // The process's participant already has the real type under this name for cmd_vel: a
    // participant of its own keeps the two apart.
    rt::RuntimeOptions ro = o;
    ro.name = "cdr_corpus_writer";
    rt::Runtime raw(ro);
    dds::DataWriter* writer = raw.publisher().create_datawriter(
        &raw.topic(t.topic, type), rt::writer_qos(t.qos, false), nullptr);
    ASSERT_NE(writer, nullptr);
    testing::eventually(
        [&] {
          dds::PublicationMatchedStatus s;
          writer->get_publication_matched_status(s);
          return s.current_count > 0;
        },
        10s);
    const std::size_t log_before = launcher.log().size();
    int sent = 0;
    for (auto& [kind, bytes] : corpus(t.size, rng)) {
      Bytes b{bytes};
      for (int i = 0; i < 10; ++i, ++sent) {
        writer->write(&b);
        std::this_thread::sleep_for(5ms);
        poll();
      }
    }
    raw.publisher().delete_datawriter(writer);
    const auto stopped = Clock::now();
    const bool again = driving_since(stopped, 60s);
    int alive = 0;
    for (pid_t p : launcher.children()) {
      alive += std::find(children.begin(), children.end(), p) != children.end();
    }
    // What the stack said meanwhile: its refusals, and Fast DDS's of payloads too big.
    std::istringstream said(launcher.log().substr(log_before));
    int refused = 0, too_big = 0;
    for (std::string line; std::getline(said, line);) {
      refused += line.find("refused") != std::string::npos;
      too_big += line.find("larger than the history payload") != std::string::npos;
    }
    std::printf("| %s | %d | %s | %d refusals, %d too big | %.1f s |\n", t.topic.c_str(), sent,
                alive == 3 ? "none died" : "one died", refused, too_big,
                std::chrono::duration<double>(Clock::now() - stopped - 1s).count());
    EXPECT_EQ(alive, 3) << "a process died (restarted): " << launcher.log();
    EXPECT_TRUE(again) << "the stack did not drive again: " << launcher.log();
  }
  launcher.signal(SIGINT);
  const int status = launcher.wait(30s);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << launcher.log();
  fs::remove_all(dir);
}

}  // namespace
}  // namespace gpmppi
