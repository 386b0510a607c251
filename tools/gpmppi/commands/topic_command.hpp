#pragma once
// `gpmppi topic list | echo TOPIC | hz TOPIC` against a running system.

#include <string>

namespace gpmppi::tools {

struct TopicOptions {
  int domain = 0;
  std::string transport = "ros2";
  std::string topic;
  double wait = 2.0;    ///< list: seconds of discovery
  int count = 0;        ///< echo: stop after this many messages; 0 = until SIGINT
  double duration = 0;  ///< echo/hz: stop after this many seconds; 0 = until SIGINT
  int window = 100;     ///< hz: intervals in the moving window
};

int topic_list(const TopicOptions& options);
int topic_echo(const TopicOptions& options);
int topic_hz(const TopicOptions& options);

}  // namespace gpmppi::tools
