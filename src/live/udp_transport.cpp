#include "sweepwatch/live/udp_transport.hpp"

#include <algorithm>
#include <chrono>
#include <optional>
#include <vector>

#include "sweepwatch/net/skeleton_datagram.hpp"

namespace sweepwatch {
namespace {

// What a receive's status makes of a poll; nullopt when a datagram is there to decode.
std::optional<InputPoll> poll_of(ReceiveStatus status, DatagramRejection& reason) noexcept {
  switch (status) {
    case ReceiveStatus::NothingWaiting: return InputPoll::Idle;
    case ReceiveStatus::Oversize: reason = DatagramRejection::Oversize; return InputPoll::Rejected;
    case ReceiveStatus::SenderRefused: reason = DatagramRejection::SenderRefused; return InputPoll::Rejected;
    case ReceiveStatus::Failed: reason = DatagramRejection::SocketError; return InputPoll::Rejected;
    case ReceiveStatus::Datagram: break;
  }
  return std::nullopt;
}

// The local end a sender binds: an ephemeral port on 127.0.0.1 while every destination is on
// loopback, else on every interface (the route picks the one a datagram leaves by; a socket bound
// to 127.0.0.1 cannot reach another host: sendto fails with EINVAL).
UdpEndpoint sending_end(const std::vector<UdpEndpoint>& destinations) noexcept {
  const bool all_loopback = std::all_of(destinations.begin(), destinations.end(), [](const UdpEndpoint& d) { return is_loopback(d); });
  return UdpEndpoint{all_loopback ? 0x7F000001U : 0U, 0};
}

}  // namespace

double shared_clock_now_s() noexcept {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

UdpLiveInput::UdpLiveInput(const UdpEndpoint& local, std::vector<std::uint32_t> allowed) : socket_(local) {
  socket_.allow_only(std::move(allowed));
}

InputPoll UdpLiveInput::poll(double timeout_s, InboundMessage& message, double& arrival_s, DatagramRejection& reason) noexcept {
  std::size_t size = 0;
  UdpEndpoint sender;
  ReceiveStatus status = socket_.receive(buffer_, size, sender);
  if (status == ReceiveStatus::NothingWaiting) {
    if (!socket_.wait_readable(timeout_s)) return InputPoll::Idle;
    status = socket_.receive(buffer_, size, sender);
  }
  arrival_s = shared_clock_now_s();
  if (const std::optional<InputPoll> p = poll_of(status, reason)) return *p;
  if (const auto r = decode_inbound_datagram(std::string_view(buffer_.data(), size), message)) {
    reason = *r;
    return InputPoll::Rejected;
  }
  return InputPoll::Message;
}

UdpVerdictOutput::UdpVerdictOutput(std::vector<UdpEndpoint> outputs) : socket_(sending_end(outputs)), outputs_(std::move(outputs)) {}

bool UdpVerdictOutput::publish(const MonitorEvent& event) noexcept {
  std::string_view datagram;
  try {
    verdict_message_of(event, message_);
    datagram = writer_.write(message_);
  } catch (...) {  // std::bad_alloc only: this verdict is lost, the next heartbeat repeats it
    return false;
  }
  bool all = true;
  for (const UdpEndpoint& to : outputs_) all = socket_.send_to(datagram, to) == SendStatus::Sent && all;
  return all;
}

UdpLiveSender::UdpLiveSender(const UdpEndpoint& to) : socket_(sending_end({to})), to_(to) {}

bool UdpLiveSender::send(const SkeletonFrame& frame, std::uint64_t sequence) noexcept {
  try {
    return socket_.send_to(frame_writer_.write(frame, sequence), to_) == SendStatus::Sent;
  } catch (...) {  // std::bad_alloc only
    return false;
  }
}

bool UdpLiveSender::send(const JointStateMessage& state, std::uint64_t sequence) noexcept {
  try {
    return socket_.send_to(encode_joint_state_datagram(state, sequence), to_) == SendStatus::Sent;
  } catch (...) {  // std::bad_alloc only
    return false;
  }
}

UdpVerdictInput::UdpVerdictInput(const UdpEndpoint& local) : socket_(local) {}

InputPoll UdpVerdictInput::poll(double timeout_s, VerdictMessage& verdict, DatagramRejection& reason) noexcept {
  if (!socket_.wait_readable(timeout_s)) return InputPoll::Idle;
  std::size_t size = 0;
  UdpEndpoint sender;
  if (const std::optional<InputPoll> p = poll_of(socket_.receive(buffer_, size, sender), reason)) return *p;
  if (const auto r = decode_verdict_datagram(std::string_view(buffer_.data(), size), verdict)) {
    reason = *r;
    return InputPoll::Rejected;
  }
  return InputPoll::Message;
}

}  // namespace sweepwatch
