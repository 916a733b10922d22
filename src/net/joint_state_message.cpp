#include "sweepwatch/net/joint_state_message.hpp"

#include <algorithm>

#include <nlohmann/json.hpp>

namespace sweepwatch {

bool JointName::assign(std::string_view name) noexcept {
  size_ = 0;
  if (name.size() > kMaxBytes) return false;
  std::copy(name.begin(), name.end(), text_.begin());
  size_ = name.size();
  return true;
}

std::string encode_joint_state_datagram(const JointStateMessage& s, std::uint64_t sequence) {
  nlohmann::ordered_json j;
  j["t"] = s.stamp_s;
  j["seq"] = sequence;
  j["positions"] = nlohmann::ordered_json::array();
  j["velocities"] = nlohmann::ordered_json::array();
  for (Eigen::Index k = 0; k < s.q.size(); ++k) {
    j["positions"].push_back(s.q[k]);
    j["velocities"].push_back(s.qdot[k]);
  }
  if (s.named) {
    j["names"] = nlohmann::ordered_json::array();
    for (const JointName& n : s.names) j["names"].push_back(std::string(n.view()));
  }
  return j.dump();
}

}  // namespace sweepwatch
