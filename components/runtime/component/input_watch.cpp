#include "runtime/component/input_watch.hpp"

#include <algorithm>

namespace gpmppi::runtime {

std::string InputWatch::update(Clock::time_point now, const std::vector<InputStatus>& inputs) {
  if (!started_) {
    started_ = true;
    start_ = now;
  }
  seen_.resize(inputs.size(), Seen{0, 0, start_, start_});
  const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(grace_).count();
  std::string lacking;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const InputStatus& in = inputs[i];
    Seen& s = seen_[i];
    const std::uint64_t accepted = in.received - in.refused;
    if (in.received != s.received) s.received_at = now;
    if (accepted != s.accepted) s.accepted_at = now;
    s.received = in.received;
    s.accepted = accepted;
    std::string why;
    if (in.once && accepted > 0) continue;  // had what it needs
    if (in.writers == 0) {
      why = "no publisher";
    } else if (now - s.received_at >= grace_) {
      why = std::to_string(in.writers) + (in.writers == 1 ? " publisher" : " publishers") +
            ", no data " + (in.received == 0 ? "yet" : "for " + std::to_string(seconds) + " s");
    } else if (now - s.accepted_at >= grace_) {
      why = "data refused: " + in.refusal;
    }
    if (!why.empty()) {
      lacking += (lacking.empty() ? "" : "; ") + in.topic + " (" + in.type + "): " + why;
    }
  }
  if (now - start_ < grace_) return "";
  const std::string state = lacking.empty() ? "every input has data" : "waiting for " + lacking;
  // The first report only when something is missing: a stack that runs says nothing.
  if (state == said_ || (said_.empty() && lacking.empty())) return "";
  said_ = state;
  return state;
}

std::string ros_topic_name(const std::string& dds_topic) {
  return dds_topic.rfind("rt/", 0) == 0 ? dds_topic.substr(2) : dds_topic;
}

std::string ros_type_name(const std::string& dds_type) {
  std::string out;
  for (std::size_t at = 0; at < dds_type.size();) {
    const std::size_t end = std::min(dds_type.find("::", at), dds_type.size());
    const std::string part = dds_type.substr(at, end - at);
    if (part != "dds_") out += (out.empty() ? "" : "/") + part;
    at = end + 2;
  }
  if (!out.empty() && out.back() == '_') out.pop_back();
  return out;
}

}  // namespace gpmppi::runtime
