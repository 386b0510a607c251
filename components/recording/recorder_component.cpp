#include "recording/recorder_component.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "idl_schema.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "recording/record_types.hpp"
#include "ros2_bridge/bridge_component.hpp"
#include "ros2_bridge/conversions.hpp"
#include "ros2_bridge/standard_outputs.hpp"
#include "runtime/component/log.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"

namespace gpmppi::recording {

namespace rt = gpmppi::runtime;

namespace {

// Samples each reader keeps until the recorder takes them: a topic's own depth (1 for cmd_vel)
// would drop messages whenever a take comes late.
constexpr int kHistory = 64;

const char* qos_name(rt::QosProfile q) {
  switch (q) {
    case rt::QosProfile::kStream:
      return "stream";
    case rt::QosProfile::kLatched:
      return "latched";
    case rt::QosProfile::kCommand:
      return "command";
    case rt::QosProfile::kSensorData:
      return "sensor_data";
  }
  return "?";
}

template <class T>
std::uint64_t stamp_ns(const T& m, std::uint64_t otherwise) {
  if constexpr (requires { m.stamp().sec(); }) {
    return static_cast<std::uint64_t>(rt::to_ns(m.stamp()));
  } else {
    return otherwise;
  }
}

std::vector<std::string> split_words(const std::string& s) {
  std::istringstream in(s);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

}  // namespace

namespace {

// A topic given on the command line or in params: its DDS or its MCAP name.
bool names_topic(const std::string& word, std::string_view dds_name) {
  return word == dds_name || word == rt::ros_name(dds_name);
}

}  // namespace

std::vector<std::string> RecorderComponent::Params::validate() const {
  rt::Violations v("recorder");
  config::check_ranges(*this, v);
  v.require(!output.empty(), "output", output, "a file name");
  bool regex_ok = true;
  try {
    std::regex r(regex);
  } catch (const std::regex_error&) {
    regex_ok = false;
  }
  v.require(regex_ok, "regex", regex, "a valid regular expression");
  std::vector<std::string> unknown;
  for (const std::string& t : split_words(topics)) {
    bool found = false;
    rt::for_each_topic([&](const auto& spec) { found = found || names_topic(t, spec.name); });
    if (!found) unknown.push_back(t);
  }
  v.require(unknown.empty(), "topics", unknown.empty() ? topics : unknown.front(),
            "topics of the stack (gpmppi topics lists them)");
  return v.take();
}

struct RecorderComponent::Impl {
  // One channel of the file.
  struct Channel {
    std::string topic, type, qos;
    bool ros2msg = false;  // a ROS 2 view: a ros2msg schema, else the type's omgidl
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
    TopicStatus status;
  };
  struct Tap : Channel {
    virtual ~Tap() = default;
    virtual void drain(Impl& impl) = 0;
  };
  template <class T>
  struct TypedTap : Tap {
    TypedTap(rt::Runtime& runtime, const rt::TopicSpec<T>& spec, std::function<void()> wake)
        : reader(runtime, spec, std::move(wake), kHistory) {}
    void drain(Impl& impl) override {
      reader.take([&](const T& m, const rt::SampleMeta&) {
        const auto received = static_cast<std::uint64_t>(rt::wall_ns());
        impl.record(*this, m, received, stamp_ns(m, received));
      });
    }
    rt::Reader<T> reader;
  };

  // The type a topic is recorded as: its ROS 2 standard type where that holds it, else its own.
  template <class T>
  static std::pair<std::string, bool> recorded_type(const rt::TopicSpec<T>& spec) {
    namespace g = gpmppi_msgs::msg;
    if constexpr (std::is_same_v<T, g::PointCloud>) return {"sensor_msgs::msg::PointCloud2", true};
    if constexpr (std::is_same_v<T, g::Costmap>) return {"nav_msgs::msg::OccupancyGrid", true};
    return {std::string(spec.type_name), false};
  }

  // Writes one message of a tap, in its recorded type, and what is drawn from it.
  template <class T>
  void record(Tap& tap, const T& m, std::uint64_t log_time, std::uint64_t stamp) {
    namespace g = gpmppi_msgs::msg;
    if constexpr (std::is_same_v<T, g::PointCloud>) {
      to_record(m, Views::kFrame, views.cloud, views.sensor.transforms()[0]);
      put(views.tf, views.sensor, log_time, stamp);  // the player finds it by the stamp
      put(tap, views.cloud, log_time, stamp);
    } else if constexpr (std::is_same_v<T, g::Costmap>) {
      put(tap, views.outputs.of(m), log_time, stamp);
    } else {
      put(tap, m, log_time, stamp);
      if (params.ros2_types) views.put(*this, m, log_time, stamp);
    }
  }

  // What Foxglove's 3D panel and RViz draw the recording with (docs/ros2.md, Recordings): the
  // frames on /tf (the base from the odometry, the sensor from each cloud), and the guidance as a
  // MarkerArray under the bridge's name; and the buffers of the recorded standard types.
  struct Views {
    static constexpr const char* kFrame = "odom";
    static constexpr const char* kBase = "base_link";
    Channel tf = view(bridge_name("tf"), "tf2_msgs::msg::TFMessage", "stream"),
            markers =
                view(bridge_name("markers"), "visualization_msgs::msg::MarkerArray", "latched");
    sensor_msgs::msg::PointCloud2 cloud;
    tf2_msgs::msg::TFMessage transforms, sensor{[] {
      tf2_msgs::msg::TFMessage m;
      m.transforms().resize(1);
      return m;
    }()};
    ros2_bridge::StandardOutputs outputs{kFrame};  // the costmap and guidance, as the bridge

    static Channel view(const std::string& topic, const std::string& type, const std::string& qos) {
      Channel c;
      c.topic = c.status.topic = topic;
      c.type = type;
      c.qos = qos;
      c.ros2msg = true;
      return c;
    }
    static std::string bridge_name(const std::string& key) {
      return std::string(
          rt::ros_name(rt::topic_name({}, key, ros2_bridge::BridgeComponent::topics())));
    }
    // The drawing of the tap whose messages are T, if it has one.
    template <class T>
    Channel* of(bool ros2_types) {
      namespace m = gpmppi_msgs::msg;
      if constexpr (std::is_same_v<T, m::PointCloud>) return &tf;  // the sensor's pose
      if (!ros2_types) return nullptr;
      if constexpr (std::is_same_v<T, m::Odometry>) return &tf;
      if constexpr (std::is_same_v<T, m::Subgoal>) return &markers;
      return nullptr;
    }
    template <class T>
    void put(Impl& impl, const T& m, std::uint64_t log_time, std::uint64_t stamp) {
      namespace rb = ros2_bridge;
      namespace g = gpmppi_msgs::msg;
      if constexpr (std::is_same_v<T, g::Odometry>) {
        rb::to_transform(m, kFrame, kBase, transforms);
        impl.put(tf, transforms, log_time, stamp);
      } else if constexpr (std::is_same_v<T, g::Plan>) {
        outputs.remember(m);
      } else if constexpr (std::is_same_v<T, g::Subgoal>) {
        impl.put(markers, outputs.of(m), log_time, stamp);
      }
    }
  };

  // Serializes m into channel c of the file.
  template <class M>
  void put(Channel& c, const M& m, std::uint64_t log_time, std::uint64_t publish_time) {
    if (!rt::to_cdr(m, payload)) {
      log("serialize " + c.topic, "cannot serialize a message on " + c.topic);
      return;
    }
    write(c, log_time, publish_time, payload.data, payload.length);
  }

  Impl(rt::Runtime& runtime, const Params& p, std::function<void()> wake) : params(p) {
    const auto wanted = split_words(p.topics);
    const std::regex re(p.regex);
    rt::for_each_topic([&](const auto& spec) {
      using T = typename std::decay_t<decltype(spec)>::Message;
      const std::string topic(rt::ros_name(spec.name));
      const bool pick = (wanted.empty() && p.regex.empty()) ||
                        std::any_of(wanted.begin(), wanted.end(),
                                    [&](const auto& w) { return names_topic(w, spec.name); }) ||
                        (!p.regex.empty() && std::regex_search(topic, re));
      if (!pick) return;
      auto tap = std::make_unique<TypedTap<T>>(runtime, spec, wake);
      tap->topic = topic;
      std::tie(tap->type, tap->ros2msg) = recorded_type(spec);
      tap->qos = qos_name(spec.qos);
      tap->status.topic = topic;
      if (Channel* view = views.of<T>(p.ros2_types);
          view && std::find(channels.begin(), channels.end(), view) == channels.end()) {
        channels.push_back(view);
      }
      channels.push_back(tap.get());
      taps.push_back(std::move(tap));
    });
  }

  void open_file() {
    std::string path = params.output;
    if (!files.empty()) {  // a split: name_001.mcap, name_002.mcap, ...
      const std::filesystem::path p(params.output);
      char suffix[16];
      std::snprintf(suffix, sizeof suffix, "_%03zu", files.size());
      path = (p.parent_path() / (p.stem().string() + suffix + p.extension().string())).string();
    }
    const auto parent = std::filesystem::path(path).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    // A file cut short (its recorder killed, and now restarted) is kept, not emptied: the
    // recording goes on in name.1.mcap, name.2.mcap, … A closed one is replaced, as a re-run
    // expects.
    const std::filesystem::path first(path);
    for (int n = 1; std::filesystem::is_regular_file(path) &&
                    std::filesystem::file_size(path) > 0 && !mcap::ends_with_magic(path);
         ++n) {
      const std::string next =
          (first.parent_path() /
           (first.stem().string() + "." + std::to_string(n) + first.extension().string()))
              .string();
      if (n == 1) {
        log.say("%s was cut short (no summary): kept", path.c_str());
      }
      path = next;
    }
    if (path != first.string()) log.say("recording to %s", path.c_str());
    mcap::WriterOptions o;
    o.compression = params.compression;
    writer = std::make_unique<mcap::Writer>(path, o);
    files.push_back(path);
    opened = std::chrono::steady_clock::now();
    std::map<std::string, std::uint16_t> schema_ids;
    for (Channel* c : channels) {
      auto [it, added] = schema_ids.try_emplace(c->type, 0);
      if (added && c->ros2msg) {  // MCAP's ros2 profile: "pkg/msg/Name", .msg text
        std::string name = c->type;
        name.replace(name.find("::"), 2, "/");
        name.replace(name.find("::"), 2, "/");
        it->second = writer->add_schema(name, "ros2msg", msgs::ros2msg_schema(c->type));
      } else if (added) {
        it->second = writer->add_schema(c->type, "omgidl", std::string(msgs::idl_schema(c->type)));
      }
      c->channel = writer->add_channel(it->second, c->topic, "cdr", {{"qos_profile", c->qos}});
    }
  }

  void write(Channel& tap, std::uint64_t log_time, std::uint64_t publish_time, const void* data,
             std::size_t size) {
    // The open chunk counts uncompressed: a split comes early rather than late.
    const bool too_big = params.max_size_mb > 0 &&
                         static_cast<double>(writer->file_bytes() + writer->pending_bytes()) +
                                 static_cast<double>(size) >
                             params.max_size_mb * 1e6;
    const bool too_long =
        params.max_duration_s > 0 && std::chrono::steady_clock::now() - opened >
                                         std::chrono::duration<double>(params.max_duration_s);
    if (too_big || too_long) {
      writer->close();
      open_file();
    }
    writer->write(tap.channel, tap.sequence++, log_time, publish_time, data, size);
    std::lock_guard<std::mutex> lock(mutex);
    ++tap.status.messages;
    tap.status.bytes += size;
    file_bytes = writer->file_bytes();
  }

  // Takes every tap's samples into the file; on a write error (a full disk) stops recording and
  // says why, instead of aborting the process (and the launcher restarting it in a loop).
  bool drain_all() {
    try {
      for (auto& tap : taps) tap->drain(*this);
      return true;
    } catch (const std::exception& e) {
      log.say("%s; recording stopped (its complete chunks stay readable)", e.what());
      writer.reset();  // its destructor closes what it can and throws nothing
      std::lock_guard<std::mutex> lock(mutex);
      error = e.what();
      return false;
    }
  }

  Params params;
  rt::Log log{"recorder"};
  Views views;
  std::vector<std::unique_ptr<Tap>> taps;
  std::vector<Channel*> channels;  // the taps' and their views', in the order of the file
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
  std::unique_ptr<mcap::Writer> writer;
  std::vector<std::string> files;
  std::chrono::steady_clock::time_point opened;
  mutable std::mutex mutex;  // guards the status figures
  std::uint64_t file_bytes = 0;
  std::string error;
};

rt::ComponentPtr RecorderComponent::make(rt::Context& context, const Params& params) {
  return rt::make_component<RecorderComponent>(context, params);
}

RecorderComponent::RecorderComponent(rt::Context& context, const Params& params)
    : WorkerComponent(context), params_(params) {
  if (std::filesystem::path(params_.output).is_relative() && !context.base_dir.empty()) {
    params_.output = (std::filesystem::path(context.base_dir) / params_.output).string();
  }
  impl_ = std::make_unique<Impl>(context.runtime, params_, worker_.waker());
  if (context.runtime.census()) return;  // its readers counted: no file
  try {
    impl_->open_file();
  } catch (const std::exception& e) {
    throw rt::ConfigError(std::string("recorder: ") + e.what());
  }
}

// Also used by value (gpmppi mcap record), not only through a ComponentPtr.
RecorderComponent::~RecorderComponent() { stop(); }

void RecorderComponent::stopped() {
  if (impl_ && impl_->writer && impl_->drain_all()) {  // what came before the stop
    try {
      impl_->writer->close();
    } catch (const std::exception& e) {
      impl_->log.say("%s", e.what());
      std::lock_guard<std::mutex> lock(impl_->mutex);
      impl_->error = e.what();
    }
    impl_->writer.reset();
  }
}

void RecorderComponent::run() {
  while (worker_.wait_for(std::chrono::milliseconds(100))) {
    if (!impl_->drain_all()) return;
  }
}

RecorderComponent::Status RecorderComponent::status() const {
  Status s;
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (const Impl::Channel* c : impl_->channels) s.topics.push_back(c->status);
  s.files = impl_->files;
  s.file_bytes = impl_->file_bytes;
  s.error = impl_->error;
  return s;
}

}  // namespace gpmppi::recording
