#include "recording/recorder_component.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <sstream>

#include "idl_schema.hpp"
#include "mcap/reader.hpp"
#include "mcap/writer.hpp"
#include "runtime/message_types.hpp"
#include "runtime/reader.hpp"
#include "runtime/stamp.hpp"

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

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count());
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
  v.require(!output.empty(), "output", output, "a file name");
  v.require(compression == "zstd" || compression == "lz4" || compression == "none", "compression",
            compression, "zstd, lz4 or none");
  v.require(max_size_mb >= 0, "max_size_mb", max_size_mb, ">= 0");
  v.require(max_duration_s >= 0, "max_duration_s", max_duration_s, ">= 0");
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
  struct Tap {
    virtual ~Tap() = default;
    virtual void drain(Impl& impl) = 0;
    std::string topic, type, qos;
    std::uint16_t channel = 0;
    std::uint32_t sequence = 0;
    TopicStatus status;
  };
  template <class T>
  struct TypedTap : Tap {
    TypedTap(rt::Runtime& runtime, const rt::TopicSpec<T>& spec, std::function<void()> wake)
        : reader(runtime, spec, std::move(wake), kHistory) {}
    void drain(Impl& impl) override {
      reader.take([&](const T& m, const rt::SampleMeta&) {
        const std::uint64_t received = now_ns();
        if (!rt::to_cdr(m, payload)) {
          std::fprintf(stderr, "recorder: cannot serialize a message on %s\n", topic.c_str());
          return;
        }
        impl.write(*this, received, stamp_ns(m, received), payload.data, payload.length);
      });
    }
    rt::Reader<T> reader;
    eprosima::fastrtps::rtps::SerializedPayload_t payload;
  };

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
      tap->type = std::string(spec.type_name);
      tap->qos = qos_name(spec.qos);
      tap->status.topic = topic;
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
        std::fprintf(stderr, "recorder: %s was cut short (no summary): kept\n", path.c_str());
      }
      path = next;
    }
    if (path != first.string()) std::fprintf(stderr, "recorder: recording to %s\n", path.c_str());
    mcap::WriterOptions o;
    o.compression = mcap::parse_compression(params.compression);
    writer = std::make_unique<mcap::Writer>(path, o);
    files.push_back(path);
    opened = std::chrono::steady_clock::now();
    std::map<std::string, std::uint16_t> schema_ids;
    for (auto& tap : taps) {
      auto [it, added] = schema_ids.try_emplace(tap->type, 0);
      if (added) {
        it->second =
            writer->add_schema(tap->type, "omgidl", std::string(msgs::idl_schema(tap->type)));
      }
      tap->channel =
          writer->add_channel(it->second, tap->topic, "cdr", {{"qos_profile", tap->qos}});
    }
  }

  void write(Tap& tap, std::uint64_t log_time, std::uint64_t publish_time, const void* data,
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
      std::fprintf(stderr, "recorder: %s; recording stopped (its complete chunks stay readable)\n",
                   e.what());
      writer.reset();  // its destructor closes what it can and throws nothing
      std::lock_guard<std::mutex> lock(mutex);
      error = e.what();
      return false;
    }
  }

  Params params;
  std::vector<std::unique_ptr<Tap>> taps;
  std::unique_ptr<mcap::Writer> writer;
  std::vector<std::string> files;
  std::chrono::steady_clock::time_point opened;
  mutable std::mutex mutex;  // guards the status figures
  std::uint64_t file_bytes = 0;
  std::string error;
};

const rt::Endpoints& RecorderComponent::endpoints() {
  static const rt::Endpoints endpoints{{rt::Endpoint::kSubscribe, "*"}};
  return endpoints;
}

RecorderComponent::RecorderComponent(rt::Context& context, const Params& params) : params_(params) {
  if (std::filesystem::path(params_.output).is_relative() && !context.base_dir.empty()) {
    params_.output = (std::filesystem::path(context.base_dir) / params_.output).string();
  }
  impl_ = std::make_unique<Impl>(context.runtime, params_, worker_.waker());
  try {
    impl_->open_file();
  } catch (const std::exception& e) {
    throw rt::ConfigError(std::string("recorder: ") + e.what());
  }
}

RecorderComponent::~RecorderComponent() { stop(); }

void RecorderComponent::start() {
  worker_.start([this] { run(); });
}

void RecorderComponent::stop() {
  worker_.stop();
  if (impl_ && impl_->writer && impl_->drain_all()) {  // what came before the stop
    try {
      impl_->writer->close();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "recorder: %s\n", e.what());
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
  for (const auto& tap : impl_->taps) s.topics.push_back(tap->status);
  s.files = impl_->files;
  s.file_bytes = impl_->file_bytes;
  s.error = impl_->error;
  return s;
}

}  // namespace gpmppi::recording
