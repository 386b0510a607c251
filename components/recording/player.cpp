#include "recording/player.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <thread>

#include "recording/record_types.hpp"
#include "runtime/dds/message_types.hpp"
#include "runtime/dds/reader.hpp"
#include "runtime/dds/stamp.hpp"
#include "runtime/dds/writer.hpp"

namespace gpmppi::recording {

namespace rt = gpmppi::runtime;

struct Player::Outlet {
  virtual ~Outlet() = default;
  /// Deserializes the recorded bytes into a loaned sample and publishes it.
  virtual bool publish(const mcap::MessageView& m) = 0;
  /// A /tf message of the recording, seen before what it places (the cloud's outlet keeps its
  /// sensor poses from them).
  virtual void sees_tf(const mcap::MessageView&) {}
};

namespace {

constexpr const char* kTf = "/tf";

template <class T>
struct TypedOutlet : Player::Outlet {
  TypedOutlet(rt::Runtime& runtime, const rt::TopicSpec<T>& spec) : writer(runtime, spec) {}
  bool publish(const mcap::MessageView& m) override {
    bool ok = false;
    if constexpr (rt::kIsPlain<T>) {
      writer.publish([&](T& sample) { ok = rt::from_cdr(m.data, m.size, sample, payload); });
    } else {  // no loans for a type that is not plain (the movers' markers)
      T sample;
      ok = rt::from_cdr(m.data, m.size, sample, payload) && writer.write(sample);
    }
    return ok;
  }
  rt::Writer<T> writer;
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
};

// The stack's cloud from its recorded form (record_types.hpp): the PointCloud2 and the sensor's
// pose that /tf holds at its stamp, written just before it; numbered in the order played.
struct CloudOutlet : Player::Outlet {
  explicit CloudOutlet(rt::Runtime& runtime) : writer(runtime, rt::topics::kPoints) {}
  void sees_tf(const mcap::MessageView& m) override {
    if (!rt::from_cdr(m.data, m.size, transforms, payload)) return;
    for (const auto& t : transforms.transforms()) {
      if (t.child_frame_id() == kSensorFrame) poses[rt::to_ns(t.header().stamp())] = t;
    }
  }
  bool publish(const mcap::MessageView& m) override {
    if (!rt::from_cdr(m.data, m.size, points, payload)) return false;
    const auto pose = poses.find(rt::to_ns(points.header().stamp()));
    if (pose == poses.end()) return false;
    bool ok = false;
    writer.publish([&](gpmppi_msgs::msg::PointCloud& cloud) {
      ok = from_record(points, pose->second, seq, cloud);
    });
    seq += ok;
    return ok;
  }
  rt::Writer<gpmppi_msgs::msg::PointCloud> writer;
  std::map<std::int64_t, geometry_msgs::msg::TransformStamped> poses;  // by stamp [ns]
  tf2_msgs::msg::TFMessage transforms;
  sensor_msgs::msg::PointCloud2 points;
  std::uint32_t seq = 0;
  eprosima::fastrtps::rtps::SerializedPayload_t payload;
};

}  // namespace

Player::Player(rt::Runtime& runtime, const std::string& file, std::vector<std::string> topics)
    : runtime_(runtime), reader_(std::make_unique<mcap::Reader>(file)) {
  const auto is_ros2msg = [&](const mcap::Channel& ch) {
    const auto it = reader_->schemas().find(ch.schema_id);
    return it != reader_->schemas().end() && it->second.encoding == "ros2msg";
  };
  for (const auto& [id, ch] : reader_->channels()) {
    if (!topics.empty() && std::find(topics.begin(), topics.end(), ch.topic) == topics.end()) {
      continue;
    }
    if (ch.topic == rt::ros_name(rt::topics::kPoints.name) && is_ros2msg(ch)) {
      outlets_.emplace_back(ch.topic, std::make_unique<CloudOutlet>(runtime));
      tf_reader_ = outlets_.back().second.get();
      continue;
    }
    // The recording's other ROS 2 types are drawings or outputs of the stack: the stack's
    // inputs are played.
    if (is_ros2msg(ch)) continue;
    bool known = false;
    rt::for_each_topic([&](const auto& spec) {
      using T = typename std::decay_t<decltype(spec)>::Message;
      if (rt::ros_name(spec.name) == ch.topic) {
        outlets_.emplace_back(ch.topic, std::make_unique<TypedOutlet<T>>(runtime, spec));
        known = true;
      }
    });
    if (!known) unknown_.push_back(ch.topic);
  }
}

Player::~Player() = default;

Player::Outlet* Player::outlet(const std::string& topic) {
  for (auto& [t, o] : outlets_) {
    if (t == topic) return o.get();
  }
  return nullptr;
}

std::uint64_t Player::play(
    std::uint64_t start,
    const std::function<bool(const mcap::Channel&, const mcap::MessageView&)>& pace) {
  std::uint64_t published = 0;
  bool stop = false;
  mcap::ReadOptions o;
  o.start = start;
  reader_->read(o, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    if (tf_reader_ != nullptr && ch.topic == kTf) return tf_reader_->sees_tf(m);
    Outlet* out = stop ? nullptr : outlet(ch.topic);
    if (out == nullptr) return;
    if (!pace(ch, m)) {
      stop = true;
      return;
    }
    if (!out->publish(m)) {
      log_("decode " + ch.topic, "a message on " + ch.topic + " does not decode");
    }
    ++published;
  });
  return published;
}

std::uint64_t Player::play_lockstep(std::chrono::duration<double> deadline,
                                    const std::function<bool(std::uint64_t)>& after_tick) {
  // The sim's inputs, grouped by stamp (= publish time): the recorder's log order across topics
  // is the order it drained them in, not the order the sim published them.
  struct Input {
    std::uint64_t stamp;
    int rank;  // within a tick: clock, odometry, cloud, as the sim publishes
    std::string topic, bytes;
    mcap::MessageView view;
  };
  const std::vector<std::string_view> order{rt::ros_name(rt::topics::kClock.name),
                                            rt::ros_name(rt::topics::kOdom.name),
                                            rt::ros_name(rt::topics::kPoints.name)};
  const std::string goal_topic(rt::ros_name(rt::topics::kGoal.name));
  std::vector<Input> inputs;
  std::string goal;
  mcap::MessageView goal_view;
  reader_->read({}, [&](const mcap::Channel& ch, const mcap::MessageView& m) {
    if (tf_reader_ != nullptr && ch.topic == kTf) return tf_reader_->sees_tf(m);
    if (ch.topic == goal_topic && goal.empty()) {
      goal.assign(reinterpret_cast<const char*>(m.data), m.size);
      goal_view = m;
      return;
    }
    const auto it = std::find(order.begin(), order.end(), ch.topic);
    if (it == order.end() || outlet(ch.topic) == nullptr) return;
    inputs.push_back({m.publish_time, static_cast<int>(it - order.begin()), ch.topic,
                      std::string(reinterpret_cast<const char*>(m.data), m.size), m});
  });
  std::stable_sort(inputs.begin(), inputs.end(), [](const Input& a, const Input& b) {
    return a.stamp < b.stamp || (a.stamp == b.stamp && a.rank < b.rank);
  });
  auto publish = [&](const std::string& topic, const std::string& bytes, mcap::MessageView m) {
    m.data = reinterpret_cast<const std::byte*>(bytes.data());
    m.size = bytes.size();
    if (Outlet* out = outlet(topic); out == nullptr || !out->publish(m)) {
      log_("decode " + topic, "a message on " + topic + " does not decode");
    }
  };

  // As the sim does: wait for the planner's cmd_vel writer, let the other matches settle, and
  // only then publish the first tick (volatile readers that match later would miss it).
  rt::Reader<geometry_msgs::msg::Twist> cmd(runtime_, rt::topics::kCmdVel);
  using Clock = std::chrono::steady_clock;
  const auto limit = std::chrono::duration_cast<Clock::duration>(deadline);
  const auto give_up = Clock::now() + limit;
  while (cmd.matched_writers() < 1 && Clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (!goal.empty()) publish(goal_topic, goal, goal_view);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  cmd.take([](const geometry_msgs::msg::Twist&, const rt::SampleMeta&) {});

  std::uint64_t ticks = 0;
  for (std::size_t i = 0; i < inputs.size();) {
    const std::uint64_t stamp = inputs[i].stamp;
    for (; i < inputs.size() && inputs[i].stamp == stamp; ++i) {
      publish(inputs[i].topic, inputs[i].bytes, inputs[i].view);
    }
    int answers = 0;
    const auto tick_deadline = Clock::now() + limit;
    while (answers == 0 && Clock::now() < tick_deadline) {
      answers += cmd.take([](const geometry_msgs::msg::Twist&, const rt::SampleMeta&) {});
      if (answers == 0) std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    if (answers == 0) {
      log_.say("lockstep tick %llu: no rt/cmd_vel within %.1f s, stopping",
               static_cast<unsigned long long>(ticks), deadline.count());
      break;
    }
    ++ticks;
    if (!after_tick(ticks - 1)) break;
  }
  return ticks;
}

}  // namespace gpmppi::recording
