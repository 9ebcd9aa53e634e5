#pragma once
// ROS 2 messages from their CDR serialisation (cdr_reader.h) into ros_messages.h structs, field
// by field in the order of their .msg definitions (sensor_msgs, nav_msgs, geometry_msgs,
// std_msgs, builtin_interfaces; ROS 2 Humble and later, unchanged since Foxy).

#include <optional>
#include <string>

#include "sim/recording/import/ros_messages.h"

namespace millimap {

// Decodes `data` as a message of normalised `type` (NormaliseRosType). nullopt for a type the
// import does not read; InputError naming `where` for a buffer that is short or malformed.
std::optional<RosMessage> DecodeRos2Message(const std::string& type, const std::string& data,
                                            const std::string& where);

}  // namespace millimap
