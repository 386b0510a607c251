#pragma once
// Records topics to MCAP, each message once, serialized as CDR with its encapsulation header:
// log time = receive time, publish time = the message's stamp, the QoS profile in each channel's
// metadata. A topic with a ROS 2 standard type that holds it is recorded as that type (ros2msg
// schema): the cloud as a PointCloud2 with its sensor pose on /tf, the costmap as an
// OccupancyGrid; the others in their own (omgidl schema). Beside them, what Foxglove's 3D panel
// draws with, unless ros2_types is off: the base's frame on /tf and the guidance's markers
// (docs/ros2.md, Recordings). In a composed launch it takes loans like any reader, so recording
// costs no copy before the serialization. Splits by size or duration.

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "mcap/records.hpp"
#include "runtime/component/component.hpp"
#include "runtime/component/params.hpp"
#include "runtime/component/worker_component.hpp"

namespace gpmppi::recording {

class RecorderComponent : public runtime::WorkerComponent {
 public:
  struct Params {
    std::string output = "out/recording.mcap";
    std::string topics;  ///< space-separated topic names (/gpmppi/points or rt/gpmppi/points)
    std::string regex;   ///< topics whose name matches; with neither, every topic of the stack
    mcap::Compression compression = mcap::Compression::kZstd;
    double max_size_mb = 0;     ///< start a new file beyond this size (0: never)
    double max_duration_s = 0;  ///< start a new file after this long (0: never)
    /// Also the drawings of the recorded topics (docs/ros2.md, Recordings): the base on /tf,
    /// /gpmppi/markers.
    bool ros2_types = true;

    template <class V>
    void visit(V& v) {
      using namespace config;
      v("output", output, rule("a file name"));
      v("topics", topics, rule("topics of the stack (gpmppi topics lists them)"));
      v("regex", regex, rule("a valid regular expression"));
      v("compression", compression, choice(mcap::compression_names().all()));
      v("max_size_mb", max_size_mb, ge(0, "MB"));
      v("max_duration_s", max_duration_s, ge(0, "s"));
      v("ros2_types", ros2_types);
    }
    std::vector<std::string> validate() const;
  };

  struct TopicStatus {
    std::string topic;
    std::uint64_t messages = 0, bytes = 0;
  };
  struct Status {
    std::vector<TopicStatus> topics;
    std::vector<std::string> files;  ///< written so far, the open one last
    std::uint64_t file_bytes = 0;    ///< of the open file
    /// Why recording stopped (a full disk), else empty; what was written stays readable.
    std::string error;
  };

  /// The component, not started (for the registry; status() needs the type itself).
  static runtime::ComponentPtr make(runtime::Context& context, const Params& params);

  RecorderComponent(runtime::Context& context, const Params& params);
  ~RecorderComponent() override;
  Status status() const;

 private:
  struct Impl;
  void run() override;
  void stopped() override;  ///< drains what has come and closes the file
  Params params_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gpmppi::recording
