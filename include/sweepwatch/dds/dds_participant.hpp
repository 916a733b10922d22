#pragma once
/// \file
/// A Fast DDS domain participant as every sweepwatch program creates it: UDPv4 on the cell's one
/// interface (loopback by default, DdsNetwork), no built-in transports, discovery by unicast to
/// the listed peers, no multicast locator at all; readers and writers with ROS 2's default QoS
/// (reliable, volatile, keep last 10).

#include <cstdint>
#include <string>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "sweepwatch/net/dds_network.hpp"

namespace sweepwatch {

/// Participants of one host find each other through these many participant ids per peer (the
/// metatraffic ports of ids 0..n-1 are where discovery announces itself).
inline constexpr std::uint32_t kDdsParticipantsPerHost = 12;

/// The QoS of a participant named `name` on `network` (the loopback-only rule: DESIGN "The live path").
[[nodiscard]] eprosima::fastdds::dds::DomainParticipantQos dds_participant_qos(const DdsNetwork& network, const std::string& name);

class DdsParticipant {
 public:
  /// Throws std::runtime_error when Fast DDS refuses (a domain id out of range, no such interface).
  /// `discovery`: told of every remote participant discovered (on_participant_discovery only:
  /// no status of the participant's entities goes to it); must outlive the participant.
  DdsParticipant(std::uint32_t domain, const DdsNetwork& network, const std::string& name,
                 eprosima::fastdds::dds::DomainParticipantListener* discovery = nullptr);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  /// A writer on `topic` of `type` (registered on first use); throws std::runtime_error.
  eprosima::fastdds::dds::DataWriter* writer(const char* topic, const eprosima::fastdds::dds::TypeSupport& type,
                                             eprosima::fastdds::dds::DataWriterListener* listener = nullptr);
  /// A reader on `topic` of `type`; throws std::runtime_error.
  eprosima::fastdds::dds::DataReader* reader(const char* topic, const eprosima::fastdds::dds::TypeSupport& type,
                                             eprosima::fastdds::dds::DataReaderListener* listener);
  [[nodiscard]] eprosima::fastdds::dds::DomainParticipant& participant() noexcept { return *participant_; }

 private:
  eprosima::fastdds::dds::Topic* topic(const char* name, const eprosima::fastdds::dds::TypeSupport& type);

  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
};

}  // namespace sweepwatch
