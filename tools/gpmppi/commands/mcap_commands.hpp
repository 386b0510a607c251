#pragma once
// `gpmppi record`, `gpmppi play`, `gpmppi mcap info` and `mcap export`: topics to an MCAP file
// and back.

#include <string>
#include <vector>

namespace gpmppi::tools {

struct RecordOptions {
  int domain = 0;
  std::string transport = "ros2";
  std::string output = "recording.mcap";
  std::vector<std::string> topics;  ///< empty with all false and regex empty: every topic
  bool all = false;
  std::string regex;
  std::string compression = "zstd";
  double max_size_mb = 0, max_duration_s = 0;
  double duration = 0;     ///< stop after this many seconds; 0 = on SIGINT/SIGTERM
  bool ros2_types = true;  ///< also the ROS 2 standard views (docs/ros2.md, Recordings)
};

struct PlayOptions {
  int domain = 0;
  std::string transport = "ros2";
  std::string file;
  double rate = 1.0;
  bool loop = false;
  double start_offset = 0;          ///< seconds into the recording
  std::vector<std::string> topics;  ///< empty: every topic the file has and the stack knows
  bool clock = false;               ///< publish rt/gpmppi/clock from the recording's log time
  bool paused = false;              ///< start paused: Enter steps one message, "r" + Enter runs
  bool lockstep = false;            ///< stand in for the sim: a tick per rt/cmd_vel answer
  double lockstep_deadline = 10;    ///< seconds to wait for an answer
};

int record(const RecordOptions& options);
/// `gpmppi mcap info FILE`: the summary, or what a scan of an unclosed file finds.
int mcap_info(const std::string& file);
int play(const PlayOptions& options);

}  // namespace gpmppi::tools
