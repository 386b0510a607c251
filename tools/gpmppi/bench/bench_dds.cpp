#include "bench/bench_dds.hpp"

#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <iostream>
#include <sstream>
#include <tuple>
#include <utility>
#include <vector>

#include "command.hpp"
#include "commands/security_command.hpp"
#include "runtime/component/worker.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/writer.hpp"
#include "signals.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint32_t kEnd = 0xffffffffu;     // seq of the last sample of a run
constexpr std::uint32_t kBurst = 0x80000000u;   // seq bit of throughput samples
constexpr std::uint32_t kWarmUp = 0x40000000u;  // seq bit of samples not measured
constexpr std::uint32_t kHot = 0x20000000u;     // seq bit of back-to-back latency samples
constexpr double kBurstSeconds = 1.0;
constexpr rt::TopicSpec<gpmppi_bench::msg::Blob4K> kTopic4K{"rt/gpmppi_bench/blob4k",
                                                            rt::QosProfile::kStream};
constexpr rt::TopicSpec<gpmppi_bench::msg::Blob64K> kTopic64K{"rt/gpmppi_bench/blob64k",
                                                              rt::QosProfile::kStream};
constexpr rt::TopicSpec<gpmppi_bench::msg::Blob1M> kTopic1M{"rt/gpmppi_bench/blob1m",
                                                            rt::QosProfile::kStream};
constexpr rt::TopicSpec<gpmppi_bench::msg::Blob4M> kTopic4M{"rt/gpmppi_bench/blob4m",
                                                            rt::QosProfile::kStream};

// The reader acknowledges each throughput and back-to-back sample here, so the writer keeps at most
// a window of samples in flight: throughput is what the path sustains, not how fast a writer can
// overwrite a ring, and a back-to-back sample leaves only when the one before it has arrived.
constexpr rt::TopicSpec<gpmppi_msgs::msg::Clock> kAckTopic{"rt/gpmppi_bench/ack",
                                                           rt::QosProfile::kStream};
constexpr std::uint32_t kWindow = 2;

struct Path {
  const char* name;
  bool in_process;
  rt::Transport transport;
  bool data_sharing;
  bool secure = false;  ///< DDS-Security with the stack's governance: data encrypted
};
const Path kPaths[] = {
    {"in-process zero-copy", true, rt::Transport::kLoopback, false},
    {"data-sharing + loans", false, rt::Transport::kLoopback, true},
    {"SHM transport (copies)", false, rt::Transport::kLoopback, false},
    {"UDP loopback", false, rt::Transport::kLoopbackUdp, false},
    // Fast DDS turns data-sharing off for protected topics: across processes the secure path is
    // the shared-memory transport with every sample encrypted (docs/security.md).
    {"secure in-process", true, rt::Transport::kLoopback, false, true},
    {"secure SHM transport (AES-GCM)", false, rt::Transport::kLoopback, true, true},
};
constexpr const char* kBenchEnclave = "/gpmppi/bench";
// The keystore of the secure paths, made by the parent and found by its reader child here.
constexpr const char* kKeystoreVariable = "GPMPPI_BENCH_KEYSTORE";

std::int64_t monotonic_ns() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

struct Result {
  double p50_us = 0;  // paced: one sample every 2 (6) ms
  double p99_us = 0;
  double hot_p50_us = 0;  // back-to-back: each sample sent when the one before it arrived
  double hot_p99_us = 0;
  int received = 0;
  double mb_per_s = 0;
  std::uint64_t burst_samples = 0;
};

// Receives one run: latency samples, then a throughput burst, then the end marker.
std::int64_t sent_ns(std::int32_t sec, std::uint32_t nanosec) {
  return std::int64_t{sec} * 1'000'000'000 + nanosec;
}

// p50 and p99 of xs (sorted in place); zeros when empty.
std::pair<double, double> percentiles(std::vector<double>& xs) {
  if (xs.empty()) return {0.0, 0.0};
  std::sort(xs.begin(), xs.end());
  return {xs[xs.size() / 2], xs[std::min(xs.size() - 1, xs.size() * 99 / 100)]};
}

template <class Blob>
struct Sink {
  std::vector<double> latencies_us;
  std::vector<double> hot_latencies_us;
  std::int64_t burst_first_ns = 0, burst_last_ns = 0;
  std::uint64_t burst_count = 0;
  bool done = false;

  void on(const Blob& b) {
    const std::int64_t now = monotonic_ns();
    if (b.seq() == kEnd) {
      done = true;
    } else if (b.seq() & kWarmUp) {
      // not measured
    } else if (b.seq() & kBurst) {
      if (burst_count++ == 0) burst_first_ns = now;
      burst_last_ns = now;
    } else if (b.seq() & kHot) {
      hot_latencies_us.push_back((now - sent_ns(b.sent_sec(), b.sent_nanosec())) / 1e3);
    } else {
      latencies_us.push_back((now - sent_ns(b.sent_sec(), b.sent_nanosec())) / 1e3);
    }
  }
  Result result() {
    Result r;
    r.received = static_cast<int>(latencies_us.size());
    std::tie(r.p50_us, r.p99_us) = percentiles(latencies_us);
    std::tie(r.hot_p50_us, r.hot_p99_us) = percentiles(hot_latencies_us);
    r.burst_samples = burst_count;
    if (burst_count > 1) {
      const double s = (burst_last_ns - burst_first_ns) / 1e9;
      r.mb_per_s = (burst_count - 1) * double(sizeof(Blob)) / 1e6 / s;
    }
    return r;
  }
};

// Reads until the end marker (or time-out), on the component pattern: listener signals, thread
// takes.
template <class Blob>
Result read_run(rt::Runtime& runtime, const rt::TopicSpec<Blob>& topic,
                std::promise<void>* ready = nullptr) {
  rt::Wakeup wakeup;
  rt::Reader<Blob> reader(runtime, topic, wakeup.waker());
  if (ready != nullptr) ready->set_value();
  rt::Writer<gpmppi_msgs::msg::Clock> ack(runtime, kAckTopic);
  Sink<Blob> sink;
  const auto give_up = Clock::now() + std::chrono::seconds(60);
  while (!sink.done && Clock::now() < give_up) {
    wakeup.wait_for(std::chrono::milliseconds(100));
    reader.take([&](const Blob& b, const rt::SampleMeta&) {
      sink.on(b);
      if ((b.seq() & (kBurst | kHot)) && b.seq() != kEnd) {
        ack.publish([&](gpmppi_msgs::msg::Clock& a) { a.tick(b.seq() & ~(kBurst | kHot)); });
      }
    });
  }
  return sink.result();
}

// One latency sample every 2 ms; the copying paths get 6 ms for payloads of 1 MiB and more, which
// take them about 2 ms to move. The zero-copy paths keep 2 ms at every size, so that their figures
// compare like with like (a longer idle lets the reader's core fall asleep and adds wake-up time).
template <class Blob>
void write_run(rt::Runtime& runtime, rt::Writer<Blob>& writer, int samples, bool copies) {
  rt::Wakeup ack_wakeup;
  rt::Reader<gpmppi_msgs::msg::Clock> acks(runtime, kAckTopic, ack_wakeup.waker());
  acks.wait_for_writers(1, std::chrono::seconds(20));
  const auto gap = copies && sizeof(Blob) >= (1u << 20) ? std::chrono::microseconds(6000)
                                                        : std::chrono::microseconds(2000);
  auto stamp = [](Blob& b, std::uint32_t seq) {
    const std::int64_t now = monotonic_ns();
    b.sent_sec(static_cast<std::int32_t>(now / 1'000'000'000));
    b.sent_nanosec(static_cast<std::uint32_t>(now % 1'000'000'000));
    b.seq(seq);
    b.size(static_cast<std::uint32_t>(sizeof(Blob)));
  };
  // Warm-up: the first samples pay for page faults in fresh pools.
  for (int i = 0; i < 10; ++i) {
    writer.publish([&](Blob& b) { stamp(b, kWarmUp); });
    std::this_thread::sleep_for(gap);
  }
  for (int i = 0; i < samples; ++i) {
    writer.publish([&](Blob& b) { stamp(b, static_cast<std::uint32_t>(i)); });
    std::this_thread::sleep_for(gap);
  }
  // Sends flag|seq while fewer than window samples are unacknowledged, until done(seq).
  auto acked_run = [&](std::uint32_t flag, std::int64_t window, auto&& done) {
    std::int64_t acked = -1;
    auto take_acks = [&] {
      acks.take([&](const gpmppi_msgs::msg::Clock& a, const rt::SampleMeta&) {
        acked = std::max<std::int64_t>(acked, a.tick());
      });
    };
    std::uint32_t seq = 0;
    while (!done(seq)) {
      take_acks();
      if (std::int64_t{seq} - acked > window) {
        ack_wakeup.wait_for(std::chrono::milliseconds(50));
        continue;
      }
      if (writer.publish([&](Blob& b) { stamp(b, flag | seq); })) ++seq;
    }
    // The next run must not count this one's late acknowledgements as its own.
    const auto give_up = Clock::now() + std::chrono::seconds(2);
    while (acked + 1 < std::int64_t{seq} && Clock::now() < give_up) {
      ack_wakeup.wait_for(std::chrono::milliseconds(50));
      take_acks();
    }
  };
  const auto hot_end = Clock::now() + std::chrono::seconds(10);
  acked_run(kHot, 1, [&](std::uint32_t seq) {
    return seq >= static_cast<std::uint32_t>(samples) || Clock::now() > hot_end;
  });
  const auto burst_end = Clock::now() + std::chrono::duration<double>(kBurstSeconds);
  acked_run(kBurst, kWindow, [&](std::uint32_t) { return Clock::now() >= burst_end; });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  writer.publish([&](Blob& b) { stamp(b, kEnd); });
}

rt::RuntimeOptions runtime_options(const Path& path, int domain, const char* who) {
  rt::RuntimeOptions ro;
  ro.domain_id = domain;
  ro.transport = path.transport;
  ro.data_sharing = path.data_sharing;
  ro.name = std::string("gpmppi/bench_") + who;
  if (path.secure) {
    const char* keystore = std::getenv(kKeystoreVariable);
    if (keystore == nullptr) throw std::runtime_error("bench dds: no keystore for a secure path");
    ro.security = {keystore, kBenchEnclave};
  }
  return ro;
}

template <class Blob>
Result run_in_process(const Path& path, const rt::TopicSpec<Blob>& topic, int domain, int samples) {
  rt::Runtime runtime(runtime_options(path, domain, "inproc"));
  rt::Writer<Blob> writer(runtime, topic);
  std::promise<void> ready;
  Result result;
  std::thread reader([&] { result = read_run(runtime, topic, &ready); });
  ready.get_future().wait();
  writer.wait_for_readers(1, std::chrono::seconds(10));
  write_run(runtime, writer, samples, false);
  reader.join();
  return result;
}

template <class Blob>
Result run_cross_process(int path_index, const rt::TopicSpec<Blob>& topic, int domain,
                         int samples) {
  const Path& path = kPaths[path_index];
  int pipe_fd[2];
  if (pipe(pipe_fd) != 0) throw std::runtime_error("pipe failed");
  const pid_t pid = fork();
  if (pid == 0) {
    unblock_shutdown_signals();
    dup2(pipe_fd[1], STDOUT_FILENO);
    close(pipe_fd[0]);
    const std::string role =
        "reader," + std::to_string(path_index) + "," + std::to_string(sizeof(Blob));
    const std::string d = std::to_string(domain);
    execl("/proc/self/exe", "gpmppi", "bench", "dds", "--role", role.c_str(), "--domain", d.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  close(pipe_fd[1]);
  Result result;
  {
    rt::Runtime runtime(runtime_options(path, domain, "writer"));
    rt::Writer<Blob> writer(runtime, topic);
    if (!writer.wait_for_readers(1, std::chrono::seconds(20))) {
      kill(pid, SIGKILL);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(300));
      write_run(runtime, writer, samples, !path.data_sharing || path.secure);
    }
    std::string text;
    char buf[256];
    ssize_t n;
    while ((n = read(pipe_fd[0], buf, sizeof(buf))) > 0)
      text.append(buf, static_cast<std::size_t>(n));
    close(pipe_fd[0]);
    std::istringstream(text) >> result.p50_us >> result.p99_us >> result.hot_p50_us >>
        result.hot_p99_us >> result.received >> result.mb_per_s >> result.burst_samples;
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return result;
}

template <class Blob>
int child_reader(const Path& path, const rt::TopicSpec<Blob>& topic, int domain) {
  rt::Runtime runtime(runtime_options(path, domain, "reader"));
  Result r = read_run<Blob>(runtime, topic);
  std::printf("%.3f %.3f %.3f %.3f %d %.3f %lu\n", r.p50_us, r.p99_us, r.hot_p50_us, r.hot_p99_us,
              r.received, r.mb_per_s, static_cast<unsigned long>(r.burst_samples));
  std::fflush(stdout);
  return 0;
}

template <class F>
void with_size(std::size_t bytes, F&& f) {
  if (bytes == sizeof(gpmppi_bench::msg::Blob4K)) f(kTopic4K);
  if (bytes == sizeof(gpmppi_bench::msg::Blob64K)) f(kTopic64K);
  if (bytes == sizeof(gpmppi_bench::msg::Blob1M)) f(kTopic1M);
  if (bytes == sizeof(gpmppi_bench::msg::Blob4M)) f(kTopic4M);
}

std::string size_name(std::size_t bytes) {
  return bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MiB"
                             : std::to_string(bytes >> 10) + " KiB";
}

}  // namespace

int bench_dds(const BenchDdsOptions& options) {
  if (!options.role.empty()) {
    int path_index = 0;
    std::size_t bytes = 0;
    if (std::sscanf(options.role.c_str(), "reader,%d,%zu", &path_index, &bytes) != 2) return 2;
    int rc = 2;
    with_size(bytes, [&](const auto& topic) {
      rc = child_reader(kPaths[path_index], topic, options.domain);
    });
    return rc;
  }
  const std::size_t sizes[] = {4096, 65536, 1u << 20, 4u << 20};
  std::ostringstream table;
  table << "| path | payload | paced p50 µs | paced p99 µs | received | back-to-back p50 µs | "
           "back-to-back p99 µs | throughput MB/s (samples/s) |\n"
        << "|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::cout << table.str() << std::flush;
  int domain = options.domain;
  const std::filesystem::path keystore =
      std::filesystem::temp_directory_path() / ("gpmppi_bench_keys_" + std::to_string(getpid()));
  try {
    const rt::Grant bench{kBenchEnclave, {"rt/gpmppi_bench/*"}, {"rt/gpmppi_bench/*"}};
    make_keystore(keystore.string(), {bench}, false);
  } catch (const std::exception& e) {
    std::cerr << "bench dds: " << e.what() << "\n";
    return 1;
  }
  setenv(kKeystoreVariable, keystore.c_str(), 1);
  struct RemoveKeystore {
    std::filesystem::path dir;
    ~RemoveKeystore() { std::filesystem::remove_all(dir); }
  } remove_keystore{keystore};
  for (std::size_t p = 0; p < std::size(kPaths); ++p) {
    for (std::size_t bytes : sizes) {
      Result r;
      with_size(bytes, [&](const auto& topic) {
        r = kPaths[p].in_process
                ? run_in_process(kPaths[p], topic, domain, options.samples)
                : run_cross_process(static_cast<int>(p), topic, domain, options.samples);
      });
      char line[256];
      std::snprintf(
          line, sizeof(line), "| %s | %s | %.1f | %.1f | %d/%d | %.1f | %.1f | %.0f (%lu) |\n",
          kPaths[p].name, size_name(bytes).c_str(), r.p50_us, r.p99_us, r.received, options.samples,
          r.hot_p50_us, r.hot_p99_us, r.mb_per_s, static_cast<unsigned long>(r.burst_samples));
      table << line;
      std::cout << line << std::flush;
      if (shutdown_requested(Clock::duration::zero())) return 130;
    }
  }
  if (!options.output.empty()) {
    std::ofstream(options.output) << table.str();
    std::cout << "wrote " << options.output << "\n";
  }
  return 0;
}

namespace {
const bool kBenchDds = register_command("bench", "dds", [](CLI::App& bench) {
  auto o = std::make_shared<BenchDdsOptions>();
  auto* cmd = bench.add_subcommand("dds", "DDS latency and throughput, 4 KiB … 4 MiB");
  cmd->add_option("--samples", o->samples, "latency samples per payload and path");
  cmd->add_option("--domain", o->domain, "DDS domain id")->check(CLI::Range(0, 232));
  cmd->add_option("--output,-o", o->output, "also write the table to this markdown file");
  cmd->add_option("--role", o->role, "")->group("");  // internal: the remote reader
  return Command{cmd, [o] { return bench_dds(*o); }};
});
}  // namespace

}  // namespace gpmppi::tools
