#include "commands/mcap_commands.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <thread>

#include "command.hpp"
#include "mcap/reader.hpp"
#include "missions/missions.hpp"
#include "observer_runtime.hpp"
#include "recording/player.hpp"
#include "recording/recorder_component.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"
#include "runtime/launch/keystore.hpp"
#include "signals.hpp"

namespace gpmppi::tools {

namespace rt = gpmppi::runtime;
using Clock = std::chrono::steady_clock;

namespace {

std::string megabytes(std::uint64_t bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.1f MB", static_cast<double>(bytes) / 1e6);
  return s;
}

}  // namespace

int record(const RecordOptions& o) {
  recording::RecorderComponent::Params p;
  p.output = o.output;
  for (const auto& t : o.topics) p.topics += t + " ";
  p.regex = o.regex;
  p.compression = mcap::compression_names().parse(o.compression);
  p.max_size_mb = o.max_size_mb;
  p.max_duration_s = o.max_duration_s;
  p.ros2_types = o.ros2_types;
  if (const auto errors = p.validate(); !errors.empty()) {
    for (const auto& e : errors) std::cerr << "gpmppi record: " << e << "\n";
    return 2;
  }
  rt::Runtime runtime(observer_options(o.domain, o.transport, "record"));
  rt::Context context{runtime, rt::Mode::kRealtime, "record", ""};
  recording::RecorderComponent rec(context, p);
  rec.start();
  const auto status = rec.status();
  std::fprintf(stderr, "recording %zu topics to %s (Ctrl-C to stop)\n", status.topics.size(),
               o.output.c_str());
  const auto start = Clock::now(), deadline = deadline_after(o.duration);
  std::map<std::string, std::uint64_t> last;
  while (!shutdown_requested(std::chrono::seconds(1)) && Clock::now() < deadline) {
    const auto s = rec.status();
    if (!s.error.empty()) break;
    const double t = std::chrono::duration<double>(Clock::now() - start).count();
    std::fprintf(stderr, "\r%6.0f s  %s  ", t, megabytes(s.file_bytes).c_str());
    for (const auto& ts : s.topics) {
      if (ts.messages == 0) continue;
      std::fprintf(stderr, "%s %lu (%.0f/s)  ", ts.topic.c_str(),
                   static_cast<unsigned long>(ts.messages),
                   static_cast<double>(ts.messages - last[ts.topic]));
      last[ts.topic] = ts.messages;
    }
    std::fflush(stderr);
  }
  rec.stop();
  const auto s = rec.status();
  std::fprintf(stderr, "\n");
  for (const auto& ts : s.topics) {
    std::printf("%-24s %8lu messages  %s\n", ts.topic.c_str(),
                static_cast<unsigned long>(ts.messages), megabytes(ts.bytes).c_str());
  }
  for (const auto& f : s.files) std::printf("wrote %s\n", f.c_str());
  if (!s.error.empty()) {
    std::cerr << "gpmppi record: " << s.error << "\n";
    return 1;
  }
  return 0;
}

int play(const PlayOptions& o) {
  rt::Runtime runtime(observer_options(o.domain, o.transport, "play", rt::kPlayerEnclave));
  recording::Player player(runtime, o.file, o.topics);
  mcap::Reader& reader = player.reader();
  if (!reader.indexed()) {
    std::cerr << "gpmppi play: " << o.file << " has no summary (" << reader.recovery_note()
              << "); playing its complete chunks\n";
  }
  for (const auto& t : player.unknown_topics()) {
    std::cerr << "gpmppi play: " << t << " is not a topic of the stack: skipped\n";
  }
  if (o.lockstep) {
    std::fprintf(stderr, "playing %s in lockstep: waiting for a planner on rt/cmd_vel\n",
                 o.file.c_str());
    const auto ticks = player.play_lockstep(std::chrono::duration<double>(o.lockstep_deadline),
                                            [](std::uint64_t) { return !shutdown_requested({}); });
    std::fprintf(stderr, "played %lu ticks\n", static_cast<unsigned long>(ticks));
    return 0;
  }
  std::unique_ptr<rt::Writer<gpmppi_msgs::msg::Clock>> clock;
  if (o.clock) {
    clock = std::make_unique<rt::Writer<gpmppi_msgs::msg::Clock>>(runtime, rt::topics::kClock);
  }
  const auto& stats = reader.statistics();
  const std::uint64_t first =
      stats.message_start_time + static_cast<std::uint64_t>(o.start_offset * 1e9);
  const std::string count = reader.indexed()
                                ? std::to_string(stats.message_count) + " messages"
                                : std::to_string(stats.chunk_count) + " complete chunks";
  std::fprintf(stderr, "playing %s: %s over %.1f s at %.2fx%s\n", o.file.c_str(), count.c_str(),
               static_cast<double>(stats.message_end_time - stats.message_start_time) / 1e9, o.rate,
               o.paused ? " (paused: Enter publishes one message, r + Enter runs)" : "");
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // discovery
  bool paused = o.paused, stopped = false;
  std::uint64_t published = 0;
  do {
    const auto wall0 = Clock::now();
    const std::uint64_t pass =
        player.play(first, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
          if (o.clock && ch.topic == rt::ros_name(rt::topics::kClock.name)) return false;  // ours
          if (paused) {
            std::string line;
            if (!std::getline(std::cin, line) || line == "r") paused = false;
          } else {
            const auto due = wall0 + std::chrono::nanoseconds(static_cast<std::int64_t>(
                                         static_cast<double>(m.log_time - first) / o.rate));
            if (shutdown_requested(due - std::chrono::steady_clock::now())) {
              stopped = true;
              return false;
            }
          }
          if (clock) {
            clock->publish([&](gpmppi_msgs::msg::Clock& c) {
              rt::to_stamp(static_cast<std::int64_t>(m.log_time), c.stamp());
            });
          }
          return true;
        });
    published += pass;
    if (pass == 0 && !stopped) {
      // A loop over nothing would spin at full speed and never see SIGINT.
      std::cerr << "gpmppi play: nothing to publish (no message of a known topic after "
                << o.start_offset << " s)\n";
      break;
    }
  } while (o.loop && !stopped && !shutdown_requested({}));
  std::fprintf(stderr, "published %lu messages\n", static_cast<unsigned long>(published));
  return 0;
}

int mcap_info(const std::string& file) {
  mcap::Reader r(file);
  if (!r.indexed()) {
    std::printf("%s: no summary (%s); counting its complete chunks\n", file.c_str(),
                r.recovery_note().c_str());
    r.read({}, [](const mcap::Channel&, const mcap::MessageView&) {});
  }
  const auto& s = r.statistics();
  std::map<std::string, std::uint64_t> compressed;
  std::uint64_t packed = 0, unpacked = 0;
  for (const auto& c : r.chunk_indexes()) {
    ++compressed[c.compression.empty() ? "none" : c.compression];
    packed += c.compressed_size;
    unpacked += c.uncompressed_size;
  }
  std::printf("file:      %s (%s)\n", file.c_str(), megabytes(r.file_size()).c_str());
  std::printf("messages:  %lu over %.3f s\n", static_cast<unsigned long>(s.message_count),
              static_cast<double>(s.message_end_time - s.message_start_time) / 1e9);
  std::printf("chunks:    %u", s.chunk_count);
  for (const auto& [name, n] : compressed)
    std::printf(", %lu %s", static_cast<unsigned long>(n), name.c_str());
  if (unpacked > 0)
    std::printf(" (%s of %s)", megabytes(packed).c_str(), megabytes(unpacked).c_str());
  std::printf("\nchannels:\n");
  for (const auto& [id, ch] : r.channels()) {
    const auto n = s.channel_message_counts.count(id) ? s.channel_message_counts.at(id) : 0;
    const auto schema = r.schemas().find(ch.schema_id);
    std::printf("  %-24s %8lu  %s [%s]\n", ch.topic.c_str(), static_cast<unsigned long>(n),
                schema == r.schemas().end() ? "?" : schema->second.name.c_str(),
                ch.message_encoding.c_str());
  }
  return 0;
}

namespace {

const bool kRecord = register_command("", "record", [](CLI::App& app) {
  auto o = std::make_shared<RecordOptions>();
  auto* cmd = app.add_subcommand("record", "record topics to an MCAP file (Foxglove opens it)");
  cmd->add_option("topics", o->topics, "topics to record (/gpmppi/points or rt/gpmppi/points)");
  cmd->add_option("-o,--output", o->output, "the MCAP file");
  cmd->add_flag("--all", o->all, "every topic of the stack (the default without topics)");
  cmd->add_option("--regex", o->regex, "topics whose name matches");
  cmd->add_option("--compression", o->compression, "chunk compression")
      ->check(CLI::IsMember(mcap::compression_names().all()));
  cmd->add_option("--max-size", o->max_size_mb, "start a new file beyond this many MB")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--max-duration", o->max_duration_s, "start a new file after this many s")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--duration", o->duration, "stop after this many seconds (0: on Ctrl-C)");
  cmd->add_flag("!--no-ros2-types", o->ros2_types,
                "leave out the ROS 2 standard types of the topics (PointCloud2, /tf, ...)");
  add_domain_options(cmd, o->domain, o->transport);
  return Command{cmd, [o] {
                   if (o->all) o->topics.clear();
                   return record(*o);
                 }};
});

const bool kPlay = register_command("", "play", [](CLI::App& app) {
  auto o = std::make_shared<PlayOptions>();
  auto* cmd = app.add_subcommand("play", "publish the topics of an MCAP file with their timing");
  cmd->add_option("file", o->file, "the MCAP file")->required()->check(CLI::ExistingFile);
  cmd->add_option("--rate", o->rate, "speed factor")->check(CLI::PositiveNumber);
  cmd->add_flag("--loop", o->loop, "start again at the end");
  cmd->add_option("--start-offset", o->start_offset, "seconds into the recording")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--topics", o->topics, "only these topics (as the file names them)");
  cmd->add_flag("--clock", o->clock, "publish rt/gpmppi/clock from the log times");
  cmd->add_flag("--pause", o->paused, "start paused: Enter publishes one message, r runs");
  cmd->add_flag("--lockstep", o->lockstep,
                "stand in for the sim: Goal, then each tick's Clock, Odometry, PointCloud, "
                "waiting for rt/cmd_vel between ticks");
  add_domain_options(cmd, o->domain, o->transport);
  return Command{cmd, [o] { return play(*o); }};
});

const bool kMcapInfo = register_command("mcap", "info", [](CLI::App& mcap) {
  auto file = std::make_shared<std::string>();
  auto* cmd = mcap.add_subcommand("info", "topics, counts, time range, chunks");
  cmd->add_option("file", *file, "the MCAP file")->required()->check(CLI::ExistingFile);
  return Command{cmd, [file] { return mcap_info(*file); }};
});

// The robot's trajectory is the recording's odometry: the CSV is made from it, not kept beside.
int mcap_export(const std::string& file, std::string output) {
  if (output.empty()) output = std::filesystem::path(file).replace_extension(".csv").string();
  try {
    const Trajectory trajectory = read_trajectory(file);
    if (trajectory.empty()) {
      std::cerr << "gpmppi mcap export: " << file << " holds no /gpmppi/odom\n";
      return 1;
    }
    write_trajectory_csv(trajectory, output);
    std::printf("wrote %s: %zu rows (t,x,y,yaw,v,omega)\n", output.c_str(), trajectory.size());
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "gpmppi mcap export: " << e.what() << "\n";
    return 1;
  }
}

const bool kMcapExport = register_command("mcap", "export", [](CLI::App& mcap) {
  auto file = std::make_shared<std::string>();
  auto output = std::make_shared<std::string>();
  auto* cmd = mcap.add_subcommand(
      "export", "the robot's trajectory (the odometry) as CSV: t, x, y, yaw, v, omega");
  cmd->add_option("file", *file, "the MCAP file")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", *output, "the CSV file (default: the MCAP's name, .csv)");
  return Command{cmd, [file, output] { return mcap_export(*file, *output); }};
});

}  // namespace

}  // namespace gpmppi::tools
