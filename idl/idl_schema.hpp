#pragma once
// The self-contained IDL text of each message type, as an MCAP omgidl schema wants it: the type's
// file with every file it includes pasted in first. Generated from idl/ at configure time.

#include <string>
#include <string_view>

namespace gpmppi::msgs {

/// "pkg::msg::Name" -> IDL text; empty for a type not defined in idl/.
std::string_view idl_schema(std::string_view type_name);

/// "pkg::msg::Name" -> its ros2msg text (MCAP's ros2 profile, as rosbag2 writes it): the type's
/// fields, then each type it uses after a line of '=' and "MSG: pkg/Name"; empty for a type not
/// defined in idl/.
std::string ros2msg_schema(std::string_view type_name);

}  // namespace gpmppi::msgs
