#include "sweepwatch/dds/dds_participant.hpp"

#include <memory>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include "sweepwatch/net/udp_endpoint.hpp"

namespace sweepwatch {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::IPLocator;
using eprosima::fastrtps::rtps::Locator_t;

namespace {

std::string dotted(std::uint32_t address) {
  const std::string text = to_string(UdpEndpoint{address, 0});
  return text.substr(6, text.rfind(':') - 6);  // udp://A.B.C.D:0
}

Locator_t udp_locator(std::uint32_t address) {
  Locator_t l;
  l.kind = LOCATOR_KIND_UDPv4;
  l.port = 0;  // Fast DDS fills in the domain's well-known port of this participant
  IPLocator::setIPv4(l, dotted(address));
  return l;
}

// ROS 2's default QoS profile: reliable, volatile, keep last 10 (a writer's or a reader's).
template <typename Qos>
Qos ros2_default(Qos q) {
  q.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  q.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  q.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  q.history().depth = 10;
  return q;
}

}  // namespace

dds::DomainParticipantQos dds_participant_qos(const DdsNetwork& network, const std::string& name) {
  dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
  q.name(name);
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList = {dotted(network.interface_address)};
  udp->maxInitialPeersRange = kDdsParticipantsPerHost;
  q.transport().user_transports = {udp};
  q.transport().use_builtin_transports = false;
  auto& wire = q.wire_protocol();
  wire.builtin.metatrafficUnicastLocatorList.clear();
  wire.builtin.metatrafficMulticastLocatorList.clear();
  wire.builtin.initialPeersList.clear();
  wire.default_unicast_locator_list.clear();
  wire.default_multicast_locator_list.clear();
  wire.builtin.metatrafficUnicastLocatorList.push_back(udp_locator(network.interface_address));
  wire.default_unicast_locator_list.push_back(udp_locator(network.interface_address));
  if (network.peers.empty()) wire.builtin.initialPeersList.push_back(udp_locator(network.interface_address));
  for (const std::uint32_t peer : network.peers) wire.builtin.initialPeersList.push_back(udp_locator(peer));
  wire.builtin.avoid_builtin_multicast = true;
  return q;
}

DdsParticipant::DdsParticipant(std::uint32_t domain, const DdsNetwork& network, const std::string& name,
                               dds::DomainParticipantListener* discovery) {
  // StatusMask::none(): the readers' own listeners keep their data callbacks (a participant
  // listener with on_data_on_readers enabled would take them); discovery is reported regardless.
  participant_ = dds::DomainParticipantFactory::get_instance()->create_participant(
      static_cast<dds::DomainId_t>(domain), dds_participant_qos(network, name), discovery, dds::StatusMask::none());
  if (participant_ == nullptr)
    throw std::runtime_error("Fast DDS could not create a participant on domain " + std::to_string(domain) + ", interface " +
                             dotted(network.interface_address));
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    (void)participant_->delete_contained_entities();
    (void)dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
    throw std::runtime_error("Fast DDS could not create a publisher and a subscriber");
  }
}

DdsParticipant::~DdsParticipant() {
  (void)participant_->delete_contained_entities();
  (void)dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* DdsParticipant::topic(const char* name, const dds::TypeSupport& type) {
  if (dds::TopicDescription* existing = participant_->lookup_topicdescription(name)) return static_cast<dds::Topic*>(existing);
  if (participant_->find_type(type.get_type_name()).empty() && type.register_type(participant_) != ReturnCode_t::RETCODE_OK)
    throw std::runtime_error("Fast DDS could not register the type " + type.get_type_name());
  dds::Topic* t = participant_->create_topic(name, type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error(std::string("Fast DDS could not create the topic ") + name);
  return t;
}

dds::DataWriter* DdsParticipant::writer(const char* name, const dds::TypeSupport& type, dds::DataWriterListener* listener) {
  dds::DataWriter* w = publisher_->create_datawriter(topic(name, type), ros2_default(dds::DATAWRITER_QOS_DEFAULT), listener);
  if (w == nullptr) throw std::runtime_error(std::string("Fast DDS could not create a writer on ") + name);
  return w;
}

dds::DataReader* DdsParticipant::reader(const char* name, const dds::TypeSupport& type, dds::DataReaderListener* listener) {
  dds::DataReader* r = subscriber_->create_datareader(topic(name, type), ros2_default(dds::DATAREADER_QOS_DEFAULT), listener);
  if (r == nullptr) throw std::runtime_error(std::string("Fast DDS could not create a reader on ") + name);
  return r;
}

}  // namespace sweepwatch
