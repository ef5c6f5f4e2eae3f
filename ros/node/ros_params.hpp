#pragma once
// The private parameters of a node as the bridge reads them (NamedValue), for both nodes.

#include <ros/ros.h>

#include <string>
#include <utility>
#include <vector>

#include "gaplan_ros/wire.hpp"

namespace gaplan::ros_bridge {

// Every value under the private namespace, flattened to "robot/max_speed" keys.
inline void collect(const XmlRpc::XmlRpcValue& v, const std::string& key, const std::string& ns,
                    std::vector<NamedValue>& out) {
  NamedValue n;
  n.key = key;
  n.origin = ns + key;
  switch (v.getType()) {
    case XmlRpc::XmlRpcValue::TypeStruct:
      for (auto it = v.begin(); it != v.end(); ++it)
        collect(it->second, key.empty() ? it->first : key + "/" + it->first, ns, out);
      return;
    case XmlRpc::XmlRpcValue::TypeInt:
      n.value = static_cast<double>(static_cast<int>(const_cast<XmlRpc::XmlRpcValue&>(v)));
      n.is_integer = true;
      break;
    case XmlRpc::XmlRpcValue::TypeDouble:
      n.value = static_cast<double>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    case XmlRpc::XmlRpcValue::TypeBoolean:
      n.value = static_cast<bool>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    case XmlRpc::XmlRpcValue::TypeString:
      n.value = static_cast<std::string>(const_cast<XmlRpc::XmlRpcValue&>(v));
      break;
    default:
      n.value = std::string("<a list or binary value>");
      break;  // refused by the checks as a mistyped value
  }
  out.push_back(std::move(n));
}

// Every private parameter of the node `pnh` names.
inline std::vector<NamedValue> privateParams(const ros::NodeHandle& pnh) {
  std::vector<NamedValue> values;
  XmlRpc::XmlRpcValue all;
  if (pnh.getParam(pnh.getNamespace(), all)) collect(all, "", pnh.getNamespace() + "/", values);
  return values;
}

}  // namespace gaplan::ros_bridge
