#include "sweepwatch/net/datagram_rejection.hpp"

namespace sweepwatch {

const char* to_string(DatagramRejection r) noexcept {
  switch (r) {
    case DatagramRejection::Oversize: return "oversize";
    case DatagramRejection::TooDeep: return "nested too deep";
    case DatagramRejection::BadJson: return "bad json";
    case DatagramRejection::NotFinite: return "not finite";
    case DatagramRejection::WrongCount: return "wrong joint count";
    case DatagramRejection::BadField: return "bad field";
    case DatagramRejection::UnknownKind: return "unknown kind";
    case DatagramRejection::UnknownCamera: return "unknown camera";
    case DatagramRejection::RepeatedSequence: return "repeated sequence";
    case DatagramRejection::ReorderedSequence: return "reordered sequence";
    case DatagramRejection::TooManySources: return "too many sources";
    case DatagramRejection::SenderRefused: return "sender not allowed";
    case DatagramRejection::Late: return "late";
    case DatagramRejection::BeforeClock: return "before the schedule clock";
    case DatagramRejection::BadCdr: return "bad cdr";
    case DatagramRejection::UnknownJointName: return "unknown joint name";
    case DatagramRejection::MissingJointName: return "missing joint name";
    case DatagramRejection::SocketError: return "socket error";
  }
  return "unknown";
}

}  // namespace sweepwatch
