#pragma once
/// \file
/// The UDP JSON transport of a live cell: one socket receives skeleton-frame and joint-state
/// datagrams (net/inbound_datagram.hpp), another sends each verdict as the compact verdict
/// datagram (net/verdict_datagram.hpp, README "Datagrams") to every output; `play` sends the
/// datagrams, `listen` decodes the verdicts.

#include <array>
#include <string>
#include <vector>

#include "sweepwatch/live/live_transport.hpp"
#include "sweepwatch/net/skeleton_datagram.hpp"
#include "sweepwatch/net/udp_socket.hpp"

namespace sweepwatch {

class UdpLiveInput final : public LiveInput {
 public:
  /// Binds `local`; with a non-empty `allowed`, other senders are dropped (SenderRefused).
  UdpLiveInput(const UdpEndpoint& local, std::vector<std::uint32_t> allowed = {});
  [[nodiscard]] InputPoll poll(double timeout_s, InboundMessage& message, double& arrival_s,
                               DatagramRejection& reason) noexcept override;
  [[nodiscard]] const UdpEndpoint& local() const noexcept { return socket_.local(); }
  /// Datagrams lost in the kernel for a full receive buffer (UdpSocket::kernel_drops()).
  [[nodiscard]] std::uint32_t kernel_drops() const noexcept { return socket_.kernel_drops(); }

 private:
  UdpSocket socket_;
  std::array<char, kMaxDatagramBytes> buffer_{};
};

class UdpVerdictOutput final : public VerdictOutput {
 public:
  /// Sends from an ephemeral port on 127.0.0.1 while every output is on loopback, else from one on
  /// every interface (so that another host is reachable).
  explicit UdpVerdictOutput(std::vector<UdpEndpoint> outputs);
  [[nodiscard]] bool publish(const MonitorEvent& event) noexcept override;

 private:
  UdpSocket socket_;
  std::vector<UdpEndpoint> outputs_;
  VerdictMessage message_;  // reused: publishing allocates nothing in steady state
  VerdictDatagramWriter writer_;
};

class UdpLiveSender final : public LiveSender {
 public:
  /// Sends from an ephemeral port on 127.0.0.1 when `to` is on loopback, on any interface otherwise.
  explicit UdpLiveSender(const UdpEndpoint& to);
  [[nodiscard]] bool wait_for_receiver(double) noexcept override { return true; }
  [[nodiscard]] bool wait_until_delivered(double) noexcept override { return true; }
  /// Allocation-free in steady state (SkeletonDatagramWriter).
  [[nodiscard]] bool send(const SkeletonFrame& frame, std::uint64_t sequence) noexcept override;
  [[nodiscard]] bool send(const JointStateMessage& state, std::uint64_t sequence) noexcept override;

 private:
  UdpSocket socket_;
  UdpEndpoint to_;
  SkeletonDatagramWriter frame_writer_;
};

class UdpVerdictInput final : public VerdictInput {
 public:
  explicit UdpVerdictInput(const UdpEndpoint& local);
  [[nodiscard]] InputPoll poll(double timeout_s, VerdictMessage& verdict, DatagramRejection& reason) noexcept override;
  [[nodiscard]] const UdpEndpoint& local() const noexcept { return socket_.local(); }

 private:
  UdpSocket socket_;
  std::array<char, kMaxDatagramBytes> buffer_{};
};

}  // namespace sweepwatch
