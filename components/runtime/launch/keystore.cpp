#include "runtime/launch/keystore.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "runtime/component/registry.hpp"
#include "runtime/dds/topics.hpp"
#include "runtime/launch/launch_file.hpp"

namespace gpmppi::runtime {

std::string enclave_of_process(const std::string& process) { return "/gpmppi/" + process; }

std::vector<Grant> grants_of(const std::vector<LaunchFile>& files, const Registry& registry) {
  std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>> by_enclave;
  auto grant = [&](const std::string& enclave, const Endpoint& e) {
    auto& [publish, subscribe] = by_enclave[enclave];
    (e.kind == Endpoint::kPublish ? publish : subscribe).insert(e.topic);
  };
  for (const LaunchFile& file : files) {
    const std::string base_dir = std::filesystem::path(file.path).parent_path().string();
    for (const ProcessEntry& process : file.processes) {
      by_enclave[enclave_of_process(process.name)];
      for (const ComponentEntry& c : process.components) {
        const ComponentFactory* f = registry.find(c.type);
        if (f == nullptr) continue;  // a loaded launch file names known types only
        for (const Endpoint& e : f->endpoints(c.params, c.remap, base_dir, file.mode)) {
          grant(enclave_of_process(process.name), e);
          grant(kComposedEnclave, e);
        }
      }
    }
  }
  by_enclave[kLauncherEnclave];
  // Teleop drives the base directly or through the mux's teleop and e-stop inputs (their
  // defaults: the mux's own topics()).
  grant(kTeleopEnclave, {Endpoint::kPublish, std::string(topics::kCmdVel.name)});
  if (const ComponentFactory* mux = registry.find("cmd_mux")) {
    for (const char* key : {"teleop", "estop"}) {
      grant(kTeleopEnclave, {Endpoint::kPublish, topic_name({}, key, mux->topics)});
    }
  }
  grant(kObserverEnclave, {Endpoint::kSubscribe, "*"});
  for (std::string_view t :
       {topics::kPoints.name, topics::kOdom.name, topics::kGoal.name, topics::kClock.name}) {
    grant(kPlayerEnclave, {Endpoint::kPublish, std::string(t)});
  }
  grant(kPlayerEnclave, {Endpoint::kSubscribe, std::string(topics::kCmdVel.name)});
  std::vector<Grant> out;
  for (const auto& [enclave, ps] : by_enclave) {
    out.push_back(
        {enclave, {ps.first.begin(), ps.first.end()}, {ps.second.begin(), ps.second.end()}});
  }
  return out;
}

namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&') {
      out += "&amp;";
    } else if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}

void topic_list(std::ostringstream& x, const char* element, const std::vector<std::string>& names) {
  if (names.empty()) return;
  x << "        <" << element << ">\n          <topics>\n";
  for (const auto& n : names) x << "            <topic>" << escaped(n) << "</topic>\n";
  x << "          </topics>\n        </" << element << ">\n";
}

constexpr const char* kHeader =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">\n";

}  // namespace

std::string governance_xml() {
  std::ostringstream x;
  x << kHeader << "  <domain_access_rules>\n    <domain_rule>\n"
    << "      <domains><id_range><min>0</min><max>232</max></id_range></domains>\n"
    << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n        <topic_rule>\n"
    << "          <topic_expression>*</topic_expression>\n"
    << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    << "          <metadata_protection_kind>ENCRYPT</metadata_protection_kind>\n"
    << "          <data_protection_kind>ENCRYPT</data_protection_kind>\n"
    << "        </topic_rule>\n      </topic_access_rules>\n"
    << "    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return x.str();
}

std::string permissions_xml(const Grant& grant, int min_domain, int max_domain,
                            const std::string& not_before, const std::string& not_after) {
  std::ostringstream x;
  x << kHeader << "  <permissions>\n    <grant name=\"" << escaped(grant.enclave) << "\">\n"
    << "      <subject_name>CN=" << escaped(grant.enclave) << "</subject_name>\n"
    << "      <validity><not_before>" << not_before << "</not_before><not_after>" << not_after
    << "</not_after></validity>\n";
  // The rule also lets the participant join the domains: one that may publish and subscribe to
  // nothing has it too.
  x << "      <allow_rule>\n        <domains><id_range><min>" << min_domain << "</min><max>"
    << max_domain << "</max></id_range></domains>\n";
  topic_list(x, "publish", grant.publish);
  topic_list(x, "subscribe", grant.subscribe);
  x << "      </allow_rule>\n";
  x << "      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return x.str();
}

}  // namespace gpmppi::runtime
