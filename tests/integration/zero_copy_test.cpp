// Zero-copy, proven: in one process the reader's sample is the writer's loan; across processes it
// lies in the writer's data-sharing segment and nothing is serialized on either side.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "process.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"

extern char** environ;

namespace gpmppi::runtime {
namespace {

using gpmppi_msgs::msg::PointCloud;
constexpr int kClouds = 20;

RuntimeOptions options(int domain, bool data_sharing) {
  RuntimeOptions o;
  o.domain_id = domain;
  o.data_sharing = data_sharing;
  o.name = "zero_copy_test";
  return o;
}

void fill(PointCloud& c, std::uint32_t seq) {
  c.seq(seq);
  c.count(3);
  for (std::uint32_t i = 0; i < 3; ++i) c.points()[i].x(static_cast<float>(seq * 10 + i));
}

TEST(ZeroCopy, InProcessReaderSeesTheWritersLoan) {
  Runtime runtime(options(101, false));
  Wakeup waker;
  Reader<PointCloud> reader(runtime, topics::kPoints, waker.waker());
  Writer<PointCloud> writer(runtime, topics::kPoints);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  const auto before = serialization_counts();
  int same_address = 0;
  for (std::uint32_t seq = 0; seq < kClouds; ++seq) {
    ASSERT_TRUE(writer.publish([&](PointCloud& c) { fill(c, seq); }));
    const void* loan = writer.last_loan();
    int got = 0;
    for (int tries = 0; got == 0 && tries < 50; ++tries) {
      got = reader.take([&](const PointCloud& c, const SampleMeta&) {
        EXPECT_EQ(c.seq(), seq);
        EXPECT_EQ(c.points()[2].x(), static_cast<float>(seq * 10 + 2));
        same_address += static_cast<const void*>(&c) == loan;
      });
      if (got == 0) waker.wait_for(std::chrono::milliseconds(200));
    }
    ASSERT_EQ(got, 1);
  }
  EXPECT_EQ(same_address, kClouds);
  const auto after = serialization_counts();
  EXPECT_EQ(after.serialized, before.serialized);
  EXPECT_EQ(after.deserialized, before.deserialized);
}

TEST(ZeroCopy, ARefusedLoanStillPublishesACopy) {
  Runtime runtime(options(109, false));
  Wakeup waker;
  Reader<PointCloud> reader(runtime, topics::kPoints, waker.waker());
  Writer<PointCloud> writer(runtime, topics::kPoints);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  // Hold loans until Fast DDS refuses one: its pool is bounded.
  std::vector<void*> held;
  for (void* m = nullptr; held.size() < 10000; held.push_back(m)) {
    if (writer.dds().loan_sample(m) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
  }
  ASSERT_LT(held.size(), 10000u) << "the loan pool did not run out";
  ::testing::internal::CaptureStderr();
  EXPECT_TRUE(writer.publish([&](PointCloud& c) { fill(c, 7); }));
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(writer.refused_loans(), 1u);
  EXPECT_NE(err.find("writer rt/gpmppi/points: loan refused"), std::string::npos) << err;
  int got = 0;
  for (int tries = 0; got == 0 && tries < 50; ++tries) {
    got = reader.take([&](const PointCloud& c, const SampleMeta&) {
      EXPECT_EQ(c.seq(), 7u);
      EXPECT_EQ(c.points()[2].x(), 72.0f);
    });
    if (got == 0) waker.wait_for(std::chrono::milliseconds(200));
  }
  EXPECT_EQ(got, 1);
  for (void* m : held) writer.dds().discard_loan(m);
}

// Split realtime runs saw Fast DDS 2.9 refuse every loan of the sim's odometry writer, and every
// copy too (a copy needs a slot of the same data-sharing pool): the robot never moved. A writer
// whose pool is stuck is made again; here the pool is emptied by holding its loans.
TEST(ZeroCopy, AWriterWhosePoolIsStuckIsMadeAgain) {
  Runtime runtime(options(119, true));
  Wakeup waker;
  Reader<PointCloud> reader(runtime, topics::kPoints, waker.waker());
  Writer<PointCloud> writer(runtime, topics::kPoints);
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  eprosima::fastdds::dds::DataWriter* stuck = &writer.dds();
  std::vector<void*> held;
  for (void* m = nullptr; held.size() < 10000; held.push_back(m)) {
    if (stuck->loan_sample(m) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
  }
  ASSERT_LT(held.size(), 10000u) << "the loan pool did not run out";
  ::testing::internal::CaptureStderr();
  int published = 0;
  for (int i = 0; i < 10 && published == 0; ++i) {
    published += writer.publish([&](PointCloud& c) { fill(c, 9); });
  }
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(published, 1) << err;
  EXPECT_EQ(writer.remade(), 1u) << err;
  EXPECT_NE(err.find("writer rt/gpmppi/points: its pool was stuck"), std::string::npos) << err;
  ASSERT_TRUE(writer.wait_for_readers(1, std::chrono::seconds(10)));
  int got = 0;
  for (int tries = 0; got == 0 && tries < 50; ++tries) {
    if (tries > 0 && writer.publish([&](PointCloud& c) { fill(c, 9); })) ++published;
    got = reader.take([&](const PointCloud& c, const SampleMeta&) { EXPECT_EQ(c.seq(), 9u); });
    if (got == 0) waker.wait_for(std::chrono::milliseconds(100));
  }
  EXPECT_GE(got, 1);
  for (void* m : held) stuck->discard_loan(m);
}

// The mapping of /proc/self/maps that contains address, or "".
std::string mapping_of(const void* address) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  while (std::getline(maps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    if (std::sscanf(line.c_str(), "%lx-%lx", &lo, &hi) == 2 && a >= lo && a < hi) {
      const auto slash = line.find('/');
      return slash == std::string::npos ? "" : line.substr(slash);
    }
  }
  return "";
}

int writer_child(int domain) {
  Runtime runtime(options(domain, true));
  Writer<PointCloud> writer(runtime, topics::kPoints);
  if (!writer.wait_for_readers(1, std::chrono::seconds(20))) return 3;
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  for (std::uint32_t seq = 0; seq < kClouds; ++seq) {
    writer.publish([&](PointCloud& c) { fill(c, seq); });
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  // Stay until the reader is done, so that the segment stays mapped.
  for (int i = 0; i < 500 && writer.matched_readers() > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::printf("serialized %lu\n", static_cast<unsigned long>(serialization_counts().serialized));
  return 0;
}

TEST(ZeroCopy, AcrossProcessesTheSampleLiesInTheWritersSegment) {
  constexpr int kDomain = 102;
  int out[2];
  ASSERT_EQ(pipe(out), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::string domain = std::to_string(kDomain);
  char arg0[] = "zero_copy_test";
  char arg1[] = "--writer-child";
  char* argv[] = {arg0, arg1, domain.data(), nullptr};
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv, environ), 0);
  close(out[1]);

  const auto before = serialization_counts();
  int in_segment = 0, received = 0;
  {
    Runtime runtime(options(kDomain, true));
    Wakeup waker;
    Reader<PointCloud> reader(runtime, topics::kPoints, waker.waker());
    for (int i = 0; i < 1500 && received < kClouds; ++i) {
      reader.take([&](const PointCloud& c, const SampleMeta& meta) {
        EXPECT_EQ(c.points()[1].x(), static_cast<float>(c.seq() * 10 + 1));
        std::ostringstream segment;
        segment << "/dev/shm/fast_datasharing_" << meta.writer.guidPrefix << "_"
                << meta.writer.entityId;
        const std::string mapping = mapping_of(&c);
        EXPECT_EQ(mapping, segment.str());
        in_segment += mapping == segment.str();
        ++received;
      });
      if (received < kClouds) waker.wait_for(std::chrono::milliseconds(200));
    }
  }
  const auto after = serialization_counts();
  std::string text;
  char buf[128];
  ssize_t n;
  while ((n = read(out[0], buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status;

  EXPECT_EQ(received, kClouds);
  EXPECT_EQ(in_segment, received);
  EXPECT_EQ(after.deserialized, before.deserialized);
  EXPECT_EQ(text, "serialized 0\n");
}

// Publishes Twists numbered 1, 2, ... (in linear.x) every 10 ms through data-sharing until the
// reader has gone (at most 60 s), so that it still sends however long a loaded machine makes the
// test take.
int command_child(int domain) {
  Runtime runtime(options(domain, true));
  Writer<geometry_msgs::msg::Twist> writer(runtime, topics::kCmdVel);
  if (!writer.wait_for_readers(1, std::chrono::seconds(20))) return 3;
  for (int i = 1; i <= 6000 && writer.matched_readers() > 0; ++i) {
    writer.publish([&](geometry_msgs::msg::Twist& t) { t.linear().x(i); });
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}

// Two writers on one topic, as when a second publisher (teleop, a stranger, a restarted process)
// joins: the reader's keep-last history drops samples that arrive older than the newest it holds,
// and Fast DDS 2.9 lost a cache each time. With a bounded pool the reader soon refused the
// data-sharing writer's next sample, and its listener thread then read that sample again forever:
// nothing more arrived, a core spun, and deleting the reader hung.
TEST(ZeroCopy, AReaderOfTwoWritersOutOfStepGoesOnReceivingTheSharedOne) {
  constexpr int kDomain = 146;
  gpmppi::testing::Process child(
      {"/proc/self/exe", "--command-child", std::to_string(kDomain)},
      (gpmppi::testing::test_dir("gpmppi_zero_copy") / "command_child.log").string());
  ASSERT_GT(child.pid(), 0);
  double at_flood_end = 0, last = 0;
  {
    Runtime runtime(options(kDomain, true));
    Wakeup waker;
    Reader<geometry_msgs::msg::Twist> reader(runtime, topics::kCmdVel, waker.waker());
    const auto newest = [&](double& into) {
      reader.take([&](const geometry_msgs::msg::Twist& t, const SampleMeta&) {
        into = std::max(into, t.linear().x());
      });
    };
    RuntimeOptions second = options(kDomain, false);
    second.name = "zero_copy_test_second";
    Runtime other(second);
    Writer<geometry_msgs::msg::Twist> flood(other, topics::kCmdVel);
    for (int i = 0; i < 2000 && at_flood_end == 0; ++i) {
      newest(at_flood_end);
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GT(at_flood_end, 0) << "the data-sharing writer's samples never arrived";
    // 2 s of the second writer at 500 Hz (x = -1) beside the first's 100 Hz.
    for (int i = 0; i < 1000; ++i) {
      flood.publish([](geometry_msgs::msg::Twist& t) { t.linear().x(-1); });
      if (i % 16 == 0) newest(at_flood_end);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (std::chrono::steady_clock::now() < until) {
      newest(last);
      waker.wait_for(std::chrono::milliseconds(30));
    }
    if (last < at_flood_end + 40) {
      // Deleting the reader would hang on its spinning listener thread: fail here.
      ADD_FAILURE() << "the shared writer's samples stopped: up to " << at_flood_end
                    << " by the flood's end, up to " << last
                    << " in the second after it (0: none; it sends 100 a second)";
      child.signal(SIGKILL);
      std::fflush(stdout);
      std::_Exit(1);
    }
  }
  const int status = child.wait();
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << status << child.log();
}

}  // namespace
}  // namespace gpmppi::runtime

int main(int argc, char** argv) {
  if (argc == 3 && std::string(argv[1]) == "--writer-child") {
    return gpmppi::runtime::writer_child(std::stoi(argv[2]));
  }
  if (argc == 3 && std::string(argv[1]) == "--command-child") {
    return gpmppi::runtime::command_child(std::stoi(argv[2]));
  }
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
